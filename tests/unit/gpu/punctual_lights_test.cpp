// Lights and alpha in the hybrid frame against their closed forms: a Lambertian plane under one
// point, spot or directional light has radiance albedo / pi times the light's irradiance at
// every pixel, a blocker casts its shadow through the shadows pass, an alpha-masked quad
// shadows and hides the floor only where its surface is, an alpha-blended sheet for its share
// of the pixels and shadow rays, and a textured emitter lights the floor as its texture says.
#include "../accel/test_geometry.hpp"
#include "gpu_test_fixture.hpp"
#include "hybrid_render.hpp"
#include "pipeline/pass.hpp"

#include <algorithm>
#include <numbers>

using namespace glint;

namespace {

constexpr float kPlaneAlbedo = 0.5f;
constexpr vk::Extent2D kLitPlaneExtent{16, 16};

// The plane y = 0 seen straight down from 2.5 m, lit by `lights` alone.
scene::Scene litPlane(const std::vector<scene::PunctualLight>& lights) {
    scene::Scene s;
    s.environment.kind = scene::EnvironmentKind::Constant;
    s.environment.constant = glm::vec3(0.0f);
    s.meshes = {groundGrid(2, 100.0f)};
    s.materials.resize(1);
    s.materials[0].layers = {scene::MaterialLayer{}};
    s.materials[0].layers[0].albedo = glm::vec3(kPlaneAlbedo);
    s.instances = {{0, glm::mat4(1.0f)}};
    s.lights = lights;
    s.camera.position = {0.0f, 2.5f, 0.0f};
    s.camera.target = {0.0f, 0.0f, 0.0f};
    s.camera.up = {0.0f, 0.0f, -1.0f};
    s.camera.verticalFovDegrees = 50.0f;
    return s;
}

// Where the ray through each pixel centre meets the plane y = 0.
std::vector<glm::vec3> planePoints(const scene::Scene& scene, vk::Extent2D extent) {
    const shading::PinholeCamera camera = pinholeCamera(cameraView(scene.camera, extent));
    std::vector<glm::vec3> points;
    for (std::uint32_t y = 0; y < extent.height; ++y)
        for (std::uint32_t x = 0; x < extent.width; ++x) {
            const glm::vec2 ndc =
                (glm::vec2(x, y) + 0.5f) / glm::vec2(extent.width, extent.height) * 2.0f - 1.0f;
            const glm::vec3 direction = shading::cameraRayDirection(camera, ndc);
            const glm::vec3 origin(camera.position);
            points.push_back(origin + direction * (-origin.y / direction.y));
        }
    return points;
}

// glTF's closed forms, written out independently of the shader code. A spot's cone: 1 inside
// the inner, 0 outside the outer, t^2 between (t linear in the cosine).
float spotCone(const scene::PunctualLight& light, const glm::vec3& point) {
    if (light.kind != scene::LightKind::Spot)
        return 1.0f;
    const float cosInner = std::cos(glm::radians(light.innerConeDegrees));
    const float cosOuter = std::cos(glm::radians(light.outerConeDegrees));
    const float cosine = glm::dot(glm::normalize(point - light.position), light.direction);
    const float t = std::clamp((cosine - cosOuter) / (cosInner - cosOuter), 0.0f, 1.0f);
    return t * t;
}

glm::vec3 irradianceAt(const scene::PunctualLight& light, const glm::vec3& point) {
    const glm::vec3 normal(0.0f, 1.0f, 0.0f);
    if (light.kind == scene::LightKind::Directional)
        return light.intensity * std::max(glm::dot(-light.direction, normal), 0.0f);
    const glm::vec3 toLight = light.position - point;
    const float d = glm::length(toLight);
    float falloff = std::max(glm::dot(toLight / d, normal), 0.0f) / (d * d);
    if (light.range > 0.0f)
        falloff *= std::clamp(1.0f - std::pow(d / light.range, 4.0f), 0.0f, 1.0f);
    return light.intensity * falloff * spotCone(light, point);
}

scene::PunctualLight punctual(scene::LightKind kind, glm::vec3 position, glm::vec3 direction,
                              glm::vec3 intensity) {
    scene::PunctualLight light;
    light.kind = kind;
    light.position = position;
    light.direction = glm::normalize(direction);
    light.intensity = intensity;
    return light;
}

} // namespace

