#include "passes/tonemap/tonemap_pass.hpp"

#include "passes/tonemap/tonemap.comp.h"

namespace glint {

namespace {

class TonemapPass : public Pass {
public:
    TonemapPass(gpu::Context& gpu, FrameResources& resources, const Settings& settings)
        : pipeline_(
              gpu, passes_tonemap_tonemap_comp,
              {.bindings = {vk::DescriptorType::eStorageImage, vk::DescriptorType::eStorageImage},
               .pushConstantBytes = sizeof(float)})
        , display_(resources.createTarget(gpu, "tonemap.display", vk::Format::eR8G8B8A8Unorm))
        , exposure_(settings.getFloat("tonemap.exposure")) {}

    void record(PassContext& context) override {
        vk::CommandBuffer cmd = context.cmd;
        context.resources.hdrColor.transition(cmd, gpu::states::computeWrite());
        display_.transition(cmd, gpu::states::computeWrite());
        pipeline_.bind(cmd);
        pipeline_.pushDescriptors(cmd, gpu::DescriptorWrites()
                                           .storageImage(0, context.resources.hdrColor.view())
                                           .storageImage(1, display_.view()));
        pipeline_.pushConstants(cmd, exposure_);
        pipeline_.dispatch2D(cmd, context.resources.extent.width, context.resources.extent.height);
    }

private:
    gpu::ComputePipeline pipeline_;
    gpu::Texture& display_;
    float exposure_;
};

} // namespace

std::unique_ptr<Pass> createTonemapPass(gpu::Context& gpu, FrameResources& resources,
                                        const Settings& settings) {
    return std::make_unique<TonemapPass>(gpu, resources, settings);
}

} // namespace glint
