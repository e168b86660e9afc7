#pragma once
// The C++ build of shading/path_tracer.glsl: the shared estimator with Embree as its ray
// tracer and the scene data read from host memory.

#include "reference/render_scene.hpp"

namespace glint::shading {
struct CpuSceneView {
    const SceneData* data;
    const accel::EmbreeScene* embree;
};
} // namespace glint::shading

#define GLINT_SCENE_PARAMS const CpuSceneView &scene,
#define GLINT_SCENE_ARGS scene,
#define GLINT_TRACE_CLOSEST(ray) scene.embree->intersect(ray)
#define GLINT_TRACE_ANY(ray) scene.embree->occluded(ray)
#define GLINT_INSTANCE_FIRST_TRIANGLE(i) scene.data->instanceFirstTriangle[i]
#define GLINT_TRIANGLE(i) scene.data->triangles[i]
#define GLINT_MATERIAL(i) scene.data->materials[i]
#define GLINT_MATERIAL_TEXTURES(i) scene.data->materialTextures[i]
#define GLINT_TEXTURE_INFO(i) scene.data->textures[i]
#define GLINT_TEXEL(i) scene.data->texels[i]
#define GLINT_LIGHTS() scene.data->lights
#define GLINT_LOCAL_LIGHT(i) scene.data->localLights[i]
#include "shading/alpha_mask.glsl"
#include "shading/path_tracer.glsl"
#undef GLINT_SCENE_PARAMS
#undef GLINT_SCENE_ARGS
#undef GLINT_TRACE_CLOSEST
#undef GLINT_TRACE_ANY
#undef GLINT_INSTANCE_FIRST_TRIANGLE
#undef GLINT_TRIANGLE
#undef GLINT_MATERIAL
#undef GLINT_MATERIAL_TEXTURES
#undef GLINT_TEXTURE_INFO
#undef GLINT_TEXEL
#undef GLINT_LIGHTS
#undef GLINT_LOCAL_LIGHT

namespace glint::reference {
inline shading::CpuSceneView viewOf(const RenderScene& scene) {
    return {&scene.data, scene.embree.get()};
}
} // namespace glint::reference
