#version 460
#extension GL_GOOGLE_include_directive : require
// Alpha masks cast the shadows of their surface only, as the shadow rays see it.

#include "pipeline/frame_bindings.glsl"

layout(location = 0) in float lightDepth;
layout(location = 1) in vec2 barycentric;
layout(location = 2) flat in uint worldTriangle;
layout(location = 0) out vec4 depth;

void main() {
    if (!surfacePresent(worldTriangle, barycentric,
                        pixelBlendSample(uvec2(gl_FragCoord.xy), frame.frame.x, worldTriangle)))
        discard;
    depth = vec4(lightDepth, 0.0, 0.0, 0.0);
}
