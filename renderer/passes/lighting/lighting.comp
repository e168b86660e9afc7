#version 460
#extension GL_GOOGLE_include_directive : require
// Direct lighting of every G-buffer pixel with its full layered material: emission, the sun
// times its shadow visibility, area lights (unshadowed estimate times their visibility ratio)
// and the sky times the ambient occlusion. Pixels with no surface show the sky and sun disc.

layout(local_size_x = 8, local_size_y = 8) in;

#include "passes/gbuffer/gbuffer.glsl"
#include "shading/hybrid_lighting.glsl"

layout(binding = GLINT_PASS_BINDING + 0, rgba32ui) uniform readonly uimage2D visibilityTarget;
layout(binding = GLINT_PASS_BINDING + 1, rgba32f) uniform readonly image2D shadows;
layout(binding = GLINT_PASS_BINDING + 2, rgba32f) uniform readonly image2D occlusion;
layout(binding = GLINT_PASS_BINDING + 3, rgba32f) uniform readonly image2D motion;
layout(binding = GLINT_PASS_BINDING + 4, rgba32f) uniform writeonly image2D hdrColor;

layout(constant_id = 0) const uint kHasShadows = 0u;
layout(constant_id = 1) const uint kHasAo = 0u;

layout(push_constant) uniform Parameters {
    uvec4 samples; // x: area-light samples, y: sky samples, z: view (0 final, 1 sun visibility,
                   // 2 area visibility, 3 ao, 4 shading normal, 5 motion)
} parameters;

const uint kLightingStream = 0x68e31da4u;

void main() {
    ivec2 pixel = ivec2(gl_GlobalInvocationID.xy);
    if (outsideFrame(pixel))
        return;
    uvec4 visibility = imageLoad(visibilityTarget, pixel);
    vec3 direction = gbufferViewDirection(pixel);
    SceneLights lights = sceneLights;
    vec4 shadow = kHasShadows == 1u ? imageLoad(shadows, pixel) : vec4(1.0);
    float ao = kHasAo == 1u ? imageLoad(occlusion, pixel).x : 1.0;
    uint view = parameters.samples.z;
    if (view == 1u || view == 2u || view == 3u) {
        imageStore(hdrColor, pixel, vec4(vec3(view == 1u ? shadow.x : (view == 2u ? shadow.y : ao)), 1.0));
        return;
    }
    if (view == 5u) {
        imageStore(hdrColor, pixel, vec4(imageLoad(motion, pixel).xy, 0.0, 1.0));
        return;
    }
    if (gbufferIsSky(visibility)) {
        imageStore(hdrColor, pixel, vec4(view == 4u ? vec3(0.0) : escapedRadiance(lights, direction), 1.0));
        return;
    }
    Surface s = gbufferSurface(visibility, pixel);
    if (view == 4u) {
        imageStore(hdrColor, pixel, vec4(s.normal, 1.0));
        return;
    }
    vec3 wo = -direction;
    Rng rng = makeRng(uint(pixel.y * frameSize().x + pixel.x), frame.frame.x,
                      frame.frame.y ^ kLightingStream);
    vec3 radiance = s.emitting ? s.emission : vec3(0.0);
    radiance += sunLighting(lights, s, wo) * shadow.x;
    vec3 area = vec3(0.0);
    for (uint i = 0u; i < parameters.samples.x; ++i)
        area += areaLighting(lights, s, wo, vec3(nextFloat(rng), nextFloat(rng), nextFloat(rng)));
    if (parameters.samples.x > 0u)
        radiance += area / float(parameters.samples.x) * shadow.y;
    vec3 sky = vec3(0.0);
    for (uint i = 0u; i < parameters.samples.y; ++i)
        sky += skyLighting(lights, s, wo, vec3(nextFloat(rng), nextFloat(rng), nextFloat(rng)));
    if (parameters.samples.y > 0u)
        radiance += sky / float(parameters.samples.y) * ao;
    imageStore(hdrColor, pixel, vec4(radiance, 1.0));
}
