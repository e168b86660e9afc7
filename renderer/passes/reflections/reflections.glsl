// What the reflection stages share on the GPU: the sampling sequence, the escaped-ray marker,
// positions from depth.
#ifndef GLINT_PASSES_REFLECTIONS_GLSL
#define GLINT_PASSES_REFLECTIONS_GLSL

#include "pipeline/frame_bindings.glsl"
#include "shading/sampling.glsl"

// Hit distance recorded for a ray that left the scene (its direction is what matters).
const float kEscapedDistance = 1.0e4;

const uint kReflectionStream = 0x1b873593u;
const uint kHitShadingStream = 0xcc9e2d51u;
const uint kResolveStream = 0x85ebca6bu;

// Point `n` of the Halton sequence (bases 2, 3, 5), shifted per pixel (Cranley-Patterson) so
// that neighbours draw decorrelated points of one low-discrepancy sequence.
vec3 reflectionSample(uint pixelIndex, uint n, uint seed) {
    Rng rng = makeRng(pixelIndex, 0u, seed ^ kReflectionStream);
    uint index = n + 1u;
    float x = cranleyPatterson(halton(0u, index), nextFloat(rng));
    float y = cranleyPatterson(halton(1u, index), nextFloat(rng));
    float z = cranleyPatterson(halton(2u, index), nextFloat(rng));
    return vec3(x, y, z);
}

// The index of a pixel in the frame, for random streams.
uint reflectionPixelIndex(ivec2 pixel) { return uint(pixel.y * frameSize().x + pixel.x); }

// Of the traced pixel's reflection rays so far, ray `layer` of `rpp` this frame: at half
// resolution the pixel traces every fourth frame, and its own count of rays indexes the sequence.
uint reflectionSampleIndex(uint layer, uint rpp, int stride) {
    uint traced = stride == 2 ? frame.frame.x >> 2u : frame.frame.x;
    return traced * rpp + layer;
}

// With several rays per ray pixel (reflections.rpp), ray `layer` of them is stored in the raw
// targets at the ray pixel shifted by whole ray images: layers 0 to 3 tile the full-size targets
// 2 x 2 (at half resolution).
ivec2 rayLayerOffset(uint layer, ivec2 raySize) {
    return ivec2(int(layer & 1u), int(layer >> 1u)) * raySize;
}

// The surface point under `pixel` at view depth `depth` (the G-buffer's .w), this frame's camera.
// The camera ray's unnormalised direction has depth 1 along the unit forward, since right and
// up are perpendicular to it.
vec3 positionAtDepth(ivec2 pixel, float depth) {
    vec2 ndc = pixelNdc(pixel);
    vec3 direction = vec3(frame.camera.forward) + ndc.x * vec3(frame.camera.right) -
                     ndc.y * vec3(frame.camera.up);
    return vec3(frame.camera.position) + direction * depth;
}

#endif
