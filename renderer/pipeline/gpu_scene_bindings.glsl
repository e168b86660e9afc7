// GPU side of GpuScene: declares its buffers at bindings GLINT_SCENE_BINDING + 0..12 (define it
// before including) and provides the accessors the shared shading code reads the scene through,
// with the compute BVH traversal as the ray tracer. Every ray traced through GLINT_TRACE_CLOSEST
// and GLINT_TRACE_ANY is counted, with the BVH inner nodes it visited, in the scene's ray
// counters, which the frame loop reads and clears after each pass (pipeline/pass_counters.hpp).
#ifndef GLINT_PIPELINE_GPU_SCENE_BINDINGS_GLSL
#define GLINT_PIPELINE_GPU_SCENE_BINDINGS_GLSL

#include "shading/material.glsl"
#include "shading/scene_layout.glsl"

// Bindings 0, 1 (the BVH's), 3, 5, 6, 7, 8 and 9 are texel buffers (GpuScene's kTexelBuffers):
// lavapipe gathers a texel fetch but loops over the lanes for a storage-buffer load. Their records
// are read one 16-byte texel at a time; the compiler drops the fetches of unused members.
layout(binding = GLINT_SCENE_BINDING + 3) uniform samplerBuffer sceneTriangles;
layout(binding = GLINT_SCENE_BINDING + 4, std430) readonly buffer SceneInstances { uint sceneInstanceFirst[]; };
layout(binding = GLINT_SCENE_BINDING + 5) uniform samplerBuffer sceneMaterials;
layout(binding = GLINT_SCENE_BINDING + 6) uniform usamplerBuffer sceneMaterialTextures;
layout(binding = GLINT_SCENE_BINDING + 7) uniform usamplerBuffer sceneTextures;
layout(binding = GLINT_SCENE_BINDING + 8) uniform samplerBuffer sceneTexels;
layout(binding = GLINT_SCENE_BINDING + 9) uniform samplerBuffer sceneLocalLights;
layout(binding = GLINT_SCENE_BINDING + 10, std430) readonly buffer SceneLightData { SceneLights sceneLights; };
// 64-bit counts as (low, high) words: rays traced, then BVH inner nodes visited.
// Per instance: from this frame's world space to where the same point of the instance was in the
// previous frame (identity for a static instance).
layout(binding = GLINT_SCENE_BINDING + 11, std430) readonly buffer SceneInstanceMotion { mat4 sceneToPreviousFrame[]; };
layout(binding = GLINT_SCENE_BINDING + 12, std430) buffer SceneRayCounters { uint sceneRayCounters[4]; };

TriangleData sceneTriangle(uint i) {
    int at = int(i * kTriangleDataTexels);
    return TriangleData(texelFetch(sceneTriangles, at), texelFetch(sceneTriangles, at + 1),
                        texelFetch(sceneTriangles, at + 2), texelFetch(sceneTriangles, at + 3),
                        texelFetch(sceneTriangles, at + 4), texelFetch(sceneTriangles, at + 5),
                        texelFetch(sceneTriangles, at + 6), texelFetch(sceneTriangles, at + 7),
                        texelFetch(sceneTriangles, at + 8), texelFetch(sceneTriangles, at + 9));
}

Material sceneMaterial(uint i) {
    int at = int(i * kMaterialTexels);
    Material m;
    for (int l = 0; l < int(kMaxLayers); ++l) {
        m.layers[l].color = texelFetch(sceneMaterials, at + 4 * l);
        m.layers[l].conductorK = texelFetch(sceneMaterials, at + 4 * l + 1);
        m.layers[l].parameters = texelFetch(sceneMaterials, at + 4 * l + 2);
        m.layers[l].base = texelFetch(sceneMaterials, at + 4 * l + 3);
    }
    m.emission = texelFetch(sceneMaterials, at + 4 * int(kMaxLayers));
    m.info = texelFetch(sceneMaterials, at + 4 * int(kMaxLayers) + 1);
    return m;
}

// Material i's info.y alone: the GGX alpha of its widest specular lobe.
float sceneMaterialWidestAlpha(uint i) {
    return texelFetch(sceneMaterials, int(i * kMaterialTexels) + 4 * int(kMaxLayers) + 1).y;
}

MaterialTextures sceneMaterialTexturesAt(uint i) {
    int at = int(i * kMaterialTexturesTexels);
    return MaterialTextures(ivec4(texelFetch(sceneMaterialTextures, at)),
                            ivec4(texelFetch(sceneMaterialTextures, at + 1)),
                            uintBitsToFloat(texelFetch(sceneMaterialTextures, at + 2)));
}

LocalLight sceneLocalLight(uint i) {
    int at = int(i * kLocalLightTexels);
    return LocalLight(texelFetch(sceneLocalLights, at), texelFetch(sceneLocalLights, at + 1),
                      texelFetch(sceneLocalLights, at + 2), texelFetch(sceneLocalLights, at + 3));
}

#define GLINT_SCENE_PARAMS
#define GLINT_SCENE_ARGS
#define GLINT_INSTANCE_FIRST_TRIANGLE(i) sceneInstanceFirst[i]
#define GLINT_TRIANGLE(i) sceneTriangle(i)
#define GLINT_MATERIAL(i) sceneMaterial(i)
#define GLINT_MATERIAL_TEXTURES(i) sceneMaterialTexturesAt(i)
#define GLINT_TEXTURE_INFO(i) TextureInfo(texelFetch(sceneTextures, int(i)))
#define GLINT_TEXEL(i) texelFetch(sceneTexels, int(i))
#define GLINT_LIGHTS() sceneLights
#define GLINT_LOCAL_LIGHT(i) sceneLocalLight(i)

// The traversal skips hits where an alpha mask or blend leaves no surface.
#include "shading/alpha_mask.glsl"
#define GLINT_SURFACE_PRESENT(id, barycentrics, ray)                                               \
    surfacePresent(sceneInstanceFirst[(id).x] + (id).y, barycentrics,                             \
                   rayBlendSample(ray, sceneInstanceFirst[(id).x] + (id).y))
#define GLINT_SCENE_HAS_ALPHA_MASKS sceneUses(kUsesAlpha)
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
