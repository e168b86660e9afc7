#pragma once
// Lighting: direct lighting of the full layered material from the sun, area lights and sky
// plus emission, using the shadow and AO targets as visibility (a pass that is off counts as
// fully visible). Writes the HDR colour; `lighting.view` writes one of its inputs instead.

#include "pipeline/pass.hpp"

namespace glint {

std::unique_ptr<Pass> createLightingPass(gpu::Context& gpu, FrameResources& resources,
                                         const Settings& settings);

} // namespace glint
