// The low-noise counts per pass (pipeline/pass_counters.hpp) against values known without the
// counters: the Embree reference's own count of the shared path tracer's rays, the rays an AO
// pass must trace on a flat floor, the invocations of an 8x8 dispatch over the frame, and
// reruns of the same frame.
#include "../accel/test_geometry.hpp"
#include "gpu_test_fixture.hpp"
#include "pipeline/frame_loop.hpp"
#include "reference/path_tracer.hpp"
#include "scene/loader.hpp"

using namespace glint;

namespace {

struct CountedRun {
    FrameCounts counts; // of the last frame
    std::optional<image::Image> normalDepth;
};

CountedRun run(gpu::Context& gpu, const scene::Scene& scene, vk::Extent2D extent, RenderMode mode,
               const std::vector<std::string>& assignments) {
    Settings settings = defaultSettings();
    for (const std::string& assignment : assignments)
        settings.assign(assignment);
    FrameLoop loop(gpu, extent, settings, mode, &scene);
    const RunTimings timings = loop.run({.frames = 2});
    return {timings.counts.back(), loop.readTarget("gbuffer.normal_depth")};
}

scene::Scene litFloor() {
    scene::Scene s;
    s.environment.kind = scene::EnvironmentKind::Constant;
    s.environment.constant = glm::vec3(1.0f);
    s.meshes = {groundGrid(4, 100.0f)};
    scene::Material m;
    m.layers = {scene::MaterialLayer{}};
    m.layers[0].kind = scene::LayerKind::Diffuse;
    s.materials = {m};
    s.instances = {{0, glm::mat4(1.0f)}};
    // Looking down at an angle, so the horizon (sky pixels: no AO rays) is in view.
    s.camera.position = {0.0f, 1.0f, 0.0f};
    s.camera.target = {0.0f, 0.6f, -1.0f};
    s.camera.verticalFovDegrees = 60.0f;
    return s;
}

} // namespace

TEST_F(GpuTest, PathTracerRaysMatchTheReferencesCount) {
    const scene::Scene scene = scene::loadScene("cornell");
    const vk::Extent2D extent(64, 36);
    const CountedRun gpuRun = run(gpu(), scene, extent, RenderMode::PathTrace,
                                  {"pathtrace.spp_per_frame=8", "pathtrace.max_depth=8"});
    const PassCounts& traced = gpuRun.counts.at("pathtrace");

    const reference::RenderScene prepared(scene);
    reference::ReferenceOptions options;
    options.width = static_cast<int>(extent.width);
    options.height = static_cast<int>(extent.height);
    options.spp = 8;
    options.maxDepth = 8;
    reference::ReferenceStatistics statistics;
    reference::renderReference(prepared, options, statistics);

    // Both run the shared estimator with independent random streams over 18432 paths. A path's
    // ray count has a standard deviation of about its mean, so each total is known to about
    // 1 / sqrt(18432) = 0.7% and their ratio to 1%: 3% is three standard deviations (measured:
    // 1.0035).
    const double gpuRays = double(traced.at("rays"));
    ASSERT_GT(statistics.rays, 0u);
    EXPECT_NEAR(gpuRays / double(statistics.rays), 1.0, 0.03)
        << "GPU " << gpuRays << " rays, reference " << statistics.rays;
    // At least the camera ray of every sample, and every ray visits the root node.
    EXPECT_GE(gpuRays, 64.0 * 36.0 * 8.0);
    EXPECT_GE(double(traced.at("bvh_nodes")), gpuRays);
    EXPECT_EQ(gpuRun.counts.at("tonemap").at("rays"), 0u);
}

TEST_F(GpuTest, AoPassTracesItsRaysPerSurfacePixelAndStatisticsCountTheDispatch) {
    const scene::Scene scene = litFloor();
    const vk::Extent2D extent(60, 36); // not a multiple of the 8x8 workgroup
    for (const int rpp : {1, 3}) {
        const CountedRun counted = run(gpu(), scene, extent, RenderMode::Hybrid,
                                       {"ao.rpp=" + std::to_string(rpp), "shadows=0", "taa=0"});
        std::uint64_t surfacePixels = 0;
        const image::Image& normalDepth = *counted.normalDepth;
        for (std::size_t p = 0; p < normalDepth.pixelCount(); ++p)
            surfacePixels += normalDepth.pixels[p * 4 + 3] > 0.0f;
        ASSERT_GT(surfacePixels, 0u);
        ASSERT_LT(surfacePixels, normalDepth.pixelCount()); // some sky
        // A flat floor's shading normal is its geometric normal: no direction is skipped.
        EXPECT_EQ(counted.counts.at("ao").at("rays"), surfacePixels * rpp) << rpp << " rpp";
        EXPECT_EQ(counted.counts.at("lighting").at("rays"), 0u);
        EXPECT_EQ(counted.counts.at("gbuffer").at("rays"), 0u);
        if (!gpu().pipelineStatistics())
            continue;
        // Tonemap: one invocation per pixel of the 8x8 groups covering the frame.
        EXPECT_EQ(counted.counts.at("tonemap").at("compute_invocations"), 64u * 40u);
        EXPECT_EQ(counted.counts.at("tonemap").at("fragment_invocations"), 0u);
        // The G-buffer rasterises every surface pixel at least once.
        EXPECT_GE(counted.counts.at("gbuffer").at("fragment_invocations"), surfacePixels);
    }
}

