#include "passes/gbuffer/gbuffer_pass.hpp"

#include "passes/gbuffer/gbuffer.frag.h"
#include "passes/gbuffer/gbuffer.vert.h"
#include "passes/gbuffer/gbuffer_resolve.comp.h"
#include "pipeline/compute_stage.hpp"
#include "pipeline/gpu_scene.hpp"

namespace glint::gbuffer {

namespace {

constexpr auto kVisibilityFormat = vk::Format::eR32G32B32A32Uint;
constexpr auto kDepthFormat = vk::Format::eD32Sfloat;
constexpr auto kAttributeFormat = vk::Format::eR32G32B32A32Sfloat;

class GBufferPass : public Pass {
public:
    GBufferPass(gpu::Context& gpu, const FrameResources& resources)
        : raster_(gpu, passes_gbuffer_gbuffer_vert, passes_gbuffer_gbuffer_frag,
                  {.bindings = FrameResources::frameBindingTypes(),
                   .sharedSpecialization = sceneSpecialization(resources.scene)},
                  {.colors = {kVisibilityFormat}, .depth = kDepthFormat},
                  {.depthTest = true, .depthWrite = true})
        , resolve_(
              gpu, passes_gbuffer_gbuffer_resolve_comp,
              {"gbuffer.visibility", "gbuffer.normal_depth", "gbuffer.geometry", "gbuffer.motion"},
              {.scene = resources.scene})
        , depth_(gpu, resources.extent, kDepthFormat,
                 vk::ImageUsageFlagBits::eDepthStencilAttachment) {}

    void record(PassContext& context) override {
        {
            auto scope = context.subScope("raster");
            vk::CommandBuffer cmd = context.cmd;
            beginRaster(cmd, context.target("gbuffer.visibility"),
                        vk::ClearColorValue(std::array<std::uint32_t, 4>{0, 0, 0, 0}), &depth_);
            bindSceneRaster(cmd, raster_, context.resources);
            cmd.draw(3 * context.resources.scene->triangleCount(), 1, 0, 0);
            cmd.endRendering();
        }
        auto scope = context.subScope("resolve");
        resolve_.dispatch(context, context.resources.extent);
    }

private:
    gpu::GraphicsPipeline raster_;
    ComputeStage resolve_;
    gpu::Texture depth_;
};

} // namespace

PassRegistration registration() {
    using U = vk::ImageUsageFlagBits;
    const auto attribute = [](const char* name, bool history, const char* description) {
        return TargetDeclaration{name,    kAttributeFormat, TargetScale::Full,
                                 history, U::eStorage,      description};
    };
    return {"gbuffer",
            "raster G-buffer: visibility, normals, depth, motion vectors",
            frames::kHybrid,
            false,
            {.creates = {{"gbuffer.visibility", kVisibilityFormat, TargetScale::Full, false,
                          U::eColorAttachment | U::eStorage,
                          "triangle + 1 and barycentrics under each pixel (0: sky)"},
                         attribute("gbuffer.normal_depth", true,
                                   "shading normal (xyz) and view depth (w)"),
                         attribute("gbuffer.geometry", false,
                                   "geometric normal (xyz), 1 on a surface (w)"),
                         attribute("gbuffer.motion", false,
                                   "offset to the previous frame, pixels (xy); its depth (z)")},
             .reads = {}},
            &constructPass<GBufferPass>};
}

} // namespace glint::gbuffer
