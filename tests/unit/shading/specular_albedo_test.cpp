// The split-sum table and the tabulated specular albedo of a layer stack
// (shading/specular_albedo.glsl) against closed forms and against the albedo estimated by
// sampling the specular lobes themselves (sampleSpecularReflection), which is exact.
#include "shading/specular_albedo_table.hpp"
#include "test_materials.hpp"

#include <algorithm>
#include <cmath>
#include <gtest/gtest.h>
#include <string>
#include <vector>

namespace glint::shading::testing {
namespace {

constexpr int kAlbedoSamples = kUnderSanitizers ? 100000 : 400000;

glm::vec3 termsAt(float cosO, float roughness) {
    const SpecularAlbedoTable& albedoTable = specularAlbedoTable();
    return splitSumTerms(albedoTable, cosO, roughness);
}

TEST(SplitSumTable, ASmoothLobeSeenHeadOnKeepsItsEnergyWithNoFresnelRise) {
    // A near-mirror lobe reflects wo about the normal: G2 / G1 = 1 and wo.h = cos_o.
    for (float cosO : {0.3f, 0.6f, 0.95f}) {
        const glm::vec3 terms = termsAt(cosO, 0.0f);
        EXPECT_NEAR(terms.x + terms.y, 1.0f, 2e-3f) << cosO;
        const float fc = std::pow(1.0f - cosO, 5.0f);
        EXPECT_NEAR(terms.y, fc, 2e-3f + 0.02f * fc) << cosO;
    }
}

TEST(SplitSumTable, NoLobeReflectsMoreThanItReceivesAndItsLightLeavesAboveTheSurface) {
    const SpecularAlbedoTable& table = specularAlbedoTable();
    for (const glm::vec3& terms : table.terms) {
        EXPECT_GE(terms.x, 0.0f);
        EXPECT_GE(terms.y, 0.0f);
        EXPECT_LE(terms.x + terms.y, 1.0f + 1e-4f);
        EXPECT_GT(terms.z, 0.0f);
        EXPECT_LE(terms.z, 1.0f);
    }
}

// The albedo of the specular lobes from wo, by sampling them.
glm::vec3 sampledSpecularAlbedo(const Material& m, const glm::vec3& wo) {
    Rng rng = makeRng(0xa1bedu, 3u, 11u);
    glm::dvec3 sum(0.0);
    for (int n = 0; n < kAlbedoSamples; ++n) {
        const glm::vec3 u(nextFloat(rng), nextFloat(rng), nextFloat(rng));
        const BsdfSample s = sampleSpecularReflection(m, wo, u);
        if (s.valid)
            sum += glm::dvec3(s.weight);
    }
    return glm::vec3(sum / double(kAlbedoSamples));
}

// Glass seen from inside beyond the critical angle is left out: there the table takes the whole
// rough lobe as totally reflected, while its tilted microfacets pass some light (below).
bool totallyReflectedInside(const BsdfCase& c) {
    return c.name.find("insideBeyondCritical") != std::string::npos;
}

std::vector<BsdfCase> tabulatedCases() {
    std::vector<BsdfCase> cases = samplingCases();
    std::erase_if(cases, totallyReflectedInside);
    return cases;
}

class TabulatedSpecularAlbedo : public ::testing::TestWithParam<BsdfCase> {};

// The bound: Schlick's curve through the exact reflectance at cos_o follows an interface's
// Fresnel over the angles a lobe reaches to about 1% of the albedo, and crossing the coats on
// the way out at the lobe's mean cos_i is first order in the spread of cos_i, a few percent of
// a lower layer's light; 3% of the albedo plus 0.005 covers both. Beyond 80 degrees from the
// normal a rough lobe's cos_i spreads over most of its range and the coats' crossing curves
// most, so 10% there. A missing layer, a wrong F0 or A and B swapped miss by far more.
TEST_P(TabulatedSpecularAlbedo, MatchesTheSampledAlbedoOfTheSpecularLobes) {
    const BsdfCase& c = GetParam();
    const SpecularAlbedoTable& albedoTable = specularAlbedoTable();
    const glm::vec3 tabulated = tabulatedSpecularAlbedo(albedoTable, c.material, c.wo);
    const glm::vec3 sampled = sampledSpecularAlbedo(c.material, c.wo);
    const float relative = std::abs(c.wo.z) < std::cos(glm::radians(80.0f)) ? 0.10f : 0.03f;
    for (int k = 0; k < 3; ++k)
        EXPECT_NEAR(tabulated[k], sampled[k], 0.005f + relative * sampled[k]) << "channel " << k;
}

INSTANTIATE_TEST_SUITE_P(Stacks, TabulatedSpecularAlbedo, ::testing::ValuesIn(tabulatedCases()),
                         [](const auto& info) { return info.param.name; });

// The case left out above: the table overestimates it, but never beyond the lobe's energy.
TEST(TabulatedSpecularAlbedoInsideGlass, BeyondTheCriticalAngleIsBoundedByTheLobesEnergy) {
    const std::vector<BsdfCase> cases = samplingCases();
    int checked = 0;
    for (const BsdfCase& c : cases) {
        if (!totallyReflectedInside(c))
            continue;
        const SpecularAlbedoTable& albedoTable = specularAlbedoTable();
        const float tabulated = tabulatedSpecularAlbedo(albedoTable, c.material, c.wo).x;
        const float sampled = sampledSpecularAlbedo(c.material, c.wo).x;
        const glm::vec3 terms =
            splitSumTerms(albedoTable, std::abs(c.wo.z), c.material.layers[0].parameters.y);
        EXPECT_GE(tabulated, sampled) << c.name;
        EXPECT_NEAR(tabulated, terms.x + terms.y, 1e-5f) << c.name;
        ++checked;
    }
    EXPECT_GT(checked, 0);
}

} // namespace
} // namespace glint::shading::testing
