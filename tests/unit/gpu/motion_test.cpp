// Moving objects: the refitted BVH against Embree on the moved geometry, object motion vectors
// against the analytic motion of a moving box, the animated frame against the scene posed still
// at the frame's time, refit against rebuild, the pass's presence, determinism; how fast GI,
// shadows and a mirror's reflection follow a block that jumps.
#include "../accel/test_geometry.hpp"
#include "accel/bvh.hpp"
#include "accel/embree_scene.hpp"
#include "accel/gpu_tracer.hpp"
#include "accel/test_rays.hpp"
#include "gpu_test_fixture.hpp"
#include "hybrid_render.hpp"
#include "image/components.hpp"
#include "pipeline/frame_loop.hpp"
#include "scene/assembly.hpp"
#include "scene/builtin_scenes.hpp"
#include "scene/materials.hpp"
#include "scene/shapes.hpp"

#include <cmath>
#include <cstdio>

using namespace glint;

namespace {

constexpr float kBoxSpeed = 3.0f; // m/s along +x
constexpr float kFrameSeconds = 1.0f / 30.0f;

// A unit box 5 m in front of the camera sliding along +x, a box turning about +y beside it, and
// a static wall behind them; the camera at the origin looks down -z.
scene::Scene movingBoxes() {
    scene::Scene scene;
    scene.name = "moving-boxes";
    const std::uint32_t white =
        scene::addMaterial(scene, scene::diffuseMaterial("white", glm::vec3(0.7f)));
    const std::uint32_t box = scene::addMesh(scene, scene::makeBox(glm::vec3(1.0f)), white);
    const std::uint32_t wall = scene::addMesh(scene, scene::makePlane({40.0f, 40.0f}), white);
    scene::InstanceMotion slide{.outer = glm::translate(glm::mat4(1.0f), {0.0f, 0.0f, -5.0f})};
    slide.keys = {{0.0f, {}}, {10.0f, scene::Trs{.translation = {10.0f * kBoxSpeed, 0.0f, 0.0f}}}};
    scene.instances.push_back({box, slide.transformAt(0.0f), slide});
    scene::InstanceMotion turn{.outer = glm::translate(glm::mat4(1.0f), {-2.0f, 0.5f, -6.0f})};
    for (int quarter = 0; quarter <= 4; ++quarter)
        turn.keys.push_back(
            {0.25f * quarter, scene::Trs{.rotation = glm::angleAxis(quarter * glm::half_pi<float>(),
                                                                    glm::vec3(0.0f, 1.0f, 0.0f))}});
    scene.instances.push_back({box, turn.transformAt(0.0f), turn});
    scene::addInstance(scene, wall,
                       glm::rotate(glm::translate(glm::mat4(1.0f), {0.0f, 0.0f, -8.0f}),
                                   glm::half_pi<float>(), glm::vec3(1.0f, 0.0f, 0.0f)));
    scene.camera.position = glm::vec3(0.0f);
    scene.camera.target = {0.0f, 0.0f, -1.0f};
    scene.camera.verticalFovDegrees = 45.0f;
    scene::Sun sun;
    sun.direction = glm::normalize(glm::vec3(0.4f, 0.7f, 0.6f));
    scene.sun = sun;
    return scene;
}

// Only the passes these tests look at: the G-buffer and the ray-traced shadows.
const std::vector<std::string> kLean = {"taa=0",         "ao=0",           "gi=0",
                                        "reflections=0", "transparency=0", "translucency=0"};

std::vector<std::string> with(std::vector<std::string> assignments,
                              const std::vector<std::string>& more) {
    assignments.insert(assignments.end(), more.begin(), more.end());
    return assignments;
}

// Pixels whose channels differ by more than `tolerance`, as a share of all pixels.
double differingShare(const image::Image& a, const image::Image& b, float tolerance) {
    std::size_t differing = 0;
    for (std::size_t p = 0; p < a.pixelCount(); ++p)
        for (int c = 0; c < a.channelCount(); ++c)
            if (std::abs(a.pixels[p * a.channelCount() + c] - b.pixels[p * b.channelCount() + c]) >
                tolerance) {
                ++differing;
                break;
            }
    return double(differing) / double(a.pixelCount());
}

double meanAbsoluteDifference(const image::Image& a, const image::Image& b) {
    double sum = 0.0;
    for (std::size_t i = 0; i < a.pixels.size(); ++i)
        sum += std::abs(a.pixels[i] - b.pixels[i]);
    return sum / double(a.pixels.size());
}

double mean(const image::Image& image) {
    double sum = 0.0;
    for (const float value : image.pixels)
        sum += value;
    return sum / double(image.pixels.size());
}

} // namespace

