#include "passes/gbuffer/gbuffer_pass.hpp"

#include "gpu/pipelines.hpp"
#include "passes/gbuffer/gbuffer.frag.h"
#include "passes/gbuffer/gbuffer.vert.h"
#include "passes/gbuffer/gbuffer_resolve.comp.h"
#include "pipeline/gpu_scene.hpp"

namespace glint {

namespace {

constexpr auto kVisibilityFormat = vk::Format::eR32G32B32A32Uint;
constexpr auto kDepthFormat = vk::Format::eD32Sfloat;
constexpr auto kAttributeFormat = vk::Format::eR32G32B32A32Sfloat;

class GBufferPass : public Pass {
public:
    GBufferPass(gpu::Context& gpu, FrameResources& resources)
        : raster_(gpu, passes_gbuffer_gbuffer_vert, passes_gbuffer_gbuffer_frag,
                  {.bindings = FrameResources::frameBindingTypes()},
                  {.colors = {kVisibilityFormat}, .depth = kDepthFormat},
                  {.depthTest = true, .depthWrite = true})
        , resolve_(gpu, passes_gbuffer_gbuffer_resolve_comp, frameComputeInterface(4))
        , depth_(gpu, resources.extent, kDepthFormat,
                 vk::ImageUsageFlagBits::eDepthStencilAttachment) {
        using U = vk::ImageUsageFlagBits;
        resources.createTarget(gpu, "gbuffer.visibility", kVisibilityFormat,
                               U::eColorAttachment | U::eStorage);
        for (const char* name : {"gbuffer.normal_depth", "gbuffer.normal_depth.previous",
                                 "gbuffer.geometry", "gbuffer.motion"})
            resources.createTarget(gpu, name, kAttributeFormat);
    }

    void record(PassContext& context) override {
        FrameResources& resources = context.resources;
        std::swap(resources.targets["gbuffer.normal_depth"],
                  resources.targets["gbuffer.normal_depth.previous"]);
        {
            auto scope = context.subScope("raster");
            rasterize(context);
        }
        auto scope = context.subScope("resolve");
        const gpu::DescriptorWrites writes =
            context.frameWrites({&resources.requireTarget("gbuffer.visibility"),
                                 &resources.requireTarget("gbuffer.normal_depth"),
                                 &resources.requireTarget("gbuffer.geometry"),
                                 &resources.requireTarget("gbuffer.motion")});
        resolve_.bind(context.cmd);
        resolve_.pushDescriptors(context.cmd, writes);
        resolve_.dispatch2D(context.cmd, resources.extent.width, resources.extent.height);
    }

private:
    void rasterize(PassContext& context) {
        FrameResources& resources = context.resources;
        vk::CommandBuffer cmd = context.cmd;
        gpu::Texture& visibility = resources.requireTarget("gbuffer.visibility");
        visibility.transition(cmd, gpu::states::colorAttachment());
        depth_.transition(cmd, gpu::states::depthAttachment());
        const vk::RenderingAttachmentInfo color(
            visibility.view(), vk::ImageLayout::eColorAttachmentOptimal, {}, {}, {},
            vk::AttachmentLoadOp::eClear, vk::AttachmentStoreOp::eStore,
            vk::ClearValue(vk::ClearColorValue(std::array<std::uint32_t, 4>{0, 0, 0, 0})));
        const vk::RenderingAttachmentInfo depth(
            depth_.view(), vk::ImageLayout::eDepthAttachmentOptimal, {}, {}, {},
            vk::AttachmentLoadOp::eClear, vk::AttachmentStoreOp::eDontCare,
            vk::ClearValue(vk::ClearDepthStencilValue(1.0f, 0)));
        const vk::Extent2D extent = resources.extent;
        cmd.beginRendering(vk::RenderingInfo({}, vk::Rect2D({0, 0}, extent), 1, 0, color, &depth));
        cmd.setViewport(
            0, vk::Viewport(0.0f, 0.0f, float(extent.width), float(extent.height), 0.0f, 1.0f));
        cmd.setScissor(0, vk::Rect2D({0, 0}, extent));
        raster_.bind(cmd);
        gpu::DescriptorWrites writes;
        resources.bindFrame(writes);
        raster_.pushDescriptors(cmd, writes);
        cmd.draw(3 * resources.scene->triangleCount(), 1, 0, 0);
        cmd.endRendering();
    }

    gpu::GraphicsPipeline raster_;
    gpu::ComputePipeline resolve_;
    gpu::Texture depth_;
};

} // namespace

std::unique_ptr<Pass> createGBufferPass(gpu::Context& gpu, FrameResources& resources,
                                        const Settings&) {
    return std::make_unique<GBufferPass>(gpu, resources);
}

} // namespace glint
