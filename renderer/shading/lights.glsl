// Light sampling for next-event estimation, shared by every tracer. Two classes of light,
// chosen with the probabilities in SceneLights: distant light (environment, sampled uniformly,
// mixed with the sun disc, sampled uniformly in its cone: one mixture over directions) and local
// lights (emissive triangles and punctual lights, chosen by power from one CDF). The pdfs are
// what multiple importance sampling weighs BSDF-sampled paths against; punctual lights are
// delta lights that no BSDF sample reaches. The includer provides GLINT_LIGHTS() -> SceneLights,
// GLINT_LOCAL_LIGHT(i) -> LocalLight, GLINT_TRIANGLE(i), GLINT_MATERIAL_TEXTURES(i) and
// texture.glsl's accessors.
#ifndef GLINT_SHADING_LIGHTS_GLSL
#define GLINT_SHADING_LIGHTS_GLSL

#include "shading/sampling.glsl"
#include "shading/scene_features.glsl"
#include "shading/scene_layout.glsl"
#include "shading/sky.glsl"
#include "shading/texture.glsl"

GLINT_SHADING_BEGIN

struct LightSample {
    vec3 direction; // unit, from the shaded point
    float distance; // to the sampled point; a huge value for distant light
    vec3 radiance;  // arriving along -direction if unoccluded
    float pdf;      // solid angle, including the choice of class; for a delta light the
                    // probability of choosing it, and `radiance` the irradiance it gives
                    // normal to `direction`
    bool valid;
    bool distant; // the environment or the sun
    bool delta;   // a punctual light: no BSDF sample reaches it, so no MIS
};

const float kDistantLight = 3.0e38f;

GLINT_FN bool insideSun(IN(SceneLights) lights, IN(vec3) direction) {
    return sceneUses(kUsesSun) && lights.probabilities.y > 0.0f &&
           dot(direction, vec3(lights.sunDirection)) >= lights.sunDirection.w;
}

// Radiance of the environment (sky or constant) without the sun disc.
GLINT_FN vec3 environmentRadiance(IN(SceneLights) lights, IN(vec3) direction) {
    if (sceneUses(kUsesGradientSky) && lights.probabilities.w > 0.5f) {
        GradientSky sky =
            GradientSky(vec3(lights.skyZenith), vec3(lights.skyHorizon), vec3(lights.skyGround));
        return gradientSkyRadiance(sky, direction);
    }
    return vec3(lights.environment);
}

// Radiance arriving from a direction that leaves the scene: environment plus sun disc.
GLINT_FN vec3 escapedRadiance(IN(SceneLights) lights, IN(vec3) direction) {
    vec3 radiance = environmentRadiance(lights, direction);
    if (insideSun(lights, direction))
        radiance += vec3(lights.sunRadiance);
    return radiance;
}

GLINT_FN float distantLightPdf(IN(SceneLights) lights, IN(vec3) direction) {
    float pdf = (1.0f - lights.probabilities.y) / (4.0f * kPi);
    if (insideSun(lights, direction))
        pdf += lights.probabilities.y / lights.sunRadiance.w;
    return lights.probabilities.x * pdf;
}

// Solid-angle pdf of sampling the point `onLight` (unit normal `lightNormal`) of emissive
// triangle `emissiveIndex` from `point`.
GLINT_FN float areaLightPdf(GLINT_SCENE_PARAMS IN(SceneLights) lights, IN(vec3) point,
                            IN(vec3) onLight, IN(vec3) lightNormal, float emissiveIndex) {
    if (!sceneUses(kUsesLocalLights) || emissiveIndex < 0.0f)
        return 0.0f;
    uint index = uint(emissiveIndex + 0.5f);
    LocalLight light = GLINT_LOCAL_LIGHT(index);
    float previous = index == 0u ? 0.0f : GLINT_LOCAL_LIGHT(index - 1u).info.x;
    vec3 toLight = onLight - point;
    float distanceSquared = dot(toLight, toLight);
    float cosLight = abs(dot(lightNormal, toLight)) / sqrt(distanceSquared);
    if (cosLight <= 0.0f)
        return 0.0f;
    return (1.0f - lights.probabilities.x) * (light.info.x - previous) / light.emission.w *
           distanceSquared / cosLight;
}

// A direction uniformly inside the sun's cone: density 1 / sunRadiance.w (its solid angle).
GLINT_FN vec3 sampleSunDirection(IN(SceneLights) lights, IN(vec2) u) {
    vec3 sun = vec3(lights.sunDirection);
    vec3 t;
    vec3 b;
    orthonormalBasis(sun, t, b);
    vec3 local = sampleUniformCone(u, lights.sunDirection.w);
    return normalize(local.x * t + local.y * b + local.z * sun);
}

