#include "pipeline/gpu_scene.hpp"

#include <algorithm>
#include <limits>
#include <tuple>

namespace glint {

namespace {

// Per axis, the 1st and 99th percentile of the triangles' centroids.
std::pair<glm::vec3, glm::vec3> centralRange(const std::vector<shading::TriangleData>& triangles) {
    if (triangles.empty())
        return {glm::vec3(0.0f), glm::vec3(0.0f)};
    std::vector<float> coordinates(triangles.size());
    glm::vec3 low(0.0f), high(0.0f);
    const std::size_t last = triangles.size() - 1;
    for (int axis = 0; axis < 3; ++axis) {
        for (std::size_t i = 0; i < triangles.size(); ++i) {
            const shading::TriangleData& t = triangles[i];
            coordinates[i] = (t.position0[axis] + t.position1[axis] + t.position2[axis]) / 3.0f;
        }
        std::sort(coordinates.begin(), coordinates.end());
        low[axis] = coordinates[last / 100];
        high[axis] = coordinates[last - last / 100];
    }
    return {low, high};
}

MovingGeometry movingGeometry(const scene::Scene& scene, const shading::SceneData& data,
                              const accel::GpuBvh& bvh) {
    MovingGeometry moving;
    std::vector<bool> moves(scene.instances.size(), false);
    for (std::uint32_t i = 0; i < scene.instances.size(); ++i) {
        if (!scene.instances[i].moves())
            continue;
        moves[i] = true;
        const auto slot = static_cast<std::uint32_t>(moving.instances.size());
        moving.instances.push_back(i);
        const std::uint32_t first = data.instanceFirstTriangle[i];
        const auto count =
            static_cast<std::uint32_t>(scene.meshes[scene.instances[i].mesh].triangles.size());
        for (std::uint32_t t = first; t < first + count; ++t) {
            moving.triangles.emplace_back(t, slot);
            moving.rest.push_back(data.triangles[t]);
        }
    }
    moving.refit = accel::planRefit(bvh, moves);
    return moving;
}

} // namespace

GpuScene::GpuScene(gpu::Context& gpu, const scene::Scene& scene)
    : scene_(scene)
    , rayCounters_(gpu, 4 * sizeof(std::uint32_t),
                   vk::BufferUsageFlagBits::eStorageBuffer | vk::BufferUsageFlagBits::eTransferSrc |
                       vk::BufferUsageFlagBits::eTransferDst,
                   gpu::MemoryUse::DeviceLocal) {
    const accel::WorldTriangles triangles = accel::flattenTriangles(scene);
    const accel::GpuBvh bvh = accel::buildBvh(triangles);
    bvhStats_ = bvh.stats;
    const shading::SceneData data = shading::buildSceneData(scene, triangles);
    triangleCount_ = static_cast<std::uint32_t>(data.triangles.size());
    lights_ = data.lights;
    features_ = shading::sceneFeatures(data);
    boundsMin_ = glm::vec3(std::numeric_limits<float>::max());
    boundsMax_ = -boundsMin_;
    for (const shading::TriangleData& t : data.triangles)
        for (const glm::vec4& p : {t.position0, t.position1, t.position2}) {
            boundsMin_ = glm::min(boundsMin_, glm::vec3(p));
            boundsMax_ = glm::max(boundsMax_, glm::vec3(p));
        }
    std::tie(detailMin_, detailMax_) = centralRange(data.triangles);
    for (const shading::Material& m : data.materials) {
        allLambertian_ = allLambertian_ && shading::materialIsLambertian(m);
        hasGlass_ = hasGlass_ || shading::materialIsTransmissive(m);
        hasTranslucent_ = hasTranslucent_ || shading::materialIsTranslucent(m);
        hasSpecular_ = hasSpecular_ || m.info.y < shading::kNoSpecularLobe;
    }
    // A moving scene's BVH may be rebuilt without spatial splits: at most one node and one
    // reference per triangle.
    const std::size_t rebuilt = scene.hasMotion() ? triangles.size() : 0;
    if (scene.hasMotion())
        moving_ = movingGeometry(scene, data, bvh);
    // Order = binding order in gpu_scene_bindings.glsl (SceneBuffer). Every buffer may be
    // viewed as texels (kTexelBuffers lists those that are).
    auto add = [&](const auto& contents, std::size_t capacity = 0) {
        buffers_.push_back(gpu::storageBufferWith(gpu, contents, capacity, gpu::kTexelBufferUsage));
    };
    add(bvh.nodes, shading::kBvhNodeWords * rebuilt);
    add(bvh.vertices, 3 * rebuilt);
    add(bvh.ids, rebuilt);
    add(data.triangles);
    add(data.instanceFirstTriangle);
    add(data.materials);
    add(data.materialTextures);
    add(data.textures);
    add(data.texels);
    add(data.localLights);
    add(std::vector<shading::SceneLights>{data.lights});
    add(std::vector<glm::mat4>(scene.instances.size(), glm::mat4(1.0f)));
    texelViews_.resize(buffers_.size());
    for (const auto& [which, format] : kTexelBuffers)
        texelViews_[static_cast<std::uint32_t>(which)].emplace(gpu, buffer(which), format);
}

void GpuScene::bind(gpu::DescriptorWrites& writes, std::uint32_t first) const {
    for (std::uint32_t i = 0; i < buffers_.size(); ++i) {
        if (texelViews_[i])
            writes.texelBuffer(first + i, texelViews_[i]->handle());
        else
            writes.storageBuffer(first + i, buffers_[i].handle());
    }
    writes.storageBuffer(first + static_cast<std::uint32_t>(buffers_.size()),
                         rayCounters_.handle());
}

std::vector<vk::DescriptorType> GpuScene::bindingTypes() {
    std::vector<vk::DescriptorType> types(kBindingCount, vk::DescriptorType::eStorageBuffer);
    for (std::uint32_t i = 0; i + 1 < kBindingCount; ++i) // the last one: the ray counters
        types[i] = descriptorTypeOf(SceneBuffer(i));
    return types;
}

std::vector<std::pair<std::uint32_t, std::uint32_t>> sceneSpecialization(const GpuScene* scene) {
    return {{shading::kSceneFeaturesConstantId,
             scene ? scene->features() : shading::kAllSceneFeatures}};
}

} // namespace glint