TEST_F(GpuTest, PunctualLightsLightAPlaneAsTheirClosedFormsSay) {
    scene::PunctualLight ranged =
        punctual(scene::LightKind::Point, {0.3f, 0.8f, -0.2f}, {0, -1, 0}, {3.0f, 2.0f, 1.0f});
    ranged.range = 1.6f; // the window ends inside the view
    scene::PunctualLight spot =
        punctual(scene::LightKind::Spot, {-0.2f, 1.0f, 0.1f}, {0.2f, -1.0f, 0.0f}, glm::vec3(4.0f));
    spot.innerConeDegrees = 15.0f;
    spot.outerConeDegrees = 35.0f; // the view shows the full cone, its edge and the dark outside
    const std::vector<std::pair<const char*, scene::PunctualLight>> cases = {
        {"point",
         punctual(scene::LightKind::Point, {0.3f, 1.2f, -0.2f}, {0, -1, 0}, {3.0f, 2.0f, 1.0f})},
        {"ranged point", ranged},
        {"spot", spot},
        {"directional",
         punctual(scene::LightKind::Directional, {}, {-1.0f, -2.0f, 0.5f}, {1.0f, 2.0f, 3.0f})}};
    for (const auto& [name, light] : cases) {
        const scene::Scene s = litPlane({light});
        const image::Image image =
            renderHybrid(gpu(), s, kLitPlaneExtent, {"taa=0"}, 2).hdr.withChannels({"R", "G", "B"});
        const std::vector<glm::vec3> points = planePoints(s, kLitPlaneExtent);
        int dark = 0, partial = 0;
        for (std::size_t p = 0; p < points.size(); ++p) {
            const glm::vec3 expected =
                kPlaneAlbedo / std::numbers::pi_v<float> * irradianceAt(light, points[p]);
            dark += expected.x == 0.0f;
            const float cone = spotCone(light, points[p]);
            partial += cone > 0.05f && cone < 0.95f;
            for (int c = 0; c < 3; ++c)
                // The G-buffer's positions are rebuilt from its depth: 1% covers their error in
                // the inverse square.
                ASSERT_NEAR(image.pixels[p * 3 + c], expected[c], 0.01f * expected[c] + 1e-5f)
                    << name << " pixel " << p << " channel " << c;
        }
        if (light.kind == scene::LightKind::Spot || light.range > 0.0f) {
            EXPECT_GT(dark, 0) << name << ": the view must reach where the light ends";
        }
        if (light.kind == scene::LightKind::Spot) {
            EXPECT_GT(partial, 0) << name << ": the view must show the cone's edge";
        }
    }
}

TEST_F(GpuTest, APunctualLightCastsShadowsThroughTheShadowsPass) {
    // A 0.4 m square blocker halfway between a point light at 1.6 m and the plane.
    scene::Scene s = litPlane(
        {punctual(scene::LightKind::Point, {0.0f, 1.6f, 0.0f}, {0, -1, 0}, glm::vec3(4.0f))});
    s.meshes.push_back(groundGrid(1, 0.4f));
    s.instances.push_back({1, glm::translate(glm::mat4(1.0f), glm::vec3(0.0f, 0.8f, 0.0f))});
    // The camera looks past the blocker's edge: from below it, so the view shows the plane.
    s.camera.position = {0.0f, 0.5f, 0.0f};
    s.camera.verticalFovDegrees = 140.0f;
    // Undenoised: every shadow ray towards a point light sees the same, so each pixel is lit or
    // not, exactly.
    const vk::Extent2D extent(32, 32);
    const image::Image image = renderHybrid(gpu(), s, extent, {"taa=0", "shadows.denoise=0"}, 1)
                                   .hdr.withChannels({"R", "G", "B"});
    const std::vector<glm::vec3> points = planePoints(s, extent);
    int umbra = 0, open = 0;
    for (std::size_t p = 0; p < points.size(); ++p) {
        // The shadow is the square 0.8 m wide below the blocker (twice its size at twice the
        // distance); pixels on its edge are left out.
        const float edge = std::max(std::abs(points[p].x), std::abs(points[p].z));
        const float unshadowed =
            kPlaneAlbedo / std::numbers::pi_v<float> * irradianceAt(s.lights[0], points[p]).x;
        if (edge < 0.35f) {
            ++umbra;
            // What reaches the shadow is light bounced off the lit plane by the blocker's
            // underside (GI), orders of magnitude below the direct light.
            EXPECT_LT(image.pixels[p * 3], 1e-3f * unshadowed) << "shadowed pixel " << p;
        } else if (edge > 0.45f) {
            ++open;
            EXPECT_NEAR(image.pixels[p * 3], unshadowed, 0.01f * unshadowed) << "lit pixel " << p;
        }
    }
    EXPECT_GT(umbra, 20);
    EXPECT_GT(open, 200);
}

