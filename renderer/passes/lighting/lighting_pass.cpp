#include "passes/lighting/lighting_pass.hpp"

#include "passes/lighting/lighting.comp.h"
#include "pipeline/compute_stage.hpp"

namespace glint::lighting {

namespace {

class LightingPass : public Pass {
public:
    LightingPass(gpu::Context& gpu, const FrameResources& resources, const Settings& settings)
        : stage_(gpu, passes_lighting_lighting_comp,
                 {"gbuffer.visibility", "shadows.visibility", "ao.visibility", kColorTarget},
                 {.pushConstantBytes = sizeof(glm::uvec4),
                  .specialization = {settings.getBool("reflections") ? 0u : 1u,
                                     settings.getBool("transparency") ? 0u : 1u,
                                     settings.getBool("translucency") ? 0u : 1u},
                  .scene = resources.scene})
        , samples_(static_cast<std::uint32_t>(settings.getInt("lighting.area_samples")),
                   static_cast<std::uint32_t>(settings.getInt("lighting.sky_samples")), 0u, 0u) {}

    void record(PassContext& context) override {
        stage_.dispatch(context, samples_, context.resources.extent);
    }

private:
    ComputeStage stage_;
    glm::uvec4 samples_;
};

} // namespace

PassRegistration registration() {
    return {
        "lighting",
        "direct lighting of the layered materials: sun, area lights, sky, emission (without the "
        "lobes the reflection, transparency and translucency passes render while they are on)",
        frames::kHybrid,
        false,
        {.creates = {},
         .reads = {required("gbuffer.visibility"), optional("shadows.visibility", Fallback::White),
                   optional("ao.visibility", Fallback::White)},
         .modifies = {kColorTarget}},
        &constructPass<LightingPass>,
        {{"lighting.area_samples", SettingType::Int, 1.0, 0.0, 64.0,
          "area-light samples per pixel for the unshadowed estimate"},
         {"lighting.sky_samples", SettingType::Int, 1.0, 0.0, 64.0,
          "BSDF samples of the sky per pixel (its visibility is the AO)"}}};
}

} // namespace glint::lighting
