#version 460
#extension GL_GOOGLE_include_directive : require
// Bilateral cleanup and composite. Only where the relative variance of the reflections'
// accumulated mean is above the threshold, a bilateral blur (Gaussian in distance, stopped at
// normal and depth edges) whose radius grows with the deviation, up to the maximum and to the
// lobe's footprint (the resolve's, in hitDistance .y: a mirror is not blurred); elsewhere the
// value passes through. The result is added to the frame's colour and kept as the reflection
// component.

layout(local_size_x = 8, local_size_y = 8) in;

#include "pipeline/frame_bindings.glsl"
#include "shading/color.glsl"

layout(binding = GLINT_PASS_BINDING + 0, rgba32f) uniform readonly image2D accumulated;
layout(binding = GLINT_PASS_BINDING + 1, rgba32f) uniform readonly image2D variance;
layout(binding = GLINT_PASS_BINDING + 2, rgba32f) uniform readonly image2D normalDepth;
layout(binding = GLINT_PASS_BINDING + 3, rgba32f) uniform image2D hdrColor;
layout(binding = GLINT_PASS_BINDING + 4, rgba32f) uniform writeonly image2D result;
layout(binding = GLINT_PASS_BINDING + 5, rgba32f) uniform readonly image2D hitDistance;

layout(push_constant) uniform Parameters {
    float maxRadius; // pixels; 0: no cleanup
    float threshold; // relative variance above which the blur runs
} parameters;

void main() {
    ivec2 pixel = ivec2(gl_GlobalInvocationID.xy);
    if (outsideFrame(pixel))
        return;
    vec3 value = imageLoad(accumulated, pixel).rgb;
    vec4 surface = imageLoad(normalDepth, pixel);
    float relativeVariance = imageLoad(variance, pixel).y;
    // No wider than the lobe's footprint: what the reference shows sharp stays sharp.
    float footprint = imageLoad(hitDistance, pixel).y;
    if (surface.w > 0.0 && parameters.maxRadius > 0.0 && relativeVariance > parameters.threshold &&
        footprint >= 1.0) {
        float radius = min(parameters.maxRadius * min(sqrt(relativeVariance), 1.0), footprint);
        // At most 5 x 5 taps: reach 1 and 2 take every pixel, 3 and 4 spread five taps per
        // axis over it.
        int reach = int(ceil(radius));
        int perSide = min(reach, 2);
        float spacing = float(reach) / float(perSide);
        vec3 sum = vec3(0.0);
        float weightSum = 0.0;
        for (int j = -perSide; j <= perSide; ++j)
            for (int i = -perSide; i <= perSide; ++i) {
                ivec2 offset = ivec2(vec2(i, j) * spacing); // truncated: symmetric about 0
                ivec2 tap = clamp(pixel + offset, ivec2(0), frameSize() - 1);
                vec4 other = imageLoad(normalDepth, tap);
                if (other.w <= 0.0)
                    continue;
                float spatial = exp(-dot(vec2(offset), vec2(offset)) / (2.0 * radius * radius));
                float alignment = max(dot(surface.xyz, other.xyz), 0.0);
                alignment *= alignment; // to the 32nd power by squaring
                alignment *= alignment;
                alignment *= alignment;
                alignment *= alignment;
                float normal = alignment * alignment;
                float depth = exp(-abs(other.w - surface.w) / (0.02 * surface.w));
                float w = spatial * normal * depth;
                sum += w * imageLoad(accumulated, tap).rgb;
                weightSum += w;
            }
        if (weightSum > 0.0)
            value = sum / weightSum;
    }
    vec4 colour = imageLoad(hdrColor, pixel);
    imageStore(hdrColor, pixel, vec4(colour.rgb + value, colour.a));
    imageStore(result, pixel, vec4(value, 1.0));
}
