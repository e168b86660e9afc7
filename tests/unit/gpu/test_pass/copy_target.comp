#version 460
#extension GL_GOOGLE_include_directive : require
// The test passes' one stage: copies a target into another of any extent, reading the source
// clamped, so a 1x1 fallback fills the whole destination.

layout(local_size_x = 8, local_size_y = 8) in;

#include "pipeline/frame_bindings.glsl"

layout(binding = GLINT_PASS_BINDING + 0, rgba32f) uniform readonly image2D source;
layout(binding = GLINT_PASS_BINDING + 1, rgba32f) uniform writeonly image2D destination;

void main() {
    ivec2 pixel = ivec2(gl_GlobalInvocationID.xy);
    if (any(greaterThanEqual(pixel, imageSize(destination))))
        return;
    imageStore(destination, pixel, GLINT_LOAD_CLAMPED(source, pixel));
}
