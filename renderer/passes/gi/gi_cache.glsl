// Reading the GI pass's probe cache (probe_grid.glsl) at a surface point. The includer defines
// GLINT_GI_CACHE_BINDING, the binding of the irradiance image (one column per probe, one row per
// spherical-harmonic coefficient) followed by the distance atlas (mean, mean square per
// octahedral texel). It declares the push constants all GI stages share.
#ifndef GLINT_PASSES_GI_CACHE_GLSL
#define GLINT_PASSES_GI_CACHE_GLSL

#include "passes/gi/probe_grid.glsl"

// The push constants every GI stage shares (gi_pass.cpp's CacheParameters).
layout(push_constant) uniform Parameters {
    vec4 grid;        // xyz: origin of probe (0, 0, 0), w: spacing
    ivec4 counts;     // xyz: probes per axis, w: probe count
    vec4 rotation[3]; // columns of this update's rotation of the ray directions
    vec4 tuning;      // x: blend weight of the new update, y: surface bias (spacings),
                      // z: largest distance the visibility keeps, w: distance sharpness
    uvec4 sizes;      // x: rays per probe, y: distance tile size, z: cache valid, w: seed
    uvec4 tracing;    // x: path vertices followed from a specular or transmitting hit,
                      // y: change threshold (float bits)
} parameters;

layout(binding = GLINT_GI_CACHE_BINDING + 0, rgba32f) uniform image2D probeIrradiance;
layout(binding = GLINT_GI_CACHE_BINDING + 1, rgba32f) uniform image2D probeDistance;

ProbeGrid cacheGrid() {
    ProbeGrid g;
    g.origin = parameters.grid.xyz;
    g.spacing = parameters.grid.w;
    g.counts = parameters.counts.xyz;
    return g;
}

// Direction `ray` of this update's set: spherical Fibonacci points, rotated anew each update.
vec3 cacheRayDirection(uint ray) {
    mat3 rotation =
        mat3(parameters.rotation[0].xyz, parameters.rotation[1].xyz, parameters.rotation[2].xyz);
    return rotation * sphericalFibonacci(ray, parameters.sizes.x);
}

// The random numbers of ray `rayIndex` of probe `probe` in this update.
Rng probeRayRng(int probe, uint rayIndex) {
    const uint kProbeRayStream = 0x2c1b3c6du;
    return makeRng(uint(probe) * parameters.sizes.x + rayIndex, parameters.sizes.w,
                   frame.frame.y ^ kProbeRayStream);
}

vec3 probeIrradianceToward(int probe, vec3 n) {
    vec3 e = vec3(0.0);
    for (uint k = 0u; k < kShCoefficients; ++k)
        e += shCosineLobe(k) * shBasis(k, n) * imageLoad(probeIrradiance, ivec2(probe, k)).rgb;
    return max(e, vec3(0.0));
}

// Mean and mean square of the distances probe `probe` saw in direction `d`, bilinear within
// its tile.
vec2 probeDistanceToward(int probe, vec3 d) {
    int size = int(parameters.sizes.y);
    vec2 t = (octahedralEncode(d) * 0.5 + 0.5) * float(size) - 0.5;
    ivec2 i0 = ivec2(floor(t));
    vec2 f = t - vec2(i0);
    ivec2 tile = atlasTileOrigin(probe, size);
    vec2 result = vec2(0.0);
    for (int corner = 0; corner < 4; ++corner) {
        ivec2 offset = ivec2(corner & 1, corner >> 1);
        ivec2 texel = clamp(i0 + offset, ivec2(0), ivec2(size - 1));
        float w = (offset.x == 1 ? f.x : 1.0 - f.x) * (offset.y == 1 ? f.y : 1.0 - f.y);
        result += w * imageLoad(probeDistance, tile + texel).xy;
    }
    return result;
}

// Irradiance from other surfaces at `position` with normal `n`, seen from direction `toViewer`:
// the eight probes around the point, moved off the surface by the bias, weighted trilinearly,
// by facing and by their Chebyshev visibility of the point.
vec3 cacheIrradiance(vec3 position, vec3 n, vec3 toViewer) {
    if (parameters.sizes.z == 0u)
        return vec3(0.0);
    ProbeGrid g = cacheGrid();
    vec3 biased = position + (0.2 * n + 0.8 * toViewer) * (parameters.tuning.y * g.spacing);
    vec3 gridPoint = (biased - g.origin) / g.spacing;
    ivec3 base = clamp(ivec3(floor(gridPoint)), ivec3(0), g.counts - 2);
    vec3 alpha = clamp(gridPoint - vec3(base), vec3(0.0), vec3(1.0));
    vec3 sum = vec3(0.0);
    float weights = 0.0;
    for (int corner = 0; corner < 8; ++corner) {
        ivec3 offset = ivec3(corner & 1, (corner >> 1) & 1, corner >> 2);
        ivec3 cell = base + offset;
        vec3 probe = probePosition(g, cell);
        int index = probeIndex(g, cell);
        vec3 trilinear = mix(1.0 - alpha, alpha, vec3(offset));
        float w = probeDirectionWeight(normalize(probe - position), n);
        vec3 probeToPoint = biased - probe;
        float distance = length(probeToPoint);
        vec2 moments = probeDistanceToward(index, probeToPoint / max(distance, 1e-6));
        float visible = chebyshevVisibility(distance, moments.x, moments.y);
        w *= visible * visible * visible;
        w = max(w, 1e-6);
        // Nearly hidden probes fade out faster than linearly: less light through thin walls.
        const float kCrush = 0.2;
        if (w < kCrush)
            w *= w * w / (kCrush * kCrush);
        w *= trilinear.x * trilinear.y * trilinear.z;
        sum += w * probeIrradianceToward(index, n);
        weights += w;
    }
    return weights > 0.0 ? sum / weights : vec3(0.0);
}

// The diffuse lobe's directional albedo towards `woLocal`: a Lambertian surface's colour, else
// an estimate from `count` cosine-distributed samples.
vec3 diffuseAlbedo(Material m, vec3 woLocal, uint count, inout Rng rng) {
    if (materialIsLambertian(m))
        return m.layers[0].color.rgb;
    vec3 albedo = vec3(0.0);
    for (uint i = 0u; i < count; ++i) {
        vec3 wi = sampleCosineHemisphere(vec2(nextFloat(rng), nextFloat(rng)));
        albedo += evaluateBsdfLobes(m, woLocal, wi).diffuse * kPi;
    }
    return albedo / float(max(count, 1u));
}

#endif
