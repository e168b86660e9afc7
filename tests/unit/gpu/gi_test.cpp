// The GI pass: the probe cache's shared math, a closed form (a glowing closed box), the Cornell
// box against the reference's own GI component, the near ground of `glass`, every switch,
// determinism.
#include "gpu_test_fixture.hpp"
#include "hybrid_render.hpp"
#include "image/components.hpp"
#include "passes/gi/probe_grid.glsl"
#include "pipeline/frame_loop.hpp"
#include "scene/loader.hpp"
#include "scene/shapes.hpp"

#include <cstdio>

using namespace glint;

namespace {

image::Image giOf(const image::Image& image) {
    return image::componentImage(image, "gi", "test image");
}

// Irradiance at normal `n` from the SH projection of `radiance` over `count` rotated spherical
// Fibonacci directions, as the update and the lookup compute it.
template <typename Radiance>
float shIrradiance(Radiance radiance, glm::vec3 n, shading::uint count, const glm::mat3& rotation) {
    float e = 0.0f;
    for (shading::uint k = 0; k < shading::kShCoefficients; ++k) {
        float coefficient = 0.0f;
        for (shading::uint i = 0; i < count; ++i) {
            const glm::vec3 d = rotation * shading::sphericalFibonacci(i, count);
            coefficient += radiance(d) * shading::shBasis(k, d);
        }
        coefficient *= 4.0f * shading::kPi / float(count);
        e += shading::shCosineLobe(k) * coefficient * shading::shBasis(k, n);
    }
    return e;
}

} // namespace

TEST(GiProbeGrid, SphericalHarmonicsGiveTheIrradianceOfAUniformSky) {
    // pi L in every direction. 1%: 64 spherical Fibonacci points integrate the order-1 and
    // order-2 harmonics to nearly, not exactly, zero (measured: up to 0.3%).
    const glm::mat3 rotation = shading::randomRotation({0.3f, 0.6f, 0.1f});
    for (const glm::vec3 n :
         {glm::vec3(0, 0, 1), glm::vec3(0, -1, 0), glm::normalize(glm::vec3(1))})
        EXPECT_NEAR(shIrradiance([](glm::vec3) { return 2.0f; }, n, 64, rotation),
                    2.0f * shading::kPi, 0.01f * 2.0f * shading::kPi);
}

TEST(GiProbeGrid, SphericalHarmonicsFollowTheIrradianceOfAHemisphere) {
    // Radiance 1 from z > 0: the irradiance is pi (1 + n.z) / 2 exactly (the lit share of the
    // cosine lobe, projected). Order-2 harmonics reproduce that linear function exactly; the
    // 256 directions' quadrature of the step leaves a few percent.
    const glm::mat3 rotation = shading::randomRotation({0.7f, 0.2f, 0.9f});
    auto hemisphere = [](glm::vec3 d) { return d.z > 0.0f ? 1.0f : 0.0f; };
    for (float z = -1.0f; z <= 1.0f; z += 0.25f) {
        const glm::vec3 n(std::sqrt(1.0f - z * z), 0.0f, z);
        const float exact = shading::kPi * 0.5f * (1.0f + z);
        EXPECT_NEAR(shIrradiance(hemisphere, n, 256, rotation), exact, 0.03f * shading::kPi)
            << "n.z " << z;
    }
}

TEST(GiProbeGrid, OctahedralMapRoundTripsAndTexelsCoverTheSphere) {
    for (shading::uint i = 0; i < 1000; ++i) {
        const glm::vec3 d = shading::sphericalFibonacci(i, 1000);
        const glm::vec2 p = shading::octahedralEncode(d);
        EXPECT_LE(std::max(std::abs(p.x), std::abs(p.y)), 1.0f);
        EXPECT_LT(glm::length(shading::octahedralDecode(p) - d), 1e-5f) << i;
    }
    // Every direction is close to the centre of the texel it falls in.
    const int size = 8;
    for (shading::uint i = 0; i < 1000; ++i) {
        const glm::vec3 d = shading::sphericalFibonacci(i, 1000);
        const glm::vec2 t = (shading::octahedralEncode(d) * 0.5f + 0.5f) * float(size);
        const glm::ivec2 texel = glm::clamp(glm::ivec2(glm::floor(t)), 0, size - 1);
        EXPECT_GT(glm::dot(shading::octahedralTexelDirection(texel, size), d), 0.8f) << i;
    }
}

