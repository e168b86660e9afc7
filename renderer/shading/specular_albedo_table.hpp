// The split-sum table of specular_albedo.glsl, computed on the CPU with the shared GGX code and
// uploaded by the reflection pass; and the C++ side of that header's table access.
#pragma once

#include <glm/glm.hpp>
#include <vector>

namespace glint::shading {

struct SpecularAlbedoTable {
    std::vector<glm::vec3> terms; // (A, B, mean cos_i), cos_o fastest
};

// Computed once per process (about 1M lobe samples, a few tens of milliseconds).
const SpecularAlbedoTable& specularAlbedoTable();

} // namespace glint::shading

#define GLINT_SPECULAR_ALBEDO_PARAMS const ::glint::shading::SpecularAlbedoTable &albedoTable,
#define GLINT_SPECULAR_ALBEDO_ARGS albedoTable,
#define GLINT_SPECULAR_ALBEDO_TEXEL(x, y)                                                          \
    albedoTable.terms[std::size_t((y)*kSpecularAlbedoTableSize + (x))]
#include "shading/specular_albedo.glsl"
