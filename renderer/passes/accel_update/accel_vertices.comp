#version 460
#extension GL_GOOGLE_include_directive : require
// Copies the moved triangles' corners into the BVH's leaf-ordered vertex buffer, for each
// triangle reference of a moving instance (a triangle split across leaves has several).

layout(local_size_x = 64) in;

#include "shading/scene_layout.glsl"

layout(binding = 0, std430) readonly buffer Triangles { TriangleData triangles[]; };
layout(binding = 1, std430) readonly buffer InstanceFirst { uint instanceFirst[]; };
layout(binding = 2, std430) readonly buffer Ids { uvec2 ids[]; };
layout(binding = 3, std430) writeonly buffer Vertices { vec4 vertices[]; };
layout(binding = 4, std430) readonly buffer References { uint references[]; };
layout(push_constant) uniform Parameters { uint count; } parameters;

void main() {
    uint i = gl_GlobalInvocationID.x;
    if (i >= parameters.count)
        return;
    uint reference = references[i];
    uvec2 id = ids[reference];
    TriangleData t = triangles[instanceFirst[id.x] + id.y];
    vertices[3u * reference + 0u] = vec4(t.position0.xyz, 0.0);
    vertices[3u * reference + 1u] = vec4(t.position1.xyz, 0.0);
    vertices[3u * reference + 2u] = vec4(t.position2.xyz, 0.0);
}
