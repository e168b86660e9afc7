#pragma once
// Scripted motion of instances and the camera over time: keyframed translate * rotate * scale
// poses, interpolated linearly (rotations by slerp). A scene is posed at a time for one frame;
// Instance::transform is always the pose at time 0, so code that renders a still image ignores
// motion altogether.

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>
#include <vector>

namespace glint::scene {

struct Trs {
    glm::vec3 translation{0.0f};
    glm::quat rotation{1.0f, 0.0f, 0.0f, 0.0f};
    glm::vec3 scale{1.0f};
    glm::mat4 matrix() const; // translate * rotate * scale
};

struct MotionKey {
    float time = 0.0f; // seconds
    Trs pose;
};

// object to world at time t = outer * pose(t) * inner, where pose(t) interpolates the keys
// (sorted by time; held before the first and after the last, or, with `repeat`, repeated with
// the period between the first and the last key).
struct InstanceMotion {
    glm::mat4 outer{1.0f}; // where the animated frame is placed (a scene file's placement)
    glm::mat4 inner{1.0f}; // the object within the animated frame (a glTF node below it)
    std::vector<MotionKey> keys;
    bool repeat = false;

    Trs poseAt(float time) const;
    glm::mat4 transformAt(float time) const { return outer * poseAt(time).matrix() * inner; }
};

} // namespace glint::scene