TEST(GiProbeGrid, RayDirectionsAreEvenAndRotationsAreRotations) {
    const shading::uint n = 64;
    glm::vec3 mean(0.0f);
    for (shading::uint i = 0; i < n; ++i) {
        const glm::vec3 d = shading::sphericalFibonacci(i, n);
        EXPECT_NEAR(glm::length(d), 1.0f, 1e-5f);
        mean += d / float(n);
    }
    EXPECT_LT(glm::length(mean), 0.02f);
    for (const glm::vec3 u : {glm::vec3(0.1f, 0.5f, 0.9f), glm::vec3(0.99f, 0.01f, 0.4f)}) {
        const glm::mat3 r = shading::randomRotation(u);
        const glm::mat3 identity = glm::transpose(r) * r;
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j)
                EXPECT_NEAR(identity[i][j], i == j ? 1.0f : 0.0f, 1e-5f);
        EXPECT_NEAR(glm::determinant(r), 1.0f, 1e-5f);
    }
}

TEST(GiProbeGrid, ChebyshevVisibilityFallsBehindTheMeanDistance) {
    EXPECT_EQ(shading::chebyshevVisibility(0.5f, 1.0f, 1.01f), 1.0f);
    float previous = 1.0f;
    for (float d = 1.05f; d < 2.0f; d += 0.1f) {
        const float v = shading::chebyshevVisibility(d, 1.0f, 1.01f);
        EXPECT_LT(v, previous);
        previous = v;
    }
    EXPECT_LT(previous, 0.02f);
    // Cells and indices are one to one.
    const shading::ProbeGrid grid{glm::vec3(0.0f), 1.0f, glm::ivec3(3, 4, 5)};
    for (int i = 0; i < 60; ++i)
        EXPECT_EQ(shading::probeIndex(grid, shading::probeCell(grid, i)), i);
}

TEST_F(GpuTest, GiInsideAGlowingBoxIsTheSumOfItsBouncesBeyondTheFirst) {
    // Every wall emits Le and reflects albedo rho (Lambertian): the radiance everywhere is
    // Le / (1 - rho). Emission and light straight from the walls, Le (1 + rho), are the direct
    // component; what the walls' diffuse lobe scatters beyond that is GI: Le rho^2 / (1 - rho).
    const float rho = 0.5f;
    const glm::vec3 le(1.0f, 0.5f, 0.25f);
    scene::Scene s;
    s.environment.kind = scene::EnvironmentKind::Constant;
    s.environment.constant = glm::vec3(0.0f);
    s.meshes = {scene::makeBox(glm::vec3(2.0f))};
    scene::Material wall;
    wall.layers = {scene::MaterialLayer{}};
    wall.layers[0].kind = scene::LayerKind::Diffuse;
    wall.layers[0].albedo = glm::vec3(rho);
    wall.emission = le;
    s.materials = {wall};
    s.instances = {{0, glm::mat4(1.0f)}};
    s.camera.position = {0.0f, 0.0f, 0.5f};
    s.camera.target = {0.0f, 0.0f, -1.0f};
    s.camera.verticalFovDegrees = 60.0f;
    const image::Image gi =
        giOf(renderHybrid(gpu(), s, {32, 32}, {"gi.probes=4", "gi.rays_per_probe=512"}, 12).hdr);
    for (int c = 0; c < 3; ++c) {
        const double expected = le[c] * rho * rho / (1.0f - rho);
        std::printf("[closed form] channel %d: gi %.5f, Le rho^2 / (1 - rho) %.5f\n", c,
                    channelMean(gi, c), expected);
        // 2%: the eight updates of the first frame leave rho^8 = 0.4% of the series out
        // (measured: -0.9%). Few probes with many rays: the radiance is the same everywhere,
        // and one light sample per ray has a heavy tail near the box's edges (1 / d^2), so at
        // 64 rays per probe the noise alone moves the mean by 3%.
        EXPECT_NEAR(channelMean(gi, c), expected, 0.02 * expected) << "channel " << c;
    }
}

