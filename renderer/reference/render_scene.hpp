#pragma once
// A scene prepared for the CPU reference: Embree geometry over the world triangles and the
// shared integrator's scene data (shading/scene_data.hpp), read in place.

#include "accel/embree_scene.hpp"
#include "shading/scene_data.hpp"

#include <memory>

namespace glint::reference {

// Embree skips the holes of alpha masks by the shared test (shading/alpha_mask.glsl).
struct RenderScene {
    const scene::Scene& scene;
    accel::WorldTriangles triangles;
    shading::SceneData data;
    std::unique_ptr<accel::EmbreeScene> embree;

    explicit RenderScene(const scene::Scene& source);
    RenderScene(const RenderScene&) = delete; // the filter holds `this`
    RenderScene& operator=(const RenderScene&) = delete;
};

} // namespace glint::reference
