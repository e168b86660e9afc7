#pragma once
// Dynamic diffuse global illumination with no precomputation: a world-space grid of probes
// over the scene's detail bounds and the camera, updated every frame by rays traced from each probe, whose
// hits are lit by one light sample and by the cache itself (each update adds a bounce), kept as
// spherical-harmonic irradiance and octahedral distance moments (probe_grid.glsl). Every pixel
// then takes the irradiance of its eight surrounding probes, weighted by Chebyshev visibility so
// that light does not leak through walls, through its diffuse lobe. Stages, timed sub-scopes:
// `trace`, `update` (irradiance and distances), `apply`. Output target "gi.result": the GI
// component, also written into the final image's gi.R/G/B channels.

#include "pipeline/pass.hpp"

namespace glint::gi {

// The pass's entry in pipeline/pass_registry.cpp.
PassRegistration registration();

} // namespace glint::gi
