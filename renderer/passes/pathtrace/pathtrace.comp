#version 460
#extension GL_GOOGLE_include_directive : require
// Progressive GPU path tracer: the shared estimator (shading/path_tracer.glsl) over the compute
// BVH traversal. Each invocation adds `samples.y` samples to its pixel's running mean and M2
// (Welford), so the output carries mean, sample variance and sample count like the reference.

layout(local_size_x = 8, local_size_y = 8) in;

#define GLINT_SCENE_BINDING 0
#include "pipeline/gpu_scene_bindings.glsl"
#include "shading/path_tracer.glsl"

layout(binding = 12, std430) buffer Accumulation { vec4 accumulation[]; }; // per pixel: mean
                                                                          // (w: n), M2
layout(binding = 13, rgba32f) uniform writeonly image2D hdrColor;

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
    vec4 mean = accumulation[2u * index];
    vec3 m2 = accumulation[2u * index + 1u].xyz;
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
        vec3 value = pathTotal(traceRadiance(ray, rng, parameters.samples.w, rays, 0.0));
        mean.w += 1.0;
        vec3 delta = value - mean.xyz;
        mean.xyz += delta / mean.w;
        m2 += delta * (value - mean.xyz);
    }
    accumulation[2u * index] = mean;
    accumulation[2u * index + 1u] = vec4(m2, 0.0);
    imageStore(hdrColor, pixel, vec4(mean.xyz, 1.0));
}
