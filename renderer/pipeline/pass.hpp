#pragma once
// What a pass sees while recording a frame. Passes never write timestamps: the frame loop opens
// the pass's scope; a pass may open named sub-scopes for its stages through `subScope`.

#include "gpu/pipelines.hpp"
#include "gpu/profiler.hpp"
#include "gpu/resources.hpp"
#include "image/image.hpp"
#include "pipeline/frame_targets.hpp"
#include "pipeline/settings.hpp"
#include "scene/scene.hpp"
#include "shading/camera.glsl"

#include <glm/glm.hpp>
#include <memory>
#include <string>
#include <type_traits>

namespace glint {

class GpuScene;

// A pinhole camera: unit basis vectors and the tangent of half the vertical field of view.
struct CameraView {
    glm::vec3 position{0.0f};
    glm::vec3 forward{0.0f, 0.0f, -1.0f};
    glm::vec3 right{1.0f, 0.0f, 0.0f};
    glm::vec3 up{0.0f, 1.0f, 0.0f};
    float tanHalfFov = 0.57735f;
    float aspect = 16.0f / 9.0f;
};

// Targets and inputs shared by the passes of a frame.
struct FrameResources {
    vk::Extent2D extent;
    const GpuScene* scene = nullptr; // null when rendering without a scene
    CameraView camera;               // this frame's camera
    CameraView previousCamera;       // the previous frame's, for motion vectors and reprojection
    glm::vec2 jitter{0.0f};          // sub-pixel offset of this frame's raster, pixels (TAA)
    FrameTargets targets;            // every declared target, by name
    // shading::FrameConstants of the frame being recorded (cameras, jitter, frame index).
    std::unique_ptr<gpu::Buffer> frameConstants;
    float time = 0.0f;         // animation time of this frame, s (frame index / 30)
    float previousTime = 0.0f; // the previous frame's (this frame's after a history reset)

    // Hybrid passes bind the scene at 0..12 and the frame constants at 13
    // (pipeline/frame_bindings.glsl); their own bindings follow from kFirstPassBinding, which
    // the shaders know as GLINT_PASS_BINDING.
    static constexpr std::uint32_t kFirstPassBinding = 14;
    static std::vector<vk::DescriptorType> frameBindingTypes();
    void bindFrame(gpu::DescriptorWrites& writes) const;
};

struct PassContext {
    gpu::Context& gpu;
    vk::CommandBuffer cmd;
    FrameResources& resources;
    const Settings& settings;
    gpu::GpuProfiler& profiler;

    gpu::GpuProfiler::Scope subScope(const std::string& name) { return {profiler, cmd, name}; }
    gpu::Texture& target(const std::string& name) const { return resources.targets.get(name); }
    bool historyValid(const std::string& name) const {
        return resources.targets.historyValid(name);
    }
};

class Pass {
public:
    virtual ~Pass() = default;
    virtual void record(PassContext& context) = 0;
    // Lets a pass add channels to the output image (R, G, B of the colour) after the last frame.
    virtual void addOutputChannels(gpu::Context&, image::Image&) {}
};

CameraView cameraView(const scene::Camera& camera, vk::Extent2D extent);
shading::PinholeCamera pinholeCamera(const CameraView& view);

// Which frame a render builds: the hybrid raster + ray-traced pipeline or the path tracer.
enum class RenderMode { Hybrid, PathTrace };

// The frames a pass takes part in: the hybrid mode without a scene renders a test frame.
namespace frames {
constexpr unsigned kTest = 1u, kHybrid = 2u, kPathTrace = 4u;
} // namespace frames

// A pass's registration, exported from its folder; pipeline/pass_registry.cpp lists them in frame
// order. A pass not in this frame, or an optional pass whose on/off key (its name) is 0, is not
// created, not recorded and absent from the timings.
struct PassRegistration {
    std::string name;
    std::string description;
    unsigned frames; // bits of frames::
    bool optional;   // has an on/off key named after the pass
    PassIo io;       // what it reads and writes
    // May return null when the pass has nothing to do in this frame (accel.update on a still
    // scene): it is then left out like a pass that is off.
    std::unique_ptr<Pass> (*create)(gpu::Context& gpu, const FrameResources& resources,
                                    const Settings& settings);
    std::vector<SettingDefinition> settings{}; // the pass's own keys besides its on/off key
};

// A registration's `create` for pass class P, constructed from (gpu, resources, settings),
// (gpu, resources), (gpu, settings) or (gpu), whichever it takes.
template <typename P>
std::unique_ptr<Pass> constructPass(gpu::Context& gpu, const FrameResources& resources,
                                    const Settings& settings) {
    if constexpr (std::is_constructible_v<P, gpu::Context&, const FrameResources&, const Settings&>)
        return std::make_unique<P>(gpu, resources, settings);
    else if constexpr (std::is_constructible_v<P, gpu::Context&, const FrameResources&>)
        return std::make_unique<P>(gpu, resources);
    else if constexpr (std::is_constructible_v<P, gpu::Context&, const Settings&>)
        return std::make_unique<P>(gpu, settings);
    else
        return std::make_unique<P>(gpu);
}

const std::vector<PassRegistration>& passRegistry();

// A table of every target the passes of `registry` create: name, pass, format, scale, what it
// holds (`glint render --list-targets`).
std::string describeTargets(const std::vector<PassRegistration>& registry = passRegistry());

// Every setting of the renderer: frame-level keys, then each pass's on/off key and its own keys.
Settings defaultSettings(const std::vector<PassRegistration>& registry = passRegistry());

} // namespace glint
