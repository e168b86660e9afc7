#pragma once
// One compute dispatch of a pass: its pipeline and the targets it binds, named once in binding
// order. Recording binds the frame (scene and frame constants) unless the stage runs without a
// scene, then the named targets from kFirstPassBinding (GLINT_PASS_BINDING in GLSL) after one
// batched barrier, pushes the constants and dispatches over the given extent.

#include "pipeline/pass.hpp"
#include "pipeline/pixel_list.hpp"

#include <optional>
#include <span>
#include <string>
#include <vector>

namespace glint {

// Whether a stage binds the scene and frame constants before its targets. The test frame has
// no scene: its passes bind only their targets, from binding 0.
enum class FrameBinding { Scene, None };

struct StageOptions {
    std::uint32_t pushConstantBytes = 0;
    std::vector<std::uint32_t> specialization{}; // constant_id i = specialization[i]
    FrameBinding frame = FrameBinding::Scene;
    // Images the pass owns that are not frame targets (a shadow map sized by a setting), bound
    // after the named targets.
    std::uint32_t ownImages = 0;
    // Storage buffers the pass owns (a PixelList), bound after the own images.
    std::uint32_t ownBuffers = 0;
    // The scene whose features (shading/scene_features.glsl) the stage is specialised to; null:
    // every feature.
    const GpuScene* scene = nullptr;
};

class ComputeStage {
public:
    ComputeStage(gpu::Context& gpu, std::span<const std::uint32_t> spirv,
                 std::vector<std::string> targets, StageOptions options = {});

    template <typename Constants>
    void dispatch(PassContext& context, const Constants& constants, vk::Extent2D extent,
                  std::initializer_list<gpu::Texture*> ownImages = {},
                  std::initializer_list<vk::Buffer> ownBuffers = {}) const {
        record(context, targets_, ownImages, ownBuffers, std::as_bytes(std::span(&constants, 1)),
               {extent});
    }
    void dispatch(PassContext& context, vk::Extent2D extent,
                  std::initializer_list<vk::Buffer> ownBuffers = {}) const {
        record(context, targets_, {}, ownBuffers, {}, {extent});
    }
    // The same stage over other targets (as many as declared): ping-pong iterations.
    template <typename Constants>
    void dispatchOver(PassContext& context, const std::vector<std::string>& targets,
                      const Constants& constants, vk::Extent2D extent) const {
        record(context, targets, {}, {}, std::as_bytes(std::span(&constants, 1)), {extent});
    }
    // One invocation per pixel of `list` (local size 64 x 1), by an indirect dispatch; the list
    // is bound as the stage's last own buffer.
    template <typename Constants>
    void dispatchOverList(PassContext& context, const Constants& constants,
                          const PixelList& list) const {
        record(context, targets_, {}, {list.buffer()}, std::as_bytes(std::span(&constants, 1)),
               {.indirect = list.buffer()});
    }

private:
    struct Grid {
        vk::Extent2D extent{};         // 8 x 8 workgroups over it, or
        vk::Buffer indirect = nullptr; // the workgroup counts at offset 0 of this buffer
    };
    void record(PassContext& context, const std::vector<std::string>& targets,
                std::initializer_list<gpu::Texture*> ownImages,
                std::initializer_list<vk::Buffer> ownBuffers, std::span<const std::byte> constants,
                const Grid& grid) const;

    std::vector<std::string> targets_;
    StageOptions options_;
    gpu::ComputePipeline pipeline_;
};

// Begins dynamic rendering into `color` (cleared to `clear`, or loaded when absent) and, when
// given, `depth` (cleared to 1), with the viewport and scissor over the colour target.
void beginRaster(vk::CommandBuffer cmd, gpu::Texture& color,
                 std::optional<vk::ClearColorValue> clear, gpu::Texture* depth = nullptr);

// Binds a raster pipeline that pulls the scene's triangles, with the frame bindings pushed.
void bindSceneRaster(vk::CommandBuffer cmd, const gpu::GraphicsPipeline& pipeline,
                     const FrameResources& resources);

} // namespace glint
