#pragma once
// The texture coordinates a glTF material's textures read. A glint mesh carries one set, so the
// textures a material uses (base colour, metallic-roughness, normal, emissive, clearcoat) must
// agree on the set (TEXCOORD_n) and on KHR_texture_transform; the importer applies that transform
// to the mesh's coordinates.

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

// A texture a glTF material reads.
struct GltfTextureRef {
    int index = -1; // into the file's textures; -1: none
    int texCoord = 0;
    const tinygltf::Value* transform = nullptr; // its KHR_texture_transform, if any
    std::string path;                           // names the texture info in messages
};

// Every texture of a material glint reads.
struct GltfMaterialTextures {
    GltfTextureRef baseColor, metallicRoughness, normal, emissive, clearcoat, clearcoatRoughness;
};

// `path` names the material in messages.
GltfMaterialTextures gltfMaterialTextures(const tinygltf::Material& material,
                                          const std::string& path, const GltfErrors& errors);

// The one mapping all of the material's textures share.
UvMapping gltfUvMapping(const GltfMaterialTextures& textures, const GltfErrors& errors);

} // namespace glint::scene