TEST_F(GpuTest, AnAlphaMaskedQuadHidesAndShadowsTheFloorOnlyWhereItsSurfaceIs) {
    // Looking down at the quad: through its holes the raster G-buffer sees the floor, and the
    // floor's shadow rays pass the holes; its surface is black.
    scene::Scene s = maskedQuadOverFloor();
    s.camera.position = {0.0f, 3.0f, 0.0f};
    s.camera.target = {0.0f, 0.0f, 0.0f};
    s.camera.up = {0.0f, 0.0f, -1.0f};
    s.camera.verticalFovDegrees = 30.0f; // the view stays on the quad: |x|, |z| < 0.81 m
    const image::Image image =
        renderHybrid(gpu(), s, kLitPlaneExtent, {"taa=0", "shadows.denoise=0"}, 1)
            .hdr.withChannels({"R", "G", "B"});
    const std::vector<glm::vec3> floor = planePoints(s, kLitPlaneExtent);
    const float lit = 0.8f / std::numbers::pi_v<float> * 2.0f;
    int holes = 0, surface = 0;
    for (std::size_t p = 0; p < floor.size(); ++p) {
        if (floor[p].x < -0.35f) {
            ++holes;
            EXPECT_NEAR(image.pixels[p * 3], lit, 0.01f * lit) << "hole pixel " << p;
        } else if (floor[p].x > 0.35f) {
            ++surface;
            EXPECT_EQ(image.pixels[p * 3], 0.0f) << "surface pixel " << p;
        }
    }
    EXPECT_GT(holes, 20);
    EXPECT_GT(surface, 20);
}

TEST_F(GpuTest, AnAlphaBlendedSheetHidesAndShadowsItsShareOfTheFloor) {
    // The masked quad as a uniform black sheet of alpha 0.3, seen from above without temporal
    // passes: each pixel's raster draw keeps the sheet (black) or shows the floor, whose one
    // shadow ray passes the sheet or not; so a pixel is black or fully lit, lit for
    // 0.7 * 0.7 of the pixels.
    scene::Scene s = blendedSheetOverFloor();
    s.camera.position = {0.0f, 3.0f, 0.0f};
    s.camera.target = {0.0f, 0.0f, 0.0f};
    s.camera.up = {0.0f, 0.0f, -1.0f};
    s.camera.verticalFovDegrees = 30.0f; // the view stays on the sheet
    const vk::Extent2D extent(64, 64);
    const image::Image image =
        renderHybrid(gpu(), s, extent, {"taa=0", "shadows.denoise=0", "gi=0"}, 1)
            .hdr.withChannels({"R", "G", "B"});
    const float lit = 0.8f / std::numbers::pi_v<float> * 2.0f;
    int litPixels = 0;
    const int pixels = int(extent.width * extent.height);
    for (int p = 0; p < pixels; ++p) {
        const float value = image.pixels[std::size_t(p) * 3];
        const bool isLit = std::abs(value - lit) < 0.01f * lit;
        ASSERT_TRUE(isLit || value == 0.0f) << "pixel " << p << " is " << value;
        litPixels += isLit;
    }
    // Binomial: standard deviation sqrt(0.49 * 0.51 / 4096) = 0.0078; the bound is 4.5 of it.
    EXPECT_NEAR(double(litPixels) / pixels, 0.49, 0.035);
}

TEST_F(GpuTest, ATexturedEmitterLightsTheFloorAsItsTextureSays) {
    // Looking down at the floor from between it and the panel: its radiance is 0.8 / pi times
    // the irradiance integral of the textured panel, brighter below the panel's white half.
    scene::Scene s = texturedEmitterOverFloor();
    s.camera.position = {0.0f, 0.5f, 0.0f};
    s.camera.target = {0.0f, 0.0f, 0.0f};
    s.camera.up = {0.0f, 0.0f, -1.0f};
    s.camera.verticalFovDegrees = 90.0f;
    // Without TAA, from 64 light samples per pixel, summed over each half of the view (about
    // 110 pixels): the sums came out 1.8% and 1.2% low, the bound leaves room for their noise.
    const image::Image image =
        renderHybrid(gpu(), s, kLitPlaneExtent, {"gi=0", "taa=0", "lighting.area_samples=64"}, 1)
            .hdr.withChannels({"R", "G", "B"});
    const std::vector<glm::vec3> points = planePoints(s, kLitPlaneExtent);
    double measured[2] = {0.0, 0.0}, expected[2] = {0.0, 0.0};
    for (std::size_t p = 0; p < points.size(); ++p) {
        if (std::abs(points[p].x) < 0.1f)
            continue;
        const int half = points[p].x < 0.0f ? 0 : 1;
        measured[half] += image.pixels[p * 3];
        expected[half] +=
            0.8 / std::numbers::pi * texturedEmitterIrradiance(points[p].x, points[p].z);
    }
    EXPECT_GT(expected[0], 1.3 * expected[1]) << "the view must show the texture's two halves";
    for (int half : {0, 1})
        EXPECT_NEAR(measured[half], expected[half], 0.03 * expected[half])
            << (half == 0 ? "below the white half" : "below the black half");
}
