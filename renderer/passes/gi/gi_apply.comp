#version 460
#extension GL_GOOGLE_include_directive : require
// Diffuse global illumination of every G-buffer pixel from the probe cache: the diffuse lobe's
// albedo (`gi.albedo_samples` of its own lobe) times the cache's irradiance / pi, added to the
// colour and kept as the GI component.

layout(local_size_x = 8, local_size_y = 8) in;

#include "passes/gbuffer/gbuffer.glsl"
#define GLINT_GI_CACHE_BINDING (GLINT_PASS_BINDING + 3)
#include "passes/gi/gi_cache.glsl"

layout(binding = GLINT_PASS_BINDING + 0, rgba32ui) uniform readonly uimage2D visibilityTarget;
layout(binding = GLINT_PASS_BINDING + 1, rgba32f) uniform image2D hdrColor;
layout(binding = GLINT_PASS_BINDING + 2, rgba32f) uniform writeonly image2D giResult;

// Samples of the diffuse lobe per pixel and frame (`gi.albedo_samples`).
layout(constant_id = 0) const uint kAlbedoSamples = 4u;

const uint kGiApplyStream = 0x5e0f2b97u;

void main() {
    ivec2 pixel = ivec2(gl_GlobalInvocationID.xy);
    if (outsideFrame(pixel))
        return;
    uvec4 visibility = imageLoad(visibilityTarget, pixel);
    if (gbufferIsSky(visibility)) {
        imageStore(giResult, pixel, vec4(0.0));
        return;
    }
    Surface s = gbufferSurface(visibility, pixel);
    vec3 wo = -gbufferViewDirection(pixel);
    Rng rng = makeRng(uint(pixel.y * frameSize().x + pixel.x), frame.frame.x,
                      frame.frame.y ^ kGiApplyStream);
    vec3 albedo = diffuseAlbedo(s.material, surfaceToLocal(s, wo), kAlbedoSamples, rng);
    vec3 gi = albedo * kInvPi * cacheIrradiance(s.position, s.normal, wo);
    imageStore(giResult, pixel, vec4(gi, 1.0));
    imageStore(hdrColor, pixel, imageLoad(hdrColor, pixel) + vec4(gi, 0.0));
}
