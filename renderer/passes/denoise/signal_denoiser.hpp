#pragma once
// Denoises a per-pixel signal of up to three channels in [0, 1] (shadow visibility, ambient
// occlusion) traced at few rays per pixel: a temporal stage (reprojection, disocclusion test,
// running average) and an edge-aware spatial stage, each with its settings under
// `<owner>.denoise.*`. With `<owner>.denoise=0` it only fills the pixels that traced no ray this
// frame (fractional rays per pixel) from their neighbours.

#include "pipeline/pass.hpp"

namespace glint {

class SignalDenoiser {
public:
    // `raysPeriod`: how many pixels share one ray (1 when every pixel traces).
    SignalDenoiser(gpu::Context& gpu, const FrameResources& resources, const Settings& settings,
                   const std::string& owner, std::uint32_t raysPeriod);
    ~SignalDenoiser();

    // Reads `raw` (.w: 1 where traced this frame) and writes `output`, opening sub-scopes
    // "temporal" and "spatial".
    void record(PassContext& context, gpu::Texture& raw, gpu::Texture& output);

private:
    struct Pipelines;
    void spatial(PassContext& context, gpu::Texture& source, gpu::Texture& destination, int step,
                 bool fillOnly);

    std::unique_ptr<Pipelines> pipelines_;
    bool enabled_;
    float alpha_;
    int spatialPasses_;
    int fillStep_;
    std::unique_ptr<gpu::Texture> history_, accumulated_, scratch_;
};

} // namespace glint
