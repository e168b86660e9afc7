#version 460
#extension GL_GOOGLE_include_directive : require
// Folds an update's rays into each probe's spherical harmonics, one invocation per probe: the
// projection of the rays' radiance (4 pi / n per ray, the directions being evenly spread),
// blended into the history with the update's weight. Where the probe's irradiance changed by
// more than the change threshold (an object or a light moved), the weight rises towards 1/2,
// so the cache follows the change in a few frames instead of 1 / (1 - hysteresis).

layout(local_size_x = 8, local_size_y = 8) in;

#include "pipeline/frame_bindings.glsl"
#define GLINT_GI_CACHE_BINDING GLINT_PASS_BINDING
#include "passes/gi/gi_cache.glsl"
#include "shading/color.glsl"

layout(binding = GLINT_PASS_BINDING + 2, rgba32f) uniform readonly image2D probeRays;

void main() {
    int probe = int(gl_GlobalInvocationID.y * 8u + gl_GlobalInvocationID.x);
    if (probe >= parameters.counts.w)
        return;
    uint n = parameters.sizes.x;
    vec3 projection[kShCoefficients];
    for (uint k = 0u; k < kShCoefficients; ++k)
        projection[k] = vec3(0.0);
    for (uint r = 0u; r < n; ++r) {
        vec3 radiance = imageLoad(probeRays, ivec2(r, probe)).rgb;
        vec3 direction = cacheRayDirection(r);
        for (uint k = 0u; k < kShCoefficients; ++k)
            projection[k] += radiance * shBasis(k, direction);
    }
    // The history is undefined before the first update: replaced, not blended.
    bool valid = parameters.sizes.z != 0u;
    float weight = valid ? parameters.tuning.x : 1.0;
    if (valid) {
        float before = luminance(imageLoad(probeIrradiance, ivec2(probe, 0)).rgb);
        float now = luminance(projection[0] * (4.0 * kPi / float(n)));
        float change = abs(now - before) / max(max(before, now), 1e-6);
        float threshold = uintBitsToFloat(parameters.tracing.y);
        weight = mix(weight, max(weight, 0.5), smoothstep(threshold, 2.0 * threshold, change));
    }
    for (uint k = 0u; k < kShCoefficients; ++k) {
        ivec2 texel = ivec2(probe, k);
        vec3 update = projection[k] * (4.0 * kPi / float(n));
        vec3 blended = valid ? mix(imageLoad(probeIrradiance, texel).rgb, update, weight) : update;
        imageStore(probeIrradiance, texel, vec4(blended, 0.0));
    }
}
