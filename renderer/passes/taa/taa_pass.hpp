#pragma once
// TAA: temporal anti-aliasing over the Halton-jittered raster (pipeline/frame_loop.cpp jitters
// when `taa` is on): reprojection by motion vectors, YCoCg variance clipping, disocclusion
// rejection. Replaces the HDR colour with the anti-aliased result and keeps it as history.

#include "pipeline/pass.hpp"

namespace glint {

std::unique_ptr<Pass> createTaaPass(gpu::Context& gpu, FrameResources& resources,
                                    const Settings& settings);

} // namespace glint
