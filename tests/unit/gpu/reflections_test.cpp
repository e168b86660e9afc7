// The reflection pass: its reconstruction pattern, a closed form, every switch, determinism.
#include "../accel/test_geometry.hpp"
#include "core/error.hpp"
#include "gpu_test_fixture.hpp"
#include "hybrid_render.hpp"
#include "image/components.hpp"
#include "passes/reflections/reconstruction_pattern.glsl"
#include "pipeline/frame_loop.hpp"
#include "scene/assembly.hpp"
#include "scene/builtin_scenes.hpp"
#include "scene/loader.hpp"
#include "scene/materials.hpp"
#include "scene/shapes.hpp"
#include "shading/material.glsl"
#include "shading/material_from_scene.hpp"
#include "shading/sampling.glsl"

#include <algorithm>
#include <cstdio>
#include <glm/gtc/matrix_transform.hpp>
#include <numeric>
#include <set>

using namespace glint;

namespace {

// The reflection component of a render (the reflections.R/G/B channels of its final image).
image::Image reflectionsOf(const HybridRender& render) {
    return image::componentImage(render.hdr, "reflections", "hybrid render");
}

} // namespace

TEST(ReflectionPattern, TheFourPixelsOfAQuadTakeDisjointSampleSets) {
    using namespace shading;
    for (float noise = 0.0f; noise < 1.0f; noise += 1.0f / 64.0f)
        for (const glm::ivec2 quad : {glm::ivec2(0, 0), glm::ivec2(7, 3)}) {
            std::set<uint> sets;
            for (int i = 0; i < 4; ++i)
                sets.insert(reconstructionSet(quad * 2 + glm::ivec2(i & 1, i >> 1), noise));
            EXPECT_EQ(sets.size(), 4u) << "noise " << noise;
        }
    // The sets' offsets: 64 distinct points of the unit disk, 16 per set, none shared.
    std::set<std::pair<float, float>> points;
    for (uint set = 0; set < kReconstructionSets; ++set)
        for (uint k = 0; k < kSamplesPerSet; ++k) {
            const glm::vec2 offset = reconstructionOffset(set, k, 0.3f);
            EXPECT_LE(glm::length(offset), 1.0f);
            points.insert({offset.x, offset.y});
        }
    EXPECT_EQ(points.size(), std::size_t(kReconstructionSets * kSamplesPerSet));
    // Every set reaches across the disk, not one ring of it: its first point is one of the
    // spiral's innermost four (radius at most sqrt(3.5 / 64) = 0.234), its last of the outermost.
    for (uint set = 0; set < kReconstructionSets; ++set) {
        float nearest = 1.0f, farthest = 0.0f;
        for (uint k = 0; k < kSamplesPerSet; ++k) {
            const float r = glm::length(reconstructionOffset(set, k, 0.0f));
            nearest = std::min(nearest, r);
            farthest = std::max(farthest, r);
        }
        EXPECT_LT(nearest, 0.25f);
        EXPECT_GT(farthest, 0.9f);
    }
}

TEST(ReflectionPattern, EachPixelOfAQuadIsTracedOnceEveryFourFrames) {
    std::set<std::pair<int, int>> traced;
    for (unsigned frame = 0; frame < 4; ++frame) {
        const glm::ivec2 pixel = shading::tracedPixel(glm::ivec2(5, 9), frame, 2);
        EXPECT_EQ(pixel / 2, glm::ivec2(5, 9));
        traced.insert({pixel.x, pixel.y});
    }
    EXPECT_EQ(traced.size(), 4u);
    EXPECT_EQ(shading::tracedPixel(glm::ivec2(5, 9), 3, 1), glm::ivec2(5, 9));
}

