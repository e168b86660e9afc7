#pragma once
// The frame: creates the enabled passes in registry order, records each frame with one profiler
// scope per pass, keeps several frames in flight, and collects their timings as fences signal.

#include "image/image.hpp"
#include "pipeline/gpu_scene.hpp"
#include "pipeline/pass.hpp"
#include "pipeline/pass_counters.hpp"

#include <optional>
#include <vector>

namespace glint {

struct FrameLoopOptions {
    std::uint32_t frames = 1;
    // Recorded and timed, left out of the summary. The path tracer's accumulation restarts after
    // them, so that its image holds the timed frames' samples alone and each timed frame costs
    // what a warm device takes (the first frame on a cold one costs up to half as much again).
    std::uint32_t warmupFrames = 0;
    std::uint32_t framesInFlight = 2;
};

struct RunTimings {
    std::vector<gpu::FrameTimings> frames; // every frame, warm-up frames first
    std::vector<FrameCounts> counts;       // per frame, as `frames`
    std::uint32_t warmupFrames = 0;
    double wallMs = 0.0; // host wall-clock time of the whole run, first record to last fence
};

class FrameLoop {
public:
    // Without a scene only passes that need none can run (the hybrid mode's test frame).
    // `registry`: the passes to choose from, in frame order (tests add their own). Throws
    // InputError when the enabled passes' reads and writes do not fit (pipeline/pass_io.hpp).
    FrameLoop(gpu::Context& gpu, vk::Extent2D extent, const Settings& settings,
              RenderMode mode = RenderMode::Hybrid, const scene::Scene* scene = nullptr,
              const std::vector<PassRegistration>& registry = passRegistry());
    ~FrameLoop();

    RunTimings run(const FrameLoopOptions& options);
    // The linear HDR image (channels R, G, B, plus any the passes add) of the last frame.
    image::Image readHdrImage();
    // What --out writes: the HDR image, or the target `debug.view` names.
    image::Image readOutputImage();

    // A render target after the last frame as floats (8-bit targets in [0, 1], integer
    // targets as their values), or nothing when no pass of this frame writes it.
    std::optional<image::Image> readTarget(const std::string& name);

    // Between runs: a camera cut (history is dropped), another size (every target and pass is
    // created again), another scene (history is dropped). Each starts the history afresh.
    void setCamera(const scene::Camera& camera);
    void resize(vk::Extent2D extent);
    void setScene(const scene::Scene& scene);

    std::vector<std::string> passNames() const;
    const FrameTargets& targets() const { return resources_.targets; }

private:
    void createPasses();
    void beginFrame(vk::CommandBuffer cmd, std::uint64_t frame);
    image::Image readTexture(gpu::Texture& texture);

    gpu::Context& gpu_;
    const Settings& settings_;
    std::vector<const PassRegistration*> enabled_; // in frame order
    std::unique_ptr<GpuScene> scene_;
    scene::Camera camera_; // the scene's, or the one setCamera gave
    FrameResources resources_;
    std::vector<std::pair<std::string, std::unique_ptr<Pass>>> passes_;
    std::uint64_t nextFrame_ = 0;
    bool jitter_;      // sub-pixel raster jitter for TAA
    bool animate_;     // the camera follows its path
    bool accumulates_; // the path tracer: the image accumulates over the frames since the reset
};

} // namespace glint