TEST_F(GpuTest, ReflectionsRecordNothingAfterTheFirstFrameOfASceneWithoutSpecularLobes) {
    if (!gpu().pipelineStatistics())
        GTEST_SKIP() << "no pipeline statistics on this device";
    // Every Cornell material is Lambertian: after the first frame has written the pass's zeros,
    // it would only find no specular albedo and add zeros again. Shiny reflects everywhere.
    const CountedRun cornell =
        run(gpu(), scene::loadScene("cornell"), {64, 36}, RenderMode::Hybrid, {});
    EXPECT_EQ(cornell.counts.at("reflections").at("compute_invocations"), 0u);
    const CountedRun shiny =
        run(gpu(), scene::loadScene("shiny"), {64, 36}, RenderMode::Hybrid, {});
    EXPECT_GT(shiny.counts.at("reflections").at("compute_invocations"), 0u);
}

TEST_F(GpuTest, ATraceBelowOneRayPerPixelRunsOnlyForThePixelsThatTrace) {
    if (!gpu().pipelineStatistics())
        GTEST_SKIP() << "no pipeline statistics on this device";
    // On a CPU device an invocation that returns early still costs most of the shader, so the
    // trace's dispatch holds the traced pixels alone: at 60x36 (15x9 4x4 tiles) 540 at a quarter
    // ray per pixel, 135 at a sixteenth, in 8x8 groups (fewer than 64 more each). The rest of
    // the pass (the fill of the untraced pixels, the denoiser) does not change with the rate.
    const scene::Scene scene = litFloor();
    const vk::Extent2D extent(60, 36);
    auto aoInvocations = [&](const char* rpp) {
        return double(run(gpu(), scene, extent, RenderMode::Hybrid,
                          {std::string("ao.rpp=") + rpp, "shadows=0", "taa=0"})
                          .counts.at("ao")
                          .at("compute_invocations"));
    };
    const double quarter = aoInvocations("0.25");
    const double sixteenth = aoInvocations("0.0625");
    EXPECT_NEAR(quarter - sixteenth, 540.0 - 135.0, 64.0);
}

TEST_F(GpuTest, CountsOfARerunAreIdentical) {
    const scene::Scene scene = scene::loadScene("cornell"); // an area light: shadow rays
    const std::vector<std::string> settings = {"shadows.rpp=0.5", "ao.rpp=2"};
    const CountedRun first = run(gpu(), scene, {64, 36}, RenderMode::Hybrid, settings);
    const CountedRun second = run(gpu(), scene, {64, 36}, RenderMode::Hybrid, settings);
    EXPECT_EQ(first.counts, second.counts);
    EXPECT_GT(first.counts.at("shadows").at("rays"), 0u);
    EXPECT_GT(first.counts.at("ao").at("bvh_nodes"), first.counts.at("ao").at("rays"));
}

TEST_F(GpuTest, TransmissionPassesRecordNothingAfterTheFirstFrameOfASceneWithoutTheirMaterials) {
    if (!gpu().pipelineStatistics())
        GTEST_SKIP() << "no pipeline statistics on this device";
    // Cornell has neither glass nor translucent surfaces: after the first frame has cleared
    // their results, the two passes would only denoise and add zeros.
    const CountedRun cornell =
        run(gpu(), scene::loadScene("cornell"), {64, 36}, RenderMode::Hybrid, {});
    EXPECT_EQ(cornell.counts.at("transparency").at("compute_invocations"), 0u);
    EXPECT_EQ(cornell.counts.at("translucency").at("compute_invocations"), 0u);
    // Glass has both, and both keep working on every frame.
    const CountedRun glass =
        run(gpu(), scene::loadScene("glass"), {64, 36}, RenderMode::Hybrid, {});
    EXPECT_GT(glass.counts.at("transparency").at("compute_invocations"), 0u);
    EXPECT_GT(glass.counts.at("translucency").at("compute_invocations"), 0u);
}
