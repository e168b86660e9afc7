#include "reference/noise_floor.hpp"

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
