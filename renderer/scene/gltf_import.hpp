#pragma once
// glTF import: .gltf (external or embedded buffers) and .glb files, parsed by tinygltf after
// glint's own checks (gltf_schema.hpp), converted by gltf_convert.hpp. glTF 1.0 .gltf documents
// are upgraded to 2.0 first (gltf1_upgrade.hpp). Problems throw InputError naming the file, the
// JSON path and what is wrong.

#include "scene/gltf_convert.hpp"

#include <cstdint>
#include <filesystem>
#include <span>

namespace glint::scene {

Scene importGltf(const std::filesystem::path& path);

// The same from bytes in memory; `path` names the file in messages, and its directory is where
// relative uris are looked up.
Scene importGltf(std::span<const std::uint8_t> bytes, const std::filesystem::path& path);

// The scene with what the file says of its viewing: its camera (importGltf, for files a scene
// file includes, does not read it).
GltfScene importGltfScene(const std::filesystem::path& path);
GltfScene importGltfScene(std::span<const std::uint8_t> bytes, const std::filesystem::path& path);

} // namespace glint::scene
