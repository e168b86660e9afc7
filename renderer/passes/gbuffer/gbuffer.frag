#version 460
// The visibility target: which triangle covers the pixel centre and where on it. Everything
// else of the surface follows from these by the shared surface function (gbuffer.glsl).

layout(location = 0) in vec2 barycentric;
layout(location = 1) flat in uint worldTriangle;

layout(location = 0) out uvec4 visibility;

void main() {
    visibility = uvec4(worldTriangle + 1u, floatBitsToUint(barycentric.x),
                       floatBitsToUint(barycentric.y), 0u);
}
