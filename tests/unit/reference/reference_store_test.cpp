#include "core/error.hpp"
#include "image/image_io.hpp"
#include "reference/path_tracer.hpp"
#include "reference/reference_store.hpp"

#include <filesystem>
#include <gtest/gtest.h>

using namespace glint;

TEST(ReferenceStore, StaleReferencesAreRefusedWithTheCommandToRegenerate) {
    image::Image image(2, 2, {"R", "G", "B", "var.R", "var.G", "var.B", "spp"});
    reference::ReferenceInfo info{
        "cornell", 2, 2, 16, 1, "00aa", reference::kReferenceRendererVersion, 0.0};
    reference::stampReference(image, info);
    const auto path = std::filesystem::temp_directory_path() / "glint-stale-ref.exr";
    image::writeExr(image, path);
    EXPECT_NO_THROW(reference::loadReference(path, "00aa"));
    try {
        reference::loadReference(path, "11bb");
        FAIL() << "a changed scene hash must be refused";
    } catch (const InputError& e) {
        const std::string message = e.what();
        EXPECT_NE(message.find("stale reference"), std::string::npos) << message;
        EXPECT_NE(message.find("glint reference --scene cornell --width 2 --height 2 --spp 16"),
                  std::string::npos)
            << message;
    }
    image.attributes["glint:referenceVersion"] = std::string("glint-reference-0");
    image::writeExr(image, path);
    EXPECT_THROW(reference::loadReference(path, "00aa"), InputError);
}

TEST(ReferenceStore, AReferenceWithoutItsNoiseFloorIsStale) {
    image::Image image(2, 2, {"R", "G", "B", "var.R", "var.G", "var.B", "spp"});
    reference::ReferenceInfo info{.scene = "cornell",
                                  .width = 2,
                                  .height = 2,
                                  .spp = 16,
                                  .seed = 1,
                                  .contentHash = "00aa",
                                  .rendererVersion = reference::kReferenceRendererVersion,
                                  .noiseFloor = {.flip = 0.25, .flipHdr = 0.5, .relmse = 0.125}};
    reference::stampReference(image, info);
    const auto path = std::filesystem::temp_directory_path() / "glint-floor-ref.exr";
    image::writeExr(image, path);
    const reference::ReferenceInfo read =
        reference::readReferenceInfo(reference::loadReference(path, "00aa"), path);
    EXPECT_EQ(read.noiseFloor.flip, 0.25);
    EXPECT_EQ(read.noiseFloor.flipHdr, 0.5);
    EXPECT_EQ(read.noiseFloor.relmse, 0.125);

    image.attributes.erase("glint:noiseFloor.relmse");
    image::writeExr(image, path);
    try {
        reference::loadReference(path, "00aa");
        FAIL() << "a reference that predates the noise floor must be refused";
    } catch (const InputError& e) {
        const std::string message = e.what();
        EXPECT_NE(message.find("noise floor"), std::string::npos) << message;
        EXPECT_NE(message.find("glint reference --scene cornell"), std::string::npos) << message;
    }
}
