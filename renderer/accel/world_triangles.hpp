#pragma once
// The scene's triangles in world space, one flat list over all instances: the input to both the
// GPU BVH and the Embree scene, so the two trace exactly the same geometry.

#include "scene/scene.hpp"

namespace glint::accel {

struct TriangleId {
    std::uint32_t instance;  // index into Scene::instances
    std::uint32_t primitive; // triangle index within the instance's mesh
};

struct WorldTriangles {
    std::vector<glm::vec3> vertices; // 3 per triangle
    std::vector<TriangleId> ids;     // 1 per triangle

    std::size_t size() const { return ids.size(); }
    glm::vec3 vertex(std::size_t triangle, int corner) const {
        return vertices[3 * triangle + corner];
    }
};

// Every instance at Instance::transform (a moving one at its time-0 pose).
WorldTriangles flattenTriangles(const scene::Scene& scene);
// Every instance at its pose at `time` seconds.
WorldTriangles flattenTrianglesAt(const scene::Scene& scene, float time);

} // namespace glint::accel
