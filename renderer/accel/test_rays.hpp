#pragma once
// Seeded ray batches for checking and measuring tracers: coherent camera rays in scanline order,
// and incoherent rays leaving random surface points in uniformly random directions.

#include "accel/world_triangles.hpp"
#include "shading/ray.glsl"

#include <vector>

namespace glint::accel {

// Rays through jittered pixel centres of a 16:9 image of about `count` pixels, row by row.
std::vector<shading::Ray> cameraRays(const scene::Camera& camera, std::size_t count,
                                     std::uint32_t seed);

// Rays from uniformly chosen points on area-weighted random triangles, in uniformly random
// directions, with the origin offset off the surface (offsetRayOrigin) to the side they leave.
std::vector<shading::Ray> surfaceRays(const WorldTriangles& triangles, std::size_t count,
                                      std::uint32_t seed);

// The same rays reordered for coherence, as a pass could bin the rays it generates in bulk:
// by direction octant, then by the Morton code of the origin on a 512^3 grid over the box
// [boundsMin, boundsMax]. Neighbours in the result start near each other and point the same way.
std::vector<shading::Ray> coherenceSorted(std::vector<shading::Ray> rays,
                                          const glm::vec3& boundsMin, const glm::vec3& boundsMax);

// Two tracers agree on a ray when both miss, or both hit the same triangle, or both hit with
// distances within `tolerance` (an edge shared by two triangles may go either way).
bool hitsAgree(const shading::Hit& a, const shading::Hit& b, float tolerance);

} // namespace glint::accel
