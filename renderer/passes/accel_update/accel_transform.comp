#version 460
#extension GL_GOOGLE_include_directive : require
// Moves the triangles of the moving instances: each one's data at time 0, carried by its
// instance's motion since then, overwrites the scene's copy that every pass reads.

layout(local_size_x = 64) in;

#include "shading/scene_layout.glsl"

struct InstanceMotion {
    mat4 fromRest;       // time-0 world position -> this frame's
    mat4 normalFromRest; // its inverse transpose (upper 3x3)
};

layout(binding = 0, std430) writeonly buffer Triangles { TriangleData triangles[]; };
layout(binding = 1, std430) readonly buffer Rest { TriangleData rest[]; };
layout(binding = 2, std430) readonly buffer Moving { uvec2 moving[]; }; // (world triangle, instance slot)
layout(binding = 3, std430) readonly buffer Motion { InstanceMotion motion[]; };
layout(push_constant) uniform Parameters { uint count; } parameters;

// The w components carry texture coordinates and the bitangent sign: kept.
vec4 movedPoint(mat4 m, vec4 p) { return vec4((m * vec4(p.xyz, 1.0)).xyz, p.w); }

vec4 movedNormal(mat3 m, vec4 n) {
    vec3 v = m * n.xyz;
    float l = length(v);
    return vec4(l > 0.0 ? v / l : vec3(0.0, 1.0, 0.0), n.w);
}

vec4 movedTangent(mat3 m, vec4 t) { return vec4(m * t.xyz, t.w); }

void main() {
    uint i = gl_GlobalInvocationID.x;
    if (i >= parameters.count)
        return;
    uvec2 entry = moving[i];
    InstanceMotion m = motion[entry.y];
    mat3 normalMatrix = mat3(m.normalFromRest), linear = mat3(m.fromRest);
    TriangleData t = rest[i];
    t.position0 = movedPoint(m.fromRest, t.position0);
    t.position1 = movedPoint(m.fromRest, t.position1);
    t.position2 = movedPoint(m.fromRest, t.position2);
    t.normal0 = movedNormal(normalMatrix, t.normal0);
    t.normal1 = movedNormal(normalMatrix, t.normal1);
    t.normal2 = movedNormal(normalMatrix, t.normal2);
    t.tangent0 = movedTangent(linear, t.tangent0);
    t.tangent1 = movedTangent(linear, t.tangent1);
    t.tangent2 = movedTangent(linear, t.tangent2);
    triangles[entry.x] = t;
}
