#version 460
#extension GL_GOOGLE_include_directive : require
// Renders every scene triangle into the sun's orthographic shadow map.

#include "pipeline/frame_bindings.glsl"
#include "passes/shadows/shadow_map.glsl"

layout(push_constant) uniform Parameters { SunView sun; } parameters;

layout(location = 0) out float lightDepth;

void main() {
    TriangleData t = sceneTriangles[uint(gl_VertexIndex) / 3u];
    uint corner = uint(gl_VertexIndex) % 3u;
    vec3 position = corner == 0u ? t.position0.xyz : (corner == 1u ? t.position1.xyz : t.position2.xyz);
    vec3 light = sunLightSpace(parameters.sun, position);
    lightDepth = light.z;
    gl_Position = vec4(light.xy, light.z / (2.0 * parameters.sun.direction.w), 1.0);
}
