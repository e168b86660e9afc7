#pragma once
// Sky: a compute pass that fills the HDR target with the gradient sky seen by the camera
// (shading/sky.glsl), the background every later pass draws over.

#include "pipeline/pass.hpp"

namespace glint {

PassRegistration skyPass();

} // namespace glint