TEST_F(GpuTest, ARefittedTreeAgreesWithEmbreeOnTheMovedGeometry) {
    scene::Scene scene = tracerTestScene();
    // Half the spheres move up to a few metres and turn; the rest and the ground stay.
    for (std::size_t i = 0; i < 12; i += 2) {
        scene::Instance& instance = scene.instances[i];
        instance.motion.outer = instance.transform;
        instance.motion.keys = {
            {0.0f, {}},
            {1.0f, scene::Trs{.translation = {1.5f, 0.5f * float(i % 3), -2.0f},
                              .rotation = glm::angleAxis(1.0f, glm::vec3(0, 1, 0))}}};
    }
    const accel::GpuBvh rest = accel::buildBvh(accel::flattenTriangles(scene));
    accel::GpuRayTracer tracer(gpu(), rest);
    const scene::Scene posed = scene::posedAt(scene, 1.0f);
    const accel::WorldTriangles moved = accel::flattenTriangles(posed);
    const accel::EmbreeScene embree(moved);
    std::vector<shading::Ray> rays = accel::cameraRays(posed.camera, 20000, 1);
    const auto surface = accel::surfaceRays(moved, 20000, 2);
    rays.insert(rays.end(), surface.begin(), surface.end());
    const float tolerance = 1e-4f * posed.worldBounds().extent();
    const auto agreement = [&] {
        const accel::TraceRun run = tracer.trace(rays, accel::TraceMode::Closest);
        std::size_t agree = 0;
        for (std::size_t i = 0; i < rays.size(); ++i)
            agree += accel::hitsAgree(run.hits[i], embree.intersect(rays[i]), tolerance);
        return double(agree) / double(rays.size());
    };
    std::vector<bool> moves;
    for (const scene::Instance& instance : scene.instances)
        moves.push_back(instance.moves());
    const accel::RefitPlan plan = accel::planRefit(rest, moves);
    EXPECT_GT(plan.movingReferences.size(), 0u);
    // The tree as built misses the moved spheres: the comparison can tell.
    EXPECT_LT(agreement(), 0.99);
    tracer.refit(rest, plan, moved);
    EXPECT_GE(agreement(), 0.9999);
}

TEST_F(GpuTest, ObjectMotionVectorsFollowTheBoxesAnalyticMotion) {
    const scene::Scene scene = movingBoxes();
    const vk::Extent2D extent{64, 36};
    const HybridRender render =
        renderHybrid(gpu(), scene, extent, with(kLean, {"objects.animate=1"}), 2,
                     {"gbuffer.motion", "gbuffer.visibility"});
    const image::Image& motion = render.targets.at("gbuffer.motion");
    const image::Image& visibility = render.targets.at("gbuffer.visibility");
    // A point of the front face (depth 4.5 m) moves kBoxSpeed / 30 m along x per frame: on screen
    // dx f / depth pixels, f = (H / 2) / tan(fov / 2); motion is previous minus current.
    const float focal = 0.5f * float(extent.height) / std::tan(glm::radians(22.5f));
    const float expected = -kBoxSpeed * kFrameSeconds * focal / 4.5f;
    std::size_t front = 0, still = 0;
    for (int y = 0; y < motion.height; ++y)
        for (int x = 0; x < motion.width; ++x) {
            const auto triangle = static_cast<std::uint32_t>(visibility.at(x, y, 0));
            const float dx = motion.at(x, y, 0), dy = motion.at(x, y, 1);
            if (triangle >= 1 && triangle <= 12) { // the sliding box
                if (std::abs(dx - expected) < 0.05f * std::abs(expected))
                    ++front; // its side faces are at other depths
                EXPECT_NEAR(dy, 0.0f, 1e-3f) << x << ", " << y;
            } else if (triangle == 0 || triangle > 24) { // sky or the wall
                EXPECT_NEAR(dx, 0.0f, 1e-4f) << x << ", " << y;
                EXPECT_NEAR(dy, 0.0f, 1e-4f) << x << ", " << y;
                ++still;
            }
        }
    EXPECT_GT(front, 30u) << "the front face covers about 45 pixels";
    EXPECT_GT(still, motion.pixelCount() / 2);
}

