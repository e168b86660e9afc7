#include "core/error.hpp"
#include "image/image_io.hpp"

#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <limits>
#include <random>

namespace fs = std::filesystem;
using glint::image::Image;

namespace {

fs::path scratch(const std::string& name) {
    const fs::path dir = fs::temp_directory_path() / ("glint-io-" + std::to_string(::getpid()));
    fs::create_directories(dir);
    return dir / name;
}

Image randomImage(int w, int h, std::vector<std::string> channels, unsigned seed) {
    Image image(w, h, std::move(channels));
    std::mt19937 random(seed);
    std::uniform_real_distribution<float> value(-10.0f, 1000.0f);
    for (float& v : image.pixels)
        v = value(random);
    return image;
}

float channelValue(const Image& image, int x, int y, const std::string& name) {
    return image.at(x, y, *image.findChannel(name));
}

} // namespace

TEST(ImageIo, ExrRoundTripPreservesFloatsChannelsAndMetadata) {
    Image image = randomImage(37, 19, {"R", "G", "B", "var.R", "var.G", "var.B", "spp"}, 3);
    image.at(5, 5, 0) = std::numeric_limits<float>::denorm_min();
    image.attributes["glint:sceneHash"] = std::string("0123456789abcdef");
    image.attributes["glint:spp"] = 4096;
    image.attributes["glint:exposure"] = 1.25f;
    const fs::path path = scratch("roundtrip.exr");
    glint::image::writeExr(image, path);

    const Image back = glint::image::readImage(path);
    ASSERT_EQ(back.width, 37);
    ASSERT_EQ(back.height, 19);
    ASSERT_EQ(back.channelCount(), image.channelCount());
    for (const std::string& name : image.channels)
        ASSERT_TRUE(back.findChannel(name)) << "channel " << name << " lost";
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x)
            for (const std::string& name : image.channels)
                ASSERT_EQ(channelValue(back, x, y, name), channelValue(image, x, y, name))
                    << name << " at " << x << "," << y;
    EXPECT_EQ(std::get<std::string>(back.attributes.at("glint:sceneHash")), "0123456789abcdef");
    EXPECT_EQ(std::get<int>(back.attributes.at("glint:spp")), 4096);
    EXPECT_EQ(std::get<float>(back.attributes.at("glint:exposure")), 1.25f);
}

TEST(ImageIo, PreviewPngUsesTheDocumentedCurve) {
    Image image(4, 1, {"R", "G", "B"});
    image.pixels = {0.0f, 0.0f, 0.0f, 0.2140f, 0.2140f, 0.2140f,
                    1.0f, 1.0f, 1.0f, 1000.0f, 1000.0f, 1000.0f};
    const fs::path path = scratch("preview.png");
    glint::image::writePreviewPng(image, path);
    const Image back = glint::image::readImage(path);
    EXPECT_EQ(back.at(0, 0, 0), 0.0f);
    // Hand-computed from tonemap.glsl's formula: sRGB(filmic(0.214)) = 0.45753, sRGB(filmic(1))
    // = 0.83968; 8-bit quantisation adds at most half a step.
    EXPECT_NEAR(back.at(1, 0, 1), 0.45753f, 0.5f / 255.0f + 1e-4f);
    EXPECT_NEAR(back.at(2, 0, 0), 0.83968f, 0.5f / 255.0f + 1e-4f);
    EXPECT_EQ(back.at(3, 0, 2), 1.0f) << "highlights compress to white";
}

TEST(ImageIo, UnreadableFilesAreInputErrorsNamingTheFile) {
    EXPECT_THROW(glint::image::readImage("/nonexistent/x.exr"), glint::InputError);
    const fs::path garbage = scratch("garbage.exr");
    std::ofstream(garbage) << "this is not an EXR file";
    try {
        glint::image::readImage(garbage);
        FAIL() << "expected InputError";
    } catch (const glint::InputError& e) {
        EXPECT_NE(std::string(e.what()).find(garbage.string()), std::string::npos);
    }
}

TEST(ImageIo, UnwritablePathFailsWithoutLeavingAFile) {
    const Image image(2, 2, {"R", "G", "B"}, 1.0f);
    EXPECT_THROW(glint::image::writeExr(image, "/nonexistent-dir/out.exr"), glint::InputError);
    const fs::path dir = scratch("subdir-as-target.exr");
    fs::create_directories(dir);
    EXPECT_THROW(glint::image::writeExr(image, dir), glint::InputError);
    for (const auto& entry : fs::directory_iterator(dir.parent_path()))
        EXPECT_EQ(entry.path().filename().string().find(".tmp-"), std::string::npos)
            << "temporary left behind: " << entry.path();
}
