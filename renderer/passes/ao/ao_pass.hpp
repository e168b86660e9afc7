#pragma once
// Ambient occlusion: `ao.rpp` cosine-distributed rays of length `ao.radius` against the BVH, or
// (`ao.mode=ssao`) the same directions tested against the G-buffer depth, then denoised
// (passes/denoise/). Output target "ao.visibility": .x unoccluded fraction in [0, 1].

#include "pipeline/pass.hpp"

namespace glint::ao {

// The pass's entry in pipeline/pass_registry.cpp.
PassRegistration registration();

} // namespace glint::ao
