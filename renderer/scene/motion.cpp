#include "scene/motion.hpp"

#include <cmath>
#include <glm/gtc/matrix_transform.hpp>

namespace glint::scene {

glm::mat4 Trs::matrix() const {
    return glm::translate(glm::mat4(1.0f), translation) * glm::mat4_cast(rotation) *
           glm::scale(glm::mat4(1.0f), scale);
}

Trs InstanceMotion::poseAt(float time) const {
    if (keys.empty())
        return {};
    const float first = keys.front().time, last = keys.back().time;
    if (repeat && last > first && time > last)
        time = first + std::fmod(time - first, last - first);
    if (time <= first)
        return keys.front().pose;
    if (time >= last)
        return keys.back().pose;
    std::size_t next = 1;
    while (keys[next].time < time)
        ++next;
    const MotionKey& a = keys[next - 1];
    const MotionKey& b = keys[next];
    const float t = (time - a.time) / (b.time - a.time);
    return {glm::mix(a.pose.translation, b.pose.translation, t),
            glm::slerp(a.pose.rotation, b.pose.rotation, t),
            glm::mix(a.pose.scale, b.pose.scale, t)};
}

} // namespace glint::scene
