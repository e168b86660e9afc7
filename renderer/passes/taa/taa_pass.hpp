#pragma once
// TAA: temporal anti-aliasing over the Halton-jittered raster (pipeline/frame_loop.cpp jitters
// when `taa` is on): reprojection by motion vectors, YCoCg variance clipping, disocclusion
// rejection. Replaces the HDR colour with the anti-aliased result, which the frame keeps as
// history (`taa.resolved.previous`).

#include "pipeline/pass.hpp"

namespace glint::taa {

// The pass's entry in pipeline/pass_registry.cpp.
PassRegistration registration();

} // namespace glint::taa
