#version 460
#extension GL_GOOGLE_include_directive : require
// Direct lighting of every G-buffer pixel with its full layered material: emission, the sun
// times its shadow visibility, local lights, area and punctual (unshadowed estimate times their
// visibility ratio) and the sky times its visibility from the AO signal (sky_visibility.glsl).
// Pixels with no surface show the sky and sun disc.

layout(local_size_x = 8, local_size_y = 8) in;

#include "passes/ao/sky_visibility.glsl"
#include "passes/gbuffer/gbuffer.glsl"
#include "shading/hybrid_lighting.glsl"

layout(binding = GLINT_PASS_BINDING + 0, rgba32ui) uniform readonly uimage2D visibilityTarget;
// Optional: white 1x1 images when the shadows or AO pass is off (read clamped).
layout(binding = GLINT_PASS_BINDING + 1, rgba32f) uniform readonly image2D shadows;
layout(binding = GLINT_PASS_BINDING + 2, rgba32f) uniform readonly image2D occlusion;
layout(binding = GLINT_PASS_BINDING + 3, rgba32f) uniform writeonly image2D hdrColor;

// 0 where another pass renders the lobe: the reflection pass the specular reflection lobe, the
// transparency pass glass's transmission, the translucency pass that of translucent surfaces.
layout(constant_id = 0) const uint kSpecular = 1u;
layout(constant_id = 1) const uint kGlassTransmission = 1u;
layout(constant_id = 2) const uint kTranslucentTransmission = 1u;

layout(push_constant) uniform Parameters {
    uvec4 samples; // x: area-light samples, y: sky samples
} parameters;

const uint kLightingStream = 0x68e31da4u;

void main() {
    ivec2 pixel = ivec2(gl_GlobalInvocationID.xy);
    if (outsideFrame(pixel))
        return;
    uvec4 visibility = imageLoad(visibilityTarget, pixel);
    vec3 direction = gbufferViewDirection(pixel);
    SceneLights lights = sceneLights;
    vec4 shadow = GLINT_LOAD_CLAMPED(shadows, pixel);
    float ao = skyVisibility(GLINT_LOAD_CLAMPED(occlusion, pixel));
    if (gbufferIsSky(visibility)) {
        imageStore(hdrColor, pixel, vec4(escapedRadiance(lights, direction), 1.0));
        return;
    }
    Surface s = gbufferSurface(visibility, pixel);
    vec3 wo = -direction;
    Rng rng = makeRng(uint(pixel.y * frameSize().x + pixel.x), frame.frame.x,
                      frame.frame.y ^ kLightingStream);
    vec3 radiance = s.emitting ? s.emission : vec3(0.0);
    bool ownTransmission =
        s.transmissive ? kGlassTransmission != 0u : kTranslucentTransmission != 0u;
    uint lobes = kLobeDiffuse | (kSpecular != 0u ? kLobeSpecular : 0u) |
                 (ownTransmission ? kLobeTransmission : 0u);
    radiance += sunLighting(lights, s, wo, lobes) * shadow.x;
    vec3 area = vec3(0.0);
    // No samples without emissive triangles: on a CPU device the light sampling and the BSDF
    // would run, masked, even for a sample areaLighting turns down at once.
    uint areaSamples = lights.probabilities.z > 0.5 ? parameters.samples.x : 0u;
    for (uint i = 0u; i < areaSamples; ++i)
        area += areaLighting(lights, s, wo, vec3(nextFloat(rng), nextFloat(rng), nextFloat(rng)),
                             lobes);
    if (areaSamples > 0u)
        area /= float(areaSamples);
    radiance += (area + punctualLighting(lights, s, wo, lobes)) * shadow.y;
    vec3 sky = vec3(0.0);
    for (uint i = 0u; i < parameters.samples.y; ++i)
        sky += skyLighting(lights, s, wo, vec3(nextFloat(rng), nextFloat(rng), nextFloat(rng)),
                           lobes);
    if (parameters.samples.y > 0u)
        radiance += sky / float(parameters.samples.y) * ao;
    imageStore(hdrColor, pixel, vec4(radiance, 1.0));
}
