#version 460
#extension GL_GOOGLE_include_directive : require
// Temporal stage of the signal denoiser: reprojects last frame's accumulation by the motion
// vectors, keeps only history taps whose depth and normal match (disocclusion), and blends the
// new value in with weight max(alpha, 1 / frames accumulated). Input .w is 1 where a ray was
// traced this frame, 0 where the pixel skipped its turn (fractional rays per pixel); output .w
// counts the frames in the average (0: no value yet).

layout(local_size_x = 8, local_size_y = 8) in;

#include "pipeline/frame_bindings.glsl"

layout(binding = GLINT_PASS_BINDING + 0, rgba32f) uniform readonly image2D raw;
layout(binding = GLINT_PASS_BINDING + 1, rgba32f) uniform readonly image2D history;
layout(binding = GLINT_PASS_BINDING + 2, rgba32f) uniform writeonly image2D accumulated;
layout(binding = GLINT_PASS_BINDING + 3, rgba32f) uniform readonly image2D normalDepth;
layout(binding = GLINT_PASS_BINDING + 4, rgba32f) uniform readonly image2D previousNormalDepth;
layout(binding = GLINT_PASS_BINDING + 5, rgba32f) uniform readonly image2D motion;

layout(push_constant) uniform Parameters {
    float alpha;
    uint historyValid;
} parameters;

// History at a continuous pixel position from the bilinear taps that see the same surface.
bool reprojectHistory(vec2 position, vec3 normal, float expectedDepth, out vec4 value) {
    vec2 base = floor(position - 0.5);
    vec2 f = position - 0.5 - base;
    value = vec4(0.0);
    float weightSum = 0.0;
    for (int i = 0; i < 4; ++i) {
        ivec2 offset = ivec2(i & 1, i >> 1);
        ivec2 tap = ivec2(base) + offset;
        if (any(lessThan(tap, ivec2(0))) || any(greaterThanEqual(tap, frameSize())))
            continue;
        vec4 previous = imageLoad(previousNormalDepth, tap);
        bool sameSurface = previous.w > 0.0 &&
                           abs(previous.w - expectedDepth) < 0.05 * expectedDepth &&
                           dot(previous.xyz, normal) > 0.9;
        vec4 h = imageLoad(history, tap);
        if (!sameSurface || h.w <= 0.0)
            continue;
        float w = (offset.x == 1 ? f.x : 1.0 - f.x) * (offset.y == 1 ? f.y : 1.0 - f.y);
        value += w * h;
        weightSum += w;
    }
    if (weightSum < 1e-3)
        return false;
    value /= weightSum;
    return true;
}

void main() {
    ivec2 pixel = ivec2(gl_GlobalInvocationID.xy);
    if (outsideFrame(pixel))
        return;
    vec4 current = imageLoad(raw, pixel);
    vec4 surface = imageLoad(normalDepth, pixel);
    if (surface.w <= 0.0) {
        imageStore(accumulated, pixel, current);
        return;
    }
    vec4 m = imageLoad(motion, pixel);
    vec4 previous;
    bool found = parameters.historyValid != 0u &&
                 reprojectHistory(vec2(pixel) + vec2(0.5) + m.xy, surface.xyz, m.z, previous);
    vec4 result;
    if (current.w > 0.0 && found) {
        float frames = min(previous.w + 1.0, 1.0 / parameters.alpha);
        result = vec4(mix(previous.xyz, current.xyz, max(parameters.alpha, 1.0 / frames)), frames);
    } else if (current.w > 0.0) {
        result = vec4(current.xyz, 1.0);
    } else {
        result = found ? previous : vec4(0.0);
    }
    imageStore(accumulated, pixel, result);
}
