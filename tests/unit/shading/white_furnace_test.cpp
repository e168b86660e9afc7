// White furnace: under a uniform white environment a lossless stack (no absorption, white base,
// conductor F0 = 1) reflects the fraction E(wo) = integral of f |cos| of the light, which must
// not exceed 1. What falls short of 1 is energy the model loses (single-scattering GGX drops the
// light that bounces between microfacets; the stack drops light reflected back down inside a
// coat). The measured loss table is printed and quoted in renderer/shading/README.md.
#include "shading/sampling.glsl"
#include "test_materials.hpp"

#include <cmath>
#include <cstdio>
#include <functional>
#include <gtest/gtest.h>

namespace glint::shading::testing {
namespace {

constexpr uint kFurnaceSamples = kUnderSanitizers ? 2048u : 16384u;

struct Albedo {
    double mean = 0.0;
    double standardError = 0.0;
};

// Energy throughput: refracted radiance carries the eta^2 compression of the radiance-mode BSDF,
// which a furnace measuring energy undoes.
Albedo furnace(const Material& m, const glm::vec3& wo) {
    double sum = 0.0, sumSquares = 0.0;
    for (uint i = 0u; i < kFurnaceSamples; ++i) {
        const glm::vec3 u(halton(0u, i), halton(1u, i), halton(2u, i));
        const BsdfSample s = sampleBsdf(m, wo, u);
        if (!s.valid)
            continue;
        double energy = s.weight.y;
        if (materialIsTransmissive(m) && s.wi.z * wo.z < 0.0f) {
            const float eta = m.layers[baseLayerIndex(m)].parameters.z;
            energy *= wo.z > 0.0f ? eta * eta : 1.0f / (eta * eta);
        }
        sum += energy;
        sumSquares += energy * energy;
    }
    Albedo a;
    a.mean = sum / kFurnaceSamples;
    a.standardError =
        std::sqrt(std::max(0.0, sumSquares / kFurnaceSamples - a.mean * a.mean) / kFurnaceSamples);
    return a;
}

// Roughness values of the table and the loss bound the test holds each stack to at each of them
// (over all view angles): the measured worst case plus a margin of about 0.01.
const float kRoughness[] = {0.0f, 0.25f, 0.5f, 0.75f, 1.0f};
constexpr int kRoughnessCount = 5;
const float kViewDegrees[] = {0.0f, 45.0f, 75.0f, 85.0f};

struct LosslessStack {
    const char* name;
    std::function<Material(float roughness)> make;
    double maxLoss[kRoughnessCount];
};

const std::vector<LosslessStack>& losslessStacks() {
    static const std::vector<LosslessStack> stacks = {
        {"diffuse",
         [](float) { return packStack({diffuseLayer(glm::vec3(1.0f))}); },
         {1e-3, 1e-3, 1e-3, 1e-3, 1e-3}},
        {"diffuse translucent 0.5",
         [](float) { return packStack({diffuseLayer(glm::vec3(1.0f), 0.0f, 0.5f)}); },
         {1e-3, 1e-3, 1e-3, 1e-3, 1e-3}},
        {"conductor F0=1",
         [](float r) { return packStack({conductorLayer(glm::vec3(1.0f), r)}); },
         {0.01, 0.12, 0.17, 0.385, 0.705}},
        {"glass ior 1.5",
         [](float r) { return packStack({glassLayer(r)}); },
         {0.01, 0.09, 0.09, 0.185, 0.31}},
        {"coat / white diffuse",
         [](float r) {
             return packStack({coatLayer(r), diffuseLayer(glm::vec3(1.0f))});
         },
         {0.095, 0.285, 0.51, 0.595, 0.63}},
        {"coat / conductor F0=1",
         [](float r) {
             return packStack({coatLayer(r), conductorLayer(glm::vec3(1.0f), r)});
         },
         {0.275, 0.42, 0.565, 0.65, 0.735}},
        {"coat / coat 1.3 / white diffuse",
         [](float r) {
             return packStack({coatLayer(r), coatLayer(r, 1.3f), diffuseLayer(glm::vec3(1.0f))});
         },
         {0.1, 0.29, 0.515, 0.6, 0.635}},
    };
    return stacks;
}

// Cosine-weighted average over view directions, 2 * integral of E(mu) mu dmu, by 6-point
// Gauss-Legendre quadrature in mu.
double hemisphericalAverage(const Material& m) {
    const double nodes[6] = {-0.9324695142, -0.6612093865, -0.2386191861,
                             0.2386191861,  0.6612093865,  0.9324695142};
    const double weights[6] = {0.1713244924, 0.3607615730, 0.4679139346,
                               0.4679139346, 0.3607615730, 0.1713244924};
    double sum = 0.0;
    for (int i = 0; i < 6; ++i) {
        const double mu = 0.5 * (nodes[i] + 1.0);
        const float degrees = float(glm::degrees(std::acos(mu)));
        sum += weights[i] * 0.5 * 2.0 * mu * furnace(m, viewAt(degrees)).mean;
    }
    return sum;
}

TEST(WhiteFurnace, LosslessStacksReflectAtMostOneAndLoseBoundedEnergy) {
    std::printf("[furnace] energy loss 1 - E(wo) at view angles");
    for (const float degrees : kViewDegrees)
        std::printf(" %4g", degrees);
    std::printf(" deg, and 1 - cosine-weighted average\n");
    for (const LosslessStack& stack : losslessStacks()) {
        for (int ri = 0; ri < kRoughnessCount; ++ri) {
            const float r = kRoughness[ri];
            const Material m = stack.make(r);
            std::printf("[furnace] %-32s r %.2f:", stack.name, r);
            for (const float degrees : kViewDegrees) {
                const Albedo a = furnace(m, viewAt(degrees));
                std::printf(" %6.3f", 1.0 - a.mean);
                EXPECT_LE(a.mean, 1.0 + 1e-3 + 4.0 * a.standardError)
                    << stack.name << " r " << r << " at " << degrees << " deg";
                EXPECT_GE(a.mean, 1.0 - stack.maxLoss[ri])
                    << stack.name << " r " << r << " at " << degrees << " deg";
            }
            std::printf("   avg %6.3f\n", 1.0 - hemisphericalAverage(m));
        }
    }
}

} // namespace
} // namespace glint::shading::testing
