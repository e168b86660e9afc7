// The lobes of one layer, evaluated with the outside directions wo and wi (local frame, normal
// +z), and what a coat does to the light crossing it. material.glsl stacks them.
#ifndef GLINT_SHADING_MATERIAL_LAYERS_GLSL
#define GLINT_SHADING_MATERIAL_LAYERS_GLSL

#include "shading/color.glsl"
#include "shading/dielectric_bsdf.glsl"
#include "shading/material_layout.glsl"

GLINT_SHADING_BEGIN

// f(wo, wi) split by the kind of scattering: Lambert reflection; glossy and mirror reflection
// (coats, conductors, the metal part of a Diffuse base, glass's Fresnel reflection); light sent
// through the surface (refraction, translucency). The path tracers split their estimate at the
// first vertex by these lobes, and the hybrid frame renders the specular one as reflections.
struct BsdfLobes {
    vec3 diffuse;
    vec3 specular;
    vec3 transmission;
};

GLINT_FN BsdfLobes noLobes() {
    BsdfLobes lobes;
    lobes.diffuse = vec3(0.0f);
    lobes.specular = vec3(0.0f);
    lobes.transmission = vec3(0.0f);
    return lobes;
}

GLINT_FN vec3 lobeSum(IN(BsdfLobes) lobes) {
    return lobes.diffuse + lobes.specular + lobes.transmission;
}

GLINT_FN BsdfLobes scaledLobes(IN(BsdfLobes) lobes, IN(vec3) factor) {
    BsdfLobes scaled;
    scaled.diffuse = lobes.diffuse * factor;
    scaled.specular = lobes.specular * factor;
    scaled.transmission = lobes.transmission * factor;
    return scaled;
}

// ---- Coats ----

GLINT_FN float coatCoverage(IN(MaterialLayer) coat) {
    return clamp(coat.parameters.w, 0.0f, 1.0f);
}

// Index seen by the interface below a coat; a partial coat blends towards the medium above.
GLINT_FN float iorBelowCoat(IN(MaterialLayer) coat, float iorAbove) {
    return mix(iorAbove, coat.parameters.z, coatCoverage(coat));
}

// Cosine inside a medium of index `ior` of a direction with cosine `cosOutside` in air; parallel
// interfaces preserve n sin(theta), so it does not matter which layers lie in between.
GLINT_FN float refractedCosine(float cosOutside, float ior) {
    return sqrt(max(0.0f, 1.0f - (1.0f - cosOutside * cosOutside) / (ior * ior)));
}

// One crossing of a coat: 1 - Schlick at the macro normal times absorption along the refracted
// path. Fresnel is symmetric in the two angles of a refraction, and Schlick's approximation
// holds for the larger one, the angle in the less dense medium.
GLINT_FN vec3 coatCrossing(IN(MaterialLayer) coat, float iorAbove, float cosOutside) {
    float ior = coat.parameters.z;
    float f0 = dielectricF0(ior / iorAbove);
    float transmittance =
        1.0f - fresnelSchlick(f0, refractedCosine(cosOutside, min(ior, iorAbove)));
    float cosInside = max(refractedCosine(cosOutside, ior), 1e-4f);
    return transmittance * exp(-vec3(coat.color) * (coat.color.w / cosInside));
}

// Exact reflectance of the interface below the medium of index iorAbove, for light arriving at
// the outside angle acos(cosOutside): the angle inside that medium follows from Snell's
// invariant, so a lower interface never shows a total internal reflection that light from
// outside cannot reach.
GLINT_FN float interfaceFresnel(float cosOutside, float iorAbove, float iorBelow) {
    return fresnelDielectric(refractedCosine(cosOutside, iorAbove), iorBelow / iorAbove);
}

// The coat's own interface: GGX reflection with the exact dielectric Fresnel.
GLINT_FN float coatReflection(IN(MaterialLayer) coat, float iorAbove, IN(vec3) wo, IN(vec3) wi) {
    vec3 h = normalize(wo + wi);
    return interfaceFresnel(dot(wo, h), iorAbove, coat.parameters.z) *
           ggxReflection(wo, wi, h, layerAlpha(coat));
}

// ---- Bases ----

// Conductor Fresnel: exact for a complex index (relative to the medium above, at the angle in
// that medium), else Schlick from F0 (the colour) at the outside angle. A Diffuse base's metal
// part uses the latter with F0 = albedo.
GLINT_FN vec3 conductorFresnel(IN(MaterialLayer) layer, float iorAbove, float cosOutside) {
    if (layer.conductorK.w > 0.5f)
        return fresnelConductor(refractedCosine(cosOutside, iorAbove), vec3(layer.color) / iorAbove,
                                vec3(layer.conductorK) / iorAbove);
    return fresnelSchlick(vec3(layer.color), cosOutside);
}

// Share of an opaque base that is a conductor lobe: all of a Conductor, the metalness of a
// Diffuse base.
GLINT_FN float specularShare(IN(MaterialLayer) layer) {
    return layerKind(layer) == kLayerConductor ? 1.0f : clamp(layer.base.x, 0.0f, 1.0f);
}

GLINT_FN float translucency(IN(MaterialLayer) layer) {
    return clamp(layer.base.y, 0.0f, 1.0f);
}

// An opaque base that passes some of its diffuse light to the back side.
GLINT_FN bool materialIsTranslucent(IN(Material) m) {
    return !materialIsTransmissive(m) && translucency(baseLayer(m)) > 0.0f;
}

