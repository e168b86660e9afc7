#version 460
#extension GL_GOOGLE_include_directive : require
// Ambient occlusion per pixel, before denoising: the fraction of cosine-distributed directions
// around the shading normal that are open for `radius` scene units (.x), and the same open
// directions weighted by the sky's luminance in them (.y) with the weights' sum (.z), whose ratio
// the sky light takes (sky_visibility.glsl; the denoiser filters all three alike). Ray traced
// against the BVH, or, in screen-space mode, by testing points of the same directions against
// the G-buffer depth (a sample is occluded when the visible surface at its pixel lies in front
// of it by less than the radius). .w is 1 where this pixel traced this frame.

layout(local_size_x = 8, local_size_y = 8) in;

#include "passes/gbuffer/gbuffer.glsl"
#include "shading/lights.glsl"

layout(binding = GLINT_PASS_BINDING + 0, rgba32ui) uniform readonly uimage2D visibilityTarget;
layout(binding = GLINT_PASS_BINDING + 1, rgba32f) uniform writeonly image2D raw;
layout(binding = GLINT_PASS_BINDING + 2, rgba32f) uniform readonly image2D normalDepth;

layout(constant_id = 0) const uint kScreenSpace = 0u;

layout(push_constant) uniform Parameters {
    uvec4 rays;   // x: rays per traced pixel, y: pixels per ray (period)
    vec4 radius;  // x: occlusion distance
} parameters;

const uint kAoStream = 0x27d4eb2fu;

bool openByRay(Surface s, vec3 direction, float radius) {
    Ray ray;
    ray.origin = surfaceSpawnOrigin(s, direction);
    ray.tMin = 0.0;
    ray.direction = direction;
    ray.tMax = radius;
    return !GLINT_TRACE_ANY(ray);
}

bool openOnScreen(Surface s, vec3 direction, float distance, float radius) {
    vec3 q = s.position + direction * distance;
    vec3 ndc = projectToNdc(frame.camera, q);
    if (ndc.z <= 0.0 || any(greaterThan(abs(ndc.xy), vec2(1.0))))
        return true; // off screen: nothing known in the way
    ivec2 tap = clamp(ivec2(ndcToPixel(ndc.xy, vec2(frameSize()))), ivec2(0), frameSize() - 1);
    float visibleDepth = imageLoad(normalDepth, tap).w;
    float bias = 1e-3 * ndc.z;
    return !(visibleDepth > 0.0 && visibleDepth < ndc.z - bias && ndc.z - visibleDepth < radius);
}

void main() {
    // The dispatch covers the pixels that trace this frame; rate_fill.comp the others.
    ivec2 pixel;
    if (!tracedPixelOfThisInvocation(parameters.rays.y, pixel))
        return;
    uvec4 visibility = imageLoad(visibilityTarget, pixel);
    if (gbufferIsSky(visibility)) {
        imageStore(raw, pixel, vec4(1.0, 0.0, 0.0, 1.0));
        return;
    }
    Surface s = gbufferSurface(visibility, pixel);
    Rng rng = makeRng(uint(pixel.y * frameSize().x + pixel.x), frame.frame.x, frame.frame.y ^ kAoStream);
    float radius = parameters.radius.x;
    float open = 0.0;
    float openSky = 0.0;
    float sky = 0.0;
    for (uint i = 0u; i < parameters.rays.x; ++i) {
        vec3 local = sampleCosineHemisphere(vec2(nextFloat(rng), nextFloat(rng)));
        vec3 direction = normalize(surfaceToWorld(s, local));
        if (dot(direction, s.geometricNormal) <= 0.0)
            continue; // into the surface itself
        bool isOpen;
        if (kScreenSpace == 1u) {
            // Points spread through the hemisphere's volume, denser near the surface.
            float u = nextFloat(rng);
            isOpen = openOnScreen(s, direction, radius * max(u * u, 0.05), radius);
        } else {
            isOpen = openByRay(s, direction, radius);
        }
        float skyLuminance = luminance(environmentRadiance(sceneLights, direction));
        open += isOpen ? 1.0 : 0.0;
        openSky += isOpen ? skyLuminance : 0.0;
        sky += skyLuminance;
    }
    imageStore(raw, pixel, vec4(vec3(open, openSky, sky) / float(parameters.rays.x), 1.0));
}