// glTF's recommended falloff: inverse square, windowed to reach zero at the range, and for a
// spot a smooth step between the inner and outer cone.
GLINT_FN float punctualAttenuation(IN(LocalLight) light, IN(vec3) fromLight, float distance) {
    float attenuation = 1.0f / (distance * distance);
    if (light.position.w > 0.0f) {
        float ratio = distance / light.position.w;
        attenuation *= clamp(1.0f - ratio * ratio * ratio * ratio, 0.0f, 1.0f);
    }
    if (light.info.w == kLightSpot) {
        float cosOuter = light.axis.w;
        float scale = 1.0f / max(light.emission.w - cosOuter, 1e-3f);
        float cone = clamp((dot(fromLight, vec3(light.axis)) - cosOuter) * scale, 0.0f, 1.0f);
        attenuation *= cone * cone;
    }
    return attenuation;
}

// The punctual light `light`, chosen with `probability`, seen from `point`.
GLINT_FN LightSample samplePunctualLight(IN(LocalLight) light, IN(vec3) point, float probability) {
    LightSample s;
    s.distant = false;
    s.delta = true;
    s.pdf = probability;
    if (light.info.w == kLightDirectional) {
        s.direction = -vec3(light.axis);
        s.distance = kDistantLight;
        s.radiance = vec3(light.emission);
        s.valid = probability > 0.0f;
        return s;
    }
    vec3 toLight = vec3(light.position) - point;
    s.distance = length(toLight);
    s.direction = s.distance > 0.0f ? toLight / s.distance : vec3(0.0f, 0.0f, 1.0f);
    s.radiance = s.distance > 0.0f
                     ? vec3(light.emission) * punctualAttenuation(light, -s.direction, s.distance)
                     : vec3(0.0f);
    s.valid = probability > 0.0f && s.distance > 0.0f;
    return s;
}

GLINT_FN LightSample sampleLight(GLINT_SCENE_PARAMS IN(SceneLights) lights, IN(vec3) point,
                                 IN(vec3) u) {
    LightSample s;
    s.valid = false;
    s.distant = false;
    s.delta = false;
    s.pdf = 0.0f;
    s.distance = 0.0f;
    s.radiance = vec3(0.0f);
    s.direction = vec3(0.0f, 0.0f, 1.0f);
    if (u.x < lights.probabilities.x) {
        // Rescaled, u.x is again uniform within the chosen class.
        float v = u.x / lights.probabilities.x;
        vec3 direction;
        if (sceneUses(kUsesSun) && v < lights.probabilities.y) {
            direction = sampleSunDirection(lights, vec2(u.y, u.z));
        } else {
            direction = sampleUniformSphere(vec2(u.y, u.z));
        }
        s.direction = direction;
        s.distance = kDistantLight;
        s.radiance = escapedRadiance(lights, direction);
        s.pdf = distantLightPdf(lights, direction);
        s.valid = true;
        s.distant = true;
        return s;
    }
    uint count = sceneUses(kUsesLocalLights) ? uint(lights.probabilities.z + 0.5f) : 0u;
    if (count == 0u)
        return s;
    float v = (u.x - lights.probabilities.x) / (1.0f - lights.probabilities.x);
    // First local light whose cumulative probability reaches v.
    uint low = 0u;
    uint high = count - 1u;
    while (low < high) {
        uint middle = (low + high) / 2u;
        if (GLINT_LOCAL_LIGHT(middle).info.x < v)
            low = middle + 1u;
        else
            high = middle;
    }
    LocalLight light = GLINT_LOCAL_LIGHT(low);
    if (light.info.w != kLightTriangle) {
        float previous = low == 0u ? 0.0f : GLINT_LOCAL_LIGHT(low - 1u).info.x;
        return samplePunctualLight(light, point,
                                   (1.0f - lights.probabilities.x) * (light.info.x - previous));
    }
    TriangleData triangle = GLINT_TRIANGLE(uint(light.info.y + 0.5f));
    vec3 a = vec3(triangle.position0);
    vec3 b = vec3(triangle.position1);
    vec3 c = vec3(triangle.position2);
    float su = sqrt(u.y);
    vec3 onLight = (1.0f - su) * a + su * (1.0f - u.z) * b + su * u.z * c;
    vec3 normal = normalize(cross(b - a, c - a));
    vec3 toLight = onLight - point;
    float distance = length(toLight);
    if (distance <= 0.0f)
        return s;
    s.direction = toLight / distance;
    bool front = dot(normal, s.direction) < 0.0f;
    if (!front && light.info.z < 0.5f)
        return s;
    s.pdf = areaLightPdf(GLINT_SCENE_ARGS lights, point, onLight, normal, float(low));
    s.distance = distance;
    s.radiance = vec3(light.emission);
    int emissionTexture = GLINT_MATERIAL_TEXTURES(uint(triangle.info.x + 0.5f)).coatAndEmission.x;
    if (emissionTexture >= 0) {
        vec2 uv = triangleTexcoord(triangle, vec2(su * (1.0f - u.z), su * u.z));
        s.radiance *= vec3(sampleTexture(GLINT_SCENE_ARGS emissionTexture, uv));
    }
    s.valid = s.pdf > 0.0f;
    return s;
}

GLINT_SHADING_END

#endif
