// The pass layer's contract (pipeline/pass_io.hpp, frame_targets.hpp): declared reads are checked
// when a frame is built, optional reads bind their fallbacks, the frame owns history and scaled
// targets, and debug.view writes any declared target. Exercised with passes registered here.
#include "core/error.hpp"
#include "gpu_test_fixture.hpp"
#include "pipeline/frame_loop.hpp"
#include "scene/loader.hpp"
#include "test_pass/copy_pass.hpp"

using namespace glint;
using glint::test_passes::withPass;

namespace {

std::string constructionError(gpu::Context& gpu, const std::vector<PassRegistration>& registry,
                              const scene::Scene& scene) {
    const Settings settings = defaultSettings(registry);
    try {
        FrameLoop loop(gpu, {32, 18}, settings, RenderMode::Hybrid, &scene, registry);
    } catch (const InputError& error) {
        return error.what();
    }
    return "";
}

image::Image read(FrameLoop& loop, const std::string& name) {
    auto image = loop.readTarget(name);
    if (!image)
        throw std::runtime_error("no target " + name);
    return std::move(*image);
}

} // namespace

TEST_F(GpuTest, ARequiredReadWithoutAnEarlierWriterFailsAtConstructionWithTheNames) {
    const scene::Scene scene = scene::loadScene("cornell");
    const std::string orphan = constructionError(
        gpu(), withPass(passRegistry(), test_passes::orphanReaderPass(), "gbuffer"), scene);
    EXPECT_NE(orphan.find("'orphan_reader'"), std::string::npos) << orphan;
    EXPECT_NE(orphan.find("'nobody.writes'"), std::string::npos) << orphan;

    // Before the G-buffer, its targets are not written yet.
    const std::string early = constructionError(
        gpu(), withPass(passRegistry(), test_passes::normalCopyPass(), "test_triangle"), scene);
    EXPECT_NE(early.find("'normal_copy'"), std::string::npos) << early;
    EXPECT_NE(early.find("'gbuffer.normal_depth'"), std::string::npos) << early;
    EXPECT_NE(early.find("only later"), std::string::npos) << early;

    // After it, the same pass fits.
    EXPECT_EQ(constructionError(
                  gpu(), withPass(passRegistry(), test_passes::normalCopyPass(), "gbuffer"), scene),
              "");
}

TEST_F(GpuTest, AnOptionalReadWhoseWriterIsAbsentBindsItsFallback) {
    const scene::Scene scene = scene::loadScene("cornell");
    const auto registry = withPass(passRegistry(), test_passes::fallbackCopyPass(), "gbuffer");
    const Settings settings = defaultSettings(registry);
    FrameLoop loop(gpu(), {16, 9}, settings, RenderMode::Hybrid, &scene, registry);
    loop.run({.frames = 1});
    for (const auto& [name, value] :
         {std::pair{"fallback_copy.white", 1.0f}, std::pair{"fallback_copy.black", 0.0f}}) {
        const image::Image image = read(loop, name);
        EXPECT_EQ(image.width, 16);
        for (float v : image.pixels)
            ASSERT_EQ(v, value) << name;
    }
}

TEST_F(GpuTest, ATestPassReadsTheNormalsAndWritesFullAndHalfResolutionTargets) {
    const scene::Scene scene = scene::loadScene("cornell");
    const auto registry = withPass(passRegistry(), test_passes::normalCopyPass(), "gbuffer");
    const Settings settings = defaultSettings(registry);
    FrameLoop loop(gpu(), {33, 19}, settings, RenderMode::Hybrid, &scene, registry);
    loop.run({.frames = 2});
    const image::Image normals = read(loop, "gbuffer.normal_depth");
    const image::Image full = read(loop, "normal_copy.full");
    const image::Image half = read(loop, "normal_copy.half");
    EXPECT_EQ(full.pixels, normals.pixels);
    ASSERT_EQ(half.width, 17); // ceil(33 / 2)
    ASSERT_EQ(half.height, 10);
    EXPECT_EQ(loop.targets().extent("normal_copy.half"), vk::Extent2D(17, 10));
    for (int y = 0; y < half.height; ++y)
        for (int x = 0; x < half.width; ++x)
            for (int c = 0; c < 4; ++c)
                ASSERT_EQ(half.pixels[(y * half.width + x) * 4 + c],
                          normals.pixels[(y * normals.width + x) * 4 + c]);
    const auto passes = loop.passNames();
    EXPECT_NE(std::find(passes.begin(), passes.end(), "normal_copy"), passes.end());
}

