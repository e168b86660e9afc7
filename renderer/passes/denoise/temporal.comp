#version 460
#extension GL_GOOGLE_include_directive : require
// Temporal stage of the signal denoiser: reprojects last frame's accumulation by the motion
// vectors, keeps only history taps whose depth and normal match (disocclusion), clips it to the
// box of this frame's rays around the pixel (mean +- gamma deviations of the traced 3x3, at
// least kBoxFloor wide): where they all agree, as in a shadow's umbra and outside its
// penumbra, a moved shadow shows at once instead of fading over 1 / alpha frames; in a
// penumbra they disagree and the box lets the history through. Then it blends the new value in
// with weight max(alpha, 1 / frames accumulated). Input .w is 1 where a ray was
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
    float clipGamma; // 0: no clipping
    uint historyValid;
} parameters;

#include "passes/common/reprojection.glsl"

// Nine rays that agree leave their mean uncertain by about this much (relative above 1, as for
// the sky-weighted AO sums), so the box is never narrower: a history of 0.95 beside nine lit
// rays is not a stale one.
const float kBoxFloor = 0.1;
// Fewer traced neighbours than this (sparse rays per pixel) say too little to clip by.
const float kMinTraced = 3.0;

// Clips `history` to the box of this frame's traced values in the 3x3 around `pixel`.
vec3 clipToTraced(ivec2 pixel, vec3 history) {
    vec3 m1 = vec3(0.0);
    vec3 m2 = vec3(0.0);
    float traced = 0.0;
    for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
            vec4 c = imageLoad(raw, clamp(pixel + ivec2(dx, dy), ivec2(0), frameSize() - 1));
            if (c.w > 0.0) {
                m1 += c.xyz;
                m2 += c.xyz * c.xyz;
                traced += 1.0;
            }
        }
    if (traced < kMinTraced)
        return history;
    vec3 mean = m1 / traced;
    vec3 deviation = sqrt(max(m2 / traced - mean * mean, vec3(0.0)));
    return clipToBox(history, mean, parameters.clipGamma * deviation +
                                       kBoxFloor * max(mean, vec3(1.0)));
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
    if (found && parameters.clipGamma > 0.0)
        previous.xyz = clipToTraced(pixel, previous.xyz);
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
