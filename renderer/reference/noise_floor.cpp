#include "reference/noise_floor.hpp"

#include "image/flip.hpp"
#include "image/image_io.hpp"
#include "image/metrics.hpp"

#include <algorithm>
#include <cmath>

namespace glint::reference {

namespace {

image::Image average(const image::Image& a, const image::Image& b) {
    image::Image mean = a;
    for (std::size_t i = 0; i < mean.pixels.size(); ++i)
        mean.pixels[i] = 0.5f * (a.pixels[i] + b.pixels[i]);
    return mean;
}

struct Errors {
    double flip, flipHdr, relmse;
};

Errors errorsBetween(const image::Image& reference, const image::Image& test) {
    return {image::ldrFlip(image::displayPreview(reference), image::displayPreview(test)).mean,
            image::hdrFlip(reference, test).mean, image::relativeMeanSquaredError(reference, test)};
}

} // namespace

NoiseFloorFit fitNoiseFloor(double halves, double quarters) {
    NoiseFloorFit fit{.halves = halves, .quarters = quarters};
    if (!(halves > 0.0) || !(quarters > 0.0))
        return fit; // a noise-free reference (or a constant image) has no floor
    fit.exponent = std::clamp(std::log(quarters / halves) / std::log(std::sqrt(2.0)), 0.0, 2.0);
    fit.floor = halves / std::pow(2.0, fit.exponent);
    return fit;
}

NoiseFloor measureNoiseFloor(const std::array<image::Image, 4>& quarterMeans) {
    const auto& q = quarterMeans;
    // Quarters hold samples k mod 4; with a sample count that is not a multiple of 4 the first
    // quarters have one sample more, a difference the floor does not resolve.
    const Errors halves = errorsBetween(average(q[0], q[1]), average(q[2], q[3]));
    const Errors first = errorsBetween(q[0], q[1]);
    const Errors second = errorsBetween(q[2], q[3]);
    NoiseFloor floor;
    floor.flip = fitNoiseFloor(halves.flip, 0.5 * (first.flip + second.flip)).floor;
    floor.flipHdr = fitNoiseFloor(halves.flipHdr, 0.5 * (first.flipHdr + second.flipHdr)).floor;
    floor.relmse = halves.relmse / 4.0;
    return floor;
}

} // namespace glint::reference
