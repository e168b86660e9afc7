#pragma once
// Shadows: soft shadows from the sun (shadow rays in the sun disc's cone, or a shadow map with
// percentage-closer filtering: `shadows.mode`) and from area lights (shadow rays to sampled
// points), at `shadows.rpp` rays per pixel and light class, then denoised
// (passes/denoise/). Output target "shadows.visibility": .x sun, .y area lights, in [0, 1].

#include "pipeline/pass.hpp"

namespace glint::shadows {

// The pass's entry in pipeline/pass_registry.cpp.
PassRegistration registration();

} // namespace glint::shadows
