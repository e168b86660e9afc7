// The layered material model (after Weidlich and Wilkie 2007, "Arbitrarily Layered Micro-Facet
// Surfaces", as the SEED PICA PICA talk uses it): a stack of GGX interfaces, top to bottom,
// where every layer but the last is a dielectric coat and the last is the base.
//
// Every lobe is evaluated with the outside directions wo and wi in the local frame (normal +z).
// A lower layer is weighted by what the layers above transmit, in and out: crossing a coat
// multiplies by 1 - Schlick(F0 of the interface) at the macro normal and by Beer-Lambert
// absorption along the refracted path, and a coat with coverage c passes (1 - c) + c * crossing.
// Light reflected back down inside a coat is dropped, so the model never creates energy;
// README.md reports what it loses.
//
// Sampling draws one direction for the whole stack: a layer is picked with probability
// proportional to its Schlick-estimated visibility from wo, that layer's lobe is sampled, and
// the pdf is the sum over layers of selection probability x that layer's pdf (the talk's
// "ask every layer for its pdf and add them up").
#ifndef GLINT_SHADING_MATERIAL_GLSL
#define GLINT_SHADING_MATERIAL_GLSL

#include "shading/material_layers.glsl"

GLINT_SHADING_BEGIN

struct BsdfSample {
    vec3 wi;
    float pdf;
    vec3 weight; // f * |cos| / pdf
    bool valid;
};

GLINT_FN float iorAboveLayer(IN(Material) m, uint layer) {
    float ior = 1.0f;
    for (uint i = 0u; i < layer; ++i)
        ior = iorBelowCoat(layerAt(m, i), ior);
    return ior;
}

// Estimated share of the reflection from wo that each layer produces (wo in the mirrored frame):
// a coat's Fresnel reflectance, a base's lobe reflectance, each times the transmittance of the
// coats above it (wi assumed along the normal for the way out). `reflectionOnly` counts only the
// base's specular reflection, for sampling the specular lobes alone.
GLINT_FN vec4 layerSelectionProbabilities(IN(Material) m, IN(vec3) wo, bool reflectionOnly) {
    vec4 masses = vec4(0.0f);
    uint base = baseLayerIndex(m);
    float visibility = 1.0f;
    float iorAbove = 1.0f;
    for (uint i = 0u; i < base; ++i) {
        MaterialLayer coat = layerAt(m, i);
        if (wo.z > 0.0f) {
            float c = coatCoverage(coat);
            masses[i] = visibility * c * interfaceFresnel(wo.z, iorAbove, coat.parameters.z);
            vec3 crossing = coatCrossing(coat, iorAbove, wo.z) * coatCrossing(coat, iorAbove, 1.0f);
            visibility *= (1.0f - c) + c * luminance(crossing);
        }
        iorAbove = iorBelowCoat(coat, iorAbove);
    }
    MaterialLayer bottom = layerAt(m, base);
    masses[base] = visibility * (reflectionOnly ? baseReflectionMass(bottom, iorAbove, wo.z)
                                                : baseMass(bottom, iorAbove, wo.z));
    float total = dot(masses, vec4(1.0f));
    return total > 0.0f ? masses / total : vec4(0.0f);
}

GLINT_FN float layerSelectionProbability(IN(Material) m, IN(vec3) wo, uint layer) {
    if (layer >= layerCount(m))
        return 0.0f;
    return layerSelectionProbabilities(m, mirrorZ(wo, materialSide(m, wo)), false)[layer];
}

// f(wo, wi) without the cosine, lobe by lobe.
GLINT_FN BsdfLobes evaluateBsdfLobes(IN(Material) m, IN(vec3) woIn, IN(vec3) wiIn) {
    float side = materialSide(m, woIn);
    vec3 wo = mirrorZ(woIn, side);
    vec3 wi = mirrorZ(wiIn, side);
    BsdfLobes lobes = noLobes();
    if (wo.z == 0.0f || wi.z == 0.0f)
        return lobes;
    // Coats lie on the outside of glass; an opaque (thin) stack is coated on both faces.
    bool woCrosses = wo.z > 0.0f;
    bool wiCrosses = wi.z > 0.0f || !materialIsTransmissive(m);
    uint base = baseLayerIndex(m);
    vec3 weight = vec3(1.0f);
    float iorAbove = 1.0f;
    for (uint i = 0u; i < base; ++i) {
        MaterialLayer coat = layerAt(m, i);
        float c = coatCoverage(coat);
        if (wo.z > 0.0f && wi.z > 0.0f)
            lobes.specular += weight * (c * coatReflection(coat, iorAbove, wo, wi));
        vec3 crossing = vec3(1.0f);
        if (woCrosses)
            crossing *= coatCrossing(coat, iorAbove, abs(wo.z));
        if (wiCrosses)
            crossing *= coatCrossing(coat, iorAbove, abs(wi.z));
        weight *= vec3(1.0f - c) + c * crossing;
        iorAbove = iorBelowCoat(coat, iorAbove);
    }
    BsdfLobes below = scaledLobes(evaluateBaseLobes(layerAt(m, base), iorAbove, wo, wi), weight);
    lobes.diffuse = below.diffuse;
    lobes.specular += below.specular;
    lobes.transmission = below.transmission;
    return lobes;
}

