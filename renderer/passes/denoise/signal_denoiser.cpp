#include "passes/denoise/signal_denoiser.hpp"

#include "gpu/pipelines.hpp"
#include "passes/denoise/spatial.comp.h"
#include "passes/denoise/temporal.comp.h"

namespace glint {

namespace {

constexpr auto kSignalFormat = vk::Format::eR32G32B32A32Sfloat;

struct TemporalParameters {
    float alpha;
    std::uint32_t historyValid;
};

struct SpatialParameters {
    std::int32_t step;
    std::uint32_t fillOnly;
};

std::unique_ptr<gpu::Texture> signalTexture(gpu::Context& gpu, vk::Extent2D extent) {
    return std::make_unique<gpu::Texture>(gpu, extent, kSignalFormat,
                                          vk::ImageUsageFlagBits::eStorage);
}

} // namespace

struct SignalDenoiser::Pipelines {
    gpu::ComputePipeline temporal, spatial;
};

SignalDenoiser::SignalDenoiser(gpu::Context& gpu, const FrameResources& resources,
                               const Settings& settings, const std::string& owner,
                               std::uint32_t raysPeriod)
    : pipelines_(std::make_unique<Pipelines>(
          Pipelines{gpu::ComputePipeline(gpu, passes_denoise_temporal_comp,
                                         frameComputeInterface(6, sizeof(TemporalParameters))),
                    gpu::ComputePipeline(gpu, passes_denoise_spatial_comp,
                                         frameComputeInterface(3, sizeof(SpatialParameters)))}))
    , enabled_(settings.getBool(owner + ".denoise"))
    , alpha_(settings.getFloat(owner + ".denoise.temporal_alpha"))
    , spatialPasses_(settings.getInt(owner + ".denoise.spatial_passes"))
    // A 5x5 kernel reaches a traced pixel within 2 pixels; sparser patterns need wider taps.
    , fillStep_(raysPeriod >= 8 ? 2 : 1)
    , history_(signalTexture(gpu, resources.extent))
    , accumulated_(signalTexture(gpu, resources.extent))
    , scratch_(signalTexture(gpu, resources.extent)) {}

SignalDenoiser::~SignalDenoiser() = default;

void SignalDenoiser::spatial(PassContext& context, gpu::Texture& source, gpu::Texture& destination,
                             int step, bool fillOnly) {
    vk::CommandBuffer cmd = context.cmd;
    const gpu::DescriptorWrites writes = context.frameWrites(
        {&source, &destination, &context.resources.requireTarget("gbuffer.normal_depth")});
    pipelines_->spatial.bind(cmd);
    pipelines_->spatial.pushDescriptors(cmd, writes);
    pipelines_->spatial.pushConstants(cmd, SpatialParameters{step, fillOnly ? 1u : 0u});
    pipelines_->spatial.dispatch2D(cmd, context.resources.extent.width,
                                   context.resources.extent.height);
}

void SignalDenoiser::record(PassContext& context, gpu::Texture& raw, gpu::Texture& output) {
    if (!enabled_) {
        auto scope = context.subScope("fill");
        spatial(context, raw, output, fillStep_, true);
        return;
    }
    {
        auto scope = context.subScope("temporal");
        std::swap(history_, accumulated_); // last frame's accumulation becomes the history
        vk::CommandBuffer cmd = context.cmd;
        FrameResources& resources = context.resources;
        const gpu::DescriptorWrites writes =
            context.frameWrites({&raw, history_.get(), accumulated_.get(),
                                 &resources.requireTarget("gbuffer.normal_depth"),
                                 &resources.requireTarget("gbuffer.normal_depth.previous"),
                                 &resources.requireTarget("gbuffer.motion")});
        pipelines_->temporal.bind(cmd);
        pipelines_->temporal.pushDescriptors(cmd, writes);
        pipelines_->temporal.pushConstants(
            cmd, TemporalParameters{alpha_, context.frameIndex > 0 ? 1u : 0u});
        pipelines_->temporal.dispatch2D(cmd, resources.extent.width, resources.extent.height);
    }
    auto scope = context.subScope("spatial");
    if (spatialPasses_ == 0) {
        spatial(context, *accumulated_, output, fillStep_, true);
        return;
    }
    // Ping-pong between output and scratch so the last iteration lands in output.
    gpu::Texture* source = accumulated_.get();
    for (int i = 0; i < spatialPasses_; ++i) {
        gpu::Texture* destination = (spatialPasses_ - 1 - i) % 2 == 0 ? &output : scratch_.get();
        spatial(context, *source, *destination, 1 << i, false);
        source = destination;
    }
}

} // namespace glint
