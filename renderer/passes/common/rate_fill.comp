#version 460
#extension GL_GOOGLE_include_directive : require
// Below one ray per pixel, the pixels a ray-traced signal leaves untraced this frame
// (ray_rate_pattern.glsl): 0 with .w 0 (not traced) on surfaces, the signal's own value on the
// sky. The trace's dispatch covers the traced pixels alone (rated_trace.hpp).

layout(local_size_x = 8, local_size_y = 8) in;

#include "passes/gbuffer/gbuffer.glsl"

layout(binding = GLINT_PASS_BINDING + 0, rgba32ui) uniform readonly uimage2D visibilityTarget;
layout(binding = GLINT_PASS_BINDING + 1, rgba32f) uniform writeonly image2D raw;

layout(push_constant) uniform Parameters {
    vec4 sky;    // the signal on the sky
    uvec4 rate;  // x: pixels per ray (period)
} parameters;

void main() {
    ivec2 pixel = ivec2(gl_GlobalInvocationID.xy);
    if (outsideFrame(pixel) || tracesThisFrame(pixel, frame.frame.x, parameters.rate.x))
        return;
    bool sky = gbufferIsSky(imageLoad(visibilityTarget, pixel));
    imageStore(raw, pixel, sky ? parameters.sky : vec4(0.0));
}
