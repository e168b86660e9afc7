// The transparency and translucency passes: the transmission component against the reference's
// own, the image against the reference with and without them, every switch.
#include "gpu_test_fixture.hpp"
#include "hybrid_render.hpp"
#include "image/compare.hpp"
#include "image/components.hpp"
#include "image/image_io.hpp"
#include "scene/loader.hpp"

#include <cstdio>

using namespace glint;

namespace {

image::Image transmissionOf(const image::Image& image) {
    return image::componentImage(image, "transmission", "test image");
}

// The mean of a channel with every value clamped to `limit`.
double clampedMean(const image::Image& rgb, int channel, float limit) {
    double sum = 0.0;
    for (std::size_t p = 0; p < rgb.pixelCount(); ++p)
        sum += std::min(rgb.pixels[p * 3 + channel], limit);
    return sum / double(rgb.pixelCount());
}

double hdrFlipMean(const image::Image& reference, const image::Image& test) {
    image::CompareOptions options;
    options.range = image::DynamicRange::Hdr;
    return image::compareImages(reference.withChannels({"R", "G", "B"}),
                                test.withChannels({"R", "G", "B"}), options)
        .flip.mean;
}

} // namespace

TEST_F(GpuTest, TransmissionOnTheGlassSceneMatchesTheReferencesComponent) {
    const scene::Scene scene = scene::loadScene("glass");
    // The committed reference (1024 samples per pixel): its components are nearly noise-free.
    const vk::Extent2D extent(320, 180);
    const image::Image reference =
        image::readImage(std::string(GLINT_SOURCE_DIR) + "/baselines/references/glass_320x180.exr");
    // GI and reflections off on both sides: they do not touch the transmission component and
    // take a third of the frame.
    const image::Image on = renderHybrid(gpu(), scene, extent, {"gi=0", "reflections=0"}, 10).hdr;
    const image::Image off =
        renderHybrid(gpu(), scene, extent,
                     {"gi=0", "reflections=0", "transparency=0", "translucency=0"}, 10)
            .hdr;
    const image::Image ours = transmissionOf(on), theirs = transmissionOf(reference);
    for (int c = 0; c < 3; ++c) {
        // Clamped at 1: the sun seen through glass and its caustics are rare, bright paths
        // that ten frames of one path per pixel do not average (unclamped, the mean is 5% to
        // 14% short; clamped, 2%).
        const double a = clampedMean(ours, c, 1.0f), b = clampedMean(theirs, c, 1.0f);
        std::printf("[glass] channel %d: transmission %.5f, reference %.5f\n", c, a, b);
        EXPECT_NEAR(a, b, 0.05 * b) << "channel " << c;
    }
    // The glass shows what is behind it, not the sky: the image is closer to the reference.
    const double flipOn = hdrFlipMean(reference, on), flipOff = hdrFlipMean(reference, off);
    std::printf("[glass] HDR-FLIP with the passes %.4f, without %.4f\n", flipOn, flipOff);
    EXPECT_LT(flipOn, 0.9 * flipOff);
}

TEST_F(GpuTest, EachTransmissionPassRendersItsOwnMaterials) {
    const scene::Scene scene = scene::loadScene("glass");
    auto transmission = [&](std::vector<std::string> settings) {
        const image::Image image = renderHybrid(gpu(), scene, {64, 36}, settings, 3).hdr;
        return image.findChannel("transmission.R") ? channelMean(transmissionOf(image), 1) : -1.0;
    };
    const double both = transmission({});
    const double glass = transmission({"translucency=0"});
    const double sheets = transmission({"transparency=0"});
    EXPECT_EQ(transmission({"transparency=0", "translucency=0"}), -1.0); // no channels
    EXPECT_GT(glass, 0.0);
    EXPECT_GT(sheets, 0.0);
    // Each pass's part of the component, summed when both run.
    EXPECT_NEAR(both, glass + sheets, 1e-6 * both);
}

class TransmissionSwitches : public GpuTest, public ::testing::WithParamInterface<const char*> {};

TEST_P(TransmissionSwitches, ChangeTheTransmission) {
    const scene::Scene scene = scene::loadScene("glass");
    const HybridRender base = renderHybrid(gpu(), scene, {64, 36}, {}, 3);
    const HybridRender changed = renderHybrid(gpu(), scene, {64, 36}, {GetParam()}, 3);
    EXPECT_NE(transmissionOf(base.hdr).pixels, transmissionOf(changed.hdr).pixels);
}

INSTANTIATE_TEST_SUITE_P(Settings, TransmissionSwitches,
                         ::testing::Values("transparency.depth=2", "transparency.denoise=0",
                                           "transparency.denoise.spatial_passes=2",
                                           "translucency.depth=1", "translucency.denoise=0"),
                         [](const auto& info) { return testNameOf(info.param); });
