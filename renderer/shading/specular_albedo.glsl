// A layer stack's specular directional albedo from a table, without samples: what the
// reflections' ratio estimator multiplies its mean radiance by (the talk's pre-integrated BRDF).
//
// For one GGX reflection lobe with Schlick's Fresnel, the albedo from wo splits into F0 A + B
// (the split sum of Karis 2013): A = integral of (1 - Fc) f cos, B = integral of Fc f cos, with
// Fc = (1 - wo.h)^5 and f = D G2 / (4 cos_o cos_i). specular_albedo_table.cpp tabulates A, B
// and the lobe's mean cos_i (weighted by f cos) over cos_o and perceptual roughness. A stack
// adds its layers as evaluateBsdfLobes weighs them: each layer's lobe times what the coats above
// pass on the way in (at cos_o) and out (at the lobe's mean cos_i). Each interface's Fresnel
// (exact dielectric or complex-index) enters through the F0 whose Schlick curve meets it at
// cos_o. Tested against the sampled albedo in tests/unit/shading/specular_albedo_test.cpp.
//
// The includer provides the table, since shared code cannot touch descriptors:
//   GLINT_SPECULAR_ALBEDO_PARAMS  leading parameter declaration (C++: the table; GLSL: empty)
//   GLINT_SPECULAR_ALBEDO_ARGS    the matching argument
//   GLINT_SPECULAR_ALBEDO_TEXEL(x, y) -> vec3 (A, B, mean cos_i) at cos_o
//                                 (x + 0.5) / kSpecularAlbedoTableSize and roughness
//                                 (y + 0.5) / kSpecularAlbedoTableSize
#ifndef GLINT_SHADING_SPECULAR_ALBEDO_GLSL
#define GLINT_SHADING_SPECULAR_ALBEDO_GLSL

#include "shading/material.glsl"

GLINT_SHADING_BEGIN

const int kSpecularAlbedoTableSize = 32;

// (A, B, mean cos_i) at cos_o and perceptual roughness, bilinear between texel centres, clamped
// at the edges.
GLINT_FN vec3 splitSumTerms(GLINT_SPECULAR_ALBEDO_PARAMS float cosO, float roughness) {
    float last = float(kSpecularAlbedoTableSize - 1);
    float x = clamp(cosO * float(kSpecularAlbedoTableSize) - 0.5f, 0.0f, last);
    float y = clamp(roughness * float(kSpecularAlbedoTableSize) - 0.5f, 0.0f, last);
    int x0 = min(int(x), kSpecularAlbedoTableSize - 2);
    int y0 = min(int(y), kSpecularAlbedoTableSize - 2);
    float fx = x - float(x0);
    float fy = y - float(y0);
    vec3 bottom =
        mix(GLINT_SPECULAR_ALBEDO_TEXEL(x0, y0), GLINT_SPECULAR_ALBEDO_TEXEL(x0 + 1, y0), fx);
    vec3 top = mix(GLINT_SPECULAR_ALBEDO_TEXEL(x0, y0 + 1),
                   GLINT_SPECULAR_ALBEDO_TEXEL(x0 + 1, y0 + 1), fx);
    return mix(bottom, top, fy);
}

// The lobe's albedo for reflectance `fresnel` at cos_o: Schlick's curve through it there.
GLINT_FN vec3 splitSumAlbedo(IN(vec3) fresnel, float cosO, IN(vec3) terms) {
    float rise = schlickWeight(cosO);
    vec3 f0 = rise < 0.999f ? clamp((fresnel - vec3(rise)) / (1.0f - rise), vec3(0.0f), vec3(1.0f))
                            : fresnel;
    return f0 * terms.x + vec3(terms.y);
}

// What coat `i` passes in at cos_o and out at cosOut, coverage included.
GLINT_FN vec3 coatPassing(IN(MaterialLayer) coat, float iorAbove, float cosO, float cosOut) {
    float c = coatCoverage(coat);
    return vec3(1.0f - c) +
           c * coatCrossing(coat, iorAbove, cosO) * coatCrossing(coat, iorAbove, cosOut);
}

// Layer `layer`'s reflection lobe from wo (mirrored frame, wo.z > 0), before the coats above.
GLINT_FN vec3 layerSpecularAlbedo(IN(MaterialLayer) layer, bool isBase, float iorAbove,
                                  float cosO, IN(vec3) terms) {
    if (!isBase)
        return coatCoverage(layer) *
               splitSumAlbedo(vec3(interfaceFresnel(cosO, iorAbove, layer.parameters.z)), cosO,
                              terms);
    if (isGlassLayer(layer))
        return splitSumAlbedo(vec3(fresnelDielectric(cosO, dielectricEta(layer, cosO))), cosO,
                              terms);
    return specularShare(layer) *
           splitSumAlbedo(conductorFresnel(layer, iorAbove, cosO), cosO, terms);
}

GLINT_FN vec3 tabulatedSpecularAlbedo(GLINT_SPECULAR_ALBEDO_PARAMS IN(Material) m,
                                      IN(vec3) woIn) {
    float side = materialSide(m, woIn);
    vec3 wo = mirrorZ(woIn, side);
    float cosO = abs(wo.z);
    uint baseIndex = baseLayerIndex(m);
    if (wo.z < 0.0f) {
        // Inside glass: no coat lies between, and the glass's reflection alone is seen.
        MaterialLayer glass = layerAt(m, baseIndex);
        vec3 terms = splitSumTerms(GLINT_SPECULAR_ALBEDO_ARGS cosO, glass.parameters.y);
        return splitSumAlbedo(vec3(fresnelDielectric(cosO, dielectricEta(glass, wo.z))), cosO,
                              terms);
    }
    vec3 albedo = vec3(0.0f);
    float iorAbove = 1.0f;
    for (uint i = 0u; i <= baseIndex; ++i) {
        MaterialLayer layer = layerAt(m, i);
        vec3 terms = splitSumTerms(GLINT_SPECULAR_ALBEDO_ARGS cosO, layer.parameters.y);
        // The coats above, crossed in at cos_o and out at this lobe's mean cos_i.
        vec3 passed = vec3(1.0f);
        float iorOver = 1.0f;
        for (uint j = 0u; j < i; ++j) {
            MaterialLayer coat = layerAt(m, j);
            passed *= coatPassing(coat, iorOver, cosO, terms.z);
            iorOver = iorBelowCoat(coat, iorOver);
        }
        albedo += passed * layerSpecularAlbedo(layer, i == baseIndex, iorAbove, cosO, terms);
        iorAbove = iorBelowCoat(layer, iorAbove);
    }
    return albedo;
}

GLINT_SHADING_END

#endif
