#version 460
#extension GL_GOOGLE_include_directive : require
// Spatial stage of the signal denoiser: one iteration of an edge-aware a-trous wavelet filter
// (Dammertz et al. 2010; the 5x5 B3-spline kernel, taps `step` pixels apart) whose weights fall
// off with normal and depth differences, so shadows and occlusion do not bleed across edges.
// Samples with .w = 0 carry no value and get no weight. In fill mode, pixels with a value keep
// it and only those without one are filled from their neighbours (fractional rays per pixel
// with the denoiser off).

layout(local_size_x = 8, local_size_y = 8) in;

#include "pipeline/frame_bindings.glsl"

layout(binding = GLINT_PASS_BINDING + 0, rgba32f) uniform readonly image2D source;
layout(binding = GLINT_PASS_BINDING + 1, rgba32f) uniform writeonly image2D destination;
layout(binding = GLINT_PASS_BINDING + 2, rgba32f) uniform readonly image2D normalDepth;

layout(push_constant) uniform Parameters {
    int step;
    uint fillOnly;
} parameters;

const float kKernel[3] = float[3](0.375, 0.25, 0.0625);

void main() {
    ivec2 pixel = ivec2(gl_GlobalInvocationID.xy);
    if (outsideFrame(pixel))
        return;
    vec4 centre = imageLoad(source, pixel);
    vec4 surface = imageLoad(normalDepth, pixel);
    if (surface.w <= 0.0 || (parameters.fillOnly != 0u && centre.w > 0.0)) {
        imageStore(destination, pixel, centre);
        return;
    }
    vec3 sum = vec3(0.0);
    float weightSum = 0.0;
    for (int dy = -2; dy <= 2; ++dy) {
        for (int dx = -2; dx <= 2; ++dx) {
            ivec2 tap = pixel + ivec2(dx, dy) * parameters.step;
            if (any(lessThan(tap, ivec2(0))) || any(greaterThanEqual(tap, frameSize())))
                continue;
            vec4 value = imageLoad(source, tap);
            vec4 other = imageLoad(normalDepth, tap);
            if (value.w <= 0.0 || other.w <= 0.0)
                continue;
            // cos^32 by five squarings: pow costs a log and an exp per tap.
            float normalWeight = max(dot(surface.xyz, other.xyz), 0.0);
            normalWeight *= normalWeight;
            normalWeight *= normalWeight;
            normalWeight *= normalWeight;
            normalWeight *= normalWeight;
            normalWeight *= normalWeight;
            float depthWeight = exp(-abs(surface.w - other.w) / (0.02 * surface.w + 1e-4));
            float w = kKernel[abs(dx)] * kKernel[abs(dy)] * normalWeight * depthWeight;
            sum += w * value.xyz;
            weightSum += w;
        }
    }
    vec4 result = centre;
    if (weightSum > 0.0)
        result = vec4(sum / weightSum, max(centre.w, 1.0));
    imageStore(destination, pixel, result);
}
