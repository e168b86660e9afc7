#version 460
#extension GL_GOOGLE_include_directive : require
// Adds the denoised transmitted light to the frame's colour.

layout(local_size_x = 8, local_size_y = 8) in;

#include "pipeline/frame_bindings.glsl"

layout(binding = GLINT_PASS_BINDING + 0, rgba32f) uniform readonly image2D transmitted;
layout(binding = GLINT_PASS_BINDING + 1, rgba32f) uniform image2D hdrColor;

void main() {
    ivec2 pixel = ivec2(gl_GlobalInvocationID.xy);
    if (outsideFrame(pixel))
        return;
    vec3 light = imageLoad(transmitted, pixel).rgb;
    imageStore(hdrColor, pixel, imageLoad(hdrColor, pixel) + vec4(light, 0.0));
}
