#include "passes/tonemap/tonemap_pass.hpp"

#include "passes/tonemap/tonemap.comp.h"
#include "pipeline/compute_stage.hpp"

namespace glint::tonemap {

namespace {

const std::string kDisplay = "tonemap.display";

class TonemapPass : public Pass {
public:
    TonemapPass(gpu::Context& gpu, const Settings& settings)
        : stage_(gpu, passes_tonemap_tonemap_comp, {kColorTarget, kDisplay},
                 {.pushConstantBytes = sizeof(float), .frame = FrameBinding::None})
        , exposure_(settings.getFloat("tonemap.exposure")) {}

    void record(PassContext& context) override {
        stage_.dispatch(context, exposure_, context.resources.extent);
    }

private:
    ComputeStage stage_;
    float exposure_;
};

} // namespace

PassRegistration registration() {
    return {"tonemap",
            "exposure and filmic curve to the sRGB display image (--preview)",
            frames::kTest | frames::kHybrid | frames::kPathTrace,
            false,
            {.creates = {{kDisplay, vk::Format::eR8G8B8A8Unorm, TargetScale::Full, false,
                          vk::ImageUsageFlagBits::eStorage, "the sRGB display image (--preview)"}},
             .reads = {required(kColorTarget)}},
            &constructPass<TonemapPass>,
            {{"tonemap.exposure", SettingType::Float, 0.0, -20.0, 20.0, "exposure, stops"}}};
}

} // namespace glint::tonemap
