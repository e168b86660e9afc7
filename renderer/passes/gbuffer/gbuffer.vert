#version 460
#extension GL_GOOGLE_include_directive : require
// Pulls the world triangles straight from the scene's triangle buffer (three vertices per
// triangle, no index buffer) and projects them with this frame's jittered camera.

#include "pipeline/frame_bindings.glsl"

layout(location = 0) out vec2 barycentric;
layout(location = 1) flat out uint worldTriangle;

void main() {
    uint triangle = uint(gl_VertexIndex) / 3u;
    uint corner = uint(gl_VertexIndex) % 3u;
    TriangleData t = GLINT_TRIANGLE(triangle);
    vec3 position = corner == 0u ? t.position0.xyz : (corner == 1u ? t.position1.xyz : t.position2.xyz);
    barycentric = vec2(corner == 1u ? 1.0 : 0.0, corner == 2u ? 1.0 : 0.0);
    worldTriangle = triangle;
    vec4 clip = projectToClip(frame.camera, position);
    clip.xy += frame.jitter.xy * 2.0 / vec2(frameSize()) * clip.w;
    gl_Position = clip;
}
