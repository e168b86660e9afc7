#version 460
#extension GL_GOOGLE_include_directive : require
// Folds an update's ray distances into each probe's octahedral distance tile, one invocation
// per texel: mean and mean square of the distances of the rays near the texel's direction
// (weights cos^sharpness), each clamped to the largest distance the visibility keeps, blended
// into the history with the update's weight.

layout(local_size_x = 8, local_size_y = 8) in;

#include "pipeline/frame_bindings.glsl"
#define GLINT_GI_CACHE_BINDING GLINT_PASS_BINDING
#include "passes/gi/gi_cache.glsl"

layout(binding = GLINT_PASS_BINDING + 2, rgba32f) uniform readonly image2D probeRays;

// The probe's rays (direction, clamped distance), loaded once per workgroup: an 8x8 workgroup
// lies inside one probe's tile (tiles are 16 texels wide).
const uint kMaxRays = 512u;
shared vec4 rays[kMaxRays];

void main() {
    ivec2 texel = ivec2(gl_GlobalInvocationID.xy);
    int size = int(parameters.sizes.y);
    ivec2 tileOrigin = ivec2(gl_WorkGroupID.xy * gl_WorkGroupSize.xy) / size;
    int probe = tileOrigin.y * int(kAtlasProbesPerRow) + tileOrigin.x;
    if (probe >= parameters.counts.w)
        return;
    uint count = min(parameters.sizes.x, kMaxRays);
    for (uint r = gl_LocalInvocationIndex; r < count; r += 64u) {
        float d = min(imageLoad(probeRays, ivec2(r, probe)).a, parameters.tuning.z);
        rays[r] = vec4(cacheRayDirection(r), d);
    }
    barrier();
    vec3 direction = octahedralTexelDirection(texel % size, size);
    vec3 sums = vec3(0.0); // weight, weight x distance, weight x distance^2
    for (uint r = 0u; r < count; ++r) {
        float c = dot(direction, rays[r].xyz);
        if (c <= 0.0)
            continue;
        float w = pow(c, parameters.tuning.w);
        float d = rays[r].w;
        sums += w * vec3(1.0, d, d * d);
    }
    bool history = parameters.sizes.z != 0u;
    vec2 previous = history ? imageLoad(probeDistance, texel).xy : vec2(0.0);
    float far = parameters.tuning.z;
    // No ray near the texel's direction: nothing learned there this update.
    vec2 moments = sums.x > 0.0 ? sums.yz / sums.x : (history ? previous : vec2(far, far * far));
    vec2 blended = history ? mix(previous, moments, parameters.tuning.x) : moments;
    imageStore(probeDistance, texel, vec4(blended, 0.0, 0.0));
}