TEST_F(GpuTest, AnAnimatedFrameShowsTheSceneAsPosedAtItsTimeByRefitAndByRebuild) {
    const scene::Scene scene = movingBoxes();
    const vk::Extent2D extent{64, 36};
    const std::uint32_t frames = 6; // the last is frame 5, at 1/6 s
    const scene::Scene still = scene::posedAt(scene, 5.0f * kFrameSeconds);
    const HybridRender expected =
        renderHybrid(gpu(), still, extent, kLean, 1, {"gbuffer.normal_depth"});
    std::map<std::string, HybridRender> renders;
    for (const std::string mode : {"refit", "rebuild"}) {
        SCOPED_TRACE(mode);
        renders[mode] = renderHybrid(
            gpu(), scene, extent, with(kLean, {"objects.animate=1", "accel.update.mode=" + mode}),
            frames, {"gbuffer.normal_depth"});
        // Edge pixels may flip where a moved vertex differs by a rounding from the posed one.
        EXPECT_LT(differingShare(renders[mode].targets.at("gbuffer.normal_depth"),
                                 expected.targets.at("gbuffer.normal_depth"), 1e-3f),
                  0.01);
    }
    // Both trees give the same shadows, traced through them every frame.
    EXPECT_LT(meanAbsoluteDifference(renders["refit"].hdr, renders["rebuild"].hdr),
              1e-4 * mean(renders["refit"].hdr));
    // ...and the moving scene is not the one standing still at time 0.
    const HybridRender atRest = renderHybrid(gpu(), scene, extent, kLean, frames);
    EXPECT_GT(meanAbsoluteDifference(renders["refit"].hdr, atRest.hdr), 0.01 * mean(atRest.hdr));
}

TEST_F(GpuTest, AccelUpdateRunsOnlyWhenSomethingMoves) {
    Settings settings = defaultSettings();
    for (const std::string& assignment : kLean)
        settings.assign(assignment);
    const auto hasAccelUpdate = [&](const scene::Scene& scene) {
        FrameLoop loop(gpu(), {32, 18}, settings, RenderMode::Hybrid, &scene);
        const std::vector<std::string> names = loop.passNames();
        return std::find(names.begin(), names.end(), "accel.update") != names.end();
    };
    const scene::Scene moving = movingBoxes();
    const scene::Scene still = scene::posedAt(moving, 0.0f);
    EXPECT_FALSE(hasAccelUpdate(moving)); // objects.animate is off by default
    settings.assign("objects.animate=1");
    EXPECT_TRUE(hasAccelUpdate(moving));
    EXPECT_FALSE(hasAccelUpdate(still));
}

TEST_F(GpuTest, AnAnimatedRerenderIsBitIdentical) {
    const scene::Scene scene = movingBoxes();
    const auto assignments = with(kLean, {"objects.animate=1", "taa=1"});
    const HybridRender first = renderHybrid(gpu(), scene, {48, 27}, assignments, 4);
    const HybridRender second = renderHybrid(gpu(), scene, {48, 27}, assignments, 4);
    EXPECT_EQ(first.hdr.pixels, second.hdr.pixels);
}

