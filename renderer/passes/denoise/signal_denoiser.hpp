#pragma once
// Denoises a per-pixel signal of up to three channels in [0, 1] (shadow visibility, ambient
// occlusion) traced at few rays per pixel: a temporal stage (reprojection, disocclusion test,
// running average) and an edge-aware spatial stage, each with its settings under
// `<owner>.denoise.*`. With `<owner>.denoise=0` it only fills the pixels that traced no ray this
// frame (fractional rays per pixel) from their neighbours.

#include "pipeline/compute_stage.hpp"

namespace glint {

class SignalDenoiser {
public:
    // Denoises target `raw` (.w: 1 where traced this frame) into target `output`.
    // `raysPeriod`: how many pixels share one ray (1 when every pixel traces).
    SignalDenoiser(gpu::Context& gpu, const Settings& settings, const std::string& owner,
                   std::string raw, std::string output, std::uint32_t raysPeriod);

    // Opens sub-scopes "temporal" and "spatial" (or "fill").
    void record(PassContext& context) const;

    // The registration of a pass that records a denoiser, with what the denoiser adds: the
    // targets it creates (its history `<owner>.denoise.accumulated` and a scratch image) and
    // reads (the G-buffer's normals, depth and motion), and the keys `<owner>.denoise`,
    // `.temporal_alpha`, `.spatial_passes` (default `spatialPasses`).
    // `clipGamma`: the default of `.clip_gamma`; 0 (no clip) where nine neighbouring rays often
    // agree by chance while the true mean lies between their values (AO's cosine rays,
    // transmitted radiance): there the clip biases the history towards the extremes.
    static PassRegistration addTo(PassRegistration owner, int spatialPasses = 2,
                                  double clipGamma = 0.0);

private:
    void spatial(PassContext& context, const std::string& source, const std::string& destination,
                 int step, bool fillOnly) const;

    std::string raw_, output_, accumulated_, scratch_;
    ComputeStage temporal_, spatial_;
    bool enabled_;
    float alpha_;
    float clipGamma_;
    int spatialPasses_;
    int fillStep_;
};

} // namespace glint
