#include "passes/taa/taa_pass.hpp"

#include "passes/taa/taa.comp.h"

namespace glint {

namespace {

struct TaaParameters {
    float alpha;
    float gamma;
    std::uint32_t historyValid;
};

class TaaPass : public Pass {
public:
    TaaPass(gpu::Context& gpu, FrameResources& resources, const Settings& settings)
        : pipeline_(gpu, passes_taa_taa_comp, frameComputeInterface(6, sizeof(TaaParameters)))
        , alpha_(settings.getFloat("taa.alpha"))
        , gamma_(settings.getFloat("taa.clip_gamma")) {
        using U = vk::ImageUsageFlagBits;
        for (auto* history : {&history_, &resolved_})
            *history = std::make_unique<gpu::Texture>(gpu, resources.extent, kFormat,
                                                      U::eStorage | U::eTransferSrc);
    }

    void record(PassContext& context) override {
        FrameResources& resources = context.resources;
        vk::CommandBuffer cmd = context.cmd;
        std::swap(history_, resolved_);
        const gpu::DescriptorWrites writes =
            context.frameWrites({&resources.hdrColor, history_.get(), resolved_.get(),
                                 &resources.requireTarget("gbuffer.motion"),
                                 &resources.requireTarget("gbuffer.normal_depth"),
                                 &resources.requireTarget("gbuffer.normal_depth.previous")});
        pipeline_.bind(cmd);
        pipeline_.pushDescriptors(cmd, writes);
        pipeline_.pushConstants(cmd,
                                TaaParameters{alpha_, gamma_, context.frameIndex > 0 ? 1u : 0u});
        pipeline_.dispatch2D(cmd, resources.extent.width, resources.extent.height);
        // The resolved image is the frame's colour from here on.
        resolved_->transition(cmd, gpu::states::transferSource());
        resources.hdrColor.transition(cmd, gpu::states::transferDestination());
        const vk::ImageCopy region(
            vk::ImageSubresourceLayers(vk::ImageAspectFlagBits::eColor, 0, 0, 1), {0, 0, 0},
            vk::ImageSubresourceLayers(vk::ImageAspectFlagBits::eColor, 0, 0, 1), {0, 0, 0},
            vk::Extent3D(resources.extent.width, resources.extent.height, 1));
        cmd.copyImage(resolved_->image(), vk::ImageLayout::eTransferSrcOptimal,
                      resources.hdrColor.image(), vk::ImageLayout::eTransferDstOptimal, region);
    }

private:
    static constexpr auto kFormat = vk::Format::eR32G32B32A32Sfloat;
    gpu::ComputePipeline pipeline_;
    float alpha_, gamma_;
    std::unique_ptr<gpu::Texture> history_, resolved_;
};

} // namespace

std::unique_ptr<Pass> createTaaPass(gpu::Context& gpu, FrameResources& resources,
                                    const Settings& settings) {
    return std::make_unique<TaaPass>(gpu, resources, settings);
}

} // namespace glint
