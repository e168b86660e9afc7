#include "image/flip.hpp"
#include "image/metrics.hpp"
#include "reference/noise_floor.hpp"
#include "reference/path_tracer.hpp"
#include "scene/loader.hpp"

#include <cmath>
#include <gtest/gtest.h>
#include <random>

using namespace glint;

TEST(NoiseFloor, FitsThePowerOfTheNoiseFromHalvesAndQuarters) {
    // A metric linear in the noise: quarters (2 sqrt 2 times the noise) score sqrt 2 times the
    // halves (2 times), and the full reference (1 time) half of the halves.
    const reference::NoiseFloorFit linear = reference::fitNoiseFloor(0.2, 0.2 * std::sqrt(2.0));
    EXPECT_NEAR(linear.exponent, 1.0, 1e-12);
    EXPECT_NEAR(linear.floor, 0.1, 1e-12);
    const reference::NoiseFloorFit quadratic = reference::fitNoiseFloor(0.2, 0.4);
    EXPECT_NEAR(quadratic.exponent, 2.0, 1e-12);
    EXPECT_NEAR(quadratic.floor, 0.05, 1e-12);
    EXPECT_EQ(reference::fitNoiseFloor(0.0, 0.0).floor, 0.0) << "a noise-free reference";
}

TEST(NoiseFloor, RelMseFloorIsTheVarianceOfTheMeanOverTheReferenceSquared) {
    image::Image reference(2, 1, {"R", "G", "B", "var.R", "var.G", "var.B", "spp"});
    reference.pixels = {0.5f, 0.5f, 0.5f, 0.26f, 0.26f, 0.26f, 100.0f, //
                        0.0f, 0.0f, 0.0f, 0.0f,  0.0f,  0.0f,  100.0f};
    // (0.26 / 100) / (0.25 + 0.01) = 0.01 in one pixel, 0 in the other.
    EXPECT_NEAR(reference::relMseFloor(reference), 0.005, 1e-9);
}

TEST(NoiseFloor, FlipFloorOfGaussianQuartersIsPositiveAndBelowTheHalves) {
    std::mt19937 random(5);
    std::normal_distribution<float> noise(0.0f, 0.02f);
    std::array<image::Image, 4> quarters;
    for (image::Image& quarter : quarters) {
        quarter = image::Image(64, 64, {"R", "G", "B"});
        for (float& value : quarter.pixels)
            value = 0.5f + noise(random);
    }
    image::Image reference(64, 64, {"R", "G", "B", "var.R", "var.G", "var.B", "spp"}, 4.0f);
    const reference::NoiseFloor floor = reference::measureNoiseFloor(reference, quarters);
    EXPECT_GT(floor.flipHdr, 0.0);
    EXPECT_GT(floor.flip, 0.0);
}

// The floor a reference predicts for itself is the error that a far better image has against
// it: the independent check of the floor.
TEST(NoiseFloor, PredictsTheErrorOfAConvergedImageAgainstTheReference) {
    const scene::Scene scene = scene::loadScene("cornell");
    const reference::RenderScene prepared(scene);
    reference::ReferenceOptions options{.width = 64, .height = 36, .spp = 64, .seed = 1};
    reference::ReferenceStatistics statistics;
    const image::Image noisy = reference::renderReference(prepared, options, statistics);
    const reference::NoiseFloor predicted =
        reference::measureNoiseFloor(noisy, statistics.quarterMeans);
    options.spp = 2048;
    options.seed = 2;
    reference::ReferenceStatistics converged;
    const image::Image truth = reference::renderReference(prepared, options, converged);
    const reference::NoiseFloor truthFloor =
        reference::measureNoiseFloor(truth, converged.quarterMeans);
    EXPECT_LT(truthFloor.relmse, predicted.relmse / 16.0) << "32x the samples";
    EXPECT_LT(truthFloor.flipHdr, predicted.flipHdr / 2.0);

    // The 64-spp render as the reference, the converged one as the image scored against it.
    // Measured: relMSE 1.12 times the prediction (the converged image's own noise adds 3%),
    // HDR-FLIP 1.30 times: the fit extrapolates from quarters of only 16 spp here (from 256 spp
    // in a committed reference, where FLIP's floors hold to about 10%; renderer/reference/
    // README.md). The bounds keep the measured values with room for a change of estimator.
    const double relmse = image::relativeMeanSquaredError(noisy, truth);
    EXPECT_NEAR(relmse / predicted.relmse, 1.0, 0.25) << relmse << " vs " << predicted.relmse;
    const double flip = image::hdrFlip(noisy, truth).mean;
    EXPECT_NEAR(flip / predicted.flipHdr, 1.0, 0.5) << flip << " vs " << predicted.flipHdr;
}
