#include "cli/commands.hpp"
#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "core/version.hpp"
#include "image/image_io.hpp"
#include "pipeline/frame_loop.hpp"
#include "pipeline/injection.hpp"
#include "pipeline/timings_report.hpp"
#include "scene/content_hash.hpp"
#include "scene/loader.hpp"

#include <iostream>
#include <map>
#include <optional>

namespace glint::cli {

namespace {

struct RenderOptions {
    GpuOptions gpu;
    std::uint32_t width = 640;
    std::uint32_t height = 360;
    std::uint32_t frames = 16;
    std::uint32_t warmup = 2;
    std::vector<std::string> settings;
    std::string scene;
    RenderMode mode = RenderMode::Hybrid;
    bool listSettings = false;
    bool listTargets = false;
    std::string out, timings, trace, preview;
};

void checkResolution(const RenderOptions& options, const gpu::Context& context) {
    const std::uint32_t limit = context.limits().maxImageDimension2D;
    if (options.width == 0 || options.height == 0 || options.width > limit ||
        options.height > limit)
        throw InputError("impossible resolution " + std::to_string(options.width) + "x" +
                         std::to_string(options.height) + ": each side must be in [1, " +
                         std::to_string(limit) + "] on " + context.info().name);
}

void run(const RenderOptions& options) {
    Settings settings = defaultSettings();
    if (options.listSettings || options.listTargets) {
        std::cout << (options.listSettings ? settings.describe() : describeTargets());
        return;
    }
    applyInjectedDefaults(settings); // test hook: a build with other defaults
    for (const std::string& assignment : options.settings)
        settings.assign(assignment);
    if (options.out.empty())
        throw InputError("render: --out is required (or use --list-settings, --list-targets)");
    // Fail before rendering, not after, when an output cannot be written.
    for (const std::string& path : {options.out, options.timings, options.trace, options.preview})
        if (!path.empty())
            checkWritable(path);

    std::optional<scene::Scene> scene;
    if (!options.scene.empty())
        scene = scene::loadScene(options.scene);

    gpu::Context context(options.gpu.contextOptions());
    checkResolution(options, context);
    const vk::Extent2D extent(options.width, options.height);
    FrameLoop loop(context, extent, settings, options.mode, scene ? &*scene : nullptr);
    const RunTimings timings = loop.run({options.frames, options.warmup, 2});
    image::Image hdr = loop.readOutputImage();
    hdr.attributes["glint:version"] = buildInfo().version;
    hdr.attributes["glint:commit"] = buildInfo().gitCommit;
    hdr.attributes["glint:device"] = context.info().name;
    // The path tracer's image holds the timed frames alone (FrameLoopOptions::warmupFrames).
    hdr.attributes["glint:frames"] = static_cast<int>(
        options.mode == RenderMode::PathTrace ? options.frames : options.warmup + options.frames);
    hdr.attributes["glint:settings"] = settings.toJson().dump();
    hdr.attributes["glint:mode"] =
        std::string(options.mode == RenderMode::Hybrid ? "hybrid" : "pathtrace");
    if (scene) {
        hdr.attributes["glint:scene"] = options.scene;
        hdr.attributes["glint:sceneHash"] = scene::contentHashHex(*scene);
    }

    image::writeExr(hdr, options.out);
    // The preview is the tonemap pass's display image when it ran and --out is the final image,
    // else the same display transform applied on the CPU.
    const bool debugView = settings.getChoice("debug.view") != "final";
    if (const auto display = loop.readTarget("tonemap.display");
        display && !debugView && !options.preview.empty())
        image::writeDisplayPng(display->withChannels({"R", "G", "B"}), options.preview);
    else if (!options.preview.empty())
        image::writePreviewPng(hdr.withChannels({"R", "G", "B"}), options.preview,
                               settings.getFloat("tonemap.exposure"));
    if (!options.timings.empty())
        writeTextAtomically(
            options.timings,
            timingsJson(context.info(), extent, settings.toJson(), timings).dump(2));
    if (!options.trace.empty())
        writeTextAtomically(options.trace, traceJson(context.info(), timings).dump());

    const auto counts = context.validationCounts();
    if (context.validationEnabled())
        std::cerr << "validation: " << counts.errors << " error(s), " << counts.warnings
                  << " warning(s)\n";
    if (counts.errors > 0)
        throw CheckFailed("the Vulkan validation layers reported " + std::to_string(counts.errors) +
                          " error(s)");
}

} // namespace

void registerRenderCommand(CLI::App& app) {
    auto options = std::make_shared<RenderOptions>();
    auto* command = app.add_subcommand("render", "Render headless and write the linear HDR image");
    options->gpu.addTo(*command);
    command->add_option(
        "--scene", options->scene, "built-in scene (" + [] {
            std::string names;
            for (const std::string& name : scene::builtinSceneNames())
                names += (names.empty() ? "" : ", ") + name;
            return names;
        }() + ") or a .json/.gltf/.glb path");
    const std::map<std::string, RenderMode> modes = {{"hybrid", RenderMode::Hybrid},
                                                     {"pathtrace", RenderMode::PathTrace}};
    command->add_option("--mode", options->mode, "hybrid or pathtrace")
        ->transform(CLI::CheckedTransformer(modes, CLI::ignore_case))
        ->capture_default_str();
    command->add_option("--width", options->width, "image width in pixels")->capture_default_str();
    command->add_option("--height", options->height, "image height in pixels")
        ->capture_default_str();
    command->add_option("--frames", options->frames, "timed frames")
        ->check(CLI::Range(1u, 100000u))
        ->capture_default_str();
    command
        ->add_option("--warmup", options->warmup,
                     "warm-up frames, left out of the summary (and of the path tracer's image)")
        ->capture_default_str();
    command->add_option("--set", options->settings, "setting key=value (repeatable)");
    command->add_flag("--list-settings", options->listSettings,
                      "list every setting with type, default, range and description");
    command->add_flag("--list-targets", options->listTargets,
                      "list every render target (for --set debug.view=<target>) with its pass, "
                      "format and scale");
    command->add_option("--out", options->out, "output OpenEXR file (linear HDR)");
    command->add_option("--timings", options->timings, "write per-pass timings JSON");
    command->add_option("--trace", options->trace, "write a Chrome trace-event JSON (Perfetto)");
    command->add_option("--preview", options->preview, "write an sRGB PNG preview");
    command->callback([options] { run(*options); });
}

} // namespace glint::cli