TEST_F(GpuTest, HistoryValidityResetsOnTheFirstFrameACameraCutAndAResize) {
    scene::Scene scene = scene::loadScene("cornell");
    const auto registry = withPass(passRegistry(), test_passes::normalCopyPass(), "gbuffer");
    const Settings settings = defaultSettings(registry);
    FrameLoop loop(gpu(), {24, 16}, settings, RenderMode::Hybrid, &scene, registry);
    const auto valid = [&](const char* name) { return loop.targets().historyValid(name); };
    EXPECT_FALSE(valid("normal_copy.full"));
    EXPECT_FALSE(valid("gbuffer.normal_depth"));
    EXPECT_EQ(loop.targets().framesSinceReset(), 0u);
    loop.run({.frames = 2});
    EXPECT_TRUE(valid("normal_copy.full"));
    EXPECT_TRUE(valid("taa.resolved"));
    EXPECT_EQ(loop.targets().framesSinceReset(), 2u);

    scene::Camera moved = scene.camera;
    moved.position += glm::vec3(0.3f, 0.0f, 0.0f);
    loop.setCamera(moved);
    EXPECT_FALSE(valid("normal_copy.full"));
    EXPECT_FALSE(valid("taa.resolved"));
    EXPECT_EQ(loop.targets().framesSinceReset(), 0u);
    loop.run({.frames = 1});
    EXPECT_TRUE(valid("normal_copy.full"));

    loop.resize({20, 12});
    EXPECT_FALSE(valid("normal_copy.full"));
    EXPECT_FALSE(valid("gbuffer.normal_depth"));
    EXPECT_EQ(loop.targets().extent("normal_copy.full"), vk::Extent2D(20, 12));
    EXPECT_EQ(loop.targets().extent("normal_copy.half"), vk::Extent2D(10, 6));
    loop.run({.frames = 1});
    EXPECT_TRUE(valid("normal_copy.full"));
    const image::Image hdr = loop.readHdrImage();
    EXPECT_EQ(hdr.width, 20);
    EXPECT_EQ(read(loop, "normal_copy.full").pixels, read(loop, "gbuffer.normal_depth").pixels);

    loop.setScene(scene::loadScene("cornell"));
    EXPECT_FALSE(valid("normal_copy.full"));
}

TEST_F(GpuTest, DebugViewWritesEachDeclaredTarget) {
    const scene::Scene scene = scene::loadScene("cornell");
    Settings settings = defaultSettings();
    FrameLoop loop(gpu(), {24, 14}, settings, RenderMode::Hybrid, &scene);
    loop.run({.frames = 2});
    const image::Image final = loop.readOutputImage();
    EXPECT_EQ(final.pixels, loop.readHdrImage().pixels);
    ASSERT_GE(loop.targets().targets().size(), 10u);
    for (const TargetInfo& target : loop.targets().targets()) {
        settings.assign("debug.view=" + target.name);
        const image::Image view = loop.readOutputImage();
        const image::Image expected = read(loop, target.name);
        EXPECT_EQ(view.pixels, expected.pixels) << target.name;
        EXPECT_EQ(view.width, int(loop.targets().extent(target.name).width)) << target.name;
    }
    settings.assign("debug.view=gbuffer.normal_depth");
    EXPECT_NE(loop.readOutputImage().pixels, read(loop, "color").pixels);
}

TEST_F(GpuTest, ADebugViewOfATargetNoPassWritesIsAnInputError) {
    const scene::Scene scene = scene::loadScene("cornell");
    Settings settings = defaultSettings();
    settings.assign("debug.view=ao.visibility");
    settings.assign("ao=0");
    EXPECT_THROW(FrameLoop(gpu(), {16, 9}, settings, RenderMode::Hybrid, &scene), InputError);
}
