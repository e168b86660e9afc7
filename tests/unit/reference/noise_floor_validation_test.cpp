// The noise floor against an independent measurement: what a far better image scores against
// a reference. (Label `validation`: seconds of path tracing, run in the release suite only.)
#include "image/flip.hpp"
#include "image/metrics.hpp"
#include "reference/noise_floor.hpp"
#include "reference/path_tracer.hpp"
#include "scene/loader.hpp"

#include <gtest/gtest.h>

using namespace glint;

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
