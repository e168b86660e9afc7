#include "passes/denoise/signal_denoiser.hpp"

#include "passes/denoise/spatial.comp.h"
#include "passes/denoise/temporal.comp.h"

namespace glint {

namespace {

constexpr auto kSignalFormat = vk::Format::eR32G32B32A32Sfloat;
const std::string kNormalDepth = "gbuffer.normal_depth";

struct TemporalParameters {
    float alpha;
    float clipGamma; // 0: no clipping
    std::uint32_t historyValid;
};

struct SpatialParameters {
    std::int32_t step;
    std::uint32_t fillOnly;
};

std::string accumulatedTarget(const std::string& owner) {
    return owner + ".denoise.accumulated";
}
std::string scratchTarget(const std::string& owner) {
    return owner + ".denoise.scratch";
}

} // namespace

PassRegistration SignalDenoiser::addTo(PassRegistration pass, int spatialPasses, double clipGamma) {
    const std::string& owner = pass.name;
    pass.io = combine(
        std::move(pass.io),
        {.creates = {{accumulatedTarget(owner), kSignalFormat, TargetScale::Full, true,
                      vk::ImageUsageFlagBits::eStorage,
                      "the denoiser's temporal average (its history)"},
                     {scratchTarget(owner), kSignalFormat, TargetScale::Full, false,
                      vk::ImageUsageFlagBits::eStorage, "the denoiser's spatial ping-pong image"}},
         .reads = {required(kNormalDepth), required(kNormalDepth + kPreviousSuffix),
                   required("gbuffer.motion")}});
    pass.settings.insert(
        pass.settings.end(),
        {{owner + ".denoise", SettingType::Bool, 1.0, 0.0, 1.0,
          "temporal + spatial denoising of the " + owner + " signal"},
         {owner + ".denoise.temporal_alpha", SettingType::Float, 0.1, 0.01, 1.0,
          "weight of the new frame in the temporal average (1: no history)"},
         {owner + ".denoise.clip_gamma", SettingType::Float, clipGamma, 0.0, 8.0,
          "half-width of the box of this frame's 3x3 rays the history is clipped to, in their "
          "standard deviations (0: no clipping; a change then fades in over 1 / alpha frames)"},
         {owner + ".denoise.spatial_passes", SettingType::Int, double(spatialPasses), 0.0, 4.0,
          "edge-aware a-trous filter iterations (0: temporal only)"}});
    return pass;
}

SignalDenoiser::SignalDenoiser(gpu::Context& gpu, const Settings& settings,
                               const std::string& owner, std::string raw, std::string output,
                               std::uint32_t raysPeriod)
    : raw_(std::move(raw))
    , output_(std::move(output))
    , accumulated_(accumulatedTarget(owner))
    , scratch_(scratchTarget(owner))
    , temporal_(gpu, passes_denoise_temporal_comp,
                {raw_, accumulated_ + kPreviousSuffix, accumulated_, kNormalDepth,
                 kNormalDepth + kPreviousSuffix, "gbuffer.motion"},
                {.pushConstantBytes = sizeof(TemporalParameters)})
    // Iterations bind their own source and destination (dispatchOver).
    , spatial_(gpu, passes_denoise_spatial_comp, {raw_, output_, kNormalDepth},
               {.pushConstantBytes = sizeof(SpatialParameters)})
    , enabled_(settings.getBool(owner + ".denoise"))
    , alpha_(settings.getFloat(owner + ".denoise.temporal_alpha"))
    , clipGamma_(settings.getFloat(owner + ".denoise.clip_gamma"))
    , spatialPasses_(settings.getInt(owner + ".denoise.spatial_passes"))
    // A 5x5 kernel reaches a traced pixel within 2 pixels; sparser patterns need wider taps.
    , fillStep_(raysPeriod >= 8 ? 2 : 1) {}

void SignalDenoiser::spatial(PassContext& context, const std::string& source,
                             const std::string& destination, int step, bool fillOnly) const {
    spatial_.dispatchOver(context, {source, destination, kNormalDepth},
                          SpatialParameters{step, fillOnly ? 1u : 0u}, context.resources.extent);
}

void SignalDenoiser::record(PassContext& context) const {
    if (!enabled_) {
        auto scope = context.subScope("fill");
        spatial(context, raw_, output_, fillStep_, true);
        return;
    }
    {
        auto scope = context.subScope("temporal");
        temporal_.dispatch(
            context,
            TemporalParameters{alpha_, clipGamma_, context.historyValid(accumulated_) ? 1u : 0u},
            context.resources.extent);
    }
    auto scope = context.subScope("spatial");
    if (spatialPasses_ == 0) {
        spatial(context, accumulated_, output_, fillStep_, true);
        return;
    }
    // Ping-pong between output and scratch so the last iteration lands in output.
    std::string source = accumulated_;
    for (int i = 0; i < spatialPasses_; ++i) {
        const std::string& destination = (spatialPasses_ - 1 - i) % 2 == 0 ? output_ : scratch_;
        spatial(context, source, destination, 1 << i, false);
        source = destination;
    }
}

} // namespace glint
