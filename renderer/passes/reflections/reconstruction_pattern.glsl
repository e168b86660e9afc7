// Which ray hits a full-resolution pixel reuses (GLSL and C++; tested in
// tests/unit/gpu/reflections_test.cpp). At half resolution rays are traced at one pixel of each
// 2x2 quad, a different one each frame. The reconstruction gathers from a disk of offsets split
// into four disjoint sets; the four pixels of a quad always take four different sets (reusing the
// same hits across a quad shows as blockiness), rotated per quad by its blue-noise value
// thresholded into four classes.
#ifndef GLINT_PASSES_REFLECTIONS_RECONSTRUCTION_PATTERN_GLSL
#define GLINT_PASSES_REFLECTIONS_RECONSTRUCTION_PATTERN_GLSL

#include "shading/prelude.glsl"

GLINT_SHADING_BEGIN

const uint kReconstructionSets = 4u;
const uint kSamplesPerSet = 16u;

// The full-resolution pixel that ray pixel `rayPixel` traces in frame `frame`. At half
// resolution (`stride` 2) the quad's pixels take turns in the order (0,0), (1,1), (1,0), (0,1),
// so every four frames each is traced once and consecutive frames sample opposite corners; at
// full resolution (`stride` 1) every pixel traces its own.
GLINT_FN ivec2 tracedPixel(IN(ivec2) rayPixel, uint frame, int stride) {
    if (stride == 1)
        return rayPixel;
    uint k = frame & 3u;
    ivec2 corner = ivec2(int(k == 1u || k == 2u), int(k == 1u || k == 3u));
    return rayPixel * 2 + corner;
}

// The pixel of a half-resolution quad whose turn comes `turn` (1 to 3) frames after `frame`:
// a sharp reflector's other three pixels trace their own rays in layers 1 to 3
// (reflections.sharp; with one ray per ray pixel those layers are free).
GLINT_FN ivec2 sharpRayPixel(IN(ivec2) rayPixel, uint frame, uint turn) {
    return tracedPixel(rayPixel, frame + turn, 2);
}

// The sample set of `pixel`, from its place in its quad and the quad's noise value in [0, 1).
GLINT_FN uint reconstructionSet(IN(ivec2) pixel, float quadNoise) {
    uint place = uint(pixel.x & 1) + 2u * uint(pixel.y & 1);
    uint rotation = min(uint(quadNoise * float(kReconstructionSets)), kReconstructionSets - 1u);
    return (place + rotation) % kReconstructionSets;
}

// The samples of one set, in units of the disk's radius, turned by `angle` radians: point
// 4k + set of a 64-point golden-angle (Vogel) spiral, whose points are evenly spread over the
// disk like a Poisson-disk pattern; each set takes every fourth point, so it covers the whole
// disk and no two sets share a point. Walked by rotating one direction by four golden angles
// per sample, so a gather of 16 costs one cosine and one sine, not 16 of each.
const float kGoldenAngle = 2.39996323f;

struct SpiralWalk {
    vec2 direction; // of the current point
    uint index;     // of the current point in the spiral
};

GLINT_FN SpiralWalk startSpiral(uint set, float angle) {
    SpiralWalk walk;
    float theta = float(set) * kGoldenAngle + angle;
    walk.direction = vec2(cos(theta), sin(theta));
    walk.index = set;
    return walk;
}

GLINT_FN vec2 spiralPoint(IN(SpiralWalk) walk) {
    float total = float(kReconstructionSets * kSamplesPerSet);
    return sqrt((float(walk.index) + 0.5f) / total) * walk.direction;
}

GLINT_FN void stepSpiral(INOUT(SpiralWalk) walk) {
    float c = cos(float(kReconstructionSets) * kGoldenAngle);
    float s = sin(float(kReconstructionSets) * kGoldenAngle);
    walk.direction = vec2(c * walk.direction.x - s * walk.direction.y,
                          s * walk.direction.x + c * walk.direction.y);
    walk.index += kReconstructionSets;
}

// Sample k of set `set` (what the gather's walk reaches after k steps).
GLINT_FN vec2 reconstructionOffset(uint set, uint k, float angle) {
    SpiralWalk walk = startSpiral(set, angle);
    for (uint i = 0u; i < k; ++i)
        stepSpiral(walk);
    return spiralPoint(walk);
}

GLINT_SHADING_END

#endif
