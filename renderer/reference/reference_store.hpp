#pragma once
// Reference images carry their provenance in EXR attributes (scene, content hash, renderer
// version, spp, seed) and its noise floor (noise_floor.hpp). A reference whose scene changed,
// that an older reference renderer made, or that predates the noise floor (those stored their
// mean in half precision, whose rounding the Welch test sees as bias) is refused with the
// command that regenerates it, never silently used. The store is a directory with the EXRs and
// manifest.json listing them.

#include "image/image.hpp"
#include "reference/noise_floor.hpp"

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

namespace glint::reference {

struct ReferenceInfo {
    std::string scene;
    int width = 0;
    int height = 0;
    std::uint32_t spp = 0;
    std::uint32_t seed = 0;
    std::string contentHash;
    std::string rendererVersion;
    double seconds = 0.0;
    NoiseFloor noiseFloor;
};

// Writes the provenance attributes into `image`.
void stampReference(image::Image& image, const ReferenceInfo& info);
ReferenceInfo readReferenceInfo(const image::Image& image, const std::filesystem::path& path);

// The command line that regenerates a reference like `info` at `path`.
std::string regenerateCommand(const ReferenceInfo& info, const std::filesystem::path& path);

// Loads a reference and checks it against the scene's current content hash and the current
// renderer version. Throws InputError naming the file, what is stale and how to regenerate.
image::Image loadReference(const std::filesystem::path& path, const std::string& contentHash);

// {"flip", "flip_hdr", "relmse"}: the names the harness scores under.
nlohmann::json toJson(const NoiseFloor& floor);

// The store: <dir>/manifest.json {"references": [ReferenceInfo + "file"]}.
std::filesystem::path storeFileName(const ReferenceInfo& info);
void addToStore(const std::filesystem::path& store, const ReferenceInfo& info);

} // namespace glint::reference
