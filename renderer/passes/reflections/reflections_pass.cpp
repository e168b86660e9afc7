#include "passes/reflections/reflections_pass.hpp"

#include "passes/common/component_channels.hpp"
#include "passes/reflections/reflections_composite.comp.h"
#include "passes/reflections/reflections_resolve.comp.h"
#include "passes/reflections/reflections_temporal.comp.h"
#include "passes/reflections/reflections_trace.comp.h"
#include "pipeline/compute_stage.hpp"
#include "shading/blue_noise/blue_noise_file.hpp"

namespace glint::reflections {

namespace {

constexpr auto kFormat = vk::Format::eR32G32B32A32Sfloat;
const std::string kRawColor = "reflections.raw.color";
const std::string kRawRay = "reflections.raw.ray";
const std::string kReconstructed = "reflections.reconstructed";
const std::string kHitDistance = "reflections.hit_distance";
const std::string kAccumulated = "reflections.accumulated";
const std::string kVariance = "reflections.variance";
const std::string kResult = "reflections.result";
const std::string kNormalDepth = "gbuffer.normal_depth";

struct TraceParameters {
    glm::vec4 sampling;
    glm::ivec4 rays;
};

struct ResolveParameters {
    glm::vec4 disk;
    glm::uvec4 counts;
};

struct TemporalParameters {
    float alpha;
    float gamma;
    std::uint32_t historyValid;
};

struct CompositeParameters {
    float maxRadius;
    float threshold;
};

// The stored blue-noise tile as an R32F image of values (rank + 0.5) / N^2.
std::unique_ptr<gpu::Texture> blueNoiseTexture(gpu::Context& gpu) {
    const shading::BlueNoiseTile tile = shading::storedBlueNoise();
    const auto size = static_cast<std::uint32_t>(tile.size);
    auto texture = std::make_unique<gpu::Texture>(
        gpu, vk::Extent2D(size, size), vk::Format::eR32Sfloat,
        vk::ImageUsageFlagBits::eStorage | vk::ImageUsageFlagBits::eTransferDst);
    std::vector<float> values(tile.ranks.size());
    for (std::size_t i = 0; i < values.size(); ++i)
        values[i] = (float(tile.ranks[i]) + 0.5f) / float(values.size());
    gpu::uploadToTexture(gpu, *texture, std::as_bytes(std::span(values)));
    return texture;
}

class ReflectionsPass : public Pass {
public:
    ReflectionsPass(gpu::Context& gpu, const FrameResources& resources, const Settings& settings)
        : targets_(&resources.targets)
        , stride_(settings.getBool("reflections.half_res") ? 2 : 1)
        , sampleBias_(settings.getFloat("reflections.sample_bias"))
        , depth_(settings.getInt("reflections.depth"))
        , spatialSamples_(settings.getBool("reflections.spatial")
                              ? std::uint32_t(settings.getInt("reflections.spatial.samples"))
                              : 0u)
        , radius_(settings.getFloat("reflections.spatial.radius"))
        , albedoSamples_(std::uint32_t(settings.getInt("reflections.spatial.albedo_samples")))
        , gapFill_(settings.getBool("reflections.gap_fill"))
        , temporal_(settings.getBool("reflections.temporal"))
        , alpha_(settings.getFloat("reflections.temporal.alpha"))
        , clipGamma_(settings.getFloat("reflections.temporal.clip_gamma"))
        , bilateralRadius_(settings.getBool("reflections.bilateral")
                               ? settings.getFloat("reflections.bilateral.radius")
                               : 0.0f)
        , bilateralThreshold_(settings.getFloat("reflections.bilateral.threshold"))
        , blueNoise_(blueNoiseTexture(gpu))
        , trace_(gpu, passes_reflections_reflections_trace_comp,
                 {"gbuffer.visibility", kNormalDepth, kRawColor, kRawRay},
                 {.pushConstantBytes = sizeof(TraceParameters)})
        , resolve_(gpu, passes_reflections_reflections_resolve_comp,
                   {"gbuffer.visibility", kNormalDepth, kRawColor, kRawRay, "shadows.visibility",
                    "ao.visibility", kReconstructed, kHitDistance},
                   {.pushConstantBytes = sizeof(ResolveParameters), .ownImages = 1})
        , temporalStage_(gpu, passes_reflections_reflections_temporal_comp,
                         {kReconstructed, kHitDistance, kNormalDepth,
                          kNormalDepth + kPreviousSuffix, "gbuffer.motion",
                          kAccumulated + kPreviousSuffix, kAccumulated, kVariance + kPreviousSuffix,
                          kVariance},
                         {.pushConstantBytes = sizeof(TemporalParameters)})
        , composite_(gpu, passes_reflections_reflections_composite_comp,
                     {kAccumulated, kVariance, kNormalDepth, kColorTarget, kResult},
                     {.pushConstantBytes = sizeof(CompositeParameters)}) {}

