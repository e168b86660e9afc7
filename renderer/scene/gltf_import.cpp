#include "scene/gltf_import.hpp"

#include "core/error.hpp"
#include "scene/gltf1_upgrade.hpp"
#include "scene/gltf_convert.hpp"
#include "scene/gltf_schema.hpp"
#include "scene/source_file.hpp"

#include <climits>
#include <cstring>
#include <tiny_gltf.h>

namespace glint::scene {

namespace {

constexpr std::uint32_t glbVersion = 2;
constexpr std::uint32_t jsonChunkType = 0x4e4f534a; // "JSON"

std::uint32_t littleEndian32(std::span<const std::uint8_t> bytes, std::size_t offset) {
    return std::uint32_t{bytes[offset]} | std::uint32_t{bytes[offset + 1]} << 8 |
           std::uint32_t{bytes[offset + 2]} << 16 | std::uint32_t{bytes[offset + 3]} << 24;
}

bool isGlb(std::span<const std::uint8_t> bytes) {
    return bytes.size() >= 4 && std::memcmp(bytes.data(), "glTF", 4) == 0;
}

// The JSON chunk of a .glb file; tinygltf checks the rest of the container again.
std::string_view glbJson(std::span<const std::uint8_t> bytes, const std::string& file) {
    const auto fail = [&file](const std::string& problem) {
        throw InputError(file + ": binary glTF: " + problem);
    };
    if (bytes.size() < 20)
        fail("the file is " + std::to_string(bytes.size()) + " bytes, shorter than the header");
    if (const std::uint32_t version = littleEndian32(bytes, 4); version != glbVersion)
        fail("container version " + std::to_string(version) + " is not supported, only 2");
    const std::uint32_t length = littleEndian32(bytes, 8);
    if (length < 20 || length > bytes.size())
        fail("the header gives a length of " + std::to_string(length) + " bytes, the file has " +
             std::to_string(bytes.size()));
    const std::uint32_t jsonLength = littleEndian32(bytes, 12);
    if (littleEndian32(bytes, 16) != jsonChunkType)
        fail("the first chunk is not JSON");
    if (jsonLength > length - 20)
        fail("the JSON chunk of " + std::to_string(jsonLength) + " bytes overruns the file");
    return {reinterpret_cast<const char*>(bytes.data()) + 20, jsonLength};
}

std::string oneLine(std::string text) {
    while (!text.empty() && (text.back() == '\n' || text.back() == '\r'))
        text.pop_back();
    for (char& c : text)
        if (c == '\n' || c == '\r')
            c = ';';
    return text;
}

void checkVersion(const JsonNode& document) {
    const JsonNode version = JsonObject(document).required("asset").member("version");
    if (!version.string().starts_with("2."))
        version.fail("glTF version '" + version.string() + "' is not supported (1.x and 2.x are)");
}

GltfScene importBytes(std::span<const std::uint8_t> bytes, const std::filesystem::path& path,
                      bool readCamera) {
    const std::string file = path.string();
    const std::filesystem::path baseDirectory = path.parent_path();
    const bool binary = isGlb(bytes);
    std::string text = binary
                           ? std::string(glbJson(bytes, file))
                           : std::string(reinterpret_cast<const char*>(bytes.data()), bytes.size());
    nlohmann::json document = parseJson(text, file);
    std::string source = file; // how messages name the document
    if (isGltf1(document)) {
        if (binary)
            throw InputError(file + ": binary glTF 1.0 is not supported");
        document = upgradeGltf1(JsonNode(document, file));
        text = document.dump();
        source = file + " (upgraded from glTF 1.0)";
    }
    const JsonNode root(document, source);
    checkGltfDocument(root, baseDirectory);
    checkVersion(root);
    if (bytes.size() > UINT_MAX)
        throw InputError(file + ": the file is larger than 4 GiB");

    tinygltf::TinyGLTF loader;
    tinygltf::Model model;
    std::string error, warning;
    const bool loaded = binary ? loader.LoadBinaryFromMemory(&model, &error, &warning, bytes.data(),
                                                             static_cast<unsigned>(bytes.size()),
                                                             baseDirectory.string())
                               : loader.LoadASCIIFromString(&model, &error, &warning, text.data(),
                                                            static_cast<unsigned>(text.size()),
                                                            baseDirectory.string());
    if (!loaded || !error.empty())
        throw InputError(source + ": " + (error.empty() ? "tinygltf failed" : oneLine(error)));
    return convertGltfModel(model, source, readCamera);
}

} // namespace

Scene importGltf(const std::filesystem::path& path) {
    return importBytes(readFileBytes(path), path, false).scene;
}

Scene importGltf(std::span<const std::uint8_t> bytes, const std::filesystem::path& path) {
    return importBytes(bytes, path, false).scene;
}

GltfScene importGltfScene(const std::filesystem::path& path) {
    return importBytes(readFileBytes(path), path, true);
}

GltfScene importGltfScene(std::span<const std::uint8_t> bytes, const std::filesystem::path& path) {
    return importBytes(bytes, path, true);
}

} // namespace glint::scene
