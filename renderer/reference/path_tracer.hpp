#pragma once
// The Embree reference: a unidirectional path tracer with next-event estimation and multiple
// importance sampling (power heuristic) for the sun, area lights and the environment, Russian
// roulette, textures and normal maps, glass and thin translucent surfaces, on every core. Every
// sample draws from its own random sequence keyed by (pixel, sample index, seed), so the image
// is the same for any thread count and schedule.

#include "image/image.hpp"
#include "reference/render_scene.hpp"

#include <array>
#include <functional>

namespace glint::reference {

inline constexpr const char* kReferenceRendererVersion = "glint-reference-2";

struct ReferenceOptions {
    int width = 640;
    int height = 360;
    std::uint32_t spp = 64;   // samples per pixel when timeSeconds is 0
    double timeSeconds = 0.0; // > 0: render whole 1-spp passes until the time is spent
    std::uint32_t seed = 1;
    int threads = 0;             // 0: every core
    std::uint32_t maxDepth = 64; // path vertices; Russian roulette ends most paths far earlier
};

struct ReferenceStatistics {
    std::uint32_t spp = 0;
    double seconds = 0.0;
    std::uint64_t paths = 0;
    std::uint64_t rays = 0;
    // R, G, B means of the samples whose index is k mod 4, for k = 0..3: four independent
    // images with a quarter of the samples each, from which the reference measures its own
    // noise (noise_floor.hpp). The full mean is accumulated separately, so it does not change.
    std::array<image::Image, 4> quarterMeans;
};

// Channels: R, G, B (mean), var.R, var.G, var.B (unbiased sample variance of the individual
// samples), spp, then the mean of each path component (image/components.hpp) as
// <component>.R/G/B; the components sum to the mean. `onPass` (may be empty) is called after each
// pass of whole-image samples with the number of samples done so far.
image::Image renderReference(const RenderScene& scene, const ReferenceOptions& options,
                             ReferenceStatistics& statistics,
                             const std::function<void(std::uint32_t)>& onPass = {});

} // namespace glint::reference
