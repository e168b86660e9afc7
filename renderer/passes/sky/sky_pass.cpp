#include "passes/sky/sky_pass.hpp"

#include "passes/sky/sky.comp.h"
#include "pipeline/compute_stage.hpp"

#include <glm/glm.hpp>

namespace glint::sky {

namespace {

struct SkyParameters {
    glm::vec4 cameraRight, cameraUp, cameraForward, zenith, horizon, ground;
};
static_assert(sizeof(SkyParameters) == 96, "must match the std430 push-constant block");

class SkyPass : public Pass {
public:
    explicit SkyPass(gpu::Context& gpu)
        : stage_(gpu, passes_sky_sky_comp, {kColorTarget},
                 {.pushConstantBytes = sizeof(SkyParameters), .frame = FrameBinding::None}) {}

    void record(PassContext& context) override {
        const CameraView& camera = context.resources.camera;
        const SkyParameters parameters{
            glm::vec4(camera.right * camera.tanHalfFov * camera.aspect, 0.0f),
            glm::vec4(camera.up * camera.tanHalfFov, 0.0f),
            glm::vec4(camera.forward, 0.0f),
            glm::vec4(0.25f, 0.45f, 0.9f, 0.0f),
            glm::vec4(0.85f, 0.9f, 1.0f, 0.0f),
            glm::vec4(0.3f, 0.27f, 0.25f, 0.0f)};
        stage_.dispatch(context, parameters, context.resources.extent);
    }

private:
    ComputeStage stage_;
};

} // namespace

PassRegistration registration() {
    return {
        "sky", "gradient sky background (compute), test frame",          frames::kTest,
        true,  {.creates = {}, .reads = {}, .modifies = {kColorTarget}}, &constructPass<SkyPass>};
}

} // namespace glint::sky
