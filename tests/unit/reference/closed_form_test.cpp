// The reference path tracer against closed forms from the literature, each within its own
// statistical error (the per-pixel sample variance it reports).
#include "../accel/test_geometry.hpp"
#include "../scene/gltf_documents.hpp"
#include "reference/path_tracer.hpp"
#include "scene/shapes.hpp"

#include <algorithm>
#include <gtest/gtest.h>
#include <numbers>
#include <string>

using namespace glint;

namespace {

scene::Material diffuse(glm::vec3 albedo, glm::vec3 emission = glm::vec3(0.0f)) {
    scene::Material m;
    m.layers = {scene::MaterialLayer{}};
    m.layers[0].kind = scene::LayerKind::Diffuse;
    m.layers[0].albedo = albedo;
    m.emission = emission;
    return m;
}

struct Estimate {
    glm::dvec3 mean{0.0};
    glm::dvec3 standardError{0.0}; // of `mean`
};

// Average over a centred window of the image, with the standard error from the per-pixel
// sample variances (pixels are independent).
Estimate renderWindow(const scene::Scene& scene, int size, std::uint32_t spp, int window) {
    const reference::RenderScene prepared(scene);
    reference::ReferenceOptions options;
    options.width = options.height = size;
    options.spp = spp;
    reference::ReferenceStatistics statistics;
    const image::Image image = reference::renderReference(prepared, options, statistics);
    Estimate e;
    int count = 0;
    glm::dvec3 varianceSum(0.0);
    for (int y = (size - window) / 2; y < (size + window) / 2; ++y)
        for (int x = (size - window) / 2; x < (size + window) / 2; ++x) {
            for (int c = 0; c < 3; ++c) {
                e.mean[c] += image.at(x, y, c);
                varianceSum[c] += image.at(x, y, 3 + c) / spp;
            }
            ++count;
        }
    e.mean /= count;
    e.standardError = glm::sqrt(varianceSum) / double(count);
    return e;
}

void expectWithinError(const Estimate& e, glm::dvec3 expected, const char* what) {
    for (int c = 0; c < 3; ++c) {
        // 4.5 sigma: a false failure in about one run in 150 000 per channel.
        const double bound = 4.5 * e.standardError[c] + 1e-6;
        EXPECT_NEAR(e.mean[c], expected[c], bound) << what << " channel " << c;
        EXPECT_LT(e.standardError[c], 0.02 * expected[c] + 1e-6)
            << what << ": too noisy for the comparison to mean anything";
    }
}

scene::Scene uniformEnvironment(glm::vec3 radiance) {
    scene::Scene s;
    s.environment.kind = scene::EnvironmentKind::Constant;
    s.environment.constant = radiance;
    return s;
}

} // namespace

TEST(ReferenceClosedForm, DiffusePlaneUnderUniformSkyHasRadianceAlbedoTimesL) {
    const glm::vec3 albedo(0.2f, 0.5f, 0.8f), sky(2.0f, 1.0f, 0.5f);
    scene::Scene s = uniformEnvironment(sky);
    s.meshes = {groundGrid(2, 100.0f)};
    s.materials = {diffuse(albedo)};
    s.instances = {{0, glm::mat4(1.0f)}};
    s.camera.position = {0.0f, 2.0f, 0.0f};
    s.camera.target = {0.0f, 0.0f, 0.0f};
    s.camera.up = {0.0f, 0.0f, -1.0f};
    s.camera.verticalFovDegrees = 30.0f;
    expectWithinError(renderWindow(s, 16, 256, 16), glm::dvec3(albedo * sky), "plane");
}

TEST(ReferenceClosedForm, WhiteFurnaceSphereVanishesAgainstTheSky) {
    // A lossless diffuse sphere in a uniform environment reflects exactly the environment:
    // every pixel, on the sphere or not, has the environment's radiance.
    const glm::vec3 sky(1.0f);
    scene::Scene s = uniformEnvironment(sky);
    s.meshes = {tessellatedSphere(32, 64)};
    s.materials = {diffuse(glm::vec3(1.0f))};
    s.instances = {{0, glm::mat4(1.0f)}};
    s.camera.position = {0.0f, 0.0f, 4.0f};
    s.camera.target = {0.0f, 0.0f, 0.0f};
    s.camera.verticalFovDegrees = 20.0f; // the sphere fills the central window
    expectWithinError(renderWindow(s, 24, 256, 12), glm::dvec3(sky), "furnace");
}

