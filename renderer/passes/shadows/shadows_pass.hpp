#pragma once
// Shadows: soft shadows from the sun (shadow rays in the sun disc's cone, or a shadow map with
// percentage-closer filtering: `shadows.mode`) and from area lights (shadow rays to sampled
// points), at `shadows.rpp` rays per pixel and light class, then denoised
// (passes/denoise/). Output target "shadows.visibility": .x sun, .y area lights, in [0, 1].

#include "pipeline/pass.hpp"

namespace glint {

std::unique_ptr<Pass> createShadowsPass(gpu::Context& gpu, FrameResources& resources,
                                        const Settings& settings);

// Rays per pixel as (rays each traced pixel shoots, pixels that share them): 2 -> (2, 1),
// 0.25 -> (1, 4). Throws InputError naming `key` for rates that are not 1..16 integers or
// 1/2, 1/4, 1/8, 1/16.
std::pair<std::uint32_t, std::uint32_t> rayRate(const Settings& settings, const std::string& key);

} // namespace glint
