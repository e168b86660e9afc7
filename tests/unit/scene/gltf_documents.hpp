#pragma once
// Small glTF documents the scene tests build in memory, and their import.
#include "scene/gltf_import.hpp"

#include <cstring>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace glint::scene::testing {

using nlohmann::json;

inline std::string base64(const std::vector<std::uint8_t>& bytes) {
    static constexpr char alphabet[] =
        "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string text;
    for (std::size_t i = 0; i < bytes.size(); i += 3) {
        const std::uint32_t chunk = std::uint32_t{bytes[i]} << 16 |
                                    (i + 1 < bytes.size() ? bytes[i + 1] << 8 : 0) |
                                    (i + 2 < bytes.size() ? bytes[i + 2] : 0);
        for (std::size_t k = 0; k < 4; ++k)
            text += i + k <= bytes.size() + (k == 0) ? alphabet[(chunk >> (18 - 6 * k)) & 63] : '=';
    }
    return text;
}

// One triangle strip of four vertices (two triangles) without normals, in an embedded buffer.
inline json stripDocument() {
    const float positions[] = {0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0};
    std::vector<std::uint8_t> bytes(sizeof positions);
    std::memcpy(bytes.data(), positions, sizeof positions);
    return {
        {"asset", {{"version", "2.0"}}},
        {"scene", 0},
        {"scenes", {{{"nodes", {0}}}}},
        {"nodes", {{{"mesh", 0}, {"translation", {5, 0, 0}}, {"scale", {2, 2, 2}}}}},
        {"meshes", {{{"primitives", {{{"attributes", {{"POSITION", 0}}}, {"mode", 5}}}}}}},
        {"accessors",
         {{{"bufferView", 0}, {"componentType", 5126}, {"count", 4}, {"type", "VEC3"}}}},
        {"bufferViews", {{{"buffer", 0}, {"byteLength", bytes.size()}}}},
        {"buffers",
         {{{"byteLength", bytes.size()},
           {"uri", "data:application/octet-stream;base64," + base64(bytes)}}}},
    };
}

inline Scene importDocument(const json& document) {
    const std::string text = document.dump();
    return importGltf({reinterpret_cast<const std::uint8_t*>(text.data()), text.size()},
                      "memory.gltf");
}

inline GltfScene importWithViewing(const json& document) {
    const std::string text = document.dump();
    return importGltfScene({reinterpret_cast<const std::uint8_t*>(text.data()), text.size()},
                           "memory.gltf");
}

// A glTF document of `mesh` (positions, normals, 32-bit indices) on one node, with `material`.
inline json meshDocument(const Mesh& mesh, const json& material) {
    std::vector<float> floats;
    for (const glm::vec3& p : mesh.positions)
        floats.insert(floats.end(), {p.x, p.y, p.z});
    for (const glm::vec3& n : mesh.normals)
        floats.insert(floats.end(), {n.x, n.y, n.z});
    std::vector<std::uint8_t> bytes(floats.size() * 4 + mesh.triangles.size() * 12);
    std::memcpy(bytes.data(), floats.data(), floats.size() * 4);
    std::memcpy(bytes.data() + floats.size() * 4, mesh.triangles.data(),
                mesh.triangles.size() * 12);
    const std::size_t vertexBytes = mesh.positions.size() * 12;
    glm::vec3 low = mesh.positions.front(), high = low;
    for (const glm::vec3& p : mesh.positions) {
        low = glm::min(low, p);
        high = glm::max(high, p);
    }
    return {
        {"asset", {{"version", "2.0"}}},
        {"scenes", {{{"nodes", {0}}}}},
        {"nodes", {{{"mesh", 0}}}},
        {"meshes",
         {{{"primitives",
            {{{"attributes", {{"POSITION", 0}, {"NORMAL", 1}}},
              {"indices", 2},
              {"material", 0}}}}}}},
        {"materials", json::array({material})},
        {"accessors",
         {{{"bufferView", 0},
           {"componentType", 5126},
           {"count", mesh.positions.size()},
           {"type", "VEC3"},
           {"min", {low.x, low.y, low.z}},
           {"max", {high.x, high.y, high.z}}},
          {{"bufferView", 1},
           {"componentType", 5126},
           {"count", mesh.normals.size()},
           {"type", "VEC3"}},
          {{"bufferView", 2},
           {"componentType", 5125},
           {"count", mesh.triangles.size() * 3},
           {"type", "SCALAR"}}}},
        {"bufferViews",
         {{{"buffer", 0}, {"byteLength", vertexBytes}},
          {{"buffer", 0}, {"byteOffset", vertexBytes}, {"byteLength", vertexBytes}},
          {{"buffer", 0},
           {"byteOffset", 2 * vertexBytes},
           {"byteLength", mesh.triangles.size() * 12}}}},
        {"buffers",
         {{{"byteLength", bytes.size()},
           {"uri", "data:application/octet-stream;base64," + base64(bytes)}}}},
    };
}

} // namespace glint::scene::testing
