#version 460
#extension GL_GOOGLE_include_directive : require
// The display image: exposure, filmic curve and sRGB encoding (shading/tonemap.glsl) of the
// linear HDR colour, which itself stays untouched for --out and the metrics.

layout(local_size_x = 8, local_size_y = 8) in;

#include "shading/tonemap.glsl"

layout(binding = 0, rgba32f) uniform readonly image2D hdrColor;
layout(binding = 1, rgba8) uniform writeonly image2D display;

layout(push_constant) uniform Parameters { float exposure; } parameters;

void main() {
    ivec2 pixel = ivec2(gl_GlobalInvocationID.xy);
    if (pixel.x >= imageSize(display).x || pixel.y >= imageSize(display).y)
        return;
    vec3 radiance = imageLoad(hdrColor, pixel).rgb;
    imageStore(display, pixel, vec4(tonemapToDisplay(radiance, parameters.exposure), 1.0));
}
