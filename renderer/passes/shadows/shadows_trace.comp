#version 460
#extension GL_GOOGLE_include_directive : require
// Shadow visibility per pixel, before denoising: .x the sun's (fraction of shadow rays in its
// cone that escape, or the shadow-map test in raster mode), .y the local lights' (emissive
// triangles and punctual lights: unshadowed-weighted fraction of light samples that are
// visible, the ratio Heitz et al. 2018 combine with an unshadowed estimate), .w 1 where this
// pixel traced this frame.

layout(local_size_x = 8, local_size_y = 8) in;

#include "passes/gbuffer/gbuffer.glsl"
#include "passes/shadows/shadow_map.glsl"
#include "shading/lights.glsl"

layout(binding = GLINT_PASS_BINDING + 0, rgba32ui) uniform readonly uimage2D visibilityTarget;
layout(binding = GLINT_PASS_BINDING + 1, rgba32f) uniform writeonly image2D raw;
layout(binding = GLINT_PASS_BINDING + 2, r32f) uniform readonly image2D shadowMap;

layout(constant_id = 0) const uint kRasterSun = 0u; // 1: the sun by the shadow map

layout(push_constant) uniform Parameters {
    uvec4 rays; // x: rays per pixel per light class, y: pixels per ray (period)
    SunView sun;
} parameters;

const uint kShadowStream = 0x5bd1e995u;

bool occluded(Surface s, vec3 direction, float distance) {
    Ray ray;
    ray.origin = surfaceSpawnOrigin(s, direction);
    ray.tMin = 0.0;
    ray.direction = direction;
    ray.tMax = distance;
    return GLINT_TRACE_ANY(ray);
}

// Percentage-closer filtering over a 4x4 footprint scaled to the sun disc's penumbra at a
// typical blocker distance of a hundredth of the scene's depth, with a slope-scaled bias.
float shadowMapVisibility(Surface s, SceneLights lights) {
    // A face turned away from the sun shadows itself (rays see this; a biased map would not).
    if (dot(s.geometricNormal, parameters.sun.direction.xyz) <= 0.0)
        return 0.0;
    vec3 light = sunLightSpace(parameters.sun, s.position);
    ivec2 size = imageSize(shadowMap);
    vec2 texel = (light.xy * 0.5 + 0.5) * vec2(size);
    float worldPerTexel = 2.0 * parameters.sun.centre.w / float(size.x);
    float cosine = max(dot(s.geometricNormal, parameters.sun.direction.xyz), 0.05);
    float bias = 2.0 * worldPerTexel * sqrt(1.0 - cosine * cosine) / cosine + worldPerTexel;
    float penumbra = 0.02 * parameters.sun.direction.w * tan(acos(lights.sunDirection.w));
    float spread = max(penumbra / worldPerTexel, 1.0);
    float lit = 0.0;
    for (int i = 0; i < 16; ++i) {
        vec2 offset = (vec2(i & 3, i >> 2) - 1.5) / 1.5 * spread;
        ivec2 tap = clamp(ivec2(texel + offset), ivec2(0), size - 1);
        lit += light.z - bias <= imageLoad(shadowMap, tap).x ? 1.0 : 0.0;
    }
    return lit / 16.0;
}

void main() {
    // The dispatch covers the pixels that trace this frame; rate_fill.comp the others.
    ivec2 pixel;
    if (!tracedPixelOfThisInvocation(parameters.rays.y, pixel))
        return;
    uvec4 visibility = imageLoad(visibilityTarget, pixel);
    if (gbufferIsSky(visibility)) {
        imageStore(raw, pixel, vec4(1.0, 1.0, 0.0, 1.0));
        return;
    }
    Surface s = gbufferSurface(visibility, pixel);
    SceneLights lights = sceneLights;
    Rng rng = makeRng(uint(pixel.y * frameSize().x + pixel.x), frame.frame.x, frame.frame.y ^ kShadowStream);
    uint count = parameters.rays.x;

    float sun = 1.0;
    bool hasSun =
        sceneUses(kUsesSun) && lights.probabilities.x > 0.0 && lights.probabilities.y > 0.0;
    if (hasSun && kRasterSun == 1u) {
        sun = shadowMapVisibility(s, lights);
    } else if (hasSun) {
        float visible = 0.0;
        for (uint i = 0u; i < count; ++i) {
            // u.x = 0 selects the sun's cone in sampleLight.
            LightSample l = sampleLight(lights, s.position, vec3(0.0, nextFloat(rng), nextFloat(rng)));
            visible += occluded(s, l.direction, kDistantLight) ? 0.0 : 1.0;
        }
        sun = visible / float(count);
    }

    // The local lights' ratio: unshadowed-weighted visible light over all of it, the emissive
    // triangles' share estimated from `count` samples, each punctual light's exactly by one ray
    // (every ray towards a point sees the same).
    float local = 1.0;
    if (sceneUses(kUsesLocalLights) && lights.probabilities.z > 0.5) {
        float weighted = 0.0;
        float total = 0.0;
        float areaShare = 1.0 - lights.probabilities.x;
        for (uint i = 0u; i < count; ++i) {
            // Rescaled into the local-light class of sampleLight's first coordinate.
            float ux = min(lights.probabilities.x + nextFloat(rng) * areaShare, 0.99999994);
            LightSample l = sampleLight(lights, s.position, vec3(ux, nextFloat(rng), nextFloat(rng)));
            if (!l.valid || l.pdf <= 0.0 || l.delta)
                continue;
            float w = luminance(l.radiance) * max(dot(l.direction, s.normal), 0.0) / l.pdf;
            if (w <= 0.0)
                continue;
            total += w;
            weighted += occluded(s, l.direction, l.distance * (1.0 - 1e-4)) ? 0.0 : w;
        }
        uint first = uint(lights.punctual.x + 0.5);
        uint end = first + uint(lights.punctual.y + 0.5);
        if (end > first) {
            // The samples' sums as estimates of the triangles' light, to add the exact rest to.
            float scale = areaShare / float(count);
            total *= scale;
            weighted *= scale;
        }
        for (uint i = first; i < end; ++i) {
            LightSample l = samplePunctualLight(GLINT_LOCAL_LIGHT(i), s.position, 1.0);
            float w = l.valid ? luminance(l.radiance) * max(dot(l.direction, s.normal), 0.0) : 0.0;
            if (w <= 0.0)
                continue;
            total += w;
            weighted += occluded(s, l.direction, l.distance * (1.0 - 1e-4)) ? 0.0 : w;
        }
        local = total > 0.0 ? weighted / total : 1.0;
    }
    imageStore(raw, pixel, vec4(sun, local, 0.0, 1.0));
}
