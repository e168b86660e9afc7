#include "scene/gltf_lights.hpp"

#include <cmath>
#include <numbers>

namespace glint::scene {

namespace {

constexpr const char* kExtension = "KHR_lights_punctual";

bool isNonNegative(double value) {
    return std::isfinite(value) && value >= 0.0;
}

PunctualLight convertLight(const tinygltf::Light& source, const std::string& path,
                           const GltfErrors& errors) {
    PunctualLight light;
    light.name = source.name.empty() ? path : source.name;
    if (source.type == "point")
        light.kind = LightKind::Point;
    else if (source.type == "spot")
        light.kind = LightKind::Spot;
    else if (source.type == "directional")
        light.kind = LightKind::Directional;
    else
        errors.fail(path + ".type", "light type '" + source.type +
                                        "' is not supported (point, spot, directional are)");
    glm::vec3 color(1.0f);
    if (!source.color.empty()) {
        if (source.color.size() != 3)
            errors.fail(path + ".color", "expected 3 numbers");
        for (int c = 0; c < 3; ++c) {
            if (!isNonNegative(source.color[static_cast<std::size_t>(c)]))
                errors.fail(path + ".color", "must be finite and not negative");
            color[c] = static_cast<float>(source.color[static_cast<std::size_t>(c)]);
        }
    }
    if (!isNonNegative(source.intensity))
        errors.fail(path + ".intensity", "must be finite and not negative");
    light.intensity = color * static_cast<float>(source.intensity);
    // tinygltf reads an absent range as 0, glint's "no range".
    if (!isNonNegative(source.range))
        errors.fail(path + ".range", "must be greater than 0");
    light.range = static_cast<float>(source.range);
    if (light.kind == LightKind::Spot) {
        const double inner = source.spot.innerConeAngle;
        const double outer = source.spot.outerConeAngle;
        if (!(outer > 0.0 && outer <= 0.5 * std::numbers::pi))
            errors.fail(path + ".spot.outerConeAngle", "must be in (0, pi/2] radians");
        if (!(inner >= 0.0 && inner < outer))
            errors.fail(path + ".spot.innerConeAngle",
                        "must be at least 0 and less than outerConeAngle");
        light.innerConeDegrees = static_cast<float>(inner * 180.0 / std::numbers::pi);
        light.outerConeDegrees = static_cast<float>(outer * 180.0 / std::numbers::pi);
    }
    return light;
}

} // namespace

std::optional<PunctualLight> gltfNodeLight(const tinygltf::Model& model, const tinygltf::Node& node,
                                           const glm::mat4& world, const std::string& nodePath,
                                           const GltfErrors& errors) {
    const auto extension = node.extensions.find(kExtension);
    if (extension == node.extensions.end() || !extension->second.Has("light"))
        return std::nullopt;
    const std::string referencePath = nodePath + ".extensions." + kExtension + ".light";
    const tinygltf::Value& reference = extension->second.Get("light");
    const int index = reference.IsInt() ? reference.GetNumberAsInt() : -1;
    if (index < 0 || static_cast<std::size_t>(index) >= model.lights.size())
        errors.fail(referencePath, "light " + std::to_string(index) +
                                       " does not exist (the file "
                                       "defines " +
                                       std::to_string(model.lights.size()) + ")");
    PunctualLight light =
        convertLight(model.lights[static_cast<std::size_t>(index)],
                     std::string(kExtension) + ".lights[" + std::to_string(index) + "]", errors);
    light.position = glm::vec3(world[3]);
    const glm::vec3 forward = -glm::vec3(world[2]);
    if (!(glm::length(forward) > 0.0f) || !std::isfinite(glm::length(forward)))
        errors.fail(nodePath, "the light's transform has no direction");
    light.direction = glm::normalize(forward);
    return light;
}

} // namespace glint::scene
