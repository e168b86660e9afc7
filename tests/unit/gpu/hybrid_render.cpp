#include "hybrid_render.hpp"

#include "pipeline/frame_loop.hpp"
#include "reference/path_tracer.hpp"

#include <cctype>
#include <stdexcept>

using namespace glint;

HybridRender renderHybrid(gpu::Context& gpu, const scene::Scene& scene, vk::Extent2D extent,
                          const std::vector<std::string>& assignments, std::uint32_t frames,
                          const std::vector<std::string>& targets) {
    Settings settings = defaultSettings();
    for (const std::string& assignment : assignments)
        settings.assign(assignment);
    FrameLoop loop(gpu, extent, settings, RenderMode::Hybrid, &scene);
    const RunTimings run = loop.run({.frames = frames});
    HybridRender render{loop.readHdrImage(), {}, run.counts.back()};
    for (const std::string& name : targets) {
        auto image = loop.readTarget(name);
        if (!image)
            throw std::runtime_error("no target " + name);
        render.targets.emplace(name, std::move(*image));
    }
    return render;
}

image::Image referenceRender(const scene::Scene& scene, vk::Extent2D extent, std::uint32_t spp) {
    const reference::RenderScene prepared(scene);
    reference::ReferenceOptions options;
    options.width = static_cast<int>(extent.width);
    options.height = static_cast<int>(extent.height);
    options.spp = spp;
    reference::ReferenceStatistics statistics;
    return reference::renderReference(prepared, options, statistics);
}

double channelMean(const image::Image& rgb, int channel) {
    double sum = 0.0;
    for (std::size_t p = 0; p < rgb.pixelCount(); ++p)
        sum += rgb.pixels[p * 3 + channel];
    return sum / double(rgb.pixelCount());
}

std::string testNameOf(std::string assignment) {
    for (char& c : assignment)
        if (!std::isalnum(static_cast<unsigned char>(c)))
            c = '_';
    return assignment;
}
