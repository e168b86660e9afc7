// Properties of evaluateBsdf and the layer selection that need no sampling statistics.
#include "shading/sampling.glsl"
#include "test_materials.hpp"

#include <cmath>
#include <gtest/gtest.h>

namespace glint::shading::testing {
namespace {

glm::vec3 randomDirection(Rng& rng, bool upper) {
    glm::vec3 d = sampleUniformSphere(glm::vec2(nextFloat(rng), nextFloat(rng)));
    return (d.z > 0.0f) == upper ? d : glm::vec3(d.x, d.y, -d.z);
}

void expectVectorsNear(const glm::vec3& a, const glm::vec3& b, float relative,
                       float absolute = 1e-7f) {
    for (int k = 0; k < 3; ++k)
        EXPECT_NEAR(a[k], b[k], relative * std::max(std::abs(a[k]), std::abs(b[k])) + absolute);
}

// Each property runs over every case in one test (ctest starts a process per test); failures
// name the case through SCOPED_TRACE.

// f(wo, wi) = f(wi, wo) for reflection (Helmholtz reciprocity): every lobe is symmetric and the
// stack weights treat the two directions alike.
TEST(BsdfProperties, ReflectionIsReciprocal) {
    for (const BsdfCase& c : samplingCases()) {
        SCOPED_TRACE(c.name);
        const bool upper = c.wo.z > 0.0f;
        Rng rng = makeRng(11u, 13u, 17u);
        for (int n = 0; n < 2000; ++n) {
            const glm::vec3 wo = randomDirection(rng, upper);
            const glm::vec3 wi = randomDirection(rng, upper);
            expectVectorsNear(evaluateBsdf(c.material, wo, wi), evaluateBsdf(c.material, wi, wo),
                              2e-4f);
        }
    }
}

// Refraction obeys the generalised reciprocity f(wo, wi) / n_o^2 = f(wi, wo) / n_i^2 (radiance
// mode); opaque translucency is plainly reciprocal. Near the critical angle 1 - F varies like
// the square root of the transmitted cosine, so float rounding of the directions alone moves f
// by up to a few 1e-3 there: hence the looser tolerance than for reflection.
TEST(BsdfProperties, TransmissionIsReciprocal) {
    for (const BsdfCase& c : samplingCases()) {
        SCOPED_TRACE(c.name);
        const Material& m = c.material;
        const float ior =
            materialIsTransmissive(m) ? m.layers[baseLayerIndex(m)].parameters.z : 1.0f;
        Rng rng = makeRng(19u, 23u, 29u);
        for (int n = 0; n < 2000; ++n) {
            const glm::vec3 wo = randomDirection(rng, true);
            const glm::vec3 wi = randomDirection(rng, false);
            // wo is outside (index 1), wi inside (index `ior`).
            expectVectorsNear(evaluateBsdf(m, wo, wi) * (ior * ior), evaluateBsdf(m, wi, wo), 5e-3f,
                              1e-5f);
        }
    }
}

TEST(BsdfProperties, BsdfAndPdfAreFiniteAndNonNegative) {
    for (const BsdfCase& c : samplingCases()) {
        SCOPED_TRACE(c.name);
        Rng rng = makeRng(31u, 37u, 41u);
        for (int n = 0; n < 4000; ++n) {
            const glm::vec3 wo = randomDirection(rng, n % 2 == 0);
            const glm::vec3 wi = randomDirection(rng, n % 3 == 0);
            const glm::vec3 f = evaluateBsdf(c.material, wo, wi);
            const float pdf = bsdfPdf(c.material, wo, wi);
            for (int k = 0; k < 3; ++k)
                ASSERT_TRUE(std::isfinite(f[k]) && f[k] >= 0.0f) << f[k];
            ASSERT_TRUE(std::isfinite(pdf) && pdf >= 0.0f) << pdf;
        }
    }
}

TEST(BsdfProperties, SelectionProbabilitiesSumToOne) {
    for (const BsdfCase& c : samplingCases()) {
        SCOPED_TRACE(c.name);
        float sum = 0.0f;
        for (uint layer = 0u; layer < kMaxLayers; ++layer)
            sum += layerSelectionProbability(c.material, c.wo, layer);
        EXPECT_NEAR(sum, 1.0f, 1e-5f);
        EXPECT_EQ(layerSelectionProbability(c.material, c.wo, layerCount(c.material)), 0.0f);
    }
}

TEST(LayerSelection, CoatIsChosenMoreOftenAtGrazingViews) {
    const Material m = packStack({coatLayer(0.2f), diffuseLayer(glm::vec3(0.8f))});
    const float normal = layerSelectionProbability(m, viewAt(0), 0u);
    const float grazing = layerSelectionProbability(m, viewAt(85), 0u);
    EXPECT_NEAR(normal, 0.04f / (0.04f + 0.96f * 0.96f * 0.8f), 1e-3f)
        << "Fresnel 0.04 against the base seen through the coat twice";
    EXPECT_GT(grazing, 3.0f * normal);
}

TEST(LayerSelection, AbsorbingCoatHidesTheBase) {
    const Material clear = packStack({coatLayer(0.2f), diffuseLayer(glm::vec3(0.8f))});
    const Material dark = packStack(
        {coatLayer(0.2f, 1.5f, 1.0f, glm::vec3(5000.0f), 0.01f), diffuseLayer(glm::vec3(0.8f))});
    EXPECT_LT(layerSelectionProbability(dark, viewAt(30), 1u), 1e-6f);
    EXPECT_GT(layerSelectionProbability(clear, viewAt(30), 1u), 0.5f);
}

TEST(Coverage, ZeroCoverageCoatIsInvisible) {
    const Material bare = packStack({diffuseLayer(glm::vec3(0.6f))});
    const Material uncovered =
        packStack({coatLayer(0.1f, 1.5f, 0.0f), diffuseLayer(glm::vec3(0.6f))});
    Rng rng = makeRng(43u, 47u, 53u);
    for (int n = 0; n < 200; ++n) {
        const glm::vec3 wo = randomDirection(rng, true);
        const glm::vec3 wi = randomDirection(rng, true);
        expectVectorsNear(evaluateBsdf(bare, wo, wi), evaluateBsdf(uncovered, wo, wi), 1e-5f);
        EXPECT_NEAR(bsdfPdf(bare, wo, wi), bsdfPdf(uncovered, wo, wi),
                    1e-5f * bsdfPdf(bare, wo, wi));
    }
}

TEST(Absorption, FollowsBeerLambertAlongRefractedPaths) {
    const glm::vec3 sigma(100.0f, 200.0f, 400.0f);
    const float thickness = 1e-3f;
    const Material clear = packStack({coatLayer(0.3f), diffuseLayer(glm::vec3(0.5f))});
    const Material tinted =
        packStack({coatLayer(0.3f, 1.5f, 1.0f, sigma, thickness), diffuseLayer(glm::vec3(0.5f))});
    // The coat's own reflection, which absorption below it does not touch.
    const Material coatOnly = packStack({coatLayer(0.3f), diffuseLayer(glm::vec3(0.0f))});
    const glm::vec3 wo = viewAt(60);
    const glm::vec3 wi = glm::vec3(-0.2f, 0.5f, 0.8426149f);
    const auto cosInside = [](float cosOutside) {
        return std::sqrt(1.0f - (1.0f - cosOutside * cosOutside) / (1.5f * 1.5f));
    };
    const float path = thickness * (1.0f / cosInside(wo.z) + 1.0f / cosInside(wi.z));
    const glm::vec3 coat = evaluateBsdf(coatOnly, wo, wi);
    const glm::vec3 ratio =
        (evaluateBsdf(tinted, wo, wi) - coat) / (evaluateBsdf(clear, wo, wi) - coat);
    expectVectorsNear(ratio, glm::exp(-sigma * path), 1e-3f);
}

TEST(Mirror, SmoothConductorReflectsIntoTheMirrorDirection) {
    const Material mirror = packStack({conductorLayer(glm::vec3(0.9f), 0.0f)});
    const glm::vec3 wo = viewAt(50);
    const glm::vec3 mirrored(-wo.x, -wo.y, wo.z);
    // Schlick F at 50 degrees, up to the masking of the kMinGgxAlpha lobe.
    const float fresnel = 0.9f + 0.1f * std::pow(1.0f - wo.z, 5.0f);
    int nearMirror = 0;
    Rng rng = makeRng(59u, 61u, 67u);
    for (int n = 0; n < 1000; ++n) {
        const BsdfSample s =
            sampleBsdf(mirror, wo, glm::vec3(nextFloat(rng), nextFloat(rng), nextFloat(rng)));
        if (!s.valid)
            continue;
        nearMirror += glm::dot(s.wi, mirrored) > std::cos(0.01f) ? 1 : 0;
        expectVectorsNear(s.weight, glm::vec3(fresnel), 2e-3f);
    }
    // GGX has long tails: a few percent of the normals of even the narrowest lobe tilt further.
    EXPECT_GT(nearMirror, 900);
}

TEST(Mirror, SmoothGlassRefractsBySnellsLaw) {
    const Material glass = packStack({glassLayer(0.0f, 1.5f)});
    const glm::vec3 wo = viewAt(40);
    const float sinT = std::sin(glm::radians(40.0f)) / 1.5f;
    const glm::vec3 refracted(-sinT, 0.0f, -std::sqrt(1.0f - sinT * sinT));
    int refractions = 0;
    int nearSnell = 0;
    Rng rng = makeRng(71u, 73u, 79u);
    for (int n = 0; n < 1000; ++n) {
        const BsdfSample s =
            sampleBsdf(glass, wo, glm::vec3(nextFloat(rng), nextFloat(rng), nextFloat(rng)));
        if (!s.valid || s.wi.z > 0.0f)
            continue;
        ++refractions;
        nearSnell += glm::dot(s.wi, refracted) > std::cos(0.01f) ? 1 : 0;
        // Radiance entering glass is compressed by 1 / eta^2.
        EXPECT_NEAR(s.weight.x, 1.0f / (1.5f * 1.5f), 2e-3f);
    }
    // Fresnel reflectance at 40 degrees is about 0.047.
    EXPECT_NEAR(refractions / 1000.0, 0.953, 0.025);
    EXPECT_GT(nearSnell, 0.9 * refractions);
}

TEST(Mirror, GlassReflectsTotallyBeyondTheCriticalAngle) {
    const Material glass = packStack({glassLayer(0.0f, 1.5f)});
    const glm::vec3 wo = viewAt(50, true); // inside; critical angle is 41.8 degrees
    Rng rng = makeRng(83u, 89u, 97u);
    for (int n = 0; n < 200; ++n) {
        const BsdfSample s =
            sampleBsdf(glass, wo, glm::vec3(nextFloat(rng), nextFloat(rng), nextFloat(rng)));
        ASSERT_TRUE(s.valid);
        EXPECT_LT(s.wi.z, 0.0f);
        EXPECT_NEAR(s.weight.x, 1.0f, 2e-3f);
    }
}

TEST(OpaqueStack, BackSideIsTheMirrorImageOfTheFront) {
    const Material m = packStack({coatLayer(0.3f), diffuseLayer(glm::vec3(0.7f), 0.2f, 0.3f)});
    Rng rng = makeRng(101u, 103u, 107u);
    for (int n = 0; n < 200; ++n) {
        const glm::vec3 wo = randomDirection(rng, true);
        const glm::vec3 wi = randomDirection(rng, n % 2 == 0);
        const auto flip = [](const glm::vec3& v) { return glm::vec3(v.x, v.y, -v.z); };
        expectVectorsNear(evaluateBsdf(m, wo, wi), evaluateBsdf(m, flip(wo), flip(wi)), 1e-6f);
    }
}

} // namespace
} // namespace glint::shading::testing

