#version 460
#extension GL_GOOGLE_include_directive : require
// Renders every scene triangle into the sun's orthographic shadow map.

#include "pipeline/frame_bindings.glsl"
#include "passes/shadows/shadow_map.glsl"

layout(push_constant) uniform Parameters { SunView sun; } parameters;

layout(location = 0) out float lightDepth;
layout(location = 1) out vec2 barycentric;
layout(location = 2) flat out uint worldTriangle;

void main() {
    worldTriangle = uint(gl_VertexIndex) / 3u;
    TriangleData t = GLINT_TRIANGLE(worldTriangle);
    uint corner = uint(gl_VertexIndex) % 3u;
    barycentric = vec2(corner == 1u ? 1.0 : 0.0, corner == 2u ? 1.0 : 0.0);
    vec3 position = corner == 0u ? t.position0.xyz : (corner == 1u ? t.position1.xyz : t.position2.xyz);
    vec3 light = sunLightSpace(parameters.sun, position);
    lightDepth = light.z;
    gl_Position = vec4(light.xy, light.z / (2.0 * parameters.sun.direction.w), 1.0);
}
