#include "accel/world_triangles.hpp"

namespace glint::accel {

namespace {

template <typename TransformOf>
WorldTriangles flatten(const scene::Scene& scene, TransformOf transformOf) {
    WorldTriangles world;
    world.vertices.reserve(3 * scene.triangleCount());
    world.ids.reserve(scene.triangleCount());
    for (std::uint32_t i = 0; i < scene.instances.size(); ++i) {
        const scene::Instance& instance = scene.instances[i];
        const scene::Mesh& mesh = scene.meshes[instance.mesh];
        const glm::mat4 transform = transformOf(instance);
        for (std::uint32_t t = 0; t < mesh.triangles.size(); ++t) {
            for (int corner = 0; corner < 3; ++corner) {
                const glm::vec3 p = mesh.positions[mesh.triangles[t][corner]];
                world.vertices.push_back(glm::vec3(transform * glm::vec4(p, 1.0f)));
            }
            world.ids.push_back({i, t});
        }
    }
    return world;
}

} // namespace

WorldTriangles flattenTriangles(const scene::Scene& scene) {
    return flatten(scene, [](const scene::Instance& instance) { return instance.transform; });
}

WorldTriangles flattenTrianglesAt(const scene::Scene& scene, float time) {
    return flatten(scene,
                   [time](const scene::Instance& instance) { return instance.transformAt(time); });
}

} // namespace glint::accel
