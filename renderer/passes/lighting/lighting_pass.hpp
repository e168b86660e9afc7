#pragma once
// Lighting: direct lighting of the full layered material from the sun, area lights and sky
// plus emission, using the shadow and AO targets as visibility (a pass that is off binds a white
// fallback: fully visible). Writes the frame's colour.

#include "pipeline/pass.hpp"

namespace glint::lighting {

// The pass's entry in pipeline/pass_registry.cpp.
PassRegistration registration();

} // namespace glint::lighting
