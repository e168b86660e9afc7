#pragma once
// Tonemap: the sRGB display image ("tonemap.display", what --preview writes) from the linear HDR
// colour by shading/tonemap.glsl's exposure and filmic curve. Runs in every frame kind.

#include "pipeline/pass.hpp"

namespace glint::tonemap {

// The pass's entry in pipeline/pass_registry.cpp.
PassRegistration registration();

} // namespace glint::tonemap
