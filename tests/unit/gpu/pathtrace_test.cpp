// The GPU path tracer against the Embree reference: both run the shared estimator, so on any
// scene their images must agree within their own noise (Welch test, Benjamini-Hochberg), and a
// biased image must be caught by the same test.
#include "gpu_test_fixture.hpp"
#include "hybrid_render.hpp"
#include "image/components.hpp"
#include "image/welch.hpp"
#include "pipeline/frame_loop.hpp"
#include "scene/loader.hpp"

#include <cmath>

using namespace glint;

namespace {

image::Image gpuPathTrace(gpu::Context& gpu, const scene::Scene& scene, vk::Extent2D extent,
                          int frames) {
    Settings settings = defaultSettings();
    settings.assign("pathtrace.spp_per_frame=16");
    FrameLoop loop(gpu, extent, settings, RenderMode::PathTrace, &scene);
    loop.run({.frames = static_cast<std::uint32_t>(frames)});
    return loop.readHdrImage();
}

} // namespace

// Outside the anonymous namespace: the test classes derived from it have external linkage.
class PathTraceAgreement : public GpuTest, public ::testing::WithParamInterface<const char*> {};

TEST_P(PathTraceAgreement, GpuPathTracerMatchesTheReferenceByTheWelchTest) {
    const scene::Scene scene = scene::loadScene(GetParam());
    const vk::Extent2D extent(64, 36);
    const image::Image gpuImage = gpuPathTrace(gpu(), scene, extent, 8); // 128 spp
    ASSERT_TRUE(image::hasSampleStatistics(gpuImage));
    EXPECT_EQ(gpuImage.at(0, 0, *gpuImage.findChannel("spp")), 128.0f);
    const image::Image referenceImage = referenceRender(scene, extent, 512);
    // 8x8 blocks of 128 spp pixels: enough samples per block to see a 10% bias on every scene.
    const image::WelchResult same = image::welchTest(referenceImage, gpuImage, 8, 0.01);
    EXPECT_GE(same.testedBlocks, 30);
    EXPECT_EQ(same.rejectedBlocks, 0) << GetParam() << ": " << same.rejectedBlocksUncorrected
                                      << " blocks differ before correction";

    // The same test, on the same images, has the power to see a 10% bias.
    image::Image biased = gpuImage;
    const std::size_t stride = biased.channels.size();
    for (std::size_t p = 0; p < biased.pixelCount(); ++p)
        for (int c = 0; c < 3; ++c)
            biased.pixels[p * stride + c] *= 1.10f;
    EXPECT_GT(image::welchTest(referenceImage, biased, 8, 0.01).rejectFraction(), 0.5);

    // The GPU path tracer splits its estimate like the reference: the same components, adding
    // up to its image, each with the reference's mean (components carrying a tenth of the light
    // or more). The bound is 4.5 standard errors of the difference of the two images' whole
    // means (from their sample variances), a component's mean being a part of the same samples.
    // On shiny that bound is 20% of the image's mean at these sample counts (sun glints on
    // metal), too loose to mean anything: there only the sum is checked.
    const auto mean = [](const image::Image& rgb) {
        double sum = 0.0;
        for (float v : rgb.pixels)
            sum += v;
        return sum / double(rgb.pixels.size());
    };
    const auto varianceOfMean = [](const image::Image& image) {
        const image::Image variance = image.withChannels({"var.R", "var.G", "var.B", "spp"});
        double sum = 0.0;
        for (std::size_t p = 0; p < variance.pixelCount(); ++p)
            for (int c = 0; c < 3; ++c)
                sum += variance.pixels[p * 4 + c] / variance.pixels[p * 4 + 3];
        const double values = 3.0 * double(variance.pixelCount());
        return sum / (values * values);
    };
    const double bound = 4.5 * std::sqrt(varianceOfMean(gpuImage) + varianceOfMean(referenceImage));
    const double total = mean(gpuImage.withChannels({"R", "G", "B"}));
    double sum = 0.0;
    for (std::string_view component : image::kPathComponents) {
        const double gpuMean = mean(image::componentImage(gpuImage, component, "GPU image"));
        const double referenceMean =
            mean(image::componentImage(referenceImage, component, "reference"));
        sum += gpuMean;
        if (referenceMean > 0.1 * total && std::string_view(GetParam()) != "shiny") {
            EXPECT_NEAR(gpuMean, referenceMean, bound) << component;
        }
    }
    EXPECT_NEAR(sum, total, 1e-4 * total);
    if (std::string_view(GetParam()) != "shiny") {
        EXPECT_LT(bound, 0.05 * total) << "too noisy for the comparison to mean anything";
    }
}

// lamps.json: lit by punctual lights alone (spot, point, directional).
INSTANTIATE_TEST_SUITE_P(Scenes, PathTraceAgreement,
                         ::testing::Values("cornell", "glass", "shiny",
                                           GLINT_SOURCE_DIR "/scenes/lamps.json"));

// Warm-up frames warm the device only: the image holds the timed frames' samples, so that a
// timed frame's image and its (warm) time belong together.
TEST_F(GpuTest, ThePathTracersImageHoldsTheTimedFramesSamplesAlone) {
    const scene::Scene scene = scene::loadScene("cornell");
    Settings settings = defaultSettings();
    settings.assign("pathtrace.spp_per_frame=4");
    FrameLoop loop(gpu(), vk::Extent2D(16, 9), settings, RenderMode::PathTrace, &scene);
    loop.run({.frames = 2, .warmupFrames = 3});
    const image::Image image = loop.readHdrImage();
    EXPECT_EQ(image.at(0, 0, *image.findChannel("spp")), 8.0f);
    // Without warm-up frames the next run goes on accumulating.
    loop.run({.frames = 1});
    const image::Image more = loop.readHdrImage();
    EXPECT_EQ(more.at(0, 0, *more.findChannel("spp")), 12.0f);
}
