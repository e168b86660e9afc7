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

struct FlipErrors {
    double ldr, hdr;
};

FlipErrors flipBetween(const image::Image& reference, const image::Image& test) {
    return {image::ldrFlip(image::displayPreview(reference), image::displayPreview(test)).mean,
            image::hdrFlip(reference, test).mean};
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

double relMseFloor(const image::Image& reference) {
    const std::array<int, 3> mean = image::rgbChannelIndices(reference);
    const std::array<const char*, 3> varianceNames = {"var.R", "var.G", "var.B"};
    std::array<int, 3> variance{};
    for (int c = 0; c < 3; ++c)
        variance[c] = *reference.findChannel(varianceNames[c]);
    const int samples = *reference.findChannel("spp");
    double sum = 0.0;
    for (int y = 0; y < reference.height; ++y)
        for (int x = 0; x < reference.width; ++x)
            for (int c = 0; c < 3; ++c) {
                const double value = reference.at(x, y, mean[c]);
                const double n = reference.at(x, y, samples);
                if (n > 0.0)
                    sum += reference.at(x, y, variance[c]) / n /
                           (value * value + image::kRelMseEpsilon);
            }
    return sum / (3.0 * double(reference.pixelCount()));
}

NoiseFloor measureNoiseFloor(const image::Image& reference,
                             const std::array<image::Image, 4>& quarterMeans) {
    const auto& q = quarterMeans;
    // Quarters hold samples k mod 4; with a sample count that is not a multiple of 4 the first
    // quarters have one sample more, a difference the floor does not resolve.
    const FlipErrors halves = flipBetween(average(q[0], q[1]), average(q[2], q[3]));
    const FlipErrors first = flipBetween(q[0], q[1]);
    const FlipErrors second = flipBetween(q[2], q[3]);
    NoiseFloor floor;
    floor.flip = fitNoiseFloor(halves.ldr, 0.5 * (first.ldr + second.ldr)).floor;
    floor.flipHdr = fitNoiseFloor(halves.hdr, 0.5 * (first.hdr + second.hdr)).floor;
    floor.relmse = relMseFloor(reference);
    return floor;
}

} // namespace glint::reference