namespace glint::shading::testing {
namespace {

// The lobe split the path tracers and the reflection pass rely on: Lambert reflection is
// diffuse, metal and coats and glass's reflection are specular, anything reaching the other side
// is transmission.
TEST(BsdfLobes, EachKindOfScatteringLandsInItsLobe) {
    const glm::vec3 red(0.8f, 0.2f, 0.1f), gold(0.95f, 0.64f, 0.54f);
    const glm::vec3 wo = viewAt(30), above = viewAt(-50), below = viewAt(40, true);
    const BsdfLobes lambert = evaluateBsdfLobes(packStack({diffuseLayer(red)}), wo, above);
    expectVectorsNear(lambert.diffuse, red * kInvPi, 1e-6f);
    EXPECT_EQ(lambert.specular + lambert.transmission, glm::vec3(0.0f));

    const Material sheet = packStack({diffuseLayer(red, 0.0f, 0.25f)});
    expectVectorsNear(evaluateBsdfLobes(sheet, wo, below).transmission, 0.25f * red * kInvPi,
                      1e-6f);
    EXPECT_EQ(evaluateBsdfLobes(sheet, wo, below).diffuse, glm::vec3(0.0f));

    const BsdfLobes metal = evaluateBsdfLobes(packStack({conductorLayer(gold, 0.4f)}), wo, above);
    EXPECT_GT(metal.specular.x, 0.0f);
    EXPECT_EQ(metal.diffuse + metal.transmission, glm::vec3(0.0f));

    const Material coated = packStack({coatLayer(0.3f), diffuseLayer(red)});
    const BsdfLobes coat = evaluateBsdfLobes(coated, wo, above);
    EXPECT_GT(coat.specular.x, 0.0f);
    EXPECT_GT(coat.diffuse.x, 0.0f);
    EXPECT_LT(coat.diffuse.x, red.x * kInvPi) << "the coat's crossings dim the base";

    const Material glass = packStack({glassLayer(0.3f)});
    const BsdfLobes reflected = evaluateBsdfLobes(glass, wo, above);
    // Snell: 30 degrees outside at index 1.5 refracts to 19.5 degrees on the far side.
    const BsdfLobes refracted = evaluateBsdfLobes(glass, wo, viewAt(-19.5f, true));
    EXPECT_GT(reflected.specular.x, 0.0f);
    EXPECT_EQ(reflected.diffuse + reflected.transmission, glm::vec3(0.0f));
    EXPECT_GT(refracted.transmission.x, 0.0f);
    EXPECT_EQ(refracted.diffuse + refracted.specular, glm::vec3(0.0f));
}

TEST(BsdfLobes, EveryLobeIsFiniteAndNonNegative) {
    for (const BsdfCase& c : samplingCases()) {
        SCOPED_TRACE(c.name);
        Rng rng = makeRng(43u, 47u, 53u);
        for (int n = 0; n < 1000; ++n) {
            const glm::vec3 wo = randomDirection(rng, n % 2 == 0);
            const glm::vec3 wi = randomDirection(rng, n % 3 == 0);
            const BsdfLobes lobes = evaluateBsdfLobes(c.material, wo, wi);
            for (const glm::vec3& lobe : {lobes.diffuse, lobes.specular, lobes.transmission})
                for (int k = 0; k < 3; ++k)
                    ASSERT_TRUE(std::isfinite(lobe[k]) && lobe[k] >= 0.0f) << lobe[k];
        }
    }
}

} // namespace
} // namespace glint::shading::testing
