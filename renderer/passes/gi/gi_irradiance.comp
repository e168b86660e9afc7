#version 460
#extension GL_GOOGLE_include_directive : require
// Folds an update's rays into each probe's spherical harmonics, one invocation per
// (coefficient, probe): the projection of the rays' radiance (4 pi / n per ray, the directions
// being evenly spread), blended into the history with the update's weight.

layout(local_size_x = 8, local_size_y = 8) in;

#include "pipeline/frame_bindings.glsl"
#define GLINT_GI_CACHE_BINDING GLINT_PASS_BINDING
#include "passes/gi/gi_cache.glsl"

layout(binding = GLINT_PASS_BINDING + 2, rgba32f) uniform readonly image2D probeRays;

void main() {
    uint k = gl_GlobalInvocationID.x;
    int probe = int(gl_GlobalInvocationID.y);
    if (k >= kShCoefficients || probe >= parameters.counts.w)
        return;
    uint n = parameters.sizes.x;
    vec3 projection = vec3(0.0);
    for (uint r = 0u; r < n; ++r)
        projection += imageLoad(probeRays, ivec2(r, probe)).rgb * shBasis(k, cacheRayDirection(r));
    projection *= 4.0 * kPi / float(n);
    ivec2 texel = ivec2(probe, k);
    // The history is undefined before the first update: replaced, not blended.
    vec3 blended = parameters.sizes.z != 0u
                       ? mix(imageLoad(probeIrradiance, texel).rgb, projection, parameters.tuning.x)
                       : projection;
    imageStore(probeIrradiance, texel, vec4(blended, 0.0));
}