// f(wo, wi) without the cosine.
GLINT_FN vec3 evaluateBsdf(IN(Material) m, IN(vec3) wo, IN(vec3) wi) {
    return lobeSum(evaluateBsdfLobes(m, wo, wi));
}

GLINT_FN float bsdfPdf(IN(Material) m, IN(vec3) woIn, IN(vec3) wiIn) {
    float side = materialSide(m, woIn);
    vec3 wo = mirrorZ(woIn, side);
    vec3 wi = mirrorZ(wiIn, side);
    if (wo.z == 0.0f || wi.z == 0.0f)
        return 0.0f;
    vec4 probabilities = layerSelectionProbabilities(m, wo, false);
    uint base = baseLayerIndex(m);
    float pdf = 0.0f;
    for (uint i = 0u; i < base; ++i)
        pdf += probabilities[i] * ggxReflectionPdf(wo, wi, layerAlpha(layerAt(m, i)));
    return pdf + probabilities[base] * basePdf(layerAt(m, base), iorAboveLayer(m, base), wo, wi);
}

GLINT_FN BsdfSample invalidBsdfSample() {
    BsdfSample s;
    s.wi = vec3(0.0f);
    s.pdf = 0.0f;
    s.weight = vec3(0.0f);
    s.valid = false;
    return s;
}

// A sample of direction wi drawn with density pdf > 0 from a lobe whose f is `f`.
GLINT_FN BsdfSample validBsdfSample(IN(vec3) wi, float pdf, IN(vec3) f) {
    BsdfSample s;
    s.wi = wi;
    s.pdf = pdf;
    s.weight = f * (abs(wi.z) / pdf);
    s.valid = true;
    return s;
}

// The layer whose interval of the cumulative selection probabilities holds u (kMaxLayers when
// every probability is zero; the last layer with non-zero probability absorbs rounding), and
// u's position inside that interval, a fresh uniform.
GLINT_FN uint pickLayer(IN(vec4) probabilities, uint count, float u, OUT(float) choice) {
    uint chosen = kMaxLayers;
    float lower = 0.0f;
    float cumulative = 0.0f;
    for (uint i = 0u; i < count; ++i) {
        if (probabilities[i] <= 0.0f)
            continue;
        chosen = i;
        lower = cumulative;
        cumulative += probabilities[i];
        if (u < cumulative)
            break;
    }
    choice = chosen == kMaxLayers
                 ? 0.0f
                 : clamp((u - lower) / probabilities[chosen], 0.0f, kOneMinusEpsilon);
    return chosen;
}

// sampleBsdf that also reports f in the sampled direction lobe by lobe (zero when invalid).
GLINT_FN BsdfSample sampleBsdfLobes(IN(Material) m, IN(vec3) woIn, IN(vec3) u,
                                    OUT(BsdfLobes) lobes) {
    BsdfSample s = invalidBsdfSample();
    lobes = noLobes();
    float side = materialSide(m, woIn);
    vec3 wo = mirrorZ(woIn, side);
    if (wo.z == 0.0f)
        return s;
    float choice;
    uint chosen = pickLayer(layerSelectionProbabilities(m, wo, false), layerCount(m), u.x, choice);
    if (chosen == kMaxLayers)
        return s;
    vec2 uDirection = vec2(u.y, u.z);
    MaterialLayer layer = layerAt(m, chosen);
    vec3 wi = chosen < baseLayerIndex(m)
                  ? sampleGgxReflection(wo, layerAlpha(layer), uDirection)
                  : sampleBase(layer, iorAboveLayer(m, chosen), wo, choice, uDirection);
    if (wi.z == 0.0f)
        return s;
    wi = mirrorZ(wi, side);
    float pdf = bsdfPdf(m, woIn, wi);
    if (!(pdf > 0.0f))
        return s;
    lobes = evaluateBsdfLobes(m, woIn, wi);
    return validBsdfSample(wi, pdf, lobeSum(lobes));
}