TEST_F(GpuTest, GiOnTheCornellBoxMatchesTheReferencesGiComponent) {
    const scene::Scene scene = scene::loadScene("cornell");
    const vk::Extent2D extent(64, 36);
    const image::Image hybrid = giOf(renderHybrid(gpu(), scene, extent, {}, 10).hdr);
    const image::Image reference = giOf(referenceRender(scene, extent, 256));
    for (int c = 0; c < 3; ++c) {
        std::printf("[cornell] channel %d: gi %.5f, reference %.5f\n", c, channelMean(hybrid, c),
                    channelMean(reference, c));
        // The issue's bound on the diffuse-indirect mean (measured: within 1.5% at 320x180).
        EXPECT_NEAR(channelMean(hybrid, c), channelMean(reference, c),
                    0.05 * channelMean(reference, c))
            << "channel " << c;
    }
    // Colour bleeding where the reference has it: in every 8x6 block with GI, the share of red
    // in it (red / (red + green)) within 0.1 of the reference's; walls bleed their colour into
    // the white surfaces beside them.
    int blocks = 0;
    for (std::uint32_t by = 0; by < extent.height; by += 6)
        for (std::uint32_t bx = 0; bx < extent.width; bx += 8) {
            glm::dvec2 ours(0.0), theirs(0.0);
            for (std::uint32_t y = by; y < by + 6; ++y)
                for (std::uint32_t x = bx; x < bx + 8; ++x) {
                    const std::size_t p = (y * extent.width + x) * 3;
                    ours += glm::dvec2(hybrid.pixels[p], hybrid.pixels[p + 1]);
                    theirs += glm::dvec2(reference.pixels[p], reference.pixels[p + 1]);
                }
            if (theirs.x + theirs.y < 48 * 0.01)
                continue;
            ++blocks;
            EXPECT_NEAR(ours.x / (ours.x + ours.y), theirs.x / (theirs.x + theirs.y), 0.1)
                << "block at " << bx << ", " << by;
        }
    EXPECT_GE(blocks, 10);
}

TEST_F(GpuTest, GiOnTheGroundBetweenTheCameraAndTheObjectsFollowsTheReference) {
    // `glass`: a 20 m floor under objects a few metres wide, seen from 6.5 m away. The bottom
    // third of the view is floor nearer the camera than any object; a grid over the objects
    // alone left it outside, lit by the border probes beside the objects.
    const scene::Scene scene = scene::loadScene("glass");
    const vk::Extent2D extent(64, 36);
    const image::Image hybrid = giOf(renderHybrid(gpu(), scene, extent, {}, 10).hdr);
    const image::Image reference = giOf(referenceRender(scene, extent, 256));
    double ours = 0.0, theirs = 0.0;
    for (std::uint32_t y = 2 * extent.height / 3; y < extent.height; ++y)
        for (std::uint32_t x = 0; x < extent.width; ++x)
            for (int c = 0; c < 3; ++c) {
                const std::size_t p = (y * extent.width + x) * 3 + c;
                ours += hybrid.pixels[p];
                theirs += reference.pixels[p];
            }
    std::printf("[near floor] gi %.5f, reference %.5f: %.2fx\n", ours, theirs, ours / theirs);
    // Measured: 0.73x (the probe spacing leaves it somewhat dark); 2.19x with the grid
    // over the objects only. The bounds fail the old grid and leave room for the spacing.
    EXPECT_GT(ours, 0.5 * theirs);
    EXPECT_LT(ours, 1.5 * theirs);
}

