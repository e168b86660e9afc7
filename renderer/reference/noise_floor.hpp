#pragma once
// A reference's own error: how far from the converged image its noise alone puts it. A score
// against the reference cannot go below this floor however good the image, so a score within it
// (or a change of score smaller than it) says nothing.
//
// Measured from the four quarter images of its samples (ReferenceStatistics::quarterMeans):
// the error between two independent halves, h = metric(half B, half A), and between two quarter
// pairs, q = mean(metric(q1, q0), metric(q3, q2)). The difference of two independent estimates
// has sqrt(2) times the noise of one, and halving the samples multiplies the noise by sqrt(2),
// so h is the metric at 2 times the full reference's noise and q at 2 sqrt(2) times.
// - relMSE grows with the noise's variance, for any unbiased estimator: floor = h / 4.
// - FLIP has no closed form; it is taken to grow as a power k of the noise, and k is fitted from
//   the two points: k = log(q / h) / log(sqrt 2), floor = h / 2^k (k is clamped to [0, 2]).
//   The exponent comes out per reference (about 0.6 to 0.9 on the built-in scenes).

#include "image/image.hpp"

#include <array>

namespace glint::reference {

struct NoiseFloor {
    double flip = 0.0;    // LDR-FLIP of the previews (what the harness's `flip` scores)
    double flipHdr = 0.0; // HDR-FLIP of the linear images
    double relmse = 0.0;
};

NoiseFloor measureNoiseFloor(const std::array<image::Image, 4>& quarterMeans);

// The floor-relevant pieces, for tests and for the record: h and q of one metric.
struct NoiseFloorFit {
    double halves = 0.0;   // h
    double quarters = 0.0; // q
    double exponent = 0.0; // k
    double floor = 0.0;
};
NoiseFloorFit fitNoiseFloor(double halves, double quarters);

} // namespace glint::reference
