#pragma once
// A scene on the GPU: the BVH (accel/bvh.hpp) and the shared integrator's scene data
// (shading/scene_data.hpp) in buffers (descriptorTypeOf says how each is bound), at consecutive
// bindings as pipeline/gpu_scene_bindings.glsl declares them, each instance's motion since the
// previous frame, and the ray counters that every traversal in a shader adds to (rays traced, BVH
// inner nodes visited: two 64-bit counts as 32-bit word pairs). The buffers hold the scene at time
// 0; the accel.update pass moves the moving instances (passes/accel_update/).

#include "accel/bvh.hpp"
#include "accel/bvh_refit.hpp"
#include "gpu/pipelines.hpp"
#include "gpu/resources.hpp"
#include "shading/scene_data.hpp"

#include <array>
#include <optional>
#include <utility>

namespace glint {

// What moves in a scene, for the accel.update pass.
struct MovingGeometry {
    std::vector<std::uint32_t> instances; // the moving instances
    // Their triangles: (world triangle, index into `instances`), with their data at time 0.
    std::vector<glm::uvec2> triangles;
    std::vector<shading::TriangleData> rest;
    accel::RefitPlan refit; // of the BVH as built
};

// The scene's buffers, in binding order.
enum class SceneBuffer : std::uint32_t {
    BvhNodes,
    BvhVertices,
    BvhIds,
    Triangles,
    InstanceFirstTriangle,
    Materials,
    MaterialTextures,
    Textures,
    Texels,
    LocalLights,
    Lights,
    InstanceMotion, // per instance: mat4 from this frame's world position to the previous one's
};

// The buffers the shaders read as texel buffers (gpu::TexelView): those of the traversal, the hit
// shading and the texture lookups, whose loads diverge. The rest are storage buffers.
inline constexpr std::array<std::pair<SceneBuffer, vk::Format>, 8> kTexelBuffers{{
    {SceneBuffer::BvhNodes, vk::Format::eR32G32B32A32Uint},
    {SceneBuffer::BvhVertices, vk::Format::eR32G32B32A32Sfloat},
    {SceneBuffer::Triangles, vk::Format::eR32G32B32A32Sfloat},
    {SceneBuffer::Materials, vk::Format::eR32G32B32A32Sfloat},
    {SceneBuffer::MaterialTextures, vk::Format::eR32G32B32A32Uint},
    {SceneBuffer::Textures, vk::Format::eR32G32B32A32Uint},
    {SceneBuffer::Texels, vk::Format::eR32G32B32A32Sfloat},
    {SceneBuffer::LocalLights, vk::Format::eR32G32B32A32Sfloat},
}};

// Texel buffers as kTexelBuffers lists them, the rest storage buffers. (Uniform buffers are no
// faster: on lavapipe, binding one made the frame's passes up to 4x slower.)
constexpr vk::DescriptorType descriptorTypeOf(SceneBuffer which) {
    for (const auto& texel : kTexelBuffers)
        if (texel.first == which)
            return vk::DescriptorType::eUniformTexelBuffer;
    return vk::DescriptorType::eStorageBuffer;
}

class GpuScene {
public:
    static constexpr std::uint32_t kBindingCount = 13;

    GpuScene(gpu::Context& gpu, const scene::Scene& scene);

    // Writes the scene's buffers at bindings [first, first + kBindingCount).
    void bind(gpu::DescriptorWrites& writes, std::uint32_t first) const;
    static std::vector<vk::DescriptorType> bindingTypes();

    const scene::Scene& scene() const { return scene_; }
    const gpu::Buffer& rayCounters() const { return rayCounters_; }
    const accel::BvhStats& bvhStats() const { return bvhStats_; }
    std::uint32_t triangleCount() const { return triangleCount_; }
    const shading::SceneLights& lights() const { return lights_; }
    const gpu::Buffer& buffer(SceneBuffer which) const {
        return buffers_[static_cast<std::uint32_t>(which)];
    }
    // Null when nothing in the scene moves.
    const MovingGeometry* moving() const { return moving_ ? &*moving_ : nullptr; }
    // World-space bounds of every triangle.
    glm::vec3 boundsMin() const { return boundsMin_; }
    glm::vec3 boundsMax() const { return boundsMax_; }
    // Where the scene's detail is: on each axis, the range of the central 98% of triangle
    // centroids, so a ground plane reaching far beyond the objects does not stretch it.
    glm::vec3 detailMin() const { return detailMin_; }
    glm::vec3 detailMax() const { return detailMax_; }
    // Whether every material is a single Lambertian layer (shading::materialIsLambertian).
    bool allLambertian() const { return allLambertian_; }
    // Whether any material is glass (materialIsTransmissive) or translucent
    // (materialIsTranslucent).
    bool hasGlass() const { return hasGlass_; }
    bool hasTranslucent() const { return hasTranslucent_; }
    // Whether any material has a specular lobe (Material.info.y).
    bool hasSpecular() const { return hasSpecular_; }
    // The kUses* bits of what its materials use (shading/scene_features.glsl).
    std::uint32_t features() const { return features_; }

private:
    const scene::Scene& scene_;
    accel::BvhStats bvhStats_;
    std::uint32_t triangleCount_ = 0;
    shading::SceneLights lights_{};
    glm::vec3 boundsMin_{0.0f}, boundsMax_{0.0f};
    glm::vec3 detailMin_{0.0f}, detailMax_{0.0f};
    bool allLambertian_ = true;
    bool hasGlass_ = false, hasTranslucent_ = false, hasSpecular_ = false;
    std::uint32_t features_ = 0;
    std::vector<gpu::Buffer> buffers_;
    std::vector<std::optional<gpu::TexelView>> texelViews_; // per buffer, for kTexelBuffers
    gpu::Buffer rayCounters_;
    std::optional<MovingGeometry> moving_;
};

// The shared specialisation that fits a pipeline's shaders to the scene's features (every feature
// without a scene); pipelines that shade the scene's surfaces pass it.
std::vector<std::pair<std::uint32_t, std::uint32_t>> sceneSpecialization(const GpuScene* scene);

} // namespace glint
