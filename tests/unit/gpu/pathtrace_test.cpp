// The GPU path tracer against the Embree reference: both run the shared estimator, so on any
// scene their images must agree within their own noise (Welch test, Benjamini-Hochberg), and a
// biased image must be caught by the same test.
#include "gpu_test_fixture.hpp"
#include "image/welch.hpp"
#include "pipeline/frame_loop.hpp"
#include "reference/path_tracer.hpp"
#include "scene/loader.hpp"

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

image::Image cpuReference(const scene::Scene& scene, vk::Extent2D extent, std::uint32_t spp) {
    const reference::RenderScene prepared(scene);
    reference::ReferenceOptions options;
    options.width = static_cast<int>(extent.width);
    options.height = static_cast<int>(extent.height);
    options.spp = spp;
    reference::ReferenceStatistics statistics;
    return reference::renderReference(prepared, options, statistics);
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
    const image::Image referenceImage = cpuReference(scene, extent, 512);
    // 8x8 blocks of 128 spp pixels: enough samples per block to see a 10% bias on every scene.
    const image::WelchResult same = image::welchTest(referenceImage, gpuImage, 8, 0.01);
    EXPECT_GE(same.testedBlocks, 30);
    EXPECT_EQ(same.rejectedBlocks, 0) << GetParam() << ": " << same.rejectedBlocksUncorrected
                                      << " blocks differ before correction";

    // The same test, on the same images, has the power to see a 10% bias.
    image::Image biased = gpuImage;
    for (std::size_t p = 0; p < biased.pixelCount(); ++p)
        for (int c = 0; c < 3; ++c)
            biased.pixels[p * 7 + c] *= 1.10f;
    EXPECT_GT(image::welchTest(referenceImage, biased, 8, 0.01).rejectFraction(), 0.5);
}

INSTANTIATE_TEST_SUITE_P(Scenes, PathTraceAgreement,
                         ::testing::Values("cornell", "glass", "shiny"));
