#include "hybrid_render.hpp"

#include "pipeline/frame_loop.hpp"

#include <stdexcept>

using namespace glint;

HybridRender renderHybrid(gpu::Context& gpu, const scene::Scene& scene, vk::Extent2D extent,
                          const std::vector<std::string>& assignments, std::uint32_t frames,
                          const std::vector<std::string>& targets) {
    Settings settings = defaultSettings();
    for (const std::string& assignment : assignments)
        settings.assign(assignment);
    FrameLoop loop(gpu, extent, settings, RenderMode::Hybrid, &scene);
    loop.run({.frames = frames});
    HybridRender render{loop.readHdrImage(), {}};
    for (const std::string& name : targets) {
        auto image = loop.readTarget(name);
        if (!image)
            throw std::runtime_error("no target " + name);
        render.targets.emplace(name, std::move(*image));
    }
    return render;
}