TEST(ReferenceClosedForm, IrradianceFromASphericalLight) {
    // A sphere of radius r and radiance Le at distance d above a plane point gives irradiance
    // E = pi Le (r/d)^2, so a diffuse plane of albedo a has radiance a Le (r/d)^2 there.
    const float r = 0.5f, d = 3.0f, albedo = 0.7f;
    const glm::vec3 le(10.0f);
    scene::Scene s = uniformEnvironment(glm::vec3(0.0f));
    s.meshes = {groundGrid(2, 100.0f), tessellatedSphere(48, 96)};
    s.materials = {diffuse(glm::vec3(albedo)), diffuse(glm::vec3(0.0f), le)};
    s.meshes[1].material = 1;
    s.instances = {
        {0, glm::mat4(1.0f)},
        {1, glm::scale(glm::translate(glm::mat4(1.0f), glm::vec3(0, d, 0)), glm::vec3(r))}};
    // Looking at the point below the light from the side, through a narrow field of view.
    s.camera.position = {2.0f, 0.3f, 0.0f};
    s.camera.target = {0.0f, 0.0f, 0.0f};
    s.camera.verticalFovDegrees = 1.0f;
    // The tessellated sphere's projected area is smaller than the true sphere's by the ratio of
    // the polygon's area to the circle's; correct the expectation for the mesh that is traced.
    const float polygon = 96.0f / (2.0f * std::numbers::pi_v<float>)*std::sin(
                                      2.0f * std::numbers::pi_v<float> / 96.0f);
    const double expected = albedo * le.x * (r / d) * (r / d) * polygon;
    expectWithinError(renderWindow(s, 8, 4096, 4), glm::dvec3(expected), "sphere light");
}

namespace {

// A diffuse plane y = 0 of albedo `albedo` lit by `light` alone, seen straight down at (x, 0, 0)
// through a narrow field of view.
Estimate planeRadianceUnder(const scene::PunctualLight& light, float x, float albedo) {
    scene::Scene s = uniformEnvironment(glm::vec3(0.0f));
    s.meshes = {groundGrid(2, 100.0f)};
    s.materials = {diffuse(glm::vec3(albedo))};
    s.instances = {{0, glm::mat4(1.0f)}};
    s.lights = {light};
    s.camera.position = {x, 0.5f, 0.0f};
    s.camera.target = {x, 0.0f, 0.0f};
    s.camera.up = {0.0f, 0.0f, -1.0f};
    s.camera.verticalFovDegrees = 1.0f;
    return renderWindow(s, 8, 1024, 4);
}

scene::PunctualLight lightAbove(scene::LightKind kind, float height, glm::vec3 intensity) {
    scene::PunctualLight light;
    light.kind = kind;
    light.position = {0.0f, height, 0.0f};
    light.direction = {0.0f, -1.0f, 0.0f};
    light.intensity = intensity;
    return light;
}

} // namespace

TEST(ReferenceClosedForm, PointLightGivesIntensityOverDistanceSquaredTimesCosine) {
    // At (x, 0, 0) below a point light at height h: E = I cos / d^2 = I h / d^3, and a diffuse
    // plane of albedo a has radiance a E / pi.
    const float h = 1.5f, albedo = 0.6f;
    const glm::vec3 intensity(4.0f, 2.0f, 1.0f);
    for (const float x : {0.0f, 1.0f, 2.5f}) {
        const float d = std::sqrt(x * x + h * h);
        const glm::vec3 expected = albedo / std::numbers::pi_v<float> * intensity * h / (d * d * d);
        expectWithinError(
            planeRadianceUnder(lightAbove(scene::LightKind::Point, h, intensity), x, albedo),
            glm::dvec3(expected), ("point light, x = " + std::to_string(x)).c_str());
    }
}

