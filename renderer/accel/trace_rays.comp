#version 460
#extension GL_GOOGLE_include_directive : require
// Traces a buffer of rays through the BVH: closest hit, or any hit when kAnyHit.

layout(local_size_x = 64) in;
layout(constant_id = 0) const bool kAnyHit = false;

#define GLINT_BVH_BINDING 0
#include "accel/bvh_bindings.glsl"

struct RayRecord {
    vec4 originTMin;
    vec4 directionTMax;
};
struct HitRecord {
    float t;
    uint instance;
    uint primitive;
    uint nodesVisited;
    vec2 barycentrics;
    vec2 unused;
};
layout(binding = 3, std430) readonly buffer Rays { RayRecord rays[]; };
layout(binding = 4, std430) writeonly buffer Hits { HitRecord hits[]; };
layout(push_constant) uniform Parameters { uint rayCount; } parameters;

void main() {
    uint i = gl_GlobalInvocationID.x;
    if (i >= parameters.rayCount)
        return;
    Ray ray = Ray(rays[i].originTMin.xyz, rays[i].originTMin.w, rays[i].directionTMax.xyz,
                  rays[i].directionTMax.w);
    if (kAnyHit) {
        Hit hit = traverseBvh(ray, true); // traceAny, with the nodes it visited
        hits[i] = HitRecord(0.0, hit.instance != kNoHit ? 0u : kNoHit, 0u, hit.nodesVisited,
                            vec2(0.0), vec2(0.0));
    } else {
        Hit hit = traceClosest(ray);
        hits[i] = HitRecord(hit.t, hit.instance, hit.primitive, hit.nodesVisited,
                            hit.barycentrics, vec2(0.0));
    }
}
