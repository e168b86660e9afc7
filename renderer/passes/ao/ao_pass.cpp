#include "passes/ao/ao_pass.hpp"

#include "gpu/pipelines.hpp"
#include "passes/ao/ao_trace.comp.h"
#include "passes/denoise/signal_denoiser.hpp"
#include "passes/shadows/shadows_pass.hpp"

namespace glint {

namespace {

constexpr auto kSignalFormat = vk::Format::eR32G32B32A32Sfloat;

struct TraceParameters {
    glm::uvec4 rays;
    glm::vec4 radius;
};

class AoPass : public Pass {
public:
    AoPass(gpu::Context& gpu, FrameResources& resources, const Settings& settings)
        : rate_(rayRate(settings, "ao.rpp"))
        , radius_(settings.getFloat("ao.radius"))
        , trace_(gpu, passes_ao_ao_trace_comp,
                 frameComputeInterface(3, sizeof(TraceParameters),
                                       {settings.getChoice("ao.mode") == "ssao" ? 1u : 0u}))
        , denoiser_(gpu, resources, settings, "ao", rate_.second)
        , raw_(gpu, resources.extent, kSignalFormat, vk::ImageUsageFlagBits::eStorage) {
        resources.createTarget(gpu, "ao.visibility", kSignalFormat);
    }

    void record(PassContext& context) override {
        FrameResources& resources = context.resources;
        vk::CommandBuffer cmd = context.cmd;
        {
            auto scope = context.subScope("trace");
            const gpu::DescriptorWrites writes =
                context.frameWrites({&resources.requireTarget("gbuffer.visibility"), &raw_,
                                     &resources.requireTarget("gbuffer.normal_depth")});
            trace_.bind(cmd);
            trace_.pushDescriptors(cmd, writes);
            trace_.pushConstants(cmd, TraceParameters{glm::uvec4(rate_.first, rate_.second, 0, 0),
                                                      glm::vec4(radius_, 0.0f, 0.0f, 0.0f)});
            trace_.dispatch2D(cmd, resources.extent.width, resources.extent.height);
        }
        denoiser_.record(context, raw_, resources.requireTarget("ao.visibility"));
    }

private:
    std::pair<std::uint32_t, std::uint32_t> rate_;
    float radius_;
    gpu::ComputePipeline trace_;
    SignalDenoiser denoiser_;
    gpu::Texture raw_;
};

} // namespace

std::unique_ptr<Pass> createAoPass(gpu::Context& gpu, FrameResources& resources,
                                   const Settings& settings) {
    return std::make_unique<AoPass>(gpu, resources, settings);
}

} // namespace glint
