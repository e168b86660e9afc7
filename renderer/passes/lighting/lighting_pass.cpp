#include "passes/lighting/lighting_pass.hpp"

#include "passes/lighting/lighting.comp.h"

namespace glint {

namespace {

class LightingPass : public Pass {
public:
    LightingPass(gpu::Context& gpu, FrameResources& resources, const Settings& settings)
        : hasShadows_(resources.target("shadows.visibility") != nullptr)
        , hasAo_(resources.target("ao.visibility") != nullptr)
        , pipeline_(gpu, passes_lighting_lighting_comp,
                    frameComputeInterface(5, sizeof(glm::uvec4),
                                          {hasShadows_ ? 1u : 0u, hasAo_ ? 1u : 0u}))
        , placeholder_(gpu, {1, 1}, vk::Format::eR32G32B32A32Sfloat,
                       vk::ImageUsageFlagBits::eStorage)
        , samples_(static_cast<std::uint32_t>(settings.getInt("lighting.area_samples")),
                   static_cast<std::uint32_t>(settings.getInt("lighting.sky_samples")),
                   static_cast<std::uint32_t>(settings.get("lighting.view")), 0u) {}

    void record(PassContext& context) override {
        FrameResources& resources = context.resources;
        // An input whose pass is off is bound to a placeholder the shader never reads.
        gpu::Texture* shadows =
            hasShadows_ ? &resources.requireTarget("shadows.visibility") : &placeholder_;
        gpu::Texture* ao = hasAo_ ? &resources.requireTarget("ao.visibility") : &placeholder_;
        const gpu::DescriptorWrites writes =
            context.frameWrites({&resources.requireTarget("gbuffer.visibility"), shadows, ao,
                                 &resources.requireTarget("gbuffer.motion"), &resources.hdrColor});
        pipeline_.bind(context.cmd);
        pipeline_.pushDescriptors(context.cmd, writes);
        pipeline_.pushConstants(context.cmd, samples_);
        pipeline_.dispatch2D(context.cmd, resources.extent.width, resources.extent.height);
    }

private:
    bool hasShadows_, hasAo_;
    gpu::ComputePipeline pipeline_;
    gpu::Texture placeholder_;
    glm::uvec4 samples_;
};

} // namespace

std::unique_ptr<Pass> createLightingPass(gpu::Context& gpu, FrameResources& resources,
                                         const Settings& settings) {
    return std::make_unique<LightingPass>(gpu, resources, settings);
}

} // namespace glint