TEST(ReferenceClosedForm, PointLightRangeWindowsTheFalloffToZero) {
    // glTF's window: the inverse square times clamp(1 - (d / range)^4, 0, 1).
    const float h = 1.0f, range = 2.0f, albedo = 0.5f;
    scene::PunctualLight light = lightAbove(scene::LightKind::Point, h, glm::vec3(3.0f));
    light.range = range;
    for (const float x : {0.0f, 1.5f}) {
        const float d = std::sqrt(x * x + h * h);
        const float window = 1.0f - std::pow(d / range, 4.0f);
        const float expected = albedo / std::numbers::pi_v<float> * 3.0f * h / (d * d * d) * window;
        expectWithinError(planeRadianceUnder(light, x, albedo), glm::dvec3(expected),
                          ("ranged point light, x = " + std::to_string(x)).c_str());
    }
    // Beyond the range nothing arrives.
    const Estimate beyond = planeRadianceUnder(light, 2.0f, albedo);
    EXPECT_EQ(beyond.mean, glm::dvec3(0.0));
}

TEST(ReferenceClosedForm, SpotLightIsFullInsideItsInnerConeAndFadesToZeroAtTheOuter) {
    // Spot pointing down from height 1, cones of 20 and 30 degrees: inside 20 the point light's
    // irradiance, beyond 30 none, between them times t^2 with t = (cos - cos30) / (cos20 - cos30).
    const float h = 1.0f, albedo = 0.5f;
    scene::PunctualLight light = lightAbove(scene::LightKind::Spot, h, glm::vec3(2.0f));
    light.innerConeDegrees = 20.0f;
    light.outerConeDegrees = 30.0f;
    const float cosInner = std::cos(glm::radians(20.0f)), cosOuter = std::cos(glm::radians(30.0f));
    for (const float degrees : {10.0f, 25.0f, 40.0f}) {
        const float angle = glm::radians(degrees), x = h * std::tan(angle);
        const float c = std::cos(angle), d = h / c;
        const float t = std::clamp((c - cosOuter) / (cosInner - cosOuter), 0.0f, 1.0f);
        const float expected = albedo / std::numbers::pi_v<float> * 2.0f * c / (d * d) * t * t;
        const Estimate e = planeRadianceUnder(light, x, albedo);
        if (degrees > 30.0f)
            EXPECT_EQ(e.mean, glm::dvec3(0.0)) << "outside the outer cone";
        else
            expectWithinError(e, glm::dvec3(expected),
                              ("spot at " + std::to_string(degrees) + " degrees").c_str());
    }
}

TEST(ReferenceClosedForm, DirectionalLightFollowsTheCosineLawEverywhere) {
    const float albedo = 0.8f;
    scene::PunctualLight light;
    light.kind = scene::LightKind::Directional;
    light.direction = glm::normalize(glm::vec3(-std::sqrt(3.0f), -1.0f, 0.0f)); // 60 degrees
    light.intensity = glm::vec3(1.0f, 2.0f, 3.0f);
    const glm::vec3 expected = albedo / std::numbers::pi_v<float> * light.intensity * 0.5f;
    for (const float x : {0.0f, 7.0f})
        expectWithinError(planeRadianceUnder(light, x, albedo), glm::dvec3(expected),
                          ("directional light, x = " + std::to_string(x)).c_str());
}

TEST(ReferenceClosedForm, AGltfGlassSlabPassesItsFresnelAndBeerLambertShare) {
    // A smooth slab of KHR_materials_transmission glass (ior 1.5, KHR_materials_volume keeping
    // `colour` over the slab's thickness) over a diffuse emitter, seen straight down in a black
    // world. Each face reflects R = ((n - 1) / (n + 1))^2 at normal incidence; with the
    // interreflections inside, the slab passes T = (1 - R)^2 t / (1 - R^2 t^2), t = colour.
    const float thickness = 0.2f, ior = 1.5f;
    const glm::vec3 colour(0.5f, 0.8f, 1.0f), emission(2.0f);
    const nlohmann::json material = {
        {"pbrMetallicRoughness", {{"roughnessFactor", 0.0}}},
        {"extensions",
         {{"KHR_materials_transmission", {{"transmissionFactor", 1.0}}},
          {"KHR_materials_ior", {{"ior", ior}}},
          {"KHR_materials_volume",
           {{"thicknessFactor", thickness},
            {"attenuationDistance", thickness},
            {"attenuationColor", {colour.x, colour.y, colour.z}}}}}}};
    scene::Scene s = scene::testing::importDocument(
        scene::testing::meshDocument(scene::makeBox({4.0f, thickness, 4.0f}), material));
    ASSERT_EQ(s.materials[0].layers.back().kind, scene::LayerKind::Dielectric);
    s.instances[0].transform = glm::translate(glm::mat4(1.0f), glm::vec3(0.0f, 1.0f, 0.0f));
    s.environment = uniformEnvironment(glm::vec3(0.0f)).environment;
    s.meshes.push_back(groundGrid(2, 100.0f));
    s.materials.push_back(diffuse(glm::vec3(0.0f), emission));
    s.meshes.back().material = 1;
    s.instances.push_back({1, glm::mat4(1.0f)});
    s.camera.position = {0.0f, 2.0f, 0.0f};
    s.camera.target = {0.0f, 0.0f, 0.0f};
    s.camera.up = {0.0f, 0.0f, -1.0f};
    s.camera.verticalFovDegrees = 1.0f;
    const float r = std::pow((ior - 1.0f) / (ior + 1.0f), 2.0f);
    glm::dvec3 expected;
    for (int c = 0; c < 3; ++c) {
        const double t = colour[c];
        expected[c] = emission[c] * (1.0 - r) * (1.0 - r) * t / (1.0 - r * r * t * t);
    }
    expectWithinError(renderWindow(s, 8, 1024, 4), expected, "glass slab");
}

