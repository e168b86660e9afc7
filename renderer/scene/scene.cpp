#include "scene/scene.hpp"

#include <algorithm>

namespace glint::scene {

std::size_t Scene::triangleCount() const {
    std::size_t count = 0;
    for (const Instance& instance : instances)
        count += meshes[instance.mesh].triangles.size();
    return count;
}

Bounds Scene::worldBounds() const {
    Bounds bounds;
    for (const Instance& instance : instances)
        for (const glm::vec3& p : meshes[instance.mesh].positions)
            bounds.extend(glm::vec3(instance.transform * glm::vec4(p, 1.0f)));
    return bounds;
}

bool Scene::hasMotion() const {
    for (const Instance& instance : instances)
        if (instance.moves())
            return true;
    return false;
}

Camera cameraAt(Camera camera, float time) {
    const auto& path = camera.path;
    if (path.empty())
        return camera;
    std::size_t next = 0;
    while (next < path.size() && path[next].time < time)
        ++next;
    if (next == 0 || next == path.size()) {
        const CameraKey& end = next == 0 ? path.front() : path.back();
        camera.position = end.position;
        camera.target = end.target;
        return camera;
    }
    const CameraKey& a = path[next - 1];
    const CameraKey& b = path[next];
    const float t = (time - a.time) / std::max(b.time - a.time, 1e-6f);
    camera.position = glm::mix(a.position, b.position, t);
    camera.target = glm::mix(a.target, b.target, t);
    return camera;
}

Scene posedAt(const Scene& scene, float time) {
    Scene posed = scene;
    for (Instance& instance : posed.instances) {
        instance.transform = instance.transformAt(time);
        instance.motion = {};
    }
    posed.camera = cameraAt(scene.camera, time);
    posed.camera.path.clear();
    return posed;
}

} // namespace glint::scene