// A glossy plane of uniform roughness under a uniform sky reflects the sky in every direction
// of its lobe: the reflection is the sky's radiance times the lobe's directional albedo,
// integrated here on the CPU from the same material code with many samples.
TEST_F(GpuTest, AGlossyPlaneUnderAUniformSkyReflectsItsAlbedoTimesTheSky) {
    const glm::vec3 sky(1.0f, 0.8f, 0.6f);
    scene::Scene s;
    s.environment.kind = scene::EnvironmentKind::Constant;
    s.environment.constant = sky;
    s.meshes = {groundGrid(2, 1000.0f)};
    scene::Material metal;
    metal.layers = {scene::MaterialLayer{}};
    metal.layers[0].kind = scene::LayerKind::Conductor;
    metal.layers[0].roughness = 0.4f;
    metal.layers[0].conductorF0 = glm::vec3(0.9f, 0.6f, 0.3f);
    s.materials = {metal};
    s.instances = {{0, glm::mat4(1.0f)}};
    // Straight down at the plane through a narrow view: every pixel sees it head on.
    s.camera.position = {0.0f, 2.0f, 0.0f};
    s.camera.target = {0.0f, 0.0f, 0.0f};
    s.camera.up = {0.0f, 0.0f, -1.0f};
    s.camera.verticalFovDegrees = 10.0f;
    const image::Image reflected = reflectionsOf(renderHybrid(gpu(), s, {32, 32}, {"taa=0"}, 16));

    const shading::Material material = shading::toShadingMaterial(metal);
    const glm::vec3 wo(0.0f, 0.0f, 1.0f);
    glm::dvec3 albedo(0.0);
    const int samples = 1 << 18;
    for (int i = 0; i < samples; ++i) {
        const glm::vec3 u(shading::halton(0, i), shading::halton(1, i), shading::halton(2, i));
        const shading::BsdfSample b = shading::sampleSpecularReflection(material, wo, u);
        if (b.valid)
            albedo += glm::dvec3(b.weight);
    }
    albedo /= samples;
    for (int c = 0; c < 3; ++c) {
        const double expected = albedo[c] * sky[c];
        std::printf("[closed form] channel %d: reflection %.5f, albedo x sky %.5f\n", c,
                    channelMean(reflected, c), expected);
        // 2%: 16 frames of 4 albedo samples and one light sample per pixel, averaged over 1024
        // pixels, leave well under 1% noise on this smooth lobe; the field of view's 5 degrees
        // of slant change the albedo by less than 0.5%. The temporal stage's clip box biases
        // the result low by about 1% (measured: 1.6%, 1.1%, 0.6% at 1, 2, 4 deviations):
        // clipping the history towards a noisy neighbourhood trims its bright tail.
        EXPECT_NEAR(channelMean(reflected, c), expected, 0.02 * expected) << "channel " << c;
    }
}

class ReflectionSwitches : public GpuTest, public ::testing::WithParamInterface<const char*> {};

// Each stage's switch and setting changes what the pass adds.
TEST_P(ReflectionSwitches, ChangeTheReflections) {
    const scene::Scene scene = scene::loadScene("shiny");
    const HybridRender base = renderHybrid(gpu(), scene, {64, 36}, {}, 6);
    const HybridRender changed = renderHybrid(gpu(), scene, {64, 36}, {GetParam()}, 6);
    EXPECT_NE(reflectionsOf(base).pixels, reflectionsOf(changed).pixels);
}

INSTANTIATE_TEST_SUITE_P(
    Stages, ReflectionSwitches,
    ::testing::Values("reflections.half_res=0", "reflections.rpp=2", "reflections.ssr=0",
                      "reflections.ssr.thickness=0.3", "reflections.ssr.max_specular=0",
                      "reflections.sample_bias=0.5", "reflections.depth=1", "reflections.spatial=0",
                      "reflections.spatial.radius=2", "reflections.spatial.samples=4",
                      "reflections.gap_fill=0", "reflections.temporal.clip_gamma=0.5",
                      "reflections.temporal=0", "reflections.bilateral=0",
                      "reflections.bilateral.threshold=0", "reflections.sharp=1"),
    [](const auto& info) { return testNameOf(info.param); });