TEST(ReferenceClosedForm, AnAlphaMaskedQuadShadowsTheFloorOnlyWhereItsSurfaceIs) {
    scene::Scene s = maskedQuadOverFloor();
    s.camera.up = {0.0f, 0.0f, -1.0f};
    s.camera.verticalFovDegrees = 1.0f;
    // From between the quad and the floor: the floor below a hole is lit (albedo / pi * E),
    // below the surface shadowed. From above: through the hole the lit floor, on the surface
    // the black quad itself.
    for (const float height : {0.5f, 3.0f})
        for (const float x : {-0.6f, 0.6f}) {
            s.camera.position = {x, height, 0.0f};
            s.camera.target = {x, 0.0f, 0.0f};
            const Estimate e = renderWindow(s, 8, 256, 4);
            const std::string where =
                "x = " + std::to_string(x) + " from " + std::to_string(height) + " m";
            if (x < 0.0f)
                expectWithinError(e, glm::dvec3(0.8 / std::numbers::pi * 2.0), where.c_str());
            else
                EXPECT_EQ(e.mean, glm::dvec3(0.0)) << where;
        }
}

TEST(ReferenceClosedForm, ATexturedEmitterLightsTheFloorAsItsTextureSays) {
    // Below the panel's white half the floor is brighter than below its black half, by the
    // irradiance integral of the textured radiance; with the texture ignored it would be
    // symmetric and twice as bright at the centre.
    scene::Scene s = texturedEmitterOverFloor();
    s.camera.up = {0.0f, 0.0f, -1.0f};
    s.camera.verticalFovDegrees = 1.0f;
    for (const float x : {-0.5f, 0.0f, 0.5f}) {
        s.camera.position = {x, 0.5f, 0.0f};
        s.camera.target = {x, 0.0f, 0.0f};
        const double expected = 0.8 / std::numbers::pi * texturedEmitterIrradiance(x, 0.0f);
        expectWithinError(renderWindow(s, 8, 1024, 4), glm::dvec3(expected),
                          ("textured emitter, x = " + std::to_string(x)).c_str());
    }
}

TEST(ReferenceClosedForm, AnAlphaBlendedSheetPassesOneMinusAlphaOfTheLightAndOfTheView) {
    // The masked quad as a uniform sheet of alpha 0.3: the floor below gets 0.7 of the light,
    // and seen from above 0.7 of that floor shows through the black sheet.
    scene::Scene s = blendedSheetOverFloor();
    s.camera.up = {0.0f, 0.0f, -1.0f};
    s.camera.verticalFovDegrees = 1.0f;
    const double floor = 0.8 / std::numbers::pi * 2.0 * 0.7;
    for (const float height : {0.5f, 3.0f}) {
        s.camera.position = {0.3f, height, 0.0f};
        s.camera.target = {0.3f, 0.0f, 0.0f};
        expectWithinError(renderWindow(s, 8, 1024, 4),
                          glm::dvec3(height < 1.0f ? floor : 0.7 * floor),
                          ("blended sheet from " + std::to_string(height) + " m").c_str());
    }
}