namespace {

// The Cornell box whose tall block jumps at 0.5 s (after frame 15) from the red side towards
// the green side.
scene::Scene cornellWithAJumpingBlock() {
    scene::Scene scene = scene::makeCornell();
    for (scene::Instance& instance : scene.instances)
        if (scene.meshes[instance.mesh].name == "tall block")
            instance.motion.keys = {{0.5f, {}},
                                    {0.5f, scene::Trs{.translation = {-0.2f, 0.0f, 0.09f}}}};
    return scene;
}

// The component's error against the reference's, over 8x8-pixel blocks (whose means average
// away the reference's noise): sum |block mean - reference block mean| / sum reference means.
double blockError(const image::Image& test, const image::Image& reference, const char* component) {
    constexpr int block = 8;
    const image::Image a = image::componentImage(test, component, "hybrid");
    const image::Image b = image::componentImage(reference, component, "reference");
    double error = 0.0, total = 0.0;
    for (int by = 0; by + block <= a.height; by += block)
        for (int bx = 0; bx + block <= a.width; bx += block)
            for (int c = 0; c < 3; ++c) {
                double sumA = 0.0, sumB = 0.0;
                for (int y = by; y < by + block; ++y)
                    for (int x = bx; x < bx + block; ++x)
                        sumA += a.at(x, y, c), sumB += b.at(x, y, c);
                error += std::abs(sumA - sumB);
                total += sumB;
            }
    return error / total;
}

} // namespace

TEST_F(GpuTest, GiCatchesUpWithAMovedBlockWithinTenFrames) {
    // At 0.5 s (after frame 15) the Cornell box's tall block jumps from the red side to the
    // green side. Lag: frames after the jump until the GI component's block error against the
    // reference of the new pose is at most 10% (it is 7% before the jump).
    const scene::Scene scene = cornellWithAJumpingBlock();
    const vk::Extent2D extent{64, 48};
    const image::Image before = referenceRender(scene::posedAt(scene, 0.0f), extent, 512);
    const image::Image after = referenceRender(scene::posedAt(scene, 1.0f), extent, 512);
    Settings settings = defaultSettings();
    settings.assign("objects.animate=1");
    FrameLoop loop(gpu(), extent, settings, RenderMode::Hybrid, &scene);
    loop.run({.frames = 16}); // frames 0..15: the block still stands where it started
    const double settled = blockError(loop.readHdrImage(), before, "gi");
    std::printf("before the jump: %.3f\n", settled);
    EXPECT_LT(settled, 0.1);
    int lag = -1;
    for (int frame = 1; frame <= 12 && lag < 0; ++frame) {
        loop.run({.frames = 1});
        const double error = blockError(loop.readHdrImage(), after, "gi");
        std::printf("frame %d after the jump: %.3f\n", frame, error);
        if (frame == 1) {
            EXPECT_GT(error, 0.15) << "the jump must show for the lag to mean anything";
        }
        if (error <= 0.1)
            lag = frame;
    }
    std::printf("lag: %d frames\n", lag);
    EXPECT_GE(lag, 1);
    EXPECT_LE(lag, 10);
}

TEST_F(GpuTest, AMovedBlocksShadowFollowsWithinTwoFrames) {
    // At 0.5 s (after frame 15) the Cornell box's tall block jumps from the red side to the
    // green side. Lag: frames after the jump until the denoised visibility of the ceiling light
    // is within 0.02 (4x4-block error) of the pipeline's own settled visibility of the new pose;
    // the settled images differ by 0.003 from frame to frame. Without the history's clip to
    // this frame's rays the old shadow fades over about ten frames.
    const scene::Scene scene = cornellWithAJumpingBlock();
    const vk::Extent2D extent{64, 48};
    const std::string visibility = "shadows.visibility";
    auto lightError = [](const image::Image& test, const image::Image& settled) {
        constexpr int block = 4;
        constexpr int localLights = 1; // .x: sun, .y: local lights
        double error = 0.0, total = 0.0;
        for (int by = 0; by + block <= test.height; by += block)
            for (int bx = 0; bx + block <= test.width; bx += block) {
                double sumTest = 0.0, sumSettled = 0.0;
                for (int y = by; y < by + block; ++y)
                    for (int x = bx; x < bx + block; ++x) {
                        sumTest += test.at(x, y, localLights);
                        sumSettled += settled.at(x, y, localLights);
                    }
                error += std::abs(sumTest - sumSettled);
                total += sumSettled;
            }
        return error / total;
    };
    auto lagWith = [&](const std::string& clip) {
        const std::vector<std::string> lean = {"taa=0", "gi=0", "reflections=0", clip};
        const image::Image settled =
            renderHybrid(gpu(), scene::posedAt(scene, 1.0f), extent, lean, 40, {visibility})
                .targets.at(visibility);
        Settings settings = defaultSettings();
        settings.assign("objects.animate=1");
        for (const std::string& assignment : lean)
            settings.assign(assignment);
        FrameLoop loop(gpu(), extent, settings, RenderMode::Hybrid, &scene);
        loop.run({.frames = 16});
        for (int frame = 1; frame <= 12; ++frame) {
            loop.run({.frames = 1});
            const double error = lightError(*loop.readTarget(visibility), settled);
            std::printf("%s, frame %d after the jump: %.3f\n", clip.c_str(), frame, error);
            if (frame == 1 && clip.ends_with("clip_gamma=0")) {
                EXPECT_GT(error, 0.03) << "the jump must show for the lag to mean anything";
            }
            if (error <= 0.02)
                return frame;
        }
        return 13; // more than the frames watched
    };
    EXPECT_GT(lagWith("shadows.denoise.clip_gamma=0"), 4);
    const int lag = lagWith("shadows.denoise=1"); // the default clip
    EXPECT_GE(lag, 1);
    EXPECT_LE(lag, 2);
}