// A smooth metal sheet on nothing, in front of a large diffuse wall, under a uniform sky: most
// of the sheet's rays meet the wall where the camera sees it, so screen space resolves them and
// only the rest are traced. The wall sees the open sky (the sheet is small and AO is off), and
// without GI the frame's colour there is that direct light, which a traced ray finds at its hit
// by a light sample and a sky-bound second ray (reflections.depth 2): what the sheet reflects
// is then the same either way, within the noise of 8 frames.
TEST_F(GpuTest, ScreenSpaceReflectionsStandInForTracedRaysAndAgreeWithThem) {
    scene::Scene s;
    s.environment.kind = scene::EnvironmentKind::Constant;
    s.environment.constant = glm::vec3(0.5f);
    s.meshes = {groundGrid(2, 3.0f), scene::makeBox({8.0f, 4.0f, 0.5f})};
    s.meshes[1].material = 1;
    scene::Material metal;
    metal.layers = {scene::MaterialLayer{}};
    metal.layers[0].kind = scene::LayerKind::Conductor;
    metal.layers[0].roughness = 0.05f;
    metal.layers[0].conductorF0 = glm::vec3(0.9f);
    scene::Material wall;
    wall.layers = {scene::MaterialLayer{}};
    wall.layers[0].albedo = glm::vec3(0.8f, 0.4f, 0.2f);
    s.materials = {metal, wall};
    s.instances = {{0, glm::mat4(1.0f)},
                   {1, glm::translate(glm::mat4(1.0f), glm::vec3(0.0f, 2.0f, -3.0f))}};
    s.camera.position = {0.0f, 1.0f, 3.0f};
    s.camera.target = {0.0f, 0.5f, -3.0f};
    s.camera.verticalFovDegrees = 50.0f;
    const std::vector<std::string> direct = {"taa=0", "gi=0", "ao=0"};
    const HybridRender marched = renderHybrid(gpu(), s, {64, 48}, direct, 8);
    std::vector<std::string> tracing = direct;
    tracing.push_back("reflections.ssr=0");
    const HybridRender traced = renderHybrid(gpu(), s, {64, 48}, tracing, 8);
    const auto rays = [](const HybridRender& r) { return r.counts.at("reflections").at("rays"); };
    std::printf("[ssr] rays traced: %llu with screen space, %llu without\n",
                static_cast<unsigned long long>(rays(marched)),
                static_cast<unsigned long long>(rays(traced)));
    EXPECT_LT(double(rays(marched)), 0.7 * double(rays(traced)));
    for (int c = 0; c < 3; ++c) {
        const double withScreenSpace = channelMean(reflectionsOf(marched), c);
        const double tracedOnly = channelMean(reflectionsOf(traced), c);
        std::printf("[ssr] channel %d: reflection %.5f with screen space, %.5f traced\n", c,
                    withScreenSpace, tracedOnly);
        // 5%: the noise of 8 frames is about 1%; the frame's colour leaves out the sheet's own
        // shadow on the wall (AO is off) where the traced light sample has it, so screen space
        // reads 1 to 3% brighter (measured).
        EXPECT_NEAR(withScreenSpace, tracedOnly, 0.05 * tracedOnly) << "channel " << c;
    }
}

TEST_F(GpuTest, SeveralReflectionRaysPerPixelNeedHalfResolution) {
    const scene::Scene scene = scene::loadScene("shiny");
    EXPECT_THROW(
        renderHybrid(gpu(), scene, {16, 16}, {"reflections.half_res=0", "reflections.rpp=2"}, 1),
        InputError);
    // At half resolution four rays fit each ray pixel, also on a frame of odd size.
    const HybridRender four = renderHybrid(gpu(), scene, {17, 15}, {"reflections.rpp=4"}, 2);
    EXPECT_GT(four.counts.at("reflections").at("rays"),
              renderHybrid(gpu(), scene, {17, 15}, {}, 2).counts.at("reflections").at("rays") * 3);
}

