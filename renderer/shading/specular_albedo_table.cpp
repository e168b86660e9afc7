#include "shading/specular_albedo_table.hpp"

#include <algorithm>
#include <cmath>

namespace glint::shading {
namespace {

// Samples per table texel, on a stratified grid: the visible-normal sampler's weight G2 / G1
// varies little over a lobe, so 32 x 32 points hold A + B to about 1e-3.
constexpr int kStrata = 32;

glm::vec3 splitSumIntegrals(float cosO, float roughness) {
    const float alpha = ggxAlpha(roughness);
    const vec3 wo(std::sqrt(std::max(0.0f, 1.0f - cosO * cosO)), 0.0f, cosO);
    glm::dvec3 sum(0.0);
    for (int j = 0; j < kStrata; ++j) {
        for (int i = 0; i < kStrata; ++i) {
            const vec2 u((float(i) + 0.5f) / kStrata, (float(j) + 0.5f) / kStrata);
            const vec3 wi = sampleGgxReflection(wo, alpha, u);
            if (wi.z <= 0.0f)
                continue; // the part of the lobe below the horizon is lost
            const vec3 h = normalize(wo + wi);
            // f cos / pdf of the visible-normal sampler.
            const double weight = ggxG2(wo, wi, alpha) / ggxG1(wo, alpha);
            const double fc = schlickWeight(dot(wo, h));
            sum += glm::dvec3((1.0 - fc) * weight, fc * weight, wi.z * weight);
        }
    }
    const double energy = sum.x + sum.y;
    const double meanCosI = energy > 0.0 ? sum.z / energy : double(cosO);
    return glm::vec3(glm::dvec2(sum) / double(kStrata * kStrata), meanCosI);
}

SpecularAlbedoTable buildSpecularAlbedoTable() {
    SpecularAlbedoTable table;
    const int n = kSpecularAlbedoTableSize;
    table.terms.reserve(std::size_t(n * n));
    for (int y = 0; y < n; ++y)
        for (int x = 0; x < n; ++x)
            table.terms.push_back(splitSumIntegrals((float(x) + 0.5f) / n, (float(y) + 0.5f) / n));
    return table;
}

} // namespace

const SpecularAlbedoTable& specularAlbedoTable() {
    static const SpecularAlbedoTable table = buildSpecularAlbedoTable();
    return table;
}

} // namespace glint::shading