TEST_F(GpuTest, AMirrorRestartsTheReflectionOfAMovedBlockTheFrameItMoves) {
    // The Cornell box with a mirror floor; its tall block jumps after frame 15. Each frame every
    // quad's traced pixel compares its own ray's hit distance with that of its last ray; where
    // it jumped, another object moved into the reflection or out of it and the history
    // restarts. Error: the reflection component's 8x8-block error against the pipeline's own
    // settled image of the new pose, GI and TAA off (GI has a lag of its own, tested above).
    scene::Scene scene = cornellWithAJumpingBlock();
    const std::uint32_t mirror =
        scene::addMaterial(scene, scene::metalMaterial("mirror", glm::vec3(0.9f), 0.0f));
    for (scene::Mesh& mesh : scene.meshes)
        if (mesh.name == "floor")
            mesh.material = mirror;
    const vk::Extent2D extent{64, 48};
    struct Lag {
        double settledNoise;        // between two settled frames of the new pose
        std::vector<double> errors; // frames 1 to 4 after the jump
    };
    auto lagWith = [&](const std::string& reset) {
        const std::vector<std::string> lean = {"taa=0", "gi=0", reset};
        const scene::Scene after = scene::posedAt(scene, 1.0f);
        const image::Image settled = renderHybrid(gpu(), after, extent, lean, 40).hdr;
        Lag lag;
        lag.settledNoise =
            blockError(renderHybrid(gpu(), after, extent, lean, 41).hdr, settled, "reflections");
        Settings settings = defaultSettings();
        settings.assign("objects.animate=1");
        for (const std::string& assignment : lean)
            settings.assign(assignment);
        FrameLoop loop(gpu(), extent, settings, RenderMode::Hybrid, &scene);
        loop.run({.frames = 16});
        for (int frame = 1; frame <= 4; ++frame) {
            loop.run({.frames = 1});
            lag.errors.push_back(blockError(loop.readHdrImage(), settled, "reflections"));
            std::printf("%s, frame %d after the jump: %.3f\n", reset.c_str(), frame,
                        lag.errors.back());
        }
        return lag;
    };
    const Lag kept = lagWith("reflections.temporal.distance_reset=0");
    const Lag restarted = lagWith("reflections.temporal.distance_reset=0.25");
    // Without the restart the old reflection fades over the history's ten-odd frames (0.44 at
    // frame 4); with it, by frame 4 the error is within one memoryless frame's noise (0.24, two
    // settled frames with reflections.temporal.alpha=1).
    EXPECT_GT(kept.errors[3], 0.35) << "the jump must show for the lag to mean anything";
    EXPECT_LT(restarted.errors[3], 0.24);
    for (int frame = 2; frame <= 4; ++frame) {
        EXPECT_LT(restarted.errors[frame - 1], 0.5 * kept.errors[frame - 1]) << "frame " << frame;
    }
    // No restarts where nothing moved: settled frames stay as steady as without them.
    EXPECT_LT(restarted.settledNoise, kept.settledNoise + 0.01);
}
