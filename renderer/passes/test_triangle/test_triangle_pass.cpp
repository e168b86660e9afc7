#include "passes/test_triangle/test_triangle_pass.hpp"

#include "passes/test_triangle/test_triangle.frag.h"
#include "passes/test_triangle/test_triangle.vert.h"
#include "pipeline/compute_stage.hpp"

namespace glint::test_triangle {

namespace {

struct TriangleConstants {
    float vertices[6];
    float pad[2];
    float radiance[4];
};
static_assert(sizeof(TriangleConstants) == 48, "must match the push-constant block");

class TestTrianglePass : public Pass {
public:
    explicit TestTrianglePass(gpu::Context& gpu)
        : pipeline_(gpu, passes_test_triangle_test_triangle_vert,
                    passes_test_triangle_test_triangle_frag,
                    {.pushConstantBytes = sizeof(TriangleConstants)},
                    {.colors = {colorTargetDeclaration().format}}) {}

    void record(PassContext& context) override {
        beginRaster(context.cmd, context.target(kColorTarget), std::nullopt);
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

PassRegistration registration() {
    return {"test_triangle",
            "one flat triangle over the image (raster), test frame",
            frames::kTest,
            true,
            {.creates = {}, .reads = {}, .modifies = {kColorTarget}},
            &constructPass<TestTrianglePass>};
}

} // namespace glint::test_triangle
