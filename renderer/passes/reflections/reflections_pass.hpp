#pragma once
// Ray-traced reflections (the PICA PICA pipeline, ../shared/docs/seed-notes.md): rays of the
// specular reflection lobes traced at half resolution, spatial reconstruction at full
// resolution with a ratio estimator, environment gap fill, temporal accumulation reprojected by
// the surface and by the reflected hit, bilateral cleanup where variance is high, then added to
// the frame's colour. While it is on, the lighting pass leaves the specular reflection lobe out
// and this pass renders all of it, the sun's highlight included. Each stage is a timed
// sub-scope with its own switch. Output target "reflections.result": the reflection component,
// also written into the final image's reflections.R/G/B channels.

#include "pipeline/pass.hpp"

namespace glint::reflections {

// The pass's entry in pipeline/pass_registry.cpp.
PassRegistration registration();

} // namespace glint::reflections