namespace {

// The Cornell box with a mirror for its back wall.
scene::Scene cornellWithAMirror() {
    scene::Scene scene = scene::makeCornell();
    const std::uint32_t mirror =
        scene::addMaterial(scene, scene::metalMaterial("mirror", glm::vec3(0.9f), 0.0f));
    for (scene::Mesh& mesh : scene.meshes)
        if (mesh.name == "back wall")
            mesh.material = mirror;
    return scene;
}

// Share of pixels whose reflection the cleanup changes by more than 1% of their value.
double cleanedShare(gpu::Context& gpu, const scene::Scene& scene, vk::Extent2D extent,
                    std::uint32_t frames) {
    const image::Image on = reflectionsOf(renderHybrid(gpu, scene, extent, {"taa=0"}, frames));
    const image::Image off = reflectionsOf(
        renderHybrid(gpu, scene, extent, {"taa=0", "reflections.bilateral=0"}, frames));
    std::size_t changed = 0, reflecting = 0;
    for (std::size_t i = 0; i < on.pixels.size(); i += 3) {
        const float a = on.pixels[i] + on.pixels[i + 1] + on.pixels[i + 2];
        const float b = off.pixels[i] + off.pixels[i + 1] + off.pixels[i + 2];
        if (std::max(a, b) <= 1e-3f)
            continue;
        ++reflecting;
        changed += std::abs(a - b) > 0.01f * b;
    }
    return double(changed) / double(std::max<std::size_t>(reflecting, 1));
}

} // namespace

// The cleanup judges the accumulated mean's noise, not one frame's: it blurs the first frames
// and leaves converged reflections alone. Measured: 0.36 of the reflecting pixels after 2
// frames, 0.11 after 30; judged by one frame's variance it changed 0.22 and 0.26.
TEST_F(GpuTest, TheCleanupStopsAsTheReflectionsConverge) {
    const scene::Scene scene = scene::loadScene("shiny");
    const double early = cleanedShare(gpu(), scene, {64, 36}, 2);
    const double converged = cleanedShare(gpu(), scene, {64, 36}, 30);
    std::printf("pixels the cleanup changes: %.3f after 2 frames, %.3f after 30\n", early,
                converged);
    EXPECT_GT(early, 0.1);
    EXPECT_LT(converged, 0.5 * early);
}

// A mirror's reflection is as sharp in the reference as its rays are: the cleanup's blur stops
// at the lobe's footprint, and only pixels whose quad has no ray of its own (at edges) are
// blurred. Measured: 0.09 of the mirror's pixels changed, 0.18 without the bound.
TEST_F(GpuTest, TheCleanupLeavesAMirrorSharp) {
    const double share = cleanedShare(gpu(), cornellWithAMirror(), {96, 72}, 12);
    std::printf("pixels the cleanup changes: %.3f\n", share);
    EXPECT_LT(share, 0.13);
}

// The Cornell box with a mirror for its back wall: half-resolution rays reach a pixel's own
// reflection once every four frames, and the temporal clip must not take the sharp detail
// (chiefly the ceiling light, a few pixels of radiance 17) for stale history in the frames
// none of its neighbourhood's rays meet it. Mean of the reflection component over frames
// 9 to 16 against the reference's, cleanup off: measured 0.93 with the 5x5 clip box, 0.85
// with a 3x3 box, 0.98 unclipped.
TEST_F(GpuTest, AHalfResolutionMirrorKeepsItsSharpReflections) {
    const scene::Scene scene = cornellWithAMirror();
    const vk::Extent2D extent{192, 144};
    const double expected = channelMean(
        image::componentImage(referenceRender(scene, extent, 256), "reflections", "reference"), 0);
    Settings settings = defaultSettings();
    settings.assign("taa=0");
    settings.assign("reflections.bilateral=0");
    FrameLoop loop(gpu(), extent, settings, RenderMode::Hybrid, &scene);
    loop.run({.frames = 8});
    double sum = 0.0;
    for (int frame = 0; frame < 8; ++frame) {
        loop.run({.frames = 1});
        sum += channelMean(image::componentImage(loop.readHdrImage(), "reflections", "hybrid"), 0);
    }
    std::printf("reflection mean %.4f, reference %.4f\n", sum / 8.0, expected);
    EXPECT_GT(sum / 8.0, 0.9 * expected);
    EXPECT_LT(sum / 8.0, 1.05 * expected);
}

