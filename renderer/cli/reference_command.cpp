#include "cli/commands.hpp"
#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "image/image_io.hpp"
#include "reference/make_reference.hpp"
#include "scene/content_hash.hpp"
#include "scene/loader.hpp"

#include <iostream>
#include <optional>

namespace glint::cli {

namespace {

struct ReferenceCommandOptions {
    std::string scene;
    reference::ReferenceOptions render;
    std::string out;
    std::string store;
    std::optional<float> time; // pose the scene at this animation time
};

void run(const ReferenceCommandOptions& options) {
    if (options.out.empty() == options.store.empty())
        throw InputError("reference: give exactly one of --out FILE and --store DIR");
    if (options.render.width <= 0 || options.render.height <= 0 || options.render.width > 16384 ||
        options.render.height > 16384)
        throw InputError("impossible resolution " + std::to_string(options.render.width) + "x" +
                         std::to_string(options.render.height) +
                         ": each side must be in [1, 16384]");
    if (options.time && !options.store.empty())
        throw InputError("reference: --time renders one pose of an animation; write it with --out "
                         "(the store keeps the still scenes the sweeps score)");
    const scene::Scene loaded = scene::loadScene(options.scene);
    const scene::Scene scene = options.time ? scene::posedAt(loaded, *options.time) : loaded;
    reference::ReferenceInfo info{.scene = options.scene,
                                  .width = options.render.width,
                                  .height = options.render.height,
                                  .contentHash = scene::contentHashHex(scene)};
    const std::filesystem::path out = options.store.empty() ? std::filesystem::path(options.out)
                                                            : std::filesystem::path(options.store) /
                                                                  reference::storeFileName(info);
    checkWritable(out);

    const reference::MadeReference made = reference::makeReference(scene, info, options.render);
    info = made.info;
    const reference::ReferenceStatistics& statistics = made.statistics;
    image::writeExr(made.image, out);
    if (!options.store.empty())
        reference::addToStore(options.store, info);
    std::cerr << "reference " << options.scene << " " << info.width << "x" << info.height << ": "
              << statistics.spp << " spp in " << statistics.seconds << " s, "
              << statistics.paths / statistics.seconds / 1e6 << " Msamples/s, "
              << statistics.rays / statistics.seconds / 1e6 << " Mrays/s; noise floor FLIP "
              << info.noiseFloor.flip << ", HDR-FLIP " << info.noiseFloor.flipHdr << ", relMSE "
              << info.noiseFloor.relmse << " -> " << out.string() << "\n";
}

} // namespace

void registerReferenceCommand(CLI::App& app) {
    auto options = std::make_shared<ReferenceCommandOptions>();
    auto* command = app.add_subcommand(
        "reference", "Render a ground-truth reference with the Embree path tracer");
    command->add_option("--scene", options->scene, "built-in scene name or scene/glTF path")
        ->required();
    command->add_option("--width", options->render.width, "image width")->capture_default_str();
    command->add_option("--height", options->render.height, "image height")->capture_default_str();
    auto* spp = command->add_option("--spp", options->render.spp, "samples per pixel")
                    ->check(CLI::Range(1u, 1u << 24))
                    ->capture_default_str();
    command
        ->add_option("--seconds", options->render.timeSeconds,
                     "render whole passes until this many seconds are spent")
        ->check(CLI::PositiveNumber)
        ->excludes(spp);
    command
        ->add_option("--time", options->time,
                     "pose the scene's moving objects and camera at this animation time, s")
        ->check(CLI::NonNegativeNumber);
    command->add_option("--seed", options->render.seed, "random seed")->capture_default_str();
    command->add_option("--threads", options->render.threads, "threads (0: every core)")
        ->check(CLI::NonNegativeNumber)
        ->capture_default_str();
    command->add_option("--out", options->out, "output EXR: mean, var.R/G/B, spp");
    command->add_option("--store", options->store,
                        "write into a reference store directory and update its manifest.json");
    command->callback([options] { run(*options); });
}

} // namespace glint::cli
