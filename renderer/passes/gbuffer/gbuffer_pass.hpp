#pragma once
// G-buffer: a raster pass that writes, per pixel, the triangle and barycentrics under the
// (jittered) pixel centre, then a compute resolve into shading and geometric normals, view depth
// and motion vectors. The layered material is not copied per pixel: it is rebuilt from the
// triangle by the shared surface function (gbuffer.glsl), the "visibility buffer" approach.
// Targets: gbuffer.visibility, gbuffer.normal_depth (+ .previous: last frame's), gbuffer.geometry,
// gbuffer.motion.

#include "pipeline/pass.hpp"

namespace glint::gbuffer {

// The pass's entry in pipeline/pass_registry.cpp.
PassRegistration registration();

} // namespace glint::gbuffer
