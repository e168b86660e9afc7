#pragma once
// Sky: a compute pass that fills the HDR target with the gradient sky seen by the camera
// (shading/sky.glsl), the background every later pass draws over.

#include "pipeline/pass.hpp"

namespace glint::sky {

// The pass's entry in pipeline/pass_registry.cpp.
PassRegistration registration();

} // namespace glint::sky