// With reflections.sharp, a mirror's pixels trace their own rays every frame at half
// resolution and its reflection is what full-resolution rays give, steady from frame to frame;
// without, at 128x96 the ceiling light's reflection (a few pixels) shows in every other frame
// and the mean falls to 0.44 of it (measured; with sharp rays 0.95, frames within 1%).
TEST_F(GpuTest, SharpRaysKeepAHalfResolutionMirrorAsFullResolutionRaysDo) {
    const scene::Scene scene = cornellWithAMirror();
    const vk::Extent2D extent{128, 96};
    auto frameMeans = [&](const std::vector<std::string>& assignments) {
        Settings settings = defaultSettings();
        for (const std::string& assignment : assignments)
            settings.assign(assignment);
        FrameLoop loop(gpu(), extent, settings, RenderMode::Hybrid, &scene);
        loop.run({.frames = 8});
        std::vector<double> means;
        for (int frame = 0; frame < 8; ++frame) {
            loop.run({.frames = 1});
            means.push_back(channelMean(
                image::componentImage(loop.readHdrImage(), "reflections", "hybrid"), 0));
        }
        return means;
    };
    auto mean = [](const std::vector<double>& values) {
        return std::accumulate(values.begin(), values.end(), 0.0) / double(values.size());
    };
    const double full = mean(frameMeans({"taa=0", "reflections.half_res=0"}));
    const std::vector<double> sharp = frameMeans({"taa=0", "reflections.sharp=1"});
    const double shared = mean(frameMeans({"taa=0"}));
    const auto [low, high] = std::minmax_element(sharp.begin(), sharp.end());
    std::printf("reflection mean: full resolution %.4f, sharp rays %.4f (frames %.4f to %.4f), "
                "shared rays %.4f\n",
                full, mean(sharp), *low, *high, shared);
    EXPECT_GT(mean(sharp), 0.9 * full);
    EXPECT_LT(mean(sharp), 1.05 * full);
    EXPECT_LT(*high, 1.03 * *low);
    EXPECT_LT(shared, 0.7 * full) << "the case the sharp rays are for";
}

TEST_F(GpuTest, ReflectionsOffLeaveTheSpecularLobeToTheLightingPass) {
    const scene::Scene scene = scene::loadScene("shiny");
    const HybridRender on = renderHybrid(gpu(), scene, {64, 36}, {}, 4);
    const HybridRender off = renderHybrid(gpu(), scene, {64, 36}, {"reflections=0"}, 4);
    EXPECT_TRUE(on.hdr.findChannel("reflections.R"));
    EXPECT_FALSE(off.hdr.findChannel("reflections.R"));
    // Off, the lighting pass still shades the metal spheres: the image is not dark.
    EXPECT_GT(channelMean(off.hdr.withChannels({"R", "G", "B"}), 1), 0.05);
}

TEST_F(GpuTest, ReflectionRerenderIsBitIdentical) {
    const scene::Scene scene = scene::loadScene("shiny");
    const HybridRender first = renderHybrid(gpu(), scene, {64, 36}, {}, 5);
    const HybridRender second = renderHybrid(gpu(), scene, {64, 36}, {}, 5);
    EXPECT_EQ(first.hdr.pixels, second.hdr.pixels);
}
