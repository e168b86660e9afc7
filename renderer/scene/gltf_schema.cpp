#include "scene/gltf_schema.hpp"

#include "scene/source_file.hpp"

#include <array>
#include <cctype>
#include <climits>
#include <string_view>

namespace glint::scene {

namespace {

enum class JsonShape {
    Object,    // an object with `members`
    Objects,   // an array of such objects
    Index,     // a non-negative integer that fits an int (tinygltf stores indices as int)
    Indices,   // an array of indices
    IndexMap,  // an object whose values are indices (primitive attributes)
    IndexMaps, // an array of index maps (morph targets)
    Size,      // a non-negative integer (byte counts)
    Number,
    Numbers, // an array of numbers; `length` numbers if length > 0
    String,
    Strings,
    Bool,
};

struct Rule {
    std::string_view key;
    JsonShape shape;
    const Rule* members = nullptr;
    std::size_t memberCount = 0;
    std::size_t length = 0;
    bool required = false;
};

constexpr Rule scalar(std::string_view key, JsonShape shape, bool required = false) {
    return {key, shape, nullptr, 0, 0, required};
}
constexpr Rule numbers(std::string_view key, std::size_t length) {
    return {key, JsonShape::Numbers, nullptr, 0, length};
}
template <std::size_t N>
constexpr Rule nested(std::string_view key, JsonShape shape, const Rule (&members)[N],
                      bool required = false) {
    return {key, shape, members, N, 0, required};
}

// Objects glint does not read: only the properties every object has are checked.
constexpr Rule commonRules[] = {scalar("name", JsonShape::String)};
constexpr Rule textureInfoRules[] = {
    scalar("index", JsonShape::Index, true), scalar("texCoord", JsonShape::Index),
    scalar("scale", JsonShape::Number), scalar("strength", JsonShape::Number)};
constexpr Rule pbrRules[] = {
    numbers("baseColorFactor", 4), nested("baseColorTexture", JsonShape::Object, textureInfoRules),
    scalar("metallicFactor", JsonShape::Number), scalar("roughnessFactor", JsonShape::Number),
    nested("metallicRoughnessTexture", JsonShape::Object, textureInfoRules)};
constexpr Rule materialRules[] = {nested("pbrMetallicRoughness", JsonShape::Object, pbrRules),
                                  nested("normalTexture", JsonShape::Object, textureInfoRules),
                                  nested("occlusionTexture", JsonShape::Object, textureInfoRules),
                                  nested("emissiveTexture", JsonShape::Object, textureInfoRules),
                                  numbers("emissiveFactor", 3),
                                  scalar("alphaMode", JsonShape::String),
                                  scalar("alphaCutoff", JsonShape::Number),
                                  scalar("doubleSided", JsonShape::Bool)};
constexpr Rule primitiveRules[] = {
    scalar("attributes", JsonShape::IndexMap, true), scalar("indices", JsonShape::Index),
    scalar("material", JsonShape::Index), scalar("mode", JsonShape::Index),
    scalar("targets", JsonShape::IndexMaps)};
constexpr Rule meshRules[] = {nested("primitives", JsonShape::Objects, primitiveRules, true),
                              numbers("weights", 0)};
constexpr Rule nodeRules[] = {scalar("children", JsonShape::Indices),
                              scalar("mesh", JsonShape::Index),
                              scalar("camera", JsonShape::Index),
                              scalar("skin", JsonShape::Index),
                              numbers("matrix", 16),
                              numbers("rotation", 4),
                              numbers("scale", 3),
                              numbers("translation", 3),
                              numbers("weights", 0)};
constexpr Rule sparseIndicesRules[] = {scalar("bufferView", JsonShape::Index, true),
                                       scalar("byteOffset", JsonShape::Size),
                                       scalar("componentType", JsonShape::Index, true)};
constexpr Rule sparseValuesRules[] = {scalar("bufferView", JsonShape::Index, true),
                                      scalar("byteOffset", JsonShape::Size)};
constexpr Rule sparseRules[] = {scalar("count", JsonShape::Size, true),
                                nested("indices", JsonShape::Object, sparseIndicesRules, true),
                                nested("values", JsonShape::Object, sparseValuesRules, true)};
constexpr Rule accessorRules[] = {scalar("bufferView", JsonShape::Index),
                                  scalar("byteOffset", JsonShape::Size),
                                  scalar("componentType", JsonShape::Index, true),
                                  scalar("normalized", JsonShape::Bool),
                                  scalar("count", JsonShape::Size, true),
                                  scalar("type", JsonShape::String, true),
                                  numbers("max", 0),
                                  numbers("min", 0),
                                  nested("sparse", JsonShape::Object, sparseRules)};
constexpr Rule bufferViewRules[] = {
    scalar("buffer", JsonShape::Index, true), scalar("byteOffset", JsonShape::Size),
    scalar("byteLength", JsonShape::Size, true), scalar("byteStride", JsonShape::Size),
    scalar("target", JsonShape::Index)};
constexpr Rule bufferRules[] = {scalar("uri", JsonShape::String),
                                scalar("byteLength", JsonShape::Size, true)};
constexpr Rule imageRules[] = {scalar("uri", JsonShape::String),
                               scalar("mimeType", JsonShape::String),
                               scalar("bufferView", JsonShape::Index)};
constexpr Rule textureRules[] = {scalar("sampler", JsonShape::Index),
                                 scalar("source", JsonShape::Index)};
constexpr Rule samplerRules[] = {
    scalar("magFilter", JsonShape::Index), scalar("minFilter", JsonShape::Index),
    scalar("wrapS", JsonShape::Index), scalar("wrapT", JsonShape::Index)};
constexpr Rule sceneRules[] = {scalar("nodes", JsonShape::Indices)};
constexpr Rule animationTargetRules[] = {scalar("node", JsonShape::Index),
                                         scalar("path", JsonShape::String, true)};
constexpr Rule animationChannelRules[] = {
    scalar("sampler", JsonShape::Index, true),
    nested("target", JsonShape::Object, animationTargetRules, true)};
constexpr Rule animationSamplerRules[] = {scalar("input", JsonShape::Index, true),
                                          scalar("output", JsonShape::Index, true),
                                          scalar("interpolation", JsonShape::String)};
constexpr Rule animationRules[] = {
    scalar("name", JsonShape::String),
    nested("channels", JsonShape::Objects, animationChannelRules, true),
    nested("samplers", JsonShape::Objects, animationSamplerRules, true)};
constexpr Rule assetRules[] = {
    scalar("version", JsonShape::String, true), scalar("minVersion", JsonShape::String),
    scalar("generator", JsonShape::String), scalar("copyright", JsonShape::String)};
constexpr Rule rootRules[] = {nested("asset", JsonShape::Object, assetRules, true),
                              scalar("scene", JsonShape::Index),
                              nested("scenes", JsonShape::Objects, sceneRules),
                              nested("nodes", JsonShape::Objects, nodeRules),
                              nested("meshes", JsonShape::Objects, meshRules),
                              nested("accessors", JsonShape::Objects, accessorRules),
                              nested("bufferViews", JsonShape::Objects, bufferViewRules),
                              nested("buffers", JsonShape::Objects, bufferRules),
                              nested("materials", JsonShape::Objects, materialRules),
                              nested("textures", JsonShape::Objects, textureRules),
                              nested("images", JsonShape::Objects, imageRules),
                              nested("samplers", JsonShape::Objects, samplerRules),
                              nested("cameras", JsonShape::Objects, commonRules),
                              nested("skins", JsonShape::Objects, commonRules),
                              nested("animations", JsonShape::Objects, animationRules),
                              scalar("extensionsUsed", JsonShape::Strings),
                              scalar("extensionsRequired", JsonShape::Strings)};

// The extensions the importer reads, with the properties it reads from them.
constexpr Rule clearcoatRules[] = {
    scalar("clearcoatFactor", JsonShape::Number),
    scalar("clearcoatRoughnessFactor", JsonShape::Number),
    nested("clearcoatTexture", JsonShape::Object, textureInfoRules),
    nested("clearcoatRoughnessTexture", JsonShape::Object, textureInfoRules),
    nested("clearcoatNormalTexture", JsonShape::Object, textureInfoRules)};
constexpr Rule emissiveStrengthRules[] = {scalar("emissiveStrength", JsonShape::Number)};
constexpr Rule spotRules[] = {scalar("innerConeAngle", JsonShape::Number),
                              scalar("outerConeAngle", JsonShape::Number)};
constexpr Rule lightRules[] = {scalar("type", JsonShape::String, true), numbers("color", 3),
                               scalar("intensity", JsonShape::Number),
                               scalar("range", JsonShape::Number),
                               nested("spot", JsonShape::Object, spotRules)};
// The document's "lights" and a node's "light" share the extension's name.
constexpr Rule lightsPunctualRules[] = {nested("lights", JsonShape::Objects, lightRules),
                                        scalar("light", JsonShape::Index)};
constexpr Rule textureTransformRules[] = {
    numbers("offset", 2), scalar("rotation", JsonShape::Number), numbers("scale", 2),
    scalar("texCoord", JsonShape::Index)};
constexpr Rule transmissionRules[] = {
    scalar("transmissionFactor", JsonShape::Number),
    nested("transmissionTexture", JsonShape::Object, textureInfoRules)};
constexpr Rule iorRules[] = {scalar("ior", JsonShape::Number)};
constexpr Rule volumeRules[] = {scalar("thicknessFactor", JsonShape::Number),
                                nested("thicknessTexture", JsonShape::Object, textureInfoRules),
                                scalar("attenuationDistance", JsonShape::Number),
                                numbers("attenuationColor", 3)};
constexpr std::array supportedExtensions = {
    nested("KHR_materials_transmission", JsonShape::Object, transmissionRules),
    nested("KHR_materials_ior", JsonShape::Object, iorRules),
    nested("KHR_materials_volume", JsonShape::Object, volumeRules),
    nested("KHR_texture_transform", JsonShape::Object, textureTransformRules),
    nested("KHR_materials_clearcoat", JsonShape::Object, clearcoatRules),
    nested("KHR_materials_emissive_strength", JsonShape::Object, emissiveStrengthRules),
    nested("KHR_lights_punctual", JsonShape::Object, lightsPunctualRules)};

void checkObject(const JsonNode& node, const Rule* rules, std::size_t count);

void checkIndex(const JsonNode& node) {
    node.integer(0, INT_MAX);
}

void checkValue(const JsonNode& node, const Rule& rule) {
    switch (rule.shape) {
    case JsonShape::Object:
        checkObject(node, rule.members, rule.memberCount);
        break;
    case JsonShape::Objects:
        for (const JsonNode& element : node.elements(rule.required ? 1 : 0))
            checkObject(element, rule.members, rule.memberCount);
        break;
    case JsonShape::Index:
        checkIndex(node);
        break;
    case JsonShape::Indices:
        for (const JsonNode& element : node.elements())
            checkIndex(element);
        break;
    case JsonShape::IndexMap:
        JsonObject{node}; // throws unless an object
        for (const auto& item : node.json().items())
            checkIndex(node.member(item.key()));
        break;
    case JsonShape::IndexMaps:
        for (const JsonNode& element : node.elements())
            checkValue(element, scalar(rule.key, JsonShape::IndexMap));
        break;
    case JsonShape::Size:
        node.integer(0, UINT32_MAX);
        break;
    case JsonShape::Number:
        node.number();
        break;
    case JsonShape::Numbers:
        if (rule.length > 0)
            node.numbers(rule.length);
        else
            for (const JsonNode& element : node.elements())
                element.number();
        break;
    case JsonShape::String:
        node.string();
        break;
    case JsonShape::Strings:
        for (const JsonNode& element : node.elements())
            element.string();
        break;
    case JsonShape::Bool:
        node.boolean();
        break;
    }
}

void checkExtensions(const JsonNode& extensions) {
    JsonObject{extensions}; // throws unless an object
    for (const auto& item : extensions.json().items()) {
        const JsonNode extension = extensions.member(item.key());
        JsonObject{extension}; // every extension's data is an object
        for (const Rule& rule : supportedExtensions)
            if (rule.key == item.key())
                checkValue(extension, rule);
    }
}

void checkObject(const JsonNode& node, const Rule* rules, std::size_t count) {
    JsonObject object(node);
    if (object.has("name"))
        node.member("name").string();
    if (object.has("extensions"))
        checkExtensions(node.member("extensions"));
    for (std::size_t i = 0; i < count; ++i) {
        const Rule& rule = rules[i];
        if (object.has(rule.key))
            checkValue(node.member(rule.key), rule);
        else if (rule.required)
            node.fail("missing required property '" + std::string(rule.key) + "'");
    }
}

std::string percentDecoded(const std::string& uri) {
    std::string result;
    for (std::size_t i = 0; i < uri.size(); ++i) {
        const auto isHex = [&uri](std::size_t at) {
            return std::isxdigit(static_cast<unsigned char>(uri[at])) != 0;
        };
        if (uri[i] == '%' && i + 2 < uri.size() && isHex(i + 1) && isHex(i + 2)) {
            result += static_cast<char>(std::stoi(uri.substr(i + 1, 2), nullptr, 16));
            i += 2;
        } else {
            result += uri[i];
        }
    }
    return result;
}

void checkReferencedFiles(const JsonNode& document, std::string_view collection,
                          const std::filesystem::path& baseDirectory) {
    if (!document.json().contains(collection))
        return;
    for (const JsonNode& item : document.member(collection).elements()) {
        if (!item.json().contains("uri"))
            continue;
        const JsonNode uri = item.member("uri");
        const std::string text = uri.string();
        if (text.starts_with("data:"))
            continue;
        const std::filesystem::path file = baseDirectory / percentDecoded(text);
        if (const std::string problem = fileProblem(file); !problem.empty())
            uri.fail("referenced file '" + file.string() + "' " + problem);
    }
}

// Extensions whose data the importer reads; any other extension may be used but not required.
bool isSupportedGltfExtension(std::string_view name) {
    for (const Rule& rule : supportedExtensions)
        if (rule.key == name)
            return true;
    return false;
}

} // namespace

void checkGltfDocument(const JsonNode& document, const std::filesystem::path& baseDirectory) {
    checkObject(document, rootRules, std::size(rootRules));
    if (document.json().contains("extensionsRequired"))
        for (const JsonNode& name : document.member("extensionsRequired").elements())
            if (!isSupportedGltfExtension(name.string()))
                name.fail("required extension '" + name.string() + "' is not supported");
    checkReferencedFiles(document, "buffers", baseDirectory);
    checkReferencedFiles(document, "images", baseDirectory);
}

} // namespace glint::scene
