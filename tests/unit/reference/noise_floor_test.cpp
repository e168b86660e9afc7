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

TEST(NoiseFloor, RelMseFloorOfGaussianNoiseIsItsClosedForm) {
    // Quarters = truth + N(0, sigma): the full mean has variance sigma^2 / 4, so its relMSE
    // against the truth is sigma^2 / 4 / (truth^2 + epsilon).
    constexpr double kTruth = 0.5, kSigma = 0.02;
    std::mt19937 random(5);
    std::normal_distribution<float> noise(0.0f, static_cast<float>(kSigma));
    std::array<image::Image, 4> quarters;
    for (image::Image& quarter : quarters) {
        quarter = image::Image(96, 96, {"R", "G", "B"});
        for (float& value : quarter.pixels)
            value = static_cast<float>(kTruth) + noise(random);
    }
    const double expected = kSigma * kSigma / 4.0 / (kTruth * kTruth + image::kRelMseEpsilon);
    const reference::NoiseFloor floor = reference::measureNoiseFloor(quarters);
    // 27648 squared differences: the estimate's relative standard deviation is about 1%.
    EXPECT_NEAR(floor.relmse, expected, 0.05 * expected);
    EXPECT_GT(floor.flipHdr, 0.0);
    EXPECT_GT(floor.flip, 0.0);
}

// The floor a reference predicts for itself is the error it has against a far better one: the
// independent check of the halves-and-quarters extrapolation.
TEST(NoiseFloor, PredictsTheErrorOfAReferenceAgainstAConvergedOne) {
    const scene::Scene scene = scene::loadScene("cornell");
    const reference::RenderScene prepared(scene);
    reference::ReferenceOptions options{.width = 64, .height = 36, .spp = 64, .seed = 1};
    reference::ReferenceStatistics statistics;
    const image::Image test = reference::renderReference(prepared, options, statistics);
    const reference::NoiseFloor predicted = reference::measureNoiseFloor(statistics.quarterMeans);
    options.spp = 2048;
    options.seed = 2;
    reference::ReferenceStatistics converged;
    const image::Image truth = reference::renderReference(prepared, options, converged);
    const reference::NoiseFloor truthFloor = reference::measureNoiseFloor(converged.quarterMeans);

    // relMSE adds: the test's own floor plus the converged reference's (1/32 of it).
    const double actual = image::relativeMeanSquaredError(truth, test);
    EXPECT_NEAR(actual / (predicted.relmse + truthFloor.relmse), 1.0, 0.25)
        << "actual " << actual << ", predicted " << predicted.relmse;
    EXPECT_LT(truthFloor.relmse, predicted.relmse / 16.0) << "32x the samples";
}
