#include "harness/scoring.hpp"

#include "core/hash.hpp"
#include "image/colormap.hpp"
#include "image/compare.hpp"
#include "image/components.hpp"
#include "image/image_io.hpp"
#include "image/metrics.hpp"
#include "reference/reference_store.hpp"

#include <cmath>

namespace glint::harness {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

json finiteOrNull(double value) {
    return std::isfinite(value) ? json(value) : json();
}

// mean(test R+G+B) / mean(reference R+G+B) - 1 over the pixels finite in both: a global
// brightness bias, which noise averages out of (a few samples per pixel suffice to see 1%).
double meanBias(const image::Image& test, const image::Image& reference) {
    const auto t = image::rgbChannelIndices(test);
    const auto r = image::rgbChannelIndices(reference);
    double sumTest = 0.0, sumReference = 0.0;
    for (std::size_t p = 0; p < test.pixelCount() && p < reference.pixelCount(); ++p) {
        double a = 0.0, b = 0.0;
        for (int c = 0; c < 3; ++c) {
            a += test.pixels[p * test.channels.size() + static_cast<std::size_t>(t[c])];
            b += reference.pixels[p * reference.channels.size() + static_cast<std::size_t>(r[c])];
        }
        if (std::isfinite(a) && std::isfinite(b)) {
            sumTest += a;
            sumReference += b;
        }
    }
    return sumReference > 0.0 ? sumTest / sumReference - 1.0 : std::nan("");
}

// The reference's own noise floor beside the scores, and the scores that lie within it: an error
// that the reference's noise alone would produce says nothing about the image.
void markNoiseFloor(json& metrics, const image::Image& reference) {
    const reference::NoiseFloor floor =
        reference::readReferenceInfo(reference, "reference").noiseFloor;
    metrics["noise_floor"] = reference::toJson(floor);
    json within = json::array();
    for (const auto& [name, value] : metrics["noise_floor"].items())
        if (metrics[name].is_number() && metrics[name].get<double>() <= value.get<double>())
            within.push_back(name);
    metrics["within_noise_floor"] = within;
}

} // namespace

json valueCounts(const image::Image& image) {
    const image::ValueScan scan = image::scanValues(image);
    return {{"nan", scan.nan.pixels}, {"inf", scan.inf.pixels}, {"negative", scan.negative.pixels}};
}

json scoreAgainstReference(const image::Image& test, const image::Image& reference,
                           const fs::path& dir) {
    const image::Comparison hdr = image::compareImages(
        reference, test,
        {.range = image::DynamicRange::Hdr, .referenceName = "reference", .testName = "image"});
    json metrics = valueCounts(test);
    metrics["flip_hdr"] = finiteOrNull(hdr.flip.mean);
    metrics["relmse"] = finiteOrNull(hdr.relmse);
    metrics["psnr"] = finiteOrNull(hdr.psnr);
    metrics["ssim"] = finiteOrNull(hdr.ssim);
    metrics["welch_reject"] = hdr.welch ? json(hdr.welch->rejectFraction()) : json();
    metrics["mean_bias"] = finiteOrNull(meanBias(test, reference));
    // Each path component the image carries (a path tracer's split, the hybrid frame's effects)
    // against the reference's own: how close one effect is to its ground truth.
    for (std::string_view component : image::kPathComponents) {
        const std::string channel = image::componentChannels(component)[0];
        if (!test.findChannel(channel) || !reference.findChannel(channel))
            continue;
        const image::Comparison c = image::compareImages(
            image::componentImage(reference, component, "reference"),
            image::componentImage(test, component, "image"),
            {.range = image::DynamicRange::Hdr, .referenceName = "reference", .testName = "image"});
        metrics[std::string(component) + "_flip_hdr"] = finiteOrNull(c.flip.mean);
        metrics[std::string(component) + "_relmse"] = finiteOrNull(c.relmse);
    }

    image::writePreviewPng(reference, dir / "reference.png");
    const image::Image testLdr = image::readImage(dir / "preview.png");
    const image::Image referenceLdr = image::readImage(dir / "reference.png");
    const image::Comparison ldr = image::compareImages(
        referenceLdr, testLdr,
        {.range = image::DynamicRange::Ldr, .referenceName = "reference", .testName = "preview"});
    metrics["flip"] = finiteOrNull(ldr.flip.mean);
    markNoiseFloor(metrics, reference);
    image::writeDisplayPng(image::magmaHeatmap(ldr.flip.values, ldr.flip.width, ldr.flip.height),
                           dir / "flip.png");
    return metrics;
}

std::string imageHash(const image::Image& image) {
    ContentHasher hasher;
    hasher.add(static_cast<std::int32_t>(image.width)).add(static_cast<std::int32_t>(image.height));
    for (const std::string& channel : image.channels)
        hasher.add(std::string_view(channel));
    hasher.add(std::span<const float>(image.pixels));
    return hashHex(hasher.value());
}

} // namespace glint::harness
