#pragma once
// The texture coordinates a glTF material's textures read. A glint mesh carries one set, so the
// textures a material uses (base colour, metallic-roughness, normal) must agree on the set
// (TEXCOORD_n) and on KHR_texture_transform; the importer applies that transform to the mesh's
// coordinates.

#include "scene/gltf_accessor.hpp"

#include <glm/glm.hpp>

namespace glint::scene {

struct UvMapping {
    int set = 0;
    glm::mat3 transform{1.0f}; // uv' = (transform * vec3(uv, 1)).xy

    glm::vec2 apply(const glm::vec2& uv) const {
        return glm::vec2(transform * glm::vec3(uv, 1.0f));
    }
    bool operator==(const UvMapping&) const = default;
};

// `path` names the material in messages.
UvMapping gltfUvMapping(const tinygltf::Material& material, const std::string& path,
                        const GltfErrors& errors);

} // namespace glint::scene
