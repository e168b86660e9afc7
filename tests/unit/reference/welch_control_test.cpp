// The Welch test's calibration on real renders: two independent Embree references of the same
// scene (what a CPU-against-CPU control is) must be rejected at most at the nominal rate on
// every built-in scene, through the store's file format, while a 3% bias over a tenth of the
// image is found. (Half-precision means in the store once made picapica's control reject 22% of
// its blocks at 320x180: block averages of 1024 spp are finer than half's rounding.) Label
// `validation`: seconds of path tracing, run in the release suite only.
#include "image/image_io.hpp"
#include "image/welch.hpp"
#include "reference/path_tracer.hpp"
#include "scene/loader.hpp"

#include <filesystem>
#include <gtest/gtest.h>

using namespace glint;

namespace {

constexpr int kWidth = 80, kHeight = 48, kBlock = 8;
constexpr double kAlpha = 0.05;

image::Image render(const reference::RenderScene& scene, std::uint32_t spp, std::uint32_t seed) {
    reference::ReferenceOptions options{
        .width = kWidth, .height = kHeight, .spp = spp, .seed = seed};
    reference::ReferenceStatistics statistics;
    return reference::renderReference(scene, options, statistics);
}

// Scales the mean of a block (and its variance, as a scaled estimator would).
void scaleBlock(image::Image& image, int bx, int by, float factor) {
    for (int y = by * kBlock; y < (by + 1) * kBlock; ++y)
        for (int x = bx * kBlock; x < (bx + 1) * kBlock; ++x)
            for (int c = 0; c < 3; ++c) {
                image.at(x, y, c) *= factor;
                image.at(x, y, 3 + c) *= factor * factor;
            }
}

struct Control {
    const char* scene;
    int blockX, blockY; // the biased region: 3 x 2 of the 10 x 6 blocks, a tenth of the image
};

class WelchControl : public ::testing::TestWithParam<Control> {};

TEST_P(WelchControl, IndependentReferencesPassAndABiasIsFound) {
    const Control control = GetParam();
    const scene::Scene scene = scene::loadScene(control.scene);
    const reference::RenderScene prepared(scene);
    const auto stored = std::filesystem::temp_directory_path() /
                        (std::string("glint-welch-control-") + control.scene + ".exr");
    image::writeExr(render(prepared, 1024, 1), stored);
    const image::Image reference = image::readImage(stored);
    image::Image test = render(prepared, 512, 7);

    const image::WelchResult unbiased = image::welchTest(reference, test, kBlock, kAlpha);
    ASSERT_EQ(unbiased.testedBlocks, 60);
    EXPECT_LE(unbiased.rejectFraction(), kAlpha) << unbiased.rejectedBlocks << " blocks rejected";

    for (int by = control.blockY; by < control.blockY + 2; ++by)
        for (int bx = control.blockX; bx < control.blockX + 3; ++bx)
            scaleBlock(test, bx, by, 1.03f);
    const image::WelchResult biased = image::welchTest(reference, test, kBlock, kAlpha);
    int found = 0;
    for (int by = control.blockY; by < control.blockY + 2; ++by)
        for (int bx = control.blockX; bx < control.blockX + 3; ++bx)
            found += biased.rejected[std::size_t(by) * biased.blocksX + bx];
    EXPECT_GE(found, 2) << "of the 6 blocks 3% too bright";
    EXPECT_GT(biased.rejectedBlocks, unbiased.rejectedBlocks);
}

// The middle of the image, except on shiny, where the middle is its row of mirror balls
// reflecting the sun: there a 3% bias is far below what 512 spp resolve (at 320x180 the Welch
// table of renderer/image/README.md finds a quarter of such blocks), and the wall above is used.
INSTANTIATE_TEST_SUITE_P(BuiltInScenes, WelchControl,
                         ::testing::Values(Control{"cornell", 3, 2}, Control{"picapica", 3, 2},
                                           Control{"shiny", 3, 0}, Control{"glass", 3, 2}),
                         [](const auto& info) { return std::string(info.param.scene); });

} // namespace
