#version 460
#extension GL_GOOGLE_include_directive : require
// Temporal anti-aliasing. The raster is jittered by a Halton (2, 3) sequence; each frame blends
// its jittered image into a history reprojected by the motion vectors. The history is first
// clipped towards the current frame's 3x3 neighbourhood in YCoCg (a box of +- gamma standard
// deviations around the mean, Salvi's variance clipping), which rejects stale colours, and is
// dropped where the reprojected surface differs in depth or normal (disocclusion). The blend is
// linear: weighting by 1 / (1 + luma), as some engines do against flicker, biases edges dark in
// the HDR image the harness scores.

layout(local_size_x = 8, local_size_y = 8) in;

#include "pipeline/frame_bindings.glsl"

layout(binding = GLINT_PASS_BINDING + 0, rgba32f) uniform readonly image2D current;
layout(binding = GLINT_PASS_BINDING + 1, rgba32f) uniform readonly image2D history;
layout(binding = GLINT_PASS_BINDING + 2, rgba32f) uniform writeonly image2D result;
layout(binding = GLINT_PASS_BINDING + 3, rgba32f) uniform readonly image2D motion;
layout(binding = GLINT_PASS_BINDING + 4, rgba32f) uniform readonly image2D normalDepth;
layout(binding = GLINT_PASS_BINDING + 5, rgba32f) uniform readonly image2D previousNormalDepth;

layout(push_constant) uniform Parameters {
    float alpha;
    float gamma;
    uint historyValid;
} parameters;

#include "passes/common/reprojection.glsl"

vec3 toYCoCg(vec3 c) {
    return vec3(0.25 * c.r + 0.5 * c.g + 0.25 * c.b, 0.5 * c.r - 0.5 * c.b,
                -0.25 * c.r + 0.5 * c.g - 0.25 * c.b);
}

vec3 fromYCoCg(vec3 c) { return vec3(c.x + c.y - c.z, c.x + c.z, c.x - c.y - c.z); }

bool sameSurface(vec4 now, vec4 before, float expectedDepth) {
    if (now.w <= 0.0 || before.w <= 0.0)
        return now.w <= 0.0 && before.w <= 0.0; // sky stays sky
    return abs(before.w - expectedDepth) < 0.05 * expectedDepth && dot(now.xyz, before.xyz) > 0.8;
}

// The surface was visible last frame somewhere within a pixel of where it projects. One pixel
// alone is not enough: at an edge the jittered samples alternate between the surfaces on either
// side, and a single-pixel test would drop the history exactly where it anti-aliases.
bool visibleLastFrame(vec4 now, vec2 position, float expectedDepth) {
    for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
            ivec2 tap = clamp(ivec2(position) + ivec2(dx, dy), ivec2(0), frameSize() - 1);
            if (sameSurface(now, imageLoad(previousNormalDepth, tap), expectedDepth))
                return true;
        }
    return false;
}

vec3 sampleHistory(vec2 position) {
    vec2 base = floor(position - 0.5);
    vec2 f = position - 0.5 - base;
    vec3 value = vec3(0.0);
    for (int i = 0; i < 4; ++i) {
        ivec2 offset = ivec2(i & 1, i >> 1);
        ivec2 tap = clamp(ivec2(base) + offset, ivec2(0), frameSize() - 1);
        float w = (offset.x == 1 ? f.x : 1.0 - f.x) * (offset.y == 1 ? f.y : 1.0 - f.y);
        value += w * imageLoad(history, tap).rgb;
    }
    return value;
}

void main() {
    ivec2 pixel = ivec2(gl_GlobalInvocationID.xy);
    if (outsideFrame(pixel))
        return;
    vec3 colour = imageLoad(current, pixel).rgb;
    vec3 m1 = vec3(0.0);
    vec3 m2 = vec3(0.0);
    for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
            vec3 c = toYCoCg(
                imageLoad(current, clamp(pixel + ivec2(dx, dy), ivec2(0), frameSize() - 1)).rgb);
            m1 += c;
            m2 += c * c;
        }
    vec3 mean = m1 / 9.0;
    vec3 deviation = sqrt(max(m2 / 9.0 - mean * mean, vec3(0.0)));

    vec4 m = imageLoad(motion, pixel);
    vec2 previousPosition = vec2(pixel) + vec2(0.5) + m.xy;
    bool onScreen = all(greaterThanEqual(previousPosition, vec2(0.0))) &&
                    all(lessThan(previousPosition, vec2(frameSize())));
    vec3 output_ = colour;
    if (parameters.historyValid != 0u && onScreen &&
        visibleLastFrame(imageLoad(normalDepth, pixel), previousPosition, m.z)) {
        vec3 previous = toYCoCg(sampleHistory(previousPosition));
        previous = fromYCoCg(clipToBox(previous, mean, parameters.gamma * deviation));
        output_ = mix(previous, colour, parameters.alpha);
    }
    imageStore(result, pixel, vec4(output_, 1.0));
}
