#pragma once
// The scene as the shared integrator reads it (shading/scene_layout.glsl): world triangles with
// their attributes, converted materials, textures as one texel array, the local lights
// (emissive triangles and punctual lights) with their selection CDF, and the light parameters.
// Built once on the host; the CPU reference reads it directly and the GPU path tracer uploads the
// same arrays.

#include "accel/world_triangles.hpp"
#include "shading/material.glsl"
#include "shading/scene_features.glsl"
#include "shading/scene_layout.glsl"

#include <vector>

namespace glint::shading {

struct SceneData {
    std::vector<TriangleData> triangles;              // per world triangle
    std::vector<std::uint32_t> instanceFirstTriangle; // per instance
    std::vector<Material> materials;
    std::vector<MaterialTextures> materialTextures;
    std::vector<TextureInfo> textures;
    std::vector<glm::vec4> texels;
    std::vector<LocalLight> localLights; // emissive triangles, then punctual lights
    SceneLights lights;
};

SceneData buildSceneData(const scene::Scene& scene, const accel::WorldTriangles& triangles);

// The kUses* bits of what the scene's materials use (scene_features.glsl).
std::uint32_t sceneFeatures(const SceneData& data);

} // namespace glint::shading
