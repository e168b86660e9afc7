#version 460
#extension GL_GOOGLE_include_directive : require
// Reflection rays, one per 2x2 quad (half resolution) or one per pixel. Each samples the specular
// reflection lobes of its pixel's whole layer stack (sampleSpecularReflection: a layer picked by
// its estimated reflection, GGX visible normals, the pdfs of all layers summed) with a Halton
// sequence over frames, Cranley-Patterson rotated per pixel, and continued by the path
// tracer's estimator (the reference's hit shading) for `reflections.depth` vertices; the lights
// it reaches directly are MIS-weighted against the resolve's light sample.
// Output: colour (radiance, depth of the traced pixel) and ray (direction x hit distance, 1/pdf;
// 1/pdf = 0: no ray).

layout(local_size_x = 8, local_size_y = 8) in;

#include "passes/gbuffer/gbuffer.glsl"
#include "passes/reflections/reconstruction_pattern.glsl"
#include "passes/reflections/reflections.glsl"
#include "shading/path_tracer.glsl"

layout(binding = GLINT_PASS_BINDING + 0, rgba32ui) uniform readonly uimage2D visibilityTarget;
layout(binding = GLINT_PASS_BINDING + 1, rgba32f) uniform readonly image2D normalDepth;
layout(binding = GLINT_PASS_BINDING + 2, rgba32f) uniform writeonly image2D rawColor;
layout(binding = GLINT_PASS_BINDING + 3, rgba32f) uniform writeonly image2D rawRay;

layout(push_constant) uniform Parameters {
    vec4 sampling; // x: sample bias (share of the lobe's tail cut off)
    ivec4 rays;    // x: stride (2: one ray per 2x2 quad), yz: ray image size, w: path vertices
} parameters;

void main() {
    ivec2 rayPixel = ivec2(gl_GlobalInvocationID.xy);
    if (any(greaterThanEqual(rayPixel, parameters.rays.yz)))
        return;
    ivec2 pixel = tracedPixel(rayPixel, frame.frame.x, parameters.rays.x);
    imageStore(rawRay, rayPixel, vec4(0.0));
    if (outsideFrame(pixel)) {
        imageStore(rawColor, rayPixel, vec4(0.0));
        return;
    }
    uvec4 visibility = imageLoad(visibilityTarget, pixel);
    float depth = imageLoad(normalDepth, pixel).w;
    imageStore(rawColor, rayPixel, vec4(0.0, 0.0, 0.0, depth));
    if (gbufferIsSky(visibility))
        return;
    Surface s = gbufferSurface(visibility, pixel);
    vec3 woLocal = surfaceToLocal(s, -gbufferViewDirection(pixel));
    uint pixelIndex = uint(pixel.y * frameSize().x + pixel.x);
    // The pixel traces every fourth frame: its own count of rays indexes the sequence.
    vec3 u = reflectionSample(pixelIndex, frame.frame.x >> 2u, frame.frame.y);
    // Truncating the lobe's tail: the visible normal's radius stays below sqrt(1 - bias).
    u.y *= 1.0 - parameters.sampling.x;
    BsdfSample b = sampleSpecularReflection(s.material, woLocal, u);
    if (!b.valid)
        return;
    vec3 direction = normalize(surfaceToWorld(s, b.wi));
    Ray ray;
    ray.origin = surfaceSpawnOrigin(s, direction);
    ray.tMin = 0.0;
    ray.direction = direction;
    ray.tMax = kDistantLight;
    // The path tracer's estimator from here on, the lights it reaches weighed against the
    // resolve's light sample: the hit's emission and lights, and what its own lobes reflect
    // (a smooth wall seen in the floor shows the sky) for `depth` vertices.
    Rng rng = makeRng(pixelIndex, frame.frame.x, frame.frame.y ^ kHitShadingStream);
    uint rays = 0u;
    PathRadiance path = traceRadiance(ray, rng, uint(parameters.rays.w), rays, b.pdf);
    vec3 radiance = pathTotal(path);
    float distance = min(path.firstDistance, kEscapedDistance);
    imageStore(rawColor, rayPixel, vec4(radiance, depth));
    imageStore(rawRay, rayPixel, vec4(direction * distance, 1.0 / b.pdf));
}