TEST_F(GpuTest, GiDoesNotLeakIntoASealedRoomBesideASunlitYard) {
    // Walls 5 cm thick, probes 1.65 m apart: probes outside see the sunlit yard, and only their
    // visibility keeps that light out of the room. The reference's interior is black.
    scene::Scene scene =
        scene::loadScene(std::string(GLINT_SOURCE_DIR) + "/scenes/sealed_room.json");
    auto luminance = [](const image::Image& rgb) {
        return 0.2126 * channelMean(rgb, 0) + 0.7152 * channelMean(rgb, 1) +
               0.0722 * channelMean(rgb, 2);
    };
    const double inside = luminance(giOf(renderHybrid(gpu(), scene, {64, 36}, {}, 6).hdr));
    scene.camera.position = {4.0f, 3.0f, 6.0f};
    scene.camera.target = {0.0f, 1.0f, 0.0f};
    const double outside =
        luminance(renderHybrid(gpu(), scene, {64, 36}, {}, 6).hdr.withChannels({"R", "G", "B"}));
    std::printf("[leak] GI inside %.5f, exterior luminance %.5f: %.3f%%\n", inside, outside,
                100.0 * inside / outside);
    // The issue's bound: at most 0.5% of the exterior above the reference's 0 (measured:
    // 0.12% at 160x90).
    EXPECT_LE(inside, 0.005 * outside);
}

TEST_F(GpuTest, GiCacheOutlivesACameraCut) {
    // One update on a fresh start: a fresh cache holds one bounce, a kept one many.
    const scene::Scene scene = scene::loadScene("cornell");
    Settings settings = defaultSettings();
    settings.assign("gi.reset_updates=1");
    scene::Camera moved = scene.camera;
    moved.position += glm::vec3(0.1f, 0.05f, 0.0f);
    auto giMean = [](FrameLoop& loop) { return channelMean(giOf(loop.readHdrImage()), 0); };
    FrameLoop kept(gpu(), {64, 36}, settings, RenderMode::Hybrid, &scene);
    kept.run({.frames = 8});
    kept.setCamera(moved);
    kept.run({.frames = 1});
    scene::Scene movedScene = scene;
    movedScene.camera = moved;
    FrameLoop fresh(gpu(), {64, 36}, settings, RenderMode::Hybrid, &movedScene);
    fresh.run({.frames = 1});
    std::printf("[cut] GI after the cut %.5f, fresh %.5f\n", giMean(kept), giMean(fresh));
    EXPECT_GT(giMean(kept), 1.1 * giMean(fresh));
}

TEST_F(GpuTest, GiOffDropsItsLightAndChannels) {
    const scene::Scene scene = scene::loadScene("cornell");
    const HybridRender on = renderHybrid(gpu(), scene, {64, 36}, {}, 4);
    const HybridRender off = renderHybrid(gpu(), scene, {64, 36}, {"gi=0"}, 4);
    EXPECT_TRUE(on.hdr.findChannel("gi.R"));
    EXPECT_FALSE(off.hdr.findChannel("gi.R"));
    const double gain = channelMean(on.hdr.withChannels({"R", "G", "B"}), 0) -
                        channelMean(off.hdr.withChannels({"R", "G", "B"}), 0);
    // What the pass adds is what it reports (TAA moves a little light between pixels).
    EXPECT_NEAR(gain, channelMean(giOf(on.hdr), 0), 0.05 * channelMean(giOf(on.hdr), 0));
}

class GiSwitches : public GpuTest, public ::testing::WithParamInterface<const char*> {};

// Each setting changes what the pass adds (glass: its transmitted light needs gi.depth).
TEST_P(GiSwitches, ChangeTheGi) {
    const scene::Scene scene = scene::loadScene("glass");
    const HybridRender base = renderHybrid(gpu(), scene, {64, 36}, {}, 3);
    const HybridRender changed = renderHybrid(gpu(), scene, {64, 36}, {GetParam()}, 3);
    EXPECT_NE(giOf(base.hdr).pixels, giOf(changed.hdr).pixels);
}

INSTANTIATE_TEST_SUITE_P(Settings, GiSwitches,
                         ::testing::Values("gi.probes=4", "gi.rays_per_probe=32",
                                           "gi.hysteresis=0.5", "gi.bias=0.5", "gi.depth=0",
                                           "gi.reset_updates=1", "gi.albedo_samples=1"),
                         [](const auto& info) { return testNameOf(info.param); });

TEST_F(GpuTest, GiRerenderIsBitIdentical) {
    const scene::Scene scene = scene::loadScene("glass");
    const HybridRender first = renderHybrid(gpu(), scene, {64, 36}, {}, 4);
    const HybridRender second = renderHybrid(gpu(), scene, {64, 36}, {}, 4);
    EXPECT_EQ(first.hdr.pixels, second.hdr.pixels);
}
