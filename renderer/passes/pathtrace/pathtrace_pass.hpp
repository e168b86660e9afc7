#pragma once
// Path trace: the progressive GPU path tracer (`--mode pathtrace`), the talk's "1 sample per
// pixel" and "seconds of accumulation" baselines. It accumulates `pathtrace.spp_per_frame`
// samples per pixel each frame and adds variance and sample-count channels to the output, so
// `glint compare` can run the Welch test against the reference.

#include "pipeline/pass.hpp"

namespace glint::pathtrace {

// The pass's entry in pipeline/pass_registry.cpp.
PassRegistration registration();

} // namespace glint::pathtrace
