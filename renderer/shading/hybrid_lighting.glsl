// Direct lighting of a surface for the hybrid renderer, split by light so each term can take
// its visibility from a screen-space signal (denoised shadow and AO buffers) instead of rays of
// its own. The BSDF, light sampling and pdfs are the path tracer's. The includer provides the
// accessors of surface.glsl and lights.glsl.
#ifndef GLINT_SHADING_HYBRID_LIGHTING_GLSL
#define GLINT_SHADING_HYBRID_LIGHTING_GLSL

#include "shading/lights.glsl"
#include "shading/surface.glsl"

GLINT_SHADING_BEGIN

// The sun as a point-like source of its disc's irradiance, towards `wo`, unshadowed.
GLINT_FN vec3 sunLighting(IN(SceneLights) lights, IN(Surface) s, IN(vec3) wo) {
    if (lights.probabilities.x <= 0.0f || lights.probabilities.y <= 0.0f)
        return vec3(0.0f);
    vec3 wi = vec3(lights.sunDirection);
    vec3 wiLocal = surfaceToLocal(s, wi);
    vec3 f = evaluateBsdf(s.material, surfaceToLocal(s, wo), wiLocal);
    // Radiance times the disc's solid angle: the irradiance of the disc the path tracer samples.
    return f * abs(wiLocal.z) * vec3(lights.sunRadiance) * lights.sunRadiance.w;
}

// One-sample estimate of the area lights' unshadowed contribution.
GLINT_FN vec3 areaLighting(GLINT_SCENE_PARAMS IN(SceneLights) lights, IN(Surface) s,
                           IN(vec3) wo, IN(vec3) u) {
    if (lights.probabilities.z < 0.5f)
        return vec3(0.0f);
    float share = 1.0f - lights.probabilities.x;
    // Rescaled into the area-light class of sampleLight's first coordinate.
    float ux = min(lights.probabilities.x + u.x * share, 0.99999994f);
    LightSample l = sampleLight(GLINT_SCENE_ARGS lights, s.position, vec3(ux, u.y, u.z));
    if (!l.valid || l.pdf <= 0.0f)
        return vec3(0.0f);
    vec3 wiLocal = surfaceToLocal(s, l.direction);
    vec3 f = evaluateBsdf(s.material, surfaceToLocal(s, wo), wiLocal);
    return f * abs(wiLocal.z) * l.radiance * (share / l.pdf);
}

// One BSDF-sampled estimate of the environment's (sky without sun) unshadowed contribution.
GLINT_FN vec3 skyLighting(IN(SceneLights) lights, IN(Surface) s, IN(vec3) wo, IN(vec3) u) {
    BsdfSample b = sampleBsdf(s.material, surfaceToLocal(s, wo), u);
    if (!b.valid)
        return vec3(0.0f);
    return b.weight * environmentRadiance(lights, normalize(surfaceToWorld(s, b.wi)));
}

GLINT_SHADING_END

#endif
