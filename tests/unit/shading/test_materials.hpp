#pragma once
// Materials and view directions shared by the shading tests. Stacks are written in the scene
// model and packed with toShadingMaterial, so every test also exercises the conversion.

#include "scene/scene.hpp"
#include "shading/material.glsl"

#include <glm/glm.hpp>
#include <ostream>
#include <string>
#include <vector>

namespace glint::shading::testing {

// The sanitisers run these suites about four times slower; studies then draw fewer samples.
#if defined(__SANITIZE_ADDRESS__)
constexpr bool kUnderSanitizers = true;
#else
constexpr bool kUnderSanitizers = false;
#endif

scene::MaterialLayer coatLayer(float roughness, float ior = 1.5f, float coverage = 1.0f,
                               const glm::vec3& absorption = glm::vec3(0.0f),
                               float thickness = 0.0f);
scene::MaterialLayer conductorLayer(const glm::vec3& f0, float roughness);
scene::MaterialLayer complexConductorLayer(const glm::vec3& eta, const glm::vec3& k,
                                           float roughness);
scene::MaterialLayer diffuseLayer(const glm::vec3& albedo, float metalness = 0.0f,
                                  float translucency = 0.0f, float roughness = 0.5f);
scene::MaterialLayer glassLayer(float roughness, float ior = 1.5f);

Material packStack(const std::vector<scene::MaterialLayer>& layers);

// Unit direction at `degrees` from the normal in the x-z plane; `below` mirrors it under the
// surface.
glm::vec3 viewAt(float degrees, bool below = false);

// A material seen from one direction: the unit of the sampling tests.
struct BsdfCase {
    std::string name; // a valid GoogleTest parameter name
    Material material;
    glm::vec3 wo;
};

// GoogleTest prints a failing parameter with this instead of its bytes.
inline void PrintTo(const BsdfCase& c, std::ostream* out) {
    *out << c.name;
}

// Single lobes, stacks of two to four layers, rough and smooth, normal to grazing views, glass
// from both sides and an opaque stack seen from its back.
std::vector<BsdfCase> samplingCases();

} // namespace glint::shading::testing
