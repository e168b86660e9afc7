// Direct lighting of a surface for the hybrid renderer, split by light so each term can take
// its visibility from a screen-space signal (denoised shadow and AO buffers) instead of rays of
// its own. The BSDF, light sampling and pdfs are the path tracer's. The terms evaluate the lobes
// they are given, leaving out those other passes render. The includer provides the accessors of
// surface.glsl and lights.glsl.
#ifndef GLINT_SHADING_HYBRID_LIGHTING_GLSL
#define GLINT_SHADING_HYBRID_LIGHTING_GLSL

#include "shading/lights.glsl"
#include "shading/surface.glsl"

GLINT_SHADING_BEGIN

// Which lobes of f a lighting term evaluates: the lighting pass leaves out those another pass
// renders (the specular reflection lobe while `reflections` is on, the transmission lobe of
// glass while `transparency` is on, of translucent surfaces while `translucency` is on).
const uint kLobeDiffuse = 1u;
const uint kLobeSpecular = 2u;
const uint kLobeTransmission = 4u;
const uint kAllLobes = 7u;

GLINT_FN vec3 selectedLobes(IN(BsdfLobes) f, uint lobes) {
    vec3 sum = vec3(0.0f);
    if ((lobes & kLobeDiffuse) != 0u)
        sum += f.diffuse;
    if ((lobes & kLobeSpecular) != 0u)
        sum += f.specular;
    if ((lobes & kLobeTransmission) != 0u)
        sum += f.transmission;
    return sum;
}

GLINT_FN vec3 lightingBsdf(IN(Material) m, IN(vec3) woLocal, IN(vec3) wiLocal, uint lobes) {
    BsdfLobes f = evaluateBsdfLobes(m, woLocal, wiLocal);
    return lobes == kAllLobes ? lobeSum(f) : selectedLobes(f, lobes);
}

// The sun as a point-like source of its disc's irradiance, towards `wo`, unshadowed.
GLINT_FN vec3 sunLighting(IN(SceneLights) lights, IN(Surface) s, IN(vec3) wo, uint lobes) {
    if (!sceneUses(kUsesSun) || lights.probabilities.x <= 0.0f || lights.probabilities.y <= 0.0f)
        return vec3(0.0f);
    vec3 wi = vec3(lights.sunDirection);
    vec3 wiLocal = surfaceToLocal(s, wi);
    vec3 f = lightingBsdf(s.material, surfaceToLocal(s, wo), wiLocal, lobes);
    // Radiance times the disc's solid angle: the irradiance of the disc the path tracer samples.
    return f * abs(wiLocal.z) * vec3(lights.sunRadiance) * lights.sunRadiance.w;
}

// The punctual lights' unshadowed contribution, each light evaluated exactly (they are few,
// and a sample of one per pixel would be noise the ratio estimator does not remove).
GLINT_FN vec3 punctualLighting(GLINT_SCENE_PARAMS IN(SceneLights) lights, IN(Surface) s,
                               IN(vec3) wo, uint lobes) {
    vec3 sum = vec3(0.0f);
    uint first = uint(lights.punctual.x + 0.5f);
    uint end = sceneUses(kUsesLocalLights) ? first + uint(lights.punctual.y + 0.5f) : first;
    vec3 woLocal = surfaceToLocal(s, wo);
    for (uint i = first; i < end; ++i) {
        LightSample l = samplePunctualLight(GLINT_LOCAL_LIGHT(i), s.position, 1.0f);
        if (!l.valid)
            continue;
        vec3 wiLocal = surfaceToLocal(s, l.direction);
        sum += lightingBsdf(s.material, woLocal, wiLocal, lobes) * abs(wiLocal.z) * l.radiance;
    }
    return sum;
}

// One-sample estimate of the emissive triangles' unshadowed contribution (a punctual light
// drawn from the shared CDF contributes nothing here: punctualLighting adds it).
GLINT_FN vec3 areaLighting(GLINT_SCENE_PARAMS IN(SceneLights) lights, IN(Surface) s, IN(vec3) wo,
                           IN(vec3) u, uint lobes) {
    if (!sceneUses(kUsesLocalLights) || lights.probabilities.z < 0.5f)
        return vec3(0.0f);
    float share = 1.0f - lights.probabilities.x;
    // Rescaled into the area-light class of sampleLight's first coordinate.
    float ux = min(lights.probabilities.x + u.x * share, 0.99999994f);
    LightSample l = sampleLight(GLINT_SCENE_ARGS lights, s.position, vec3(ux, u.y, u.z));
    if (!l.valid || l.pdf <= 0.0f || l.delta)
        return vec3(0.0f);
    vec3 wiLocal = surfaceToLocal(s, l.direction);
    vec3 f = lightingBsdf(s.material, surfaceToLocal(s, wo), wiLocal, lobes);
    return f * abs(wiLocal.z) * l.radiance * (share / l.pdf);
}

// One BSDF-sampled estimate of the environment's (sky without sun) unshadowed contribution.
GLINT_FN vec3 skyLighting(IN(SceneLights) lights, IN(Surface) s, IN(vec3) wo, IN(vec3) u,
                          uint lobes) {
    BsdfLobes f;
    BsdfSample b = sampleBsdfLobes(s.material, surfaceToLocal(s, wo), u, f);
    if (!b.valid)
        return vec3(0.0f);
    vec3 weight = lobes == kAllLobes ? b.weight : selectedLobes(f, lobes) * (abs(b.wi.z) / b.pdf);
    return weight * environmentRadiance(lights, normalize(surfaceToWorld(s, b.wi)));
}

// Light reaching the surface through its specular reflection lobe by one light sample (the
// path tracer's light sampling), MIS-weighted against the reflection rays, which reach the same
// lights themselves (path_tracer.glsl's firstRayPdf). `visibility`: the sun's, the area lights'
// and the sky's (shadow and AO signals). A near-mirror shows the sun disc through its rays, a
// rough surface its highlight through this sample. Punctual lights, which no ray reaches, are
// added exactly (times the local lights' visibility) instead of being sampled. `lobes`: the
// surface's specularLobes seen from wo, for the reflection rays' pdf.
GLINT_FN vec3 specularLightSample(GLINT_SCENE_PARAMS IN(SceneLights) lights, IN(Surface) s,
                                  IN(vec3) wo, IN(SpecularLobes) lobes, IN(vec3) u,
                                  IN(vec3) visibility) {
    vec3 punctual = punctualLighting(GLINT_SCENE_ARGS lights, s, wo, kLobeSpecular) * visibility.y;
    LightSample l = sampleLight(GLINT_SCENE_ARGS lights, s.position, u);
    if (!l.valid || l.pdf <= 0.0f || l.delta)
        return punctual;
    vec3 woLocal = surfaceToLocal(s, wo);
    vec3 wiLocal = surfaceToLocal(s, l.direction);
    vec3 f = evaluateBsdfLobes(s.material, woLocal, wiLocal).specular;
    float weight = powerHeuristic(l.pdf, specularLobesPdf(lobes, wiLocal));
    float visible =
        !l.distant ? visibility.y : (insideSun(lights, l.direction) ? visibility.x : visibility.z);
    return punctual + f * abs(wiLocal.z) * l.radiance * (weight * visible / l.pdf);
}

GLINT_SHADING_END

#endif
