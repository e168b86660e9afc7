#version 460
#extension GL_GOOGLE_include_directive : require
// Reflection rays traced through the scene, over the rays the generate stage listed
// (those screen space left unresolved; all of them with reflections.ssr off). Each ray
// (reflection_ray.glsl) continues with the path tracer's estimator, the reference's hit
// shading, for `reflections.depth` vertices; the lights it reaches directly are MIS-weighted
// against the resolve's light sample.
// Output: colour (radiance, depth of the traced pixel) and ray (direction x hit distance,
// 1/pdf).

layout(local_size_x = 64) in;

#include "passes/gbuffer/gbuffer.glsl"
#include "shading/path_tracer.glsl"

layout(binding = GLINT_PASS_BINDING + 0, rgba32ui) uniform readonly uimage2D visibilityTarget;
layout(binding = GLINT_PASS_BINDING + 1, rgba32f) uniform readonly image2D normalDepth;
layout(binding = GLINT_PASS_BINDING + 2, rgba32f) uniform writeonly image2D rawColor;
layout(binding = GLINT_PASS_BINDING + 3, rgba32f) uniform writeonly image2D rawRay;
#define GLINT_PIXEL_LIST_BINDING (GLINT_PASS_BINDING + 4)
#include "pipeline/pixel_list.glsl"

#include "passes/reflections/reflection_ray.glsl"

layout(push_constant) uniform Parameters {
    vec4 sampling; // x: sample bias (share of the lobe's tail cut off)
    ivec4 rays;    // x: stride (2: one ray per 2x2 quad), yz: ray image size, w: path vertices
    uvec4 layers;  // x: rays per ray pixel
} parameters;

void main() {
    // The list holds where each ray is stored: its layer and ray pixel.
    ivec2 stored;
    if (!listedPixel(gl_GlobalInvocationID.x, stored))
        return;
    ivec2 raySize = parameters.rays.yz;
    uvec2 layerPlace = uvec2(greaterThanEqual(stored, raySize));
    uint layer = layerPlace.x + 2u * layerPlace.y;
    ivec2 rayPixel = stored - rayLayerOffset(layer, raySize);
    ReflectionRay r;
    if (!reflectionRayOf(rayPixel, layer, parameters.layers.x, parameters.rays.x,
                         parameters.sampling.x, r))
        return;
    // The path tracer's estimator from here on, the lights it reaches weighed against the
    // resolve's light sample: the hit's emission and lights, and what its own lobes reflect
    // (a smooth wall seen in the floor shows the sky) for `depth` vertices.
    Rng rng = makeRng(r.pixelIndex, r.sampleIndex, frame.frame.y ^ kHitShadingStream);
    uint rays = 0u;
    PathRadiance path = traceRadiance(r.ray, rng, uint(parameters.rays.w), rays, r.pdf);
    float distance = min(path.firstDistance, kEscapedDistance);
    imageStore(rawColor, stored, vec4(pathTotal(path), r.depth));
    imageStore(rawRay, stored, vec4(r.ray.direction * distance, 1.0 / r.pdf));
}
