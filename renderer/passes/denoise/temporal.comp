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

#include "passes/common/reprojection.glsl"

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
