// GPU side of GpuScene: declares its buffers at bindings GLINT_SCENE_BINDING + 0..12 (define it
// before including) and provides the accessors the shared shading code reads the scene through,
// with the compute BVH traversal as the ray tracer. Every ray traced through GLINT_TRACE_CLOSEST
// and GLINT_TRACE_ANY is counted, with the BVH inner nodes it visited, in the scene's ray
// counters, which the frame loop reads and clears after each pass (pipeline/pass_counters.hpp).
#ifndef GLINT_PIPELINE_GPU_SCENE_BINDINGS_GLSL
#define GLINT_PIPELINE_GPU_SCENE_BINDINGS_GLSL

#include "shading/material.glsl"
#include "shading/scene_layout.glsl"

layout(binding = GLINT_SCENE_BINDING + 3, std430) readonly buffer SceneTriangles { TriangleData sceneTriangles[]; };
layout(binding = GLINT_SCENE_BINDING + 4, std430) readonly buffer SceneInstances { uint sceneInstanceFirst[]; };
layout(binding = GLINT_SCENE_BINDING + 5, std430) readonly buffer SceneMaterials { Material sceneMaterials[]; };
layout(binding = GLINT_SCENE_BINDING + 6, std430) readonly buffer SceneMaterialTextures { MaterialTextures sceneMaterialTextures[]; };
layout(binding = GLINT_SCENE_BINDING + 7, std430) readonly buffer SceneTextures { TextureInfo sceneTextures[]; };
layout(binding = GLINT_SCENE_BINDING + 8, std430) readonly buffer SceneTexels { vec4 sceneTexels[]; };
layout(binding = GLINT_SCENE_BINDING + 9, std430) readonly buffer SceneLocalLights { LocalLight sceneLocalLights[]; };
layout(binding = GLINT_SCENE_BINDING + 10, std430) readonly buffer SceneLightData { SceneLights sceneLights; };
// 64-bit counts as (low, high) words: rays traced, then BVH inner nodes visited.
// Per instance: from this frame's world space to where the same point of the instance was in the
// previous frame (identity for a static instance).
layout(binding = GLINT_SCENE_BINDING + 11, std430) readonly buffer SceneInstanceMotion { mat4 sceneToPreviousFrame[]; };
layout(binding = GLINT_SCENE_BINDING + 12, std430) buffer SceneRayCounters { uint sceneRayCounters[4]; };

#define GLINT_SCENE_PARAMS
#define GLINT_SCENE_ARGS
#define GLINT_INSTANCE_FIRST_TRIANGLE(i) sceneInstanceFirst[i]
#define GLINT_TRIANGLE(i) sceneTriangles[i]
#define GLINT_MATERIAL(i) sceneMaterials[i]
#define GLINT_MATERIAL_TEXTURES(i) sceneMaterialTextures[i]
#define GLINT_TEXTURE_INFO(i) sceneTextures[i]
#define GLINT_TEXEL(i) sceneTexels[i]
#define GLINT_LIGHTS() sceneLights
#define GLINT_LOCAL_LIGHT(i) sceneLocalLights[i]

// The traversal skips hits where an alpha mask or blend leaves no surface.
#include "shading/alpha_mask.glsl"
#define GLINT_SURFACE_PRESENT(id, barycentrics, ray)                                               \
    surfacePresent(sceneInstanceFirst[(id).x] + (id).y, barycentrics,                             \
                   rayBlendSample(ray, sceneInstanceFirst[(id).x] + (id).y))
#define GLINT_SCENE_HAS_ALPHA_MASKS (sceneLights.scene.x != 0.0)
#define GLINT_BVH_BINDING GLINT_SCENE_BINDING
#include "accel/bvh_bindings.glsl"

#extension GL_KHR_shader_subgroup_arithmetic : require

void addToRayCounter(uint word, uint amount) {
    uint before = atomicAdd(sceneRayCounters[word], amount);
    if (before + amount < before) // the low word wrapped: carry into the high word
        atomicAdd(sceneRayCounters[word + 1u], 1u);
}

// One pair of atomics per subgroup rather than per ray: the sums cover exactly the invocations
// tracing at this point, whatever the control flow around it.
void countRay(uint nodesVisited) {
    uint rays = subgroupAdd(1u);
    uint nodes = subgroupAdd(nodesVisited);
    if (subgroupElect()) {
        addToRayCounter(0u, rays);
        addToRayCounter(2u, nodes);
    }
}

Hit countedTraceClosest(Ray ray) {
    Hit hit = traceClosest(ray);
    countRay(hit.nodesVisited);
    return hit;
}

bool countedTraceAny(Ray ray) {
    Hit hit = traverseBvh(ray, true);
    countRay(hit.nodesVisited);
    return hit.instance != kNoHit;
}

#define GLINT_TRACE_CLOSEST(ray) countedTraceClosest(ray)
#define GLINT_TRACE_ANY(ray) countedTraceAny(ray)

#endif
