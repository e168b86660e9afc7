#version 460
#extension GL_GOOGLE_include_directive : require
// Progressive GPU path tracer: the shared estimator (shading/path_tracer.glsl) over the compute
// BVH traversal. Each invocation adds `samples.y` samples to its pixel's running mean and M2
// (Welford), so the output carries mean, sample variance, sample count and the path components
// like the reference.

layout(local_size_x = 8, local_size_y = 8) in;

#define GLINT_SCENE_BINDING 0
#include "pipeline/gpu_scene_bindings.glsl"
#include "shading/path_tracer.glsl"

// Per pixel, kStride vec4: mean (w: n), M2, then the running mean of each path component
// (direct, reflections, gi, transmission).
layout(binding = 13, std430) buffer Accumulation { vec4 accumulation[]; };
const uint kStride = 6u;
layout(binding = 14, rgba32f) uniform writeonly image2D hdrColor;

layout(push_constant) uniform Parameters {
    vec4 position;
    vec4 forward;
    vec4 right; // scaled by tan(fov/2) * aspect
    vec4 up;    // scaled by tan(fov/2)
    uvec4 samples; // x: first sample index, y: samples this frame, z: seed, w: max path depth
} parameters;

// A stream distinct from the reference's, so the two estimates are statistically independent.
const uint kGpuStream = 0x9E3779B9u;

void main() {
    ivec2 pixel = ivec2(gl_GlobalInvocationID.xy);
    ivec2 size = imageSize(hdrColor);
    if (pixel.x >= size.x || pixel.y >= size.y)
        return;
    uint index = uint(pixel.y * size.x + pixel.x);
    uint base = kStride * index;
    vec4 mean = accumulation[base];
    vec3 m2 = accumulation[base + 1u].xyz;
    vec3 direct = accumulation[base + 2u].xyz;
    vec3 reflections = accumulation[base + 3u].xyz;
    vec3 gi = accumulation[base + 4u].xyz;
    vec3 transmission = accumulation[base + 5u].xyz;
    for (uint s = 0u; s < parameters.samples.y; ++s) {
        Rng rng = makeRng(index, parameters.samples.x + s, parameters.samples.z ^ kGpuStream);
        float x = (float(pixel.x) + nextFloat(rng)) / float(size.x) * 2.0 - 1.0;
        float y = (float(pixel.y) + nextFloat(rng)) / float(size.y) * 2.0 - 1.0;
        Ray ray;
        ray.origin = parameters.position.xyz;
        ray.tMin = 0.0;
        ray.direction = normalize(parameters.forward.xyz + x * parameters.right.xyz -
                                  y * parameters.up.xyz);
        ray.tMax = kDistantLight;
        uint rays = 0u;
        PathRadiance path = traceRadiance(ray, rng, parameters.samples.w, rays, 0.0);
        vec3 value = pathTotal(path);
        mean.w += 1.0;
        vec3 delta = value - mean.xyz;
        mean.xyz += delta / mean.w;
        m2 += delta * (value - mean.xyz);
        direct += (path.direct - direct) / mean.w;
        reflections += (path.reflections - reflections) / mean.w;
        gi += (path.gi - gi) / mean.w;
        transmission += (path.transmission - transmission) / mean.w;
    }
    accumulation[base] = mean;
    accumulation[base + 1u] = vec4(m2, 0.0);
    accumulation[base + 2u] = vec4(direct, 0.0);
    accumulation[base + 3u] = vec4(reflections, 0.0);
    accumulation[base + 4u] = vec4(gi, 0.0);
    accumulation[base + 5u] = vec4(transmission, 0.0);
    imageStore(hdrColor, pixel, vec4(mean.xyz, 1.0));
}
