#pragma once
// Test hooks that let the regression gate be validated against known changes (see
// bench/harness/README.md). Both are off unless their environment variable is set.
//   GLINT_INJECT_WORK=<pass>:<microseconds>  adds a busy compute dispatch of about that many
//       microseconds inside <pass>'s timing scope, every frame. The dispatch is N workgroups
//       that each spin a fixed chain of dependent floating-point steps; N is calibrated at
//       start-up from two timed dispatches (their difference cancels the submission overhead)
//       and printed on stderr.
//   GLINT_INJECT_WORK=<pass>:<N>wg  the same with N workgroups as given: the same work in every
//       process, where a calibration under a changing load would vary it.
//   GLINT_INJECT_BIAS=<factor>  multiplies the R, G and B of the output image by <factor>
//       (e.g. 1.03: everything 3% too bright).
//   GLINT_INJECT_DEFAULTS=<key>=<value>[,<key>=<value>...]  changes setting defaults before
//       --set applies, as a build with other defaults would (e.g. ao.radius=0.8).
// A malformed value is an InputError naming the variable.

#include "gpu/context.hpp"
#include "gpu/pipelines.hpp"
#include "gpu/resources.hpp"
#include "image/image.hpp"
#include "pipeline/settings.hpp"

#include <memory>
#include <optional>
#include <string>

namespace glint {

class WorkInjection {
public:
    explicit WorkInjection(gpu::Context& gpu); // reads GLINT_INJECT_WORK; calibrates if set
    ~WorkInjection();

    // Records the busy dispatch when `pass` is the one named; nothing otherwise.
    void record(vk::CommandBuffer cmd, const std::string& pass) const;

    bool active() const { return iterations_ > 0; }
    std::uint32_t workgroups() const { return iterations_; }

private:
    struct Gpu;
    std::string pass_;
    std::uint32_t iterations_ = 0;
    std::unique_ptr<Gpu> gpu_;
};

// Applies GLINT_INJECT_BIAS to the R, G, B channels of `image`, if set.
void applyInjectedBias(image::Image& image);

// Applies GLINT_INJECT_DEFAULTS to `settings`, if set (InputError naming the variable for an
// unknown key or a bad value).
void applyInjectedDefaults(Settings& settings);

} // namespace glint
