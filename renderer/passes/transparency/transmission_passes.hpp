#pragma once
// The transmission lobe, rendered by ray tracing: `transparency` for glass (a Dielectric base:
// refraction with its roughness, Fresnel, Beer-Lambert absorption, every interface a path
// crosses) and `translucency` for translucent surfaces (a Diffuse base's translucency: thin
// sheets, and thick translucent objects by the path through them). The two passes share their
// folder and shaders: one path per pixel of their materials by the path tracer's estimator
// (the reference's transmission component), then the signal denoiser (temporal by default),
// added to the colour. While a pass is on, the lighting pass leaves its lobe out. Output
// targets "<pass>.result", also written into the final image's transmission.R/G/B channels
// (summed when both run).

#include "pipeline/pass.hpp"

namespace glint::transparency {
PassRegistration registration();
} // namespace glint::transparency

namespace glint::translucency {
PassRegistration registration();
} // namespace glint::translucency
