#include "cli/compare_command.hpp"

#include "core/error.hpp"
#include "image/colormap.hpp"
#include "image/compare.hpp"
#include "image/components.hpp"
#include "image/image_io.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>

namespace glint::cli {
namespace {

struct CompareArguments {
    std::string reference;
    std::string test;
    bool json = false;
    std::string flipHeatmap;
    std::string relMseMap;
    std::string welchMap;
    std::string component;
    int blockSize = 16;
    double alpha = 0.05;
};

// Floating-point formats hold linear HDR radiance; everything else (PNG, JPEG, ...) is sRGB LDR.
image::DynamicRange rangeOf(const std::string& path) {
    std::string extension = std::filesystem::path(path).extension().string();
    std::transform(extension.begin(), extension.end(), extension.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    const bool hdr = extension == ".exr" || extension == ".hdr" || extension == ".pfm";
    return hdr ? image::DynamicRange::Hdr : image::DynamicRange::Ldr;
}

const char* rangeName(image::DynamicRange range) {
    return range == image::DynamicRange::Hdr ? "HDR" : "LDR";
}

std::string fixed(double value, int digits) {
    std::ostringstream text;
    text << std::fixed << std::setprecision(digits) << value;
    return text.str();
}

void printSummary(const image::Comparison& c, std::ostream& out) {
    const auto row = [&](const char* name, const std::string& value) {
        out << std::left << std::setw(10) << name << value << "\n";
    };
    row("rmse", fixed(c.rmse, 6));
    row("relmse", fixed(c.relmse, 6));
    row("psnr", std::isinf(c.psnr) ? "inf (identical)" : fixed(c.psnr, 2) + " dB");
    row("ssim", fixed(c.ssim, 5));
    row("flip",
        fixed(c.flip.mean, 5) + " (" + (c.range == image::DynamicRange::Hdr ? "hdr" : "ldr") +
            "; weighted median " + fixed(c.flipQuartiles.median, 5) + ", quartiles " +
            fixed(c.flipQuartiles.first, 5) + " .. " + fixed(c.flipQuartiles.third, 5) + ")");
    row("values", std::to_string(c.testValues.nan.pixels) + " NaN, " +
                      std::to_string(c.testValues.inf.pixels) + " infinite, " +
                      std::to_string(c.testValues.negative.pixels) + " negative pixels");
    if (c.welch)
        row("welch", std::to_string(c.welch->rejectedBlocks) + " of " +
                         std::to_string(c.welch->testedBlocks) + " blocks rejected (" +
                         fixed(100.0 * c.welch->rejectFraction(), 2) + "%) at alpha " +
                         fixed(c.welch->alpha, 3) + ", Benjamini-Hochberg; " +
                         std::to_string(c.welch->rejectedBlocksUncorrected) + " uncorrected");
}

void writeMaps(const CompareArguments& args, const image::Comparison& c) {
    const int width = c.flip.width;
    const int height = c.flip.height;
    if (!args.flipHeatmap.empty())
        image::writeDisplayPng(image::magmaHeatmap(c.flip.values, width, height), args.flipHeatmap);
    if (!args.relMseMap.empty())
        image::writeDisplayPng(image::relMseHeatmap(c.relMseMap, width, height), args.relMseMap);
    if (!args.welchMap.empty())
        image::writeDisplayPng(image::welchHeatmap(*c.welch, width, height), args.welchMap);
}

void runCompare(const CompareArguments& args) {
    if (args.blockSize < 1)
        throw InputError("--block must be at least 1, got " + std::to_string(args.blockSize));
    if (!(args.alpha > 0.0 && args.alpha < 1.0))
        throw InputError("--alpha must lie strictly between 0 and 1, got " + fixed(args.alpha, 6));
    const image::DynamicRange range = rangeOf(args.reference);
    if (rangeOf(args.test) != range)
        throw InputError(args.test + " is " + rangeName(rangeOf(args.test)) + " but " +
                         args.reference + " is " + rangeName(range) +
                         "; compare images of one kind");

    image::Image reference = image::readImage(args.reference);
    image::Image test = image::readImage(args.test);
    if (!args.component.empty()) {
        reference = image::componentImage(reference, args.component, args.reference);
        // A test image with components of its own is scored by the same one; one without (a
        // hybrid frame's debug.view of the effect) is that component already.
        if (test.findChannel(image::componentChannels(args.component)[0]))
            test = image::componentImage(test, args.component, args.test);
    }
    const image::Comparison comparison = image::compareImages(reference, test,
                                                              {.range = range,
                                                               .welchBlockSize = args.blockSize,
                                                               .welchAlpha = args.alpha,
                                                               .referenceName = args.reference,
                                                               .testName = args.test});
    if (!args.welchMap.empty() && !comparison.welch)
        throw InputError("--welch-map needs R, G, B, var.R, var.G, var.B and spp channels in " +
                         args.reference + " and " + args.test);

    if (args.json)
        std::cout << image::toJson(comparison).dump(2) << "\n";
    else
        printSummary(comparison, std::cout);
    writeMaps(args, comparison);

    if (!comparison.testValues.allFinite())
        throw CheckFailed(args.test + ": " + image::describeNonFinite(comparison.testValues));
}

} // namespace

void registerCompareCommand(CLI::App& app) {
    auto* command = app.add_subcommand(
        "compare", "Compare a test image with a reference: RMSE, relMSE, PSNR, SSIM, FLIP and, "
                   "for images with sample statistics, a per-block Welch t-test");
    auto args = std::make_shared<CompareArguments>();
    command
        ->add_option("REF", args->reference,
                     "reference image (EXR: linear HDR; PNG, JPEG: sRGB LDR)")
        ->required();
    command->add_option("TEST", args->test, "test image of the same size and kind")->required();
    command->add_flag("--json", args->json, "print the metrics as JSON");
    command->add_option("--heatmap", args->flipHeatmap, "write the FLIP error map as a magma PNG");
    command->add_option("--relmse-map", args->relMseMap,
                        "write the relMSE map as a magma PNG (log scale)");
    command->add_option("--welch-map", args->welchMap,
                        "write the Welch test's rejected blocks as a PNG");
    command->add_option("--component", args->component,
                        "score one path component of the reference (" + image::pathComponentList() +
                            ") against TEST's own, or against TEST's R, G, B when it has none");
    command->add_option("--block", args->blockSize, "Welch test block size in pixels")
        ->capture_default_str();
    command->add_option("--alpha", args->alpha, "Welch test significance level")
        ->capture_default_str();
    command->callback([args] { runCompare(*args); });
}

} // namespace glint::cli
