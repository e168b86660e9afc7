#version 460
#extension GL_GOOGLE_include_directive : require
// Reflection rays traced through the scene, over the rays the generate stage listed
// (those screen space left unresolved; all of them with reflections.ssr off), each read from
// where that stage left it (origin and direction drawn by reflection_ray.glsl). Each ray
// continues with the path tracer's estimator, the reference's hit shading, for
// `reflections.depth` vertices; the lights it reaches directly are MIS-weighted against the
// resolve's light sample.
// Output, in place of the ray: colour (radiance, depth of the traced pixel) and ray (direction
// x hit distance, 1/pdf).

layout(local_size_x = 64) in;

#include "passes/reflections/reconstruction_pattern.glsl"
#include "passes/reflections/reflections.glsl"
#include "shading/path_tracer.glsl"

layout(binding = GLINT_PASS_BINDING + 0, rgba32f) uniform image2D rawColor;
layout(binding = GLINT_PASS_BINDING + 1, rgba32f) uniform image2D rawRay;
#define GLINT_PIXEL_LIST_BINDING (GLINT_PASS_BINDING + 2)
#include "pipeline/pixel_list.glsl"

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
    vec4 origin = imageLoad(rawColor, stored);
    vec4 direction = imageLoad(rawRay, stored);
    Ray ray;
    ray.origin = origin.xyz;
    ray.tMin = 0.0;
    ray.direction = direction.xyz;
    ray.tMax = kDistantLight;
    float pdf = direction.w;
    // Layers past the rays per ray pixel hold sharp reflectors' own rays (reflection_ray.glsl).
    bool sharp = layer >= parameters.layers.x;
    uint pixelIndex = reflectionPixelIndex(
        sharp ? sharpRayPixel(rayPixel, frame.frame.x, layer)
              : tracedPixel(rayPixel, frame.frame.x, parameters.rays.x));
    uint sampleIndex = sharp ? frame.frame.x
                             : reflectionSampleIndex(layer, parameters.layers.x, parameters.rays.x);
    // The path tracer's estimator from here on, the lights it reaches weighed against the
    // resolve's light sample: the hit's emission and lights, and what its own lobes reflect
    // (a smooth wall seen in the floor shows the sky) for `depth` vertices.
    Rng rng = makeRng(pixelIndex, sampleIndex, frame.frame.y ^ kHitShadingStream);
    uint rays = 0u;
    PathRadiance path = traceRadiance(ray, rng, uint(parameters.rays.w), rays, pdf);
    float distance = min(path.firstDistance, kEscapedDistance);
    imageStore(rawColor, stored, vec4(pathTotal(path), origin.w));
    imageStore(rawRay, stored, vec4(ray.direction * distance, 1.0 / pdf));
}
