#pragma once
// Passes registered from the tests, each one folder's worth of code: the declared I/O, the frame's
// checks, fallbacks, history and scaled targets exercised without touching the renderer's passes.

#include "pipeline/pass.hpp"

namespace glint::test_passes {

// Reads gbuffer.normal_depth; writes it to `normal_copy.full` (a history target) and to
// `normal_copy.half`, a half-resolution target.
PassRegistration normalCopyPass();
// Reads two optional targets no pass writes; copies their fallbacks (white, black) to
// `fallback_copy.white` and `fallback_copy.black`.
PassRegistration fallbackCopyPass();
// Reads `nobody.writes`, a required target no pass creates.
PassRegistration orphanReaderPass();

// `registry` with `pass` inserted after the pass named `after`.
std::vector<PassRegistration> withPass(const std::vector<PassRegistration>& registry,
                                       PassRegistration pass, const std::string& after);

} // namespace glint::test_passes
