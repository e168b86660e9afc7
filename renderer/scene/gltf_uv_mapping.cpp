#include "scene/gltf_uv_mapping.hpp"

#include <cmath>
#include <optional>
#include <vector>

namespace glint::scene {

namespace {

struct TextureUse {
    int index;
    int texCoord;
    const tinygltf::ExtensionMap* extensions;
    std::string path;
};

glm::vec2 pair(const tinygltf::Value& object, const char* key, glm::vec2 fallback,
               const std::string& path, const GltfErrors& errors) {
    if (!object.Has(key))
        return fallback;
    const tinygltf::Value& value = object.Get(key);
    if (!value.IsArray() || value.ArrayLen() != 2 || !value.Get(0).IsNumber() ||
        !value.Get(1).IsNumber())
        errors.fail(path + "." + key, "expected 2 numbers");
    const glm::vec2 v(value.Get(0).GetNumberAsDouble(), value.Get(1).GetNumberAsDouble());
    if (!std::isfinite(v.x) || !std::isfinite(v.y))
        errors.fail(path + "." + key, "must be finite");
    return v;
}

// KHR_texture_transform: uv' = offset + R * (scale * uv). R turns the coordinates
// counter-clockwise in glTF's v-down texture space (the extension's examples and every
// implementation; the GLSL listing of its README has the opposite sign, glTF issue 1563).
UvMapping mappingOf(const TextureUse& use, const GltfErrors& errors) {
    UvMapping mapping;
    mapping.set = use.texCoord;
    const auto extension = use.extensions->find("KHR_texture_transform");
    if (extension == use.extensions->end())
        return mapping;
    const tinygltf::Value& t = extension->second;
    const std::string path = use.path + ".extensions.KHR_texture_transform";
    const glm::vec2 offset = pair(t, "offset", glm::vec2(0.0f), path, errors);
    const glm::vec2 scale = pair(t, "scale", glm::vec2(1.0f), path, errors);
    float rotation = 0.0f;
    if (t.Has("rotation")) {
        if (!t.Get("rotation").IsNumber() || !std::isfinite(t.Get("rotation").GetNumberAsDouble()))
            errors.fail(path + ".rotation", "expected a finite number");
        rotation = static_cast<float>(t.Get("rotation").GetNumberAsDouble());
    }
    if (t.Has("texCoord")) {
        if (!t.Get("texCoord").IsInt() || t.Get("texCoord").GetNumberAsInt() < 0)
            errors.fail(path + ".texCoord", "expected a non-negative integer");
        mapping.set = t.Get("texCoord").GetNumberAsInt();
    }
    const float c = std::cos(rotation), s = std::sin(rotation);
    // Columns: u' = c sx u + s sy v + ox, v' = -s sx u + c sy v + oy.
    mapping.transform =
        glm::mat3(glm::vec3(c * scale.x, -s * scale.x, 0.0f),
                  glm::vec3(s * scale.y, c * scale.y, 0.0f), glm::vec3(offset, 1.0f));
    return mapping;
}

} // namespace

UvMapping gltfUvMapping(const tinygltf::Material& material, const std::string& path,
                        const GltfErrors& errors) {
    const tinygltf::PbrMetallicRoughness& pbr = material.pbrMetallicRoughness;
    const TextureUse uses[] = {
        {pbr.baseColorTexture.index, pbr.baseColorTexture.texCoord,
         &pbr.baseColorTexture.extensions, path + ".pbrMetallicRoughness.baseColorTexture"},
        {pbr.metallicRoughnessTexture.index, pbr.metallicRoughnessTexture.texCoord,
         &pbr.metallicRoughnessTexture.extensions,
         path + ".pbrMetallicRoughness.metallicRoughnessTexture"},
        {material.normalTexture.index, material.normalTexture.texCoord,
         &material.normalTexture.extensions, path + ".normalTexture"}};
    std::optional<UvMapping> shared;
    std::string sharedPath;
    for (const TextureUse& use : uses) {
        if (use.index < 0)
            continue;
        const UvMapping mapping = mappingOf(use, errors);
        if (!shared) {
            shared = mapping;
            sharedPath = use.path;
        } else if (!(mapping == *shared)) {
            errors.fail(use.path, "reads other texture coordinates than " + sharedPath +
                                      " (a different TEXCOORD set or KHR_texture_transform); "
                                      "glint meshes carry one set per material");
        }
    }
    return shared.value_or(UvMapping{});
}

} // namespace glint::scene
