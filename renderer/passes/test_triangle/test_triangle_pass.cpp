#include "passes/test_triangle/test_triangle_pass.hpp"

#include "gpu/pipelines.hpp"
#include "passes/test_triangle/test_triangle.frag.h"
#include "passes/test_triangle/test_triangle.vert.h"

namespace glint {

namespace {

struct TriangleConstants {
    float vertices[6];
    float pad[2];
    float radiance[4];
};
static_assert(sizeof(TriangleConstants) == 48, "must match the push-constant block");

class TestTrianglePass : public Pass {
public:
    TestTrianglePass(gpu::Context& gpu, const FrameResources& resources)
        : pipeline_(gpu, passes_test_triangle_test_triangle_vert,
                    passes_test_triangle_test_triangle_frag,
                    {.pushConstantBytes = sizeof(TriangleConstants)},
                    {.colors = {resources.hdrColor.format()}}) {}

    void record(PassContext& context) override {
        gpu::Texture& target = context.resources.hdrColor;
        const vk::Extent2D extent = context.resources.extent;
        target.transition(context.cmd, gpu::states::colorAttachment());
        const vk::RenderingAttachmentInfo color(
            target.view(), vk::ImageLayout::eColorAttachmentOptimal, {}, {}, {},
            vk::AttachmentLoadOp::eLoad, vk::AttachmentStoreOp::eStore);
        context.cmd.beginRendering(vk::RenderingInfo({}, vk::Rect2D({0, 0}, extent), 1, 0, color));
        context.cmd.setViewport(
            0, vk::Viewport(0.0f, 0.0f, float(extent.width), float(extent.height), 0.0f, 1.0f));
        context.cmd.setScissor(0, vk::Rect2D({0, 0}, extent));
        pipeline_.bind(context.cmd);
        const auto& v = kTestTriangle.vertices;
        const auto& r = kTestTriangle.radiance;
        const TriangleConstants constants{
            {v[0][0], v[0][1], v[1][0], v[1][1], v[2][0], v[2][1]}, {0, 0}, {r[0], r[1], r[2], 1}};
        pipeline_.pushConstants(context.cmd, constants);
        context.cmd.draw(3, 1, 0, 0);
        context.cmd.endRendering();
    }

private:
    gpu::GraphicsPipeline pipeline_;
};

} // namespace

std::unique_ptr<Pass> createTestTrianglePass(gpu::Context& gpu, FrameResources& resources,
                                             const Settings&) {
    return std::make_unique<TestTrianglePass>(gpu, resources);
}

} // namespace glint
