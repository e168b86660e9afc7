#version 460
#extension GL_GOOGLE_include_directive : require
// The visibility target: which triangle covers the pixel centre and where on it. Everything
// else of the surface follows from these by the shared surface function (gbuffer.glsl). Holes
// of alpha masks are left to what lies behind, as the rays see them.

#include "pipeline/frame_bindings.glsl"

layout(location = 0) in vec2 barycentric;
layout(location = 1) flat in uint worldTriangle;

layout(location = 0) out uvec4 visibility;

void main() {
    if (!surfacePresent(worldTriangle, barycentric,
                        pixelBlendSample(uvec2(gl_FragCoord.xy), frame.frame.x, worldTriangle)))
        discard;
    visibility = uvec4(worldTriangle + 1u, floatBitsToUint(barycentric.x),
                       floatBitsToUint(barycentric.y), 0u);
}
