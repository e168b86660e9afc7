#include "reference/reference_store.hpp"

#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "image/image_io.hpp"
#include "reference/path_tracer.hpp"

#include <fstream>
#include <nlohmann/json.hpp>

namespace glint::reference {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

std::string stringAttribute(const image::Image& image, const std::string& name,
                            const fs::path& path) {
    const auto it = image.attributes.find(name);
    if (it == image.attributes.end() || !std::holds_alternative<std::string>(it->second))
        throw InputError(path.string() + ": not a glint reference (attribute '" + name +
                         "' missing)");
    return std::get<std::string>(it->second);
}

int intAttribute(const image::Image& image, const std::string& name, const fs::path& path) {
    const auto it = image.attributes.find(name);
    if (it == image.attributes.end() || !std::holds_alternative<int>(it->second))
        throw InputError(path.string() + ": not a glint reference (attribute '" + name +
                         "' missing)");
    return std::get<int>(it->second);
}

float floatAttribute(const image::Image& image, const std::string& name, const fs::path& path,
                     const ReferenceInfo& info) {
    const auto it = image.attributes.find(name);
    if (it == image.attributes.end() || !std::holds_alternative<float>(it->second))
        throw InputError(path.string() +
                         ": stale reference: made before references recorded their noise floor "
                         "(attribute '" +
                         name + "' missing); regenerate: " + regenerateCommand(info, path));
    return std::get<float>(it->second);
}

json toJson(const ReferenceInfo& info) {
    return {{"scene", info.scene},
            {"width", info.width},
            {"height", info.height},
            {"spp", info.spp},
            {"seed", info.seed},
            {"content_hash", info.contentHash},
            {"renderer_version", info.rendererVersion},
            {"seconds", info.seconds},
            {"noise_floor", toJson(info.noiseFloor)},
            {"file", storeFileName(info).string()}};
}

} // namespace

void stampReference(image::Image& image, const ReferenceInfo& info) {
    image.attributes["glint:scene"] = info.scene;
    image.attributes["glint:sceneHash"] = info.contentHash;
    image.attributes["glint:referenceVersion"] = info.rendererVersion;
    image.attributes["glint:spp"] = static_cast<int>(info.spp);
    image.attributes["glint:seed"] = static_cast<int>(info.seed);
    image.attributes["glint:noiseFloor.flip"] = static_cast<float>(info.noiseFloor.flip);
    image.attributes["glint:noiseFloor.flipHdr"] = static_cast<float>(info.noiseFloor.flipHdr);
    image.attributes["glint:noiseFloor.relmse"] = static_cast<float>(info.noiseFloor.relmse);
}

json toJson(const NoiseFloor& floor) {
    return {{"flip", floor.flip}, {"flip_hdr", floor.flipHdr}, {"relmse", floor.relmse}};
}

ReferenceInfo readReferenceInfo(const image::Image& image, const fs::path& path) {
    ReferenceInfo info;
    info.scene = stringAttribute(image, "glint:scene", path);
    info.contentHash = stringAttribute(image, "glint:sceneHash", path);
    info.rendererVersion = stringAttribute(image, "glint:referenceVersion", path);
    info.spp = static_cast<std::uint32_t>(intAttribute(image, "glint:spp", path));
    info.seed = static_cast<std::uint32_t>(intAttribute(image, "glint:seed", path));
    info.width = image.width;
    info.height = image.height;
    info.noiseFloor.flip = floatAttribute(image, "glint:noiseFloor.flip", path, info);
    info.noiseFloor.flipHdr = floatAttribute(image, "glint:noiseFloor.flipHdr", path, info);
    info.noiseFloor.relmse = floatAttribute(image, "glint:noiseFloor.relmse", path, info);
    return info;
}

std::string regenerateCommand(const ReferenceInfo& info, const fs::path& path) {
    return "glint reference --scene " + info.scene + " --width " + std::to_string(info.width) +
           " --height " + std::to_string(info.height) + " --spp " + std::to_string(info.spp) +
           " --seed " + std::to_string(info.seed) + " --out " + path.string();
}

image::Image loadReference(const fs::path& path, const std::string& contentHash) {
    image::Image image = image::readImage(path);
    const ReferenceInfo info = readReferenceInfo(image, path);
    if (info.contentHash != contentHash)
        throw InputError(path.string() + ": stale reference: scene '" + info.scene +
                         "' changed since it was rendered (content hash " + contentHash +
                         ", reference has " + info.contentHash +
                         "); regenerate: " + regenerateCommand(info, path));
    if (info.rendererVersion != kReferenceRendererVersion)
        throw InputError(path.string() + ": stale reference: made by " + info.rendererVersion +
                         ", current renderer is " + kReferenceRendererVersion +
                         "; regenerate: " + regenerateCommand(info, path));
    for (const char* channel : {"R", "G", "B", "var.R", "var.G", "var.B", "spp"})
        if (!image.findChannel(channel))
            throw InputError(path.string() + ": reference lacks channel '" + channel + "'");
    return image;
}

fs::path storeFileName(const ReferenceInfo& info) {
    return info.scene + "_" + std::to_string(info.width) + "x" + std::to_string(info.height) +
           ".exr";
}

void addToStore(const fs::path& store, const ReferenceInfo& info) {
    const fs::path manifestPath = store / "manifest.json";
    json manifest = {{"references", json::array()}};
    if (fs::exists(manifestPath)) {
        std::ifstream in(manifestPath);
        try {
            manifest = json::parse(in);
        } catch (const json::exception& e) {
            throw InputError(manifestPath.string() + ": corrupt manifest: " + e.what());
        }
    }
    json& references = manifest["references"];
    for (auto it = references.begin(); it != references.end(); ++it)
        if ((*it)["file"] == storeFileName(info).string()) {
            references.erase(it);
            break;
        }
    references.push_back(toJson(info));
    writeTextAtomically(manifestPath, manifest.dump(2) + "\n");
}

} // namespace glint::reference