GLINT_FN BsdfSample sampleBsdf(IN(Material) m, IN(vec3) woIn, IN(vec3) u) {
    BsdfLobes lobes;
    return sampleBsdfLobes(m, woIn, u, lobes);
}

// ---- The specular lobes alone ----
// One direction for the stack's specular reflection (what the hybrid frame traces as
// reflections): a layer picked by its estimated reflection, then that layer's GGX reflection;
// the pdf sums every layer's. Glass reflects from either side, opaque stacks from their side.

// The specular reflection lobes of a stack seen from wo, for evaluating their pdf in many
// directions: wo in the frame where the lobes lie above (+z), and per layer its alpha and the
// factor of D(h) in its share of the pdf, selection probability x G1(wo) / (4 wo.z).
struct SpecularLobes {
    vec3 wo;
    float frame; // mirrors a direction into that frame (materialSide, then glass's inside)
    vec4 alphas;
    vec4 scales;
    uint count; // layers in the stack
};

GLINT_FN SpecularLobes specularLobes(IN(Material) m, IN(vec3) woIn) {
    SpecularLobes lobes;
    float side = materialSide(m, woIn);
    vec3 wo = mirrorZ(woIn, side);
    // Inside glass the reflection lobe lies below; mirror once more so it is above.
    float inside = wo.z < 0.0f ? -1.0f : 1.0f;
    lobes.wo = mirrorZ(wo, inside);
    lobes.frame = side * inside;
    vec4 probabilities = layerSelectionProbabilities(m, wo, true);
    lobes.count = layerCount(m);
    lobes.alphas = vec4(0.0f);
    lobes.scales = vec4(0.0f);
    for (uint i = 0u; i < lobes.count; ++i) {
        float alpha = layerAlpha(layerAt(m, i));
        lobes.alphas[i] = alpha;
        lobes.scales[i] = lobes.wo.z > 0.0f
                              ? probabilities[i] * ggxG1(lobes.wo, alpha) / (4.0f * lobes.wo.z)
                              : 0.0f;
    }
    return lobes;
}

// The layers' ggxReflectionPdf weighted by their selection probabilities, with the factors
// that depend on wo alone taken once in specularLobes.
GLINT_FN float specularLobesPdf(IN(SpecularLobes) lobes, IN(vec3) wiIn) {
    vec3 wi = mirrorZ(wiIn, lobes.frame);
    if (lobes.wo.z <= 0.0f || wi.z <= 0.0f)
        return 0.0f;
    vec3 h = normalize(lobes.wo + wi);
    float pdf = 0.0f;
    for (uint i = 0u; i < lobes.count; ++i)
        pdf += lobes.scales[i] * ggxD(h, lobes.alphas[i]);
    return pdf;
}

GLINT_FN float specularReflectionPdf(IN(Material) m, IN(vec3) woIn, IN(vec3) wiIn) {
    return specularLobesPdf(specularLobes(m, woIn), wiIn);
}

// `weight` is the specular lobe's f |cos| / pdf.
GLINT_FN BsdfSample sampleSpecularReflection(IN(Material) m, IN(vec3) woIn, IN(vec3) u) {
    BsdfSample s = invalidBsdfSample();
    float side = materialSide(m, woIn);
    vec3 wo = mirrorZ(woIn, side);
    if (wo.z == 0.0f)
        return s;
    float choice;
    uint chosen = pickLayer(layerSelectionProbabilities(m, wo, true), layerCount(m), u.x, choice);
    if (chosen == kMaxLayers)
        return s;
    float inside = wo.z < 0.0f ? -1.0f : 1.0f;
    vec3 wi =
        sampleGgxReflection(mirrorZ(wo, inside), layerAlpha(layerAt(m, chosen)), vec2(u.y, u.z));
    if (wi.z <= 0.0f)
        return s;
    wi = mirrorZ(mirrorZ(wi, inside), side);
    float pdf = specularReflectionPdf(m, woIn, wi);
    return pdf > 0.0f ? validBsdfSample(wi, pdf, evaluateBsdfLobes(m, woIn, wi).specular) : s;
}

GLINT_SHADING_END

#endif
