// libFuzzer target: glTF import (.gltf text and .glb containers, glTF 1.0 and 2.0). Any input must
// either import or throw InputError; anything else is a bug.
#include "core/error.hpp"
#include "scene/gltf_import.hpp"

#include <cstddef>
#include <cstdint>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    try {
        // External buffers and images resolve in a directory that does not exist.
        // With the camera read, as for a file opened directly.
        glint::scene::importGltfScene({data, size}, "/nonexistent/fuzz.gltf");
    } catch (const glint::InputError&) {
    }
    return 0;
}