// Relative index of a Dielectric base seen from the side of wo. It is taken against the outside
// medium even under coats: parallel layers do not change where refracted light goes (Snell's
// invariant), and coats then only attenuate, through their crossings.
GLINT_FN float dielectricEta(IN(MaterialLayer) layer, float woZ) {
    float eta = layer.parameters.z;
    return woZ > 0.0f ? eta : 1.0f / eta;
}

// Estimated reflectance of an opaque base's lobes from wo: (Lambert, translucency, conductor).
GLINT_FN vec3 opaqueBaseLobeMasses(IN(MaterialLayer) layer, float iorAbove, float cosO) {
    float specular = specularShare(layer);
    float diffuse = layerKind(layer) == kLayerConductor
                        ? 0.0f
                        : (1.0f - specular) * luminance(vec3(layer.color));
    float t = translucency(layer);
    return vec3(diffuse * (1.0f - t), diffuse * t,
                specular * luminance(conductorFresnel(layer, iorAbove, cosO)));
}

// wo.z > 0 for opaque bases (the caller mirrors the frame).
GLINT_FN BsdfLobes evaluateBaseLobes(IN(MaterialLayer) layer, float iorAbove, IN(vec3) wo,
                                     IN(vec3) wi) {
    BsdfLobes lobes = noLobes();
    float alpha = layerAlpha(layer);
    if (isGlassLayer(layer)) {
        float side = wo.z > 0.0f ? 1.0f : -1.0f;
        vec3 f = vec3(dielectricBsdf(mirrorZ(wo, side), mirrorZ(wi, side),
                                     dielectricEta(layer, wo.z), alpha));
        if (wo.z * wi.z > 0.0f)
            lobes.specular = f;
        else
            lobes.transmission = f;
        return lobes;
    }
    float specular = specularShare(layer);
    if (wi.z > 0.0f && specular > 0.0f) {
        vec3 h = normalize(wo + wi);
        lobes.specular = specular * conductorFresnel(layer, iorAbove, dot(wo, h)) *
                         ggxReflection(wo, wi, h, alpha);
    }
    if (layerKind(layer) == kLayerDiffuse) {
        float t = translucency(layer);
        vec3 lambert = (1.0f - specular) * kInvPi * vec3(layer.color);
        if (wi.z > 0.0f)
            lobes.diffuse = (1.0f - t) * lambert;
        else
            lobes.transmission = t * lambert;
    }
    return lobes;
}

GLINT_FN float basePdf(IN(MaterialLayer) layer, float iorAbove, IN(vec3) wo, IN(vec3) wi) {
    float alpha = layerAlpha(layer);
    if (isGlassLayer(layer)) {
        float side = wo.z > 0.0f ? 1.0f : -1.0f;
        return dielectricBsdfPdf(mirrorZ(wo, side), mirrorZ(wi, side), dielectricEta(layer, wo.z),
                                 alpha);
    }
    vec3 masses = opaqueBaseLobeMasses(layer, iorAbove, wo.z);
    float total = masses.x + masses.y + masses.z;
    if (total <= 0.0f)
        return 0.0f;
    float diffuseMass = wi.z > 0.0f ? masses.x : masses.y;
    return (masses.z * ggxReflectionPdf(wo, wi, alpha) + diffuseMass * abs(wi.z) * kInvPi) / total;
}

// `choice` in [0,1) picks the lobe; vec3(0) is an invalid sample.
GLINT_FN vec3 sampleBase(IN(MaterialLayer) layer, float iorAbove, IN(vec3) wo, float choice,
                         IN(vec2) u) {
    float alpha = layerAlpha(layer);
    if (isGlassLayer(layer)) {
        float side = wo.z > 0.0f ? 1.0f : -1.0f;
        vec3 wi =
            sampleDielectricBsdf(mirrorZ(wo, side), dielectricEta(layer, wo.z), alpha, choice, u);
        return mirrorZ(wi, side);
    }
    vec3 masses = opaqueBaseLobeMasses(layer, iorAbove, wo.z);
    float pick = choice * (masses.x + masses.y + masses.z);
    // A lobe with zero mass is never chosen, even when rounding pushes `pick` past the others.
    if (pick < masses.z || masses.x + masses.y <= 0.0f)
        return sampleGgxReflection(wo, alpha, u);
    vec3 wi = sampleCosineHemisphere(u);
    return (pick < masses.z + masses.x || masses.y <= 0.0f) ? wi : mirrorZ(wi, -1.0f);
}

// Estimated reflectance of a base's specular reflection alone from wo (the frame mirrored for
// opaque bases; glass seen from either side).
GLINT_FN float baseReflectionMass(IN(MaterialLayer) layer, float iorAbove, float woZ) {
    if (isGlassLayer(layer))
        return fresnelDielectric(abs(woZ), dielectricEta(layer, woZ));
    return opaqueBaseLobeMasses(layer, iorAbove, woZ).z;
}

GLINT_FN float baseMass(IN(MaterialLayer) layer, float iorAbove, float cosO) {
    if (isGlassLayer(layer))
        return 1.0f;
    vec3 masses = opaqueBaseLobeMasses(layer, iorAbove, cosO);
    return masses.x + masses.y + masses.z;
}

GLINT_SHADING_END

#endif
