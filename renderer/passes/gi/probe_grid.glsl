// The world-space irradiance cache of the GI pass (GLSL and C++; tested in
// tests/unit/gpu/gi_test.cpp): a regular grid of probes, each keeping the light that reaches it
// from other surfaces as order-2 spherical harmonics and the distance to those surfaces, mean
// and mean square per octahedral texel, for a Chebyshev visibility test (the probes of Majercik
// et al. 2019, "Dynamic Diffuse Global Illumination with Ray-Traced Irradiance Fields").
#ifndef GLINT_PASSES_GI_PROBE_GRID_GLSL
#define GLINT_PASSES_GI_PROBE_GRID_GLSL

#include "shading/sampling.glsl"

GLINT_SHADING_BEGIN

const uint kShCoefficients = 9u;
// Probes per row of the distance atlas.
const uint kAtlasProbesPerRow = 64u;

// Probe (i, j, k) sits at origin + spacing * (i, j, k); cells are cubes.
struct ProbeGrid {
    vec3 origin;
    float spacing;
    ivec3 counts;
};

GLINT_FN int probeIndex(IN(ProbeGrid) grid, IN(ivec3) cell) {
    return cell.x + grid.counts.x * (cell.y + grid.counts.y * cell.z);
}

GLINT_FN ivec3 probeCell(IN(ProbeGrid) grid, int index) {
    int perLayer = grid.counts.x * grid.counts.y;
    return ivec3(index % grid.counts.x, (index % perLayer) / grid.counts.x, index / perLayer);
}

GLINT_FN vec3 probePosition(IN(ProbeGrid) grid, IN(ivec3) cell) {
    return grid.origin + grid.spacing * vec3(cell);
}

// Direction `i` of `n` spread evenly over the sphere (spherical Fibonacci points).
GLINT_FN vec3 sphericalFibonacci(uint i, uint n) {
    const float kGoldenFraction = 0.618033988749895f;
    float z = 1.0f - (2.0f * float(i) + 1.0f) / float(n);
    float r = sqrt(max(0.0f, 1.0f - z * z));
    float phi = 2.0f * kPi * fract(float(i) * kGoldenFraction);
    return vec3(r * cos(phi), r * sin(phi), z);
}

// A uniformly distributed rotation from three uniforms (Shoemake's unit quaternion).
GLINT_FN mat3 randomRotation(IN(vec3) u) {
    float a = sqrt(1.0f - u.x), b = sqrt(u.x);
    float x = a * sin(2.0f * kPi * u.y), y = a * cos(2.0f * kPi * u.y);
    float z = b * sin(2.0f * kPi * u.z), w = b * cos(2.0f * kPi * u.z);
    return mat3(1.0f - 2.0f * (y * y + z * z), 2.0f * (x * y + w * z), 2.0f * (x * z - w * y),
                2.0f * (x * y - w * z), 1.0f - 2.0f * (x * x + z * z), 2.0f * (y * z + w * x),
                2.0f * (x * z + w * y), 2.0f * (y * z - w * x), 1.0f - 2.0f * (x * x + y * y));
}

// Real spherical harmonics of order 0..2 (the basis of Ramamoorthi and Hanrahan 2001), index
// k = l^2 + l + m.
GLINT_FN float shBasis(uint k, IN(vec3) d) {
    if (k == 0u)
        return 0.282094792f;
    if (k == 1u)
        return 0.488602512f * d.y;
    if (k == 2u)
        return 0.488602512f * d.z;
    if (k == 3u)
        return 0.488602512f * d.x;
    if (k == 4u)
        return 1.092548431f * d.x * d.y;
    if (k == 5u)
        return 1.092548431f * d.y * d.z;
    if (k == 6u)
        return 0.315391565f * (3.0f * d.z * d.z - 1.0f);
    if (k == 7u)
        return 1.092548431f * d.x * d.z;
    return 0.546274215f * (d.x * d.x - d.y * d.y);
}

// The clamped cosine's zonal coefficients: irradiance E(n) = sum_k A_l L_k Y_k(n).
GLINT_FN float shCosineLobe(uint k) {
    if (k == 0u)
        return kPi;
    if (k < 4u)
        return 2.0f * kPi / 3.0f;
    return 0.25f * kPi;
}

// Octahedral map of the unit sphere onto [-1, 1]^2 (Cigolle et al. 2014).
GLINT_FN vec2 octahedralEncode(IN(vec3) d) {
    float l1 = abs(d.x) + abs(d.y) + abs(d.z);
    vec2 p = vec2(d.x, d.y) / l1;
    if (d.z < 0.0f) {
        vec2 s = vec2(p.x >= 0.0f ? 1.0f : -1.0f, p.y >= 0.0f ? 1.0f : -1.0f);
        p = (vec2(1.0f) - vec2(abs(p.y), abs(p.x))) * s;
    }
    return p;
}

GLINT_FN vec3 octahedralDecode(IN(vec2) p) {
    vec3 d = vec3(p.x, p.y, 1.0f - abs(p.x) - abs(p.y));
    if (d.z < 0.0f) {
        vec2 s = vec2(d.x >= 0.0f ? 1.0f : -1.0f, d.y >= 0.0f ? 1.0f : -1.0f);
        d.x = (1.0f - abs(p.y)) * s.x;
        d.y = (1.0f - abs(p.x)) * s.y;
    }
    return normalize(d);
}

// The direction at the centre of texel `texel` of a probe's `size` x `size` octahedral tile.
GLINT_FN vec3 octahedralTexelDirection(IN(ivec2) texel, int size) {
    vec2 p = (vec2(texel) + vec2(0.5f)) / float(size) * 2.0f - vec2(1.0f);
    return octahedralDecode(p);
}

// Top-left atlas texel of probe `index`'s tile.
GLINT_FN ivec2 atlasTileOrigin(int index, int size) {
    int perRow = int(kAtlasProbesPerRow);
    return ivec2(index % perRow, index / perRow) * size;
}

// Chebyshev's upper bound on the chance that a point at `distance` from the probe is visible
// from it, given the mean and mean square of the distances the probe saw that way.
GLINT_FN float chebyshevVisibility(float distance, float mean, float meanSquare) {
    if (distance <= mean)
        return 1.0f;
    float variance = abs(meanSquare - mean * mean);
    float d = distance - mean;
    return variance / (variance + d * d);
}

// How much a probe in direction `toProbe` (unit) from a surface with normal `n` counts, before
// its visibility: trilinear weight times a smooth cut of probes behind the surface.
GLINT_FN float probeDirectionWeight(IN(vec3) toProbe, IN(vec3) n) {
    float facing = 0.5f * (dot(toProbe, n) + 1.0f);
    return facing * facing + 0.2f;
}

GLINT_SHADING_END

#endif
