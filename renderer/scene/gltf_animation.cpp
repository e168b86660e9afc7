#include "scene/gltf_animation.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <set>

namespace glint::scene {

namespace {

enum class Interpolation { Linear, Step, CubicSpline };

// One animated property of one node: key times and, per key, `width` values (three per key for
// cubic splines: in-tangent, value, out-tangent).
struct Channel {
    std::vector<float> times;
    std::vector<float> values;
    int width = 3;
    Interpolation interpolation = Interpolation::Linear;

    std::vector<float> at(std::size_t key, int part) const {
        const std::size_t stride = interpolation == Interpolation::CubicSpline ? 3 : 1;
        const auto first = values.begin() + static_cast<std::ptrdiff_t>(
                                                (key * stride + static_cast<std::size_t>(part)) *
                                                static_cast<std::size_t>(width));
        return {first, first + width};
    }

    // The value at `time`; `before`: the limit from earlier times (where a step jumps).
    std::vector<float> valueAt(float time, bool before) const {
        const int valuePart = interpolation == Interpolation::CubicSpline ? 1 : 0;
        if (time <= times.front())
            return at(0, valuePart);
        if (time > times.back() || (time == times.back() && !before))
            return at(times.size() - 1, valuePart);
        std::size_t next = 1;
        while (times[next] < time)
            ++next;
        if (times[next] == time && !before)
            return at(next, valuePart);
        const std::size_t previous = next - 1;
        const float span = times[next] - times[previous];
        const float s = (time - times[previous]) / span;
        if (interpolation == Interpolation::Step)
            return at(previous, 0);
        std::vector<float> result(static_cast<std::size_t>(width));
        if (interpolation == Interpolation::Linear) {
            const std::vector<float> a = at(previous, 0), b = at(next, 0);
            if (width == 4) { // rotations: along the great circle
                const glm::quat q = glm::slerp(glm::quat(a[3], a[0], a[1], a[2]),
                                               glm::quat(b[3], b[0], b[1], b[2]), s);
                return {q.x, q.y, q.z, q.w};
            }
            for (std::size_t i = 0; i < result.size(); ++i)
                result[i] = a[i] + s * (b[i] - a[i]);
            return result;
        }
        // Cubic Hermite spline between the two keys' values with their out- and in-tangents.
        const std::vector<float> p0 = at(previous, 1), m0 = at(previous, 2), p1 = at(next, 1),
                                 m1 = at(next, 0);
        const float s2 = s * s, s3 = s2 * s;
        for (std::size_t i = 0; i < result.size(); ++i)
            result[i] = (2 * s3 - 3 * s2 + 1) * p0[i] + (s3 - 2 * s2 + s) * span * m0[i] +
                        (-2 * s3 + 3 * s2) * p1[i] + (s3 - s2) * span * m1[i];
        return result;
    }
};

struct NodeChannels {
    std::optional<Channel> translation, rotation, scale;
};

Channel readChannel(const tinygltf::Model& model, const tinygltf::AnimationSampler& sampler,
                    int width, const std::string& path, const GltfErrors& errors) {
    Channel channel;
    channel.width = width;
    if (sampler.interpolation == "STEP")
        channel.interpolation = Interpolation::Step;
    else if (sampler.interpolation == "CUBICSPLINE")
        channel.interpolation = Interpolation::CubicSpline;
    else if (!sampler.interpolation.empty() && sampler.interpolation != "LINEAR")
        errors.fail(path + ".interpolation",
                    "unknown interpolation '" + sampler.interpolation + "'");
    channel.times =
        readFloatAccessor(model, sampler.input, 1, ComponentRule::Float, path + ".input", errors);
    if (channel.times.empty())
        errors.fail(path + ".input", "the sampler has no keys");
    for (std::size_t i = 0; i < channel.times.size(); ++i)
        if (!std::isfinite(channel.times[i]) || channel.times[i] < 0.0f ||
            (i > 0 && !(channel.times[i] > channel.times[i - 1])))
            errors.fail(path + ".input", "key times must be finite, at least 0 and increasing");
    channel.values = readFloatAccessor(model, sampler.output, width, ComponentRule::Float,
                                       path + ".output", errors);
    const std::size_t perKey = channel.interpolation == Interpolation::CubicSpline ? 3 : 1;
    if (channel.values.size() != channel.times.size() * perKey * static_cast<std::size_t>(width))
        errors.fail(path + ".output", "expected " + std::to_string(perKey) +
                                          " value(s) per key time, got " +
                                          std::to_string(channel.values.size() / width) + " for " +
                                          std::to_string(channel.times.size()));
    for (const float value : channel.values)
        if (!std::isfinite(value))
            errors.fail(path + ".output", "the values are not finite");
    return channel;
}

// The times that give the channel's motion exactly to linear keys: its key times, and for a
// cubic spline every frame time (1/30 s) between its first and last key.
void addKeyTimes(const Channel& channel, std::set<float>& times) {
    times.insert(channel.times.begin(), channel.times.end());
    if (channel.interpolation != Interpolation::CubicSpline)
        return;
    constexpr float kFrame = 1.0f / 30.0f;
    for (auto frame = static_cast<long>(std::ceil(channel.times.front() / kFrame));
         frame * kFrame < channel.times.back(); ++frame)
        times.insert(float(frame) * kFrame);
}

Trs staticPose(const tinygltf::Node& node) {
    Trs pose;
    if (node.translation.size() == 3)
        pose.translation = glm::vec3(node.translation[0], node.translation[1], node.translation[2]);
    if (node.rotation.size() == 4)
        pose.rotation = glm::normalize(glm::quat(float(node.rotation[3]), float(node.rotation[0]),
                                                 float(node.rotation[1]), float(node.rotation[2])));
    if (node.scale.size() == 3)
        pose.scale = glm::vec3(node.scale[0], node.scale[1], node.scale[2]);
    return pose;
}

Trs poseAt(const NodeChannels& channels, const Trs& rest, float time, bool before) {
    Trs pose = rest;
    if (channels.translation) {
        const std::vector<float> v = channels.translation->valueAt(time, before);
        pose.translation = {v[0], v[1], v[2]};
    }
    if (channels.rotation) {
        const std::vector<float> v = channels.rotation->valueAt(time, before);
        const glm::quat q(v[3], v[0], v[1], v[2]);
        pose.rotation = glm::length(q) > 0.0f ? glm::normalize(q) : rest.rotation;
    }
    if (channels.scale) {
        const std::vector<float> v = channels.scale->valueAt(time, before);
        pose.scale = {v[0], v[1], v[2]};
    }
    return pose;
}

bool jumpsAt(const std::optional<Channel>& channel, float time) {
    return channel && channel->interpolation == Interpolation::Step &&
           time > channel->times.front() &&
           std::binary_search(channel->times.begin(), channel->times.end(), time);
}

} // namespace

std::map<int, std::vector<MotionKey>> readNodeAnimations(const tinygltf::Model& model,
                                                         const GltfErrors& errors) {
    std::map<int, std::vector<MotionKey>> animations;
    if (model.animations.empty())
        return animations;
    const tinygltf::Animation& animation = model.animations.front();
    std::map<int, NodeChannels> nodes;
    for (std::size_t c = 0; c < animation.channels.size(); ++c) {
        const tinygltf::AnimationChannel& channel = animation.channels[c];
        const std::string path = "animations[0].channels[" + std::to_string(c) + "]";
        if (channel.target_path == "weights")
            continue; // morph targets are not imported
        if (channel.target_node < 0 ||
            static_cast<std::size_t>(channel.target_node) >= model.nodes.size())
            errors.fail(path + ".target.node", "the channel targets no node of the file");
        if (channel.sampler < 0 ||
            static_cast<std::size_t>(channel.sampler) >= animation.samplers.size())
            errors.fail(path + ".sampler", "the animation has no such sampler");
        if (!model.nodes[static_cast<std::size_t>(channel.target_node)].matrix.empty())
            errors.fail(path + ".target.node", "a node placed by a matrix cannot be animated");
        const tinygltf::AnimationSampler& sampler =
            animation.samplers[static_cast<std::size_t>(channel.sampler)];
        const std::string samplerPath =
            "animations[0].samplers[" + std::to_string(channel.sampler) + "]";
        NodeChannels& target = nodes[channel.target_node];
        if (channel.target_path == "translation")
            target.translation = readChannel(model, sampler, 3, samplerPath, errors);
        else if (channel.target_path == "rotation")
            target.rotation = readChannel(model, sampler, 4, samplerPath, errors);
        else if (channel.target_path == "scale")
            target.scale = readChannel(model, sampler, 3, samplerPath, errors);
        else
            errors.fail(path + ".target.path",
                        "unknown animated property '" + channel.target_path + "'");
    }
    for (const auto& [node, channels] : nodes) {
        std::set<float> times;
        for (const std::optional<Channel>* channel :
             {&channels.translation, &channels.rotation, &channels.scale})
            if (*channel)
                addKeyTimes(**channel, times);
        const Trs rest = staticPose(model.nodes[static_cast<std::size_t>(node)]);
        std::vector<MotionKey>& keys = animations[node];
        for (const float time : times) {
            if (jumpsAt(channels.translation, time) || jumpsAt(channels.rotation, time) ||
                jumpsAt(channels.scale, time))
                keys.push_back({time, poseAt(channels, rest, time, true)});
            keys.push_back({time, poseAt(channels, rest, time, false)});
        }
    }
    return animations;
}

} // namespace glint::scene
