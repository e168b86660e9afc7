#pragma once
// A reference's own error: how far from the converged image its noise alone puts it. A score
// against the reference cannot go below this floor however good the image, so a score within it
// (or a change of score smaller than it) says nothing.
//
// - relMSE, whose denominator is the reference's own value, is the delta method's expectation
//   for a noise-free image: the mean over pixels and channels of (s^2 / n) / (ref^2 + epsilon),
//   from the reference's variance and sample count. (Two halves would also count noise on the
//   test side, where a firefly is not divided by its own value: on picapica that made a floor
//   60 times the hybrid frame's whole error.)
// - FLIP has no closed form. It is measured between two independent halves of the samples,
//   h = FLIP(half B, half A), and between two pairs of quarters, q = mean(FLIP(q1, q0),
//   FLIP(q3, q2)) (ReferenceStatistics::quarterMeans). The difference of two independent
//   estimates has sqrt(2) times the noise of one, and halving the samples multiplies the noise by
//   sqrt(2), so h is FLIP at 2 times the full reference's noise and q at 2 sqrt(2) times. FLIP is
//   taken to grow as a power k of the noise, fitted from the two points:
//   k = log(q / h) / log(sqrt 2), floor = h / 2^k (k clamped to [0, 2]).

#include "image/image.hpp"

#include <array>

namespace glint::reference {

struct NoiseFloor {
    double flip = 0.0;    // LDR-FLIP of the previews (what the harness's `flip` scores)
    double flipHdr = 0.0; // HDR-FLIP of the linear images
    double relmse = 0.0;
};

// `reference` has R, G, B, var.R, var.G, var.B and spp (renderReference's image).
NoiseFloor measureNoiseFloor(const image::Image& reference,
                             const std::array<image::Image, 4>& quarterMeans);

// The mean of (s^2 / n) / (ref^2 + epsilon): relMSE's floor.
double relMseFloor(const image::Image& reference);

// FLIP's fit from h and q.
struct NoiseFloorFit {
    double halves = 0.0;   // h
    double quarters = 0.0; // q
    double exponent = 0.0; // k
    double floor = 0.0;
};
NoiseFloorFit fitNoiseFloor(double halves, double quarters);

} // namespace glint::reference