    void record(PassContext& context) override {
        const vk::Extent2D extent = context.resources.extent;
        const vk::Extent2D rays((extent.width + stride_ - 1) / stride_,
                                (extent.height + stride_ - 1) / stride_);
        {
            auto scope = context.subScope("trace");
            trace_.dispatch(context,
                            TraceParameters{glm::vec4(sampleBias_, 0.0f, 0.0f, 0.0f),
                                            glm::ivec4(stride_, rays.width, rays.height, depth_)},
                            rays);
        }
        {
            auto scope = context.subScope("spatial");
            resolve_.dispatch(
                context,
                ResolveParameters{glm::vec4(radius_, 0.0f, 0.0f, 0.0f),
                                  glm::uvec4(spatialSamples_, albedoSamples_,
                                             std::uint32_t(stride_), gapFill_ ? 1u : 0u)},
                extent, {blueNoise_.get()});
        }
        {
            // Off: history is never valid, so the stage passes the reconstruction through.
            auto scope = context.subScope("temporal");
            const bool valid = temporal_ && context.historyValid(kAccumulated);
            temporalStage_.dispatch(
                context, TemporalParameters{alpha_, clipGamma_, valid ? 1u : 0u}, extent);
        }
        {
            auto scope = context.subScope("bilateral");
            composite_.dispatch(context, CompositeParameters{bilateralRadius_, bilateralThreshold_},
                                extent);
        }
    }

    void addOutputChannels(gpu::Context& gpu, image::Image& image) override {
        appendComponentChannels(gpu, image, targets_->get(kResult), "reflections");
    }

private:
    const FrameTargets* targets_;
    std::uint32_t stride_;
    float sampleBias_;
    int depth_;
    std::uint32_t spatialSamples_;
    float radius_;
    std::uint32_t albedoSamples_;
    bool gapFill_;
    bool temporal_;
    float alpha_;
    float clipGamma_;
    float bilateralRadius_, bilateralThreshold_;
    std::unique_ptr<gpu::Texture> blueNoise_;
    ComputeStage trace_, resolve_, temporalStage_, composite_;
};

TargetDeclaration target(const std::string& name, bool history, std::string description) {
    return {name,
            kFormat,
            TargetScale::Full,
            history,
            vk::ImageUsageFlagBits::eStorage,
            std::move(description)};
}

} // namespace

PassRegistration registration() {
    return {"reflections",
            "ray-traced reflections: half-resolution rays, spatial reconstruction, temporal "
            "accumulation, bilateral cleanup",
            frames::kHybrid,
            true,
            {.creates =
                 {// Full size so that reflections.half_res=0 can use them whole; at half resolution
                  // the rays fill the top-left quarter.
                  target(kRawColor, false,
                         "reflection rays: radiance found, depth of the traced pixel"),
                  target(kRawRay, false, "reflection rays: direction x hit distance, 1 / pdf"),
                  target(kReconstructed, false,
                         "spatially reconstructed reflections, relative variance (.w)"),
                  target(kHitDistance, false, "mean reflected hit distance (.x)"),
                  target(kAccumulated, true, "temporally accumulated reflections, frames (.w)"),
                  target(kVariance, true, "relative variance smoothed over time (.x)"),
                  target(kResult, false, "the reflection component added to the colour")},
             .reads = {required("gbuffer.visibility"), required(kNormalDepth),
                       required(kNormalDepth + kPreviousSuffix), required("gbuffer.motion"),
                       optional("shadows.visibility", Fallback::White),
                       optional("ao.visibility", Fallback::White), required(kColorTarget)},
             .modifies = {kColorTarget}},
            &constructPass<ReflectionsPass>,
            {{"reflections.half_res", SettingType::Bool, 1.0, 0.0, 1.0,
              "one ray per 2x2 quad, each pixel in turn (off: one ray per pixel)"},
             {"reflections.sample_bias", SettingType::Float, 0.0, 0.0, 0.9,
              "share of the GGX lobe's tail left unsampled: less noise, some lost glossy spread"},
             {"reflections.depth", SettingType::Int, 2.0, 1.0, 8.0,
              "path vertices a reflection ray follows (1: the light at its hit only)"},
             {"reflections.spatial", SettingType::Bool, 1.0, 0.0, 1.0,
              "spatial reconstruction from neighbouring hits (off: each pixel its quad's own hit)"},
             {"reflections.spatial.samples", SettingType::Int, 16.0, 1.0, 16.0,
              "hits reused per pixel, from its disjoint set"},
             {"reflections.spatial.radius", SettingType::Float, 8.0, 1.0, 64.0,
              "radius of the reuse disk, full-resolution pixels"},
             {"reflections.spatial.albedo_samples", SettingType::Int, 4.0, 1.0, 16.0,
              "samples of the pixel's own lobe (no rays) for its specular albedo, per frame"},
             {"reflections.gap_fill", SettingType::Bool, 1.0, 0.0, 1.0,
              "the environment in the mirror direction where no hit is usable (off: black)"},
             {"reflections.temporal", SettingType::Bool, 1.0, 0.0, 1.0,
              "temporal accumulation reprojected by surface and by reflected hit"},
             {"reflections.temporal.alpha", SettingType::Float, 0.1, 0.01, 1.0,
              "weight of the new frame in the history"},
             {"reflections.temporal.clip_gamma", SettingType::Float, 2.0, 0.25, 8.0,
              "half-width of the history's clip box, in standard deviations of the neighbourhood"},
             {"reflections.bilateral", SettingType::Bool, 1.0, 0.0, 1.0,
              "bilateral cleanup where the variance is high"},
             {"reflections.bilateral.radius", SettingType::Float, 4.0, 1.0, 16.0,
              "largest cleanup radius, pixels"},
             {"reflections.bilateral.threshold", SettingType::Float, 0.25, 0.0, 100.0,
              "relative variance above which the cleanup runs"}}};
}

} // namespace glint::reflections
