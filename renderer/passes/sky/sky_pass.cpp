#include "passes/sky/sky_pass.hpp"

#include "gpu/pipelines.hpp"
#include "passes/sky/sky.comp.h"

#include <cmath>
#include <glm/glm.hpp>

namespace glint {

namespace {

struct SkyParameters {
    glm::vec4 cameraRight, cameraUp, cameraForward, zenith, horizon, ground;
};
static_assert(sizeof(SkyParameters) == 96, "must match the std430 push-constant block");

class SkyPass : public Pass {
public:
    explicit SkyPass(gpu::Context& gpu)
        : pipeline_(gpu, passes_sky_sky_comp,
                    {.bindings = {vk::DescriptorType::eStorageImage},
                     .pushConstantBytes = sizeof(SkyParameters)}) {}

    void record(PassContext& context) override {
        gpu::Texture& target = context.resources.hdrColor;
        target.transition(context.cmd, gpu::states::computeWrite());
        const vk::Extent2D extent = context.resources.extent;
        const CameraView& camera = context.resources.camera;
        const SkyParameters parameters{
            glm::vec4(camera.right * camera.tanHalfFov * camera.aspect, 0.0f),
            glm::vec4(camera.up * camera.tanHalfFov, 0.0f),
            glm::vec4(camera.forward, 0.0f),
            glm::vec4(0.25f, 0.45f, 0.9f, 0.0f),
            glm::vec4(0.85f, 0.9f, 1.0f, 0.0f),
            glm::vec4(0.3f, 0.27f, 0.25f, 0.0f)};
        pipeline_.bind(context.cmd);
        pipeline_.pushDescriptors(context.cmd,
                                  gpu::DescriptorWrites().storageImage(0, target.view()));
        pipeline_.pushConstants(context.cmd, parameters);
        pipeline_.dispatch2D(context.cmd, extent.width, extent.height);
    }

private:
    gpu::ComputePipeline pipeline_;
};

} // namespace

std::unique_ptr<Pass> createSkyPass(gpu::Context& gpu, FrameResources&, const Settings&) {
    return std::make_unique<SkyPass>(gpu);
}

} // namespace glint
