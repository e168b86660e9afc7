#include "scene/gltf_uv_mapping.hpp"

#include <cmath>
#include <optional>
#include <vector>

namespace glint::scene {

namespace {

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
UvMapping mappingOf(const GltfTextureRef& use, const GltfErrors& errors) {
    UvMapping mapping;
    mapping.set = use.texCoord;
    if (!use.transform)
        return mapping;
    const tinygltf::Value& t = *use.transform;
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

GltfTextureRef standardTexture(int index, int texCoord, const tinygltf::ExtensionMap& extensions,
                               std::string path) {
    const auto transform = extensions.find("KHR_texture_transform");
    return {index, texCoord, transform == extensions.end() ? nullptr : &transform->second,
            std::move(path)};
}

// A texture info inside an extension (tinygltf leaves those as JSON values); the schema has
// checked the types of `index` and `texCoord`.
GltfTextureRef extensionTexture(const tinygltf::Value& extension, const char* key,
                                const std::string& extensionPath, const GltfErrors& errors) {
    GltfTextureRef ref;
    ref.path = extensionPath + "." + key;
    if (!extension.Has(key))
        return ref;
    const tinygltf::Value& info = extension.Get(key);
    ref.index = info.Get("index").GetNumberAsInt();
    if (info.Has("texCoord"))
        ref.texCoord = info.Get("texCoord").GetNumberAsInt();
    if (info.Has("extensions") && info.Get("extensions").Has("KHR_texture_transform")) {
        ref.transform = &info.Get("extensions").Get("KHR_texture_transform");
        if (!ref.transform->IsObject())
            errors.fail(ref.path + ".extensions.KHR_texture_transform", "expected an object");
    }
    return ref;
}

} // namespace

GltfMaterialTextures gltfMaterialTextures(const tinygltf::Material& material,
                                          const std::string& path, const GltfErrors& errors) {
    const tinygltf::PbrMetallicRoughness& pbr = material.pbrMetallicRoughness;
    GltfMaterialTextures textures{
        standardTexture(pbr.baseColorTexture.index, pbr.baseColorTexture.texCoord,
                        pbr.baseColorTexture.extensions,
                        path + ".pbrMetallicRoughness.baseColorTexture"),
        standardTexture(pbr.metallicRoughnessTexture.index, pbr.metallicRoughnessTexture.texCoord,
                        pbr.metallicRoughnessTexture.extensions,
                        path + ".pbrMetallicRoughness.metallicRoughnessTexture"),
        standardTexture(material.normalTexture.index, material.normalTexture.texCoord,
                        material.normalTexture.extensions, path + ".normalTexture"),
        standardTexture(material.emissiveTexture.index, material.emissiveTexture.texCoord,
                        material.emissiveTexture.extensions, path + ".emissiveTexture"),
        {},
        {}};
    if (const auto clearcoat = material.extensions.find("KHR_materials_clearcoat");
        clearcoat != material.extensions.end()) {
        const std::string clearcoatPath = path + ".extensions.KHR_materials_clearcoat";
        textures.clearcoat =
            extensionTexture(clearcoat->second, "clearcoatTexture", clearcoatPath, errors);
        textures.clearcoatRoughness =
            extensionTexture(clearcoat->second, "clearcoatRoughnessTexture", clearcoatPath, errors);
    }
    return textures;
}

UvMapping gltfUvMapping(const GltfMaterialTextures& textures, const GltfErrors& errors) {
    const GltfTextureRef* uses[] = {&textures.baseColor, &textures.metallicRoughness,
                                    &textures.normal,    &textures.emissive,
                                    &textures.clearcoat, &textures.clearcoatRoughness};
    std::optional<UvMapping> shared;
    std::string sharedPath;
    for (const GltfTextureRef* use : uses) {
        if (use->index < 0)
            continue;
        const UvMapping mapping = mappingOf(*use, errors);
        if (!shared) {
            shared = mapping;
            sharedPath = use->path;
        } else if (!(mapping == *shared)) {
            errors.fail(use->path, "reads other texture coordinates than " + sharedPath +
                                       " (a different TEXCOORD set or KHR_texture_transform); "
                                       "glint meshes carry one set per material");
        }
    }
    return shared.value_or(UvMapping{});
}

} // namespace glint::scene
