#version 460
#extension GL_GOOGLE_include_directive : require
// One level of the depth pyramid the screen-space march skips empty space with: each texel
// holds the nearest view depth of the 2x2 texels below it (level 1 from the G-buffer's depth,
// where the sky and everything outside the frame count as infinitely far). Layout in
// depth_pyramid.glsl.

layout(local_size_x = 8, local_size_y = 8) in;

#include "pipeline/frame_bindings.glsl"

layout(binding = GLINT_PASS_BINDING + 0, rgba32f) uniform readonly image2D normalDepth;
layout(binding = GLINT_PASS_BINDING + 1, r32f) uniform image2D depthPyramid;

#include "passes/reflections/depth_pyramid.glsl"

layout(push_constant) uniform Parameters {
    ivec4 level; // x: the level written (>= 1)
} parameters;

void main() {
    int level = parameters.level.x;
    ivec2 texel = ivec2(gl_GlobalInvocationID.xy);
    if (any(greaterThanEqual(texel, pyramidLevelSize(level))))
        return;
    float nearest = kFarDepth;
    for (int i = 0; i < 4; ++i)
        nearest = min(nearest, pyramidDepth(level - 1, texel * 2 + ivec2(i & 1, i >> 1)));
    imageStore(depthPyramid, pyramidTexel(level, texel), vec4(nearest));
}
