#pragma once
// Embree's own scene over the same world-space triangles as the GPU BVH: one triangle geometry
// per instance (geometry id = instance index, primitive id = triangle in the mesh), robust
// traversal, high build quality. Used by the reference path tracer and to check the GPU tracer.

#include "accel/world_triangles.hpp"
#include "shading/ray.glsl"

#include <embree3/rtcore.h>
#include <functional>
#include <span>

namespace glint::accel {

// Whether a hit of `ray` on `primitive` of `instance` at `barycentrics` (weights of corners 1
// and 2) counts: alpha masks and blending (shading/alpha_mask.glsl); empty, every hit counts.
using SurfaceFilter = std::function<bool(const shading::Ray& ray, std::uint32_t instance,
                                         std::uint32_t primitive, glm::vec2 barycentrics)>;

class EmbreeScene {
public:
    explicit EmbreeScene(const WorldTriangles& triangles, SurfaceFilter filter = {});
    ~EmbreeScene();
    EmbreeScene(const EmbreeScene&) = delete;
    EmbreeScene& operator=(const EmbreeScene&) = delete;

    shading::Hit intersect(const shading::Ray& ray) const; // rtcIntersect1
    bool occluded(const shading::Ray& ray) const;          // rtcOccluded1

    // Traces every ray, one rtcIntersect1 / rtcOccluded1 call each, on all cores.
    void intersectAll(std::span<const shading::Ray> rays, std::span<shading::Hit> hits) const;
    void occludedAll(std::span<const shading::Ray> rays, std::span<std::uint8_t> occluded) const;
    // Traces every ray in packets of eight consecutive rays (rtcIntersect8, coherent context),
    // on all cores: Embree's own limit for coherent rays such as a camera's.
    void intersectAllInPackets(std::span<const shading::Ray> rays,
                               std::span<shading::Hit> hits) const;

private:
    static void filterHits(const RTCFilterFunctionNArguments* arguments);

    RTCDevice device_;
    RTCScene scene_;
    SurfaceFilter filter_;
};

} // namespace glint::accel
