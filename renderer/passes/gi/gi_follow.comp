#version 460
#extension GL_GOOGLE_include_directive : require
// What the specular and transmission lobes of the cache rays' hits pass on (the sky in a
// mirror, the light through glass): the BSDF sample gi_trace.comp chose, followed by the path
// tracer's estimator for `gi.depth` vertices, its lights MIS-weighted against the hit's light
// sample, added to the ray's radiance. A stage of its own, so that the tracing of diffuse
// hits stays small; skipped where every material of the scene is Lambertian.

layout(local_size_x = 8, local_size_y = 8) in;

#include "pipeline/frame_bindings.glsl"
#include "shading/path_tracer.glsl"
#define GLINT_GI_CACHE_BINDING GLINT_PASS_BINDING
#include "passes/gi/gi_cache.glsl"

layout(binding = GLINT_PASS_BINDING + 2, rgba32f) uniform image2D probeRays;
layout(binding = GLINT_PASS_BINDING + 3, rgba32f) uniform readonly image2D probeFollow;

void main() {
    uint rayIndex = gl_GlobalInvocationID.x;
    int probe = int(gl_GlobalInvocationID.y);
    if (rayIndex >= parameters.sizes.x || probe >= parameters.counts.w)
        return;
    ivec2 texel = ivec2(3u * rayIndex, probe);
    vec4 weight = imageLoad(probeFollow, texel + ivec2(2, 0));
    if (weight.w == 0.0)
        return;
    vec4 origin = imageLoad(probeFollow, texel);
    Ray ray;
    ray.origin = origin.xyz;
    ray.direction = imageLoad(probeFollow, texel + ivec2(1, 0)).xyz;
    ray.tMin = 0.0;
    ray.tMax = kDistantLight;
    // A stream of its own: the trace stage's draws are not repeated.
    Rng rng = probeRayRng(probe, rayIndex ^ 0x80000000u);
    uint rays = 0u;
    PathRadiance path = traceRadiance(ray, rng, parameters.tracing.x, rays, origin.w);
    ivec2 rayTexel = ivec2(rayIndex, probe);
    vec4 stored = imageLoad(probeRays, rayTexel);
    imageStore(probeRays, rayTexel, vec4(stored.rgb + weight.rgb * pathTotal(path), stored.a));
}
