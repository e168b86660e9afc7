#pragma once
// Ambient occlusion: ray traced against the BVH or screen space from the G-buffer depth
// (`ao.mode`), `ao.rpp` rays per pixel of length `ao.radius`, then denoised (passes/denoise/).
// Output target "ao.visibility": .x the unoccluded fraction in [0, 1].

#include "pipeline/pass.hpp"

namespace glint {

std::unique_ptr<Pass> createAoPass(gpu::Context& gpu, FrameResources& resources,
                                   const Settings& settings);

} // namespace glint
