#pragma once
// glTF's KHR_lights_punctual: the point, spot and directional lights nodes carry, placed by
// their node (lights shine along the node's -Z). Intensities are taken one to one in the units
// of material emission (candela as radiant intensity, lux as irradiance), as glTF pairs them
// with emission in nits.

#include "scene/gltf_accessor.hpp"
#include "scene/scene.hpp"

#include <optional>

namespace glint::scene {

// The light `node` (at `nodePath`, placed by `world`) carries, if any.
std::optional<PunctualLight> gltfNodeLight(const tinygltf::Model& model, const tinygltf::Node& node,
                                           const glm::mat4& world, const std::string& nodePath,
                                           const GltfErrors& errors);

} // namespace glint::scene
