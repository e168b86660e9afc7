#include "passes/taa/taa_pass.hpp"

#include "passes/taa/taa.comp.h"
#include "pipeline/compute_stage.hpp"

namespace glint::taa {

namespace {

const std::string kResolved = "taa.resolved";

struct TaaParameters {
    float alpha;
    float gamma;
    std::uint32_t historyValid;
};

class TaaPass : public Pass {
public:
    TaaPass(gpu::Context& gpu, const Settings& settings)
        : stage_(gpu, passes_taa_taa_comp,
                 {kColorTarget, kResolved + kPreviousSuffix, kResolved, "gbuffer.motion",
                  "gbuffer.normal_depth", std::string("gbuffer.normal_depth") + kPreviousSuffix},
                 {.pushConstantBytes = sizeof(TaaParameters)})
        , alpha_(settings.getFloat("taa.alpha"))
        , gamma_(settings.getFloat("taa.clip_gamma")) {}

    void record(PassContext& context) override {
        vk::CommandBuffer cmd = context.cmd;
        const vk::Extent2D extent = context.resources.extent;
        stage_.dispatch(context,
                        TaaParameters{alpha_, gamma_, context.historyValid(kResolved) ? 1u : 0u},
                        extent);
        // The resolved image is the frame's colour from here on.
        gpu::Texture& resolved = context.target(kResolved);
        gpu::Texture& color = context.target(kColorTarget);
        resolved.transition(cmd, gpu::states::transferSource());
        color.transition(cmd, gpu::states::transferDestination());
        const vk::ImageCopy region(
            vk::ImageSubresourceLayers(vk::ImageAspectFlagBits::eColor, 0, 0, 1), {0, 0, 0},
            vk::ImageSubresourceLayers(vk::ImageAspectFlagBits::eColor, 0, 0, 1), {0, 0, 0},
            vk::Extent3D(extent.width, extent.height, 1));
        cmd.copyImage(resolved.image(), vk::ImageLayout::eTransferSrcOptimal, color.image(),
                      vk::ImageLayout::eTransferDstOptimal, region);
    }

private:
    ComputeStage stage_;
    float alpha_, gamma_;
};

} // namespace

PassRegistration registration() {
    return {"taa",
            "temporal anti-aliasing: jitter, reprojection, YCoCg variance clipping",
            frames::kHybrid,
            true,
            {.creates = {{kResolved, vk::Format::eR32G32B32A32Sfloat, TargetScale::Full, true,
                          vk::ImageUsageFlagBits::eStorage, "the anti-aliased colour (history)"}},
             .reads = {required(kColorTarget), required("gbuffer.motion"),
                       required("gbuffer.normal_depth"),
                       required(std::string("gbuffer.normal_depth") + kPreviousSuffix)},
             .modifies = {kColorTarget}},
            &constructPass<TaaPass>,
            {{"taa.alpha", SettingType::Float, 0.1, 0.01, 1.0,
              "weight of the new frame in the history"},
             {"taa.clip_gamma", SettingType::Float, 1.0, 0.25, 4.0,
              "half-width of the colour clip box, in standard deviations"}}};
}

} // namespace glint::taa
