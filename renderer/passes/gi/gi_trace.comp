#version 460
#extension GL_GOOGLE_include_directive : require
// The rays of one cache update, one invocation per (ray, probe): each probe sends its rays
// in a spherical Fibonacci set, rotated anew each update. A hit reports the light it sends back
// except its own emission (emitters seen straight from a pixel are the lighting pass's direct
// light): one light sample with its shadow ray, and what its diffuse lobe reflects of the
// cache's irradiance there, which gives the cache its further bounces from update to update.
// What its specular and transmission lobes pass on is left to gi_follow.comp: this stage
// writes the BSDF sample to follow. A miss reports nothing (the sky seen from a pixel is
// direct light too).
// Output: radiance, distance to the hit (kDistantLight on a miss); the sample to follow
// (origin, pdf; direction; weight, 0 for none).

layout(local_size_x = 8, local_size_y = 8) in;

#include "pipeline/frame_bindings.glsl"
#include "shading/path_tracer.glsl"
#define GLINT_GI_CACHE_BINDING GLINT_PASS_BINDING
#include "passes/gi/gi_cache.glsl"

layout(binding = GLINT_PASS_BINDING + 2, rgba32f) uniform image2D probeRays;
layout(binding = GLINT_PASS_BINDING + 3, rgba32f) uniform writeonly image2D probeFollow;

void storeNothingToFollow(uint rayIndex, int probe) {
    imageStore(probeFollow, ivec2(3u * rayIndex + 2u, probe), vec4(0.0));
}

void main() {
    uint rayIndex = gl_GlobalInvocationID.x;
    int probe = int(gl_GlobalInvocationID.y);
    if (rayIndex >= parameters.sizes.x || probe >= parameters.counts.w)
        return;
    ProbeGrid g = cacheGrid();
    Ray ray;
    ray.origin = probePosition(g, probeCell(g, probe));
    ray.direction = cacheRayDirection(rayIndex);
    ray.tMin = 0.0;
    ray.tMax = kDistantLight;
    Hit hit = GLINT_TRACE_CLOSEST(ray);
    storeNothingToFollow(rayIndex, probe);
    if (hit.instance == kNoHit) {
        imageStore(probeRays, ivec2(rayIndex, probe), vec4(0.0, 0.0, 0.0, kDistantLight));
        return;
    }
    Surface s = surfaceAt(ray, hit);
    vec3 wo = -ray.direction;
    vec3 woLocal = surfaceToLocal(s, wo);
    Rng rng = probeRayRng(probe, rayIndex);
    uint rays = 0u;
    float misWeight;
    BsdfLobes light = directLightSample(sceneLights, s, wo, rng, rays, false, misWeight);
    // The diffuse lobe takes its indirect light from the cache, so its light sample is whole;
    // the other lobes follow their BSDF sample into lights too.
    vec3 radiance = light.diffuse + (light.specular + light.transmission) * misWeight;
    vec3 albedo = diffuseAlbedo(s.material, woLocal, 1u, rng);
    radiance += albedo * kInvPi * cacheIrradiance(s.position, s.normal, wo);
    imageStore(probeRays, ivec2(rayIndex, probe), vec4(radiance, hit.t));
    if (parameters.tracing.x == 0u || materialIsLambertian(s.material))
        return;
    BsdfLobes f;
    BsdfSample b = sampleBsdfLobes(s.material, woLocal, nextFloat3(rng), f);
    BsdfLobes shares = lobeShares(f);
    vec3 weight = b.weight * (shares.specular + shares.transmission);
    if (!b.valid || isBlack(weight))
        return;
    vec3 direction = normalize(surfaceToWorld(s, b.wi));
    ivec2 texel = ivec2(3u * rayIndex, probe);
    imageStore(probeFollow, texel, vec4(surfaceSpawnOrigin(s, direction), b.pdf));
    imageStore(probeFollow, texel + ivec2(1, 0), vec4(direction, 0.0));
    imageStore(probeFollow, texel + ivec2(2, 0), vec4(weight, 1.0));
}
