#version 460
#extension GL_GOOGLE_include_directive : require
// One tree level of a BVH refit: each invocation recomputes the planned child boxes of one node,
// a leaf child's from its triangles' vertices, an inner child's as the union of that node's own
// child boxes (refitted by the previous, deeper dispatch).

layout(local_size_x = 64) in;

#include "shading/bvh_layout.glsl"

layout(binding = 0, std430) buffer Nodes { uvec4 nodes[]; };
layout(binding = 1, std430) readonly buffer Vertices { vec4 vertices[]; };
layout(binding = 2, std430) readonly buffer Plan { uvec2 plan[]; };
layout(push_constant) uniform Level { uint first; uint count; } level;

void main() {
    uint i = gl_GlobalInvocationID.x;
    if (i >= level.count)
        return;
    uvec2 entry = plan[level.first + i];
    uint base = entry.x * kBvhNodeWords;
    uvec4 children = nodes[base + 6u];
    for (uint c = 0u; c < 4u; ++c) {
        if ((entry.y & (1u << c)) == 0u)
            continue;
        uint child = children[c];
        vec3 lo = vec3(uintBitsToFloat(0x7F800000u)), hi = -lo;
        if (bvhIsLeaf(child)) {
            uint first = bvhLeafFirst(child), count = bvhLeafCount(child);
            for (uint v = 3u * first; v < 3u * (first + count); ++v) {
                lo = min(lo, vertices[v].xyz);
                hi = max(hi, vertices[v].xyz);
            }
        } else {
            uint childBase = child * kBvhNodeWords;
            uvec4 grandchildren = nodes[childBase + 6u];
            for (uint g = 0u; g < 4u; ++g) {
                if (grandchildren[g] == kBvhEmptyChild)
                    continue;
                lo = min(lo, uintBitsToFloat(uvec3(nodes[childBase + 0u][g], nodes[childBase + 2u][g], nodes[childBase + 4u][g])));
                hi = max(hi, uintBitsToFloat(uvec3(nodes[childBase + 1u][g], nodes[childBase + 3u][g], nodes[childBase + 5u][g])));
            }
        }
        nodes[base + 0u][c] = floatBitsToUint(lo.x);
        nodes[base + 1u][c] = floatBitsToUint(hi.x);
        nodes[base + 2u][c] = floatBitsToUint(lo.y);
        nodes[base + 3u][c] = floatBitsToUint(hi.y);
        nodes[base + 4u][c] = floatBitsToUint(lo.z);
        nodes[base + 5u][c] = floatBitsToUint(hi.z);
    }
}
