#pragma once
// accel.update: moves the moving instances of a scene to this frame's time (frame / 30 s) at the
// start of the hybrid frame, so every later pass rasterises, traces and shades them there. It
// transforms their triangles from their time-0 data, writes each instance's motion since the
// previous frame (the G-buffer's motion vectors include it), and then refits the BVH on the GPU
// or rebuilds it on the host (`accel.update.mode`). It exists only with `objects.animate=1` on a
// scene with motion.

#include "pipeline/pass.hpp"

namespace glint::accel_update {

// The pass's entry in pipeline/pass_registry.cpp.
PassRegistration registration();

} // namespace glint::accel_update
