#include "passes/ao/ao_pass.hpp"

#include "passes/ao/ao_trace.comp.h"
#include "passes/common/rated_trace.hpp"
#include "passes/common/ray_rate.hpp"
#include "passes/denoise/signal_denoiser.hpp"

namespace glint::ao {

namespace {

constexpr auto kSignalFormat = vk::Format::eR32G32B32A32Sfloat;
const std::string kRaw = "ao.raw";
const std::string kVisibility = "ao.visibility";

struct TraceParameters {
    glm::uvec4 rays;
    glm::vec4 radius;
};

class AoPass : public Pass {
public:
    AoPass(gpu::Context& gpu, const FrameResources& resources, const Settings& settings)
        : rate_(rayRate(settings, "ao.rpp"))
        , radius_(settings.getFloat("ao.radius"))
        , trace_(gpu, passes_ao_ao_trace_comp, {"gbuffer.visibility", kRaw, "gbuffer.normal_depth"},
                 {.pushConstantBytes = sizeof(TraceParameters),
                  .specialization = {settings.getChoice("ao.mode") == "ssao" ? 1u : 0u},
                  .scene = resources.scene})
        , fill_(gpu, kRaw, glm::vec4(1.0f, 0.0f, 0.0f, 1.0f), rate_.second)
        , denoiser_(gpu, settings, "ao", kRaw, kVisibility, rate_.second) {}

    void record(PassContext& context) override {
        {
            auto scope = context.subScope("trace");
            trace_.dispatch(context,
                            TraceParameters{glm::uvec4(rate_.first, rate_.second, 0, 0),
                                            glm::vec4(radius_, 0.0f, 0.0f, 0.0f)},
                            tracedDispatchExtent(context.resources.extent, rate_.second));
            fill_.record(context);
        }
        denoiser_.record(context);
    }

private:
    std::pair<std::uint32_t, std::uint32_t> rate_;
    float radius_;
    ComputeStage trace_;
    RateFill fill_;
    SignalDenoiser denoiser_;
};

} // namespace

PassRegistration registration() {
    return SignalDenoiser::addTo(
        {"ao",
         "ambient occlusion, ray traced or screen space",
         frames::kHybrid,
         true,
         {.creates = {{kRaw, kSignalFormat, TargetScale::Full, false,
                       vk::ImageUsageFlagBits::eStorage,
                       "traced openness before denoising (.x; .y, .z: sky-weighted; .w: traced "
                       "this frame)"},
                      {kVisibility, kSignalFormat, TargetScale::Full, false,
                       vk::ImageUsageFlagBits::eStorage,
                       "denoised ambient visibility (.x) and sky visibility (.y / .z)"}},
          .reads = {required("gbuffer.visibility"), required("gbuffer.normal_depth")}},
         &constructPass<AoPass>,
         {raysPerPixelSetting("ao.rpp"),
          {"ao.radius", SettingType::Float, 3.0, 0.01, 1000.0,
           "occlusion distance, scene units (the sky beyond it counts as open)"},
          choiceSetting("ao.mode", {"raytrace", "ssao"}, 0,
                        "rays against the BVH or samples of the depth buffer")}});
}

} // namespace glint::ao
