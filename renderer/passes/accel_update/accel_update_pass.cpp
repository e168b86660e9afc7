#include "passes/accel_update/accel_update_pass.hpp"

#include "accel/bvh_refit.hpp"
#include "passes/accel_update/accel_transform.comp.h"
#include "passes/accel_update/accel_vertices.comp.h"
#include "pipeline/gpu_scene.hpp"

#include <optional>

namespace glint::accel_update {

namespace {

struct InstanceMotion {
    glm::mat4 fromRest;
    glm::mat4 normalFromRest;
};

gpu::PipelineInterface buffersAndCount(std::uint32_t buffers) {
    return {.bindings =
                std::vector<vk::DescriptorType>(buffers, vk::DescriptorType::eStorageBuffer),
            .pushConstantBytes = 4};
}

template <typename T>
void recordUpdate(vk::CommandBuffer cmd, const gpu::Buffer& buffer, const std::vector<T>& data,
                  vk::DeviceSize offset = 0) {
    gpu::recordBufferUpdate(cmd, buffer, std::as_bytes(std::span(data)), offset);
}

class AccelUpdatePass : public Pass {
public:
    AccelUpdatePass(gpu::Context& gpu, const GpuScene& scene, bool rebuild)
        : scene_(scene)
        , moving_(*scene.moving())
        , transform_(gpu, passes_accel_update_accel_transform_comp, buffersAndCount(4))
        , copyVertices_(gpu, passes_accel_update_accel_vertices_comp, buffersAndCount(5))
        , rest_(gpu::storageBufferWith(gpu, moving_.rest))
        , movingTriangles_(gpu::storageBufferWith(gpu, moving_.triangles))
        , movingReferences_(gpu::storageBufferWith(gpu, moving_.refit.movingReferences))
        , motion_(gpu, moving_.instances.size() * sizeof(InstanceMotion),
                  vk::BufferUsageFlagBits::eStorageBuffer | vk::BufferUsageFlagBits::eTransferDst,
                  gpu::MemoryUse::DeviceLocal) {
        if (!rebuild)
            refit_.emplace(gpu, moving_.refit);
    }

    void record(PassContext& context) override {
        vk::CommandBuffer cmd = context.cmd;
        accel::shaderWriteBarrier(cmd); // the previous frame is done reading the scene
        writeMotion(cmd, context.resources.time, context.resources.previousTime);
        accel::shaderWriteBarrier(cmd);
        {
            auto scope = context.subScope("transform");
            dispatch(cmd, transform_,
                     gpu::DescriptorWrites()
                         .storageBuffer(0, buffer(SceneBuffer::Triangles))
                         .storageBuffer(1, rest_.handle())
                         .storageBuffer(2, movingTriangles_.handle())
                         .storageBuffer(3, motion_.handle()),
                     moving_.triangles.size());
        }
        if (refit_) {
            auto scope = context.subScope("refit");
            accel::shaderWriteBarrier(cmd);
            dispatch(cmd, copyVertices_,
                     gpu::DescriptorWrites()
                         .storageBuffer(0, buffer(SceneBuffer::Triangles))
                         .storageBuffer(1, buffer(SceneBuffer::InstanceFirstTriangle))
                         .storageBuffer(2, buffer(SceneBuffer::BvhIds))
                         .storageBuffer(3, buffer(SceneBuffer::BvhVertices))
                         .storageBuffer(4, movingReferences_.handle()),
                     moving_.refit.movingReferences.size());
            refit_->record(cmd, scene_.buffer(SceneBuffer::BvhNodes),
                           scene_.buffer(SceneBuffer::BvhVertices));
        } else {
            // Without spatial splits a rebuilt tree fits the buffers GpuScene sized for it.
            const accel::GpuBvh bvh =
                accel::buildBvh(accel::flattenTrianglesAt(scene_.scene(), context.resources.time),
                                {.quality = accel::BuildQuality::Medium});
            auto scope = context.subScope("upload");
            recordUpdate(cmd, scene_.buffer(SceneBuffer::BvhNodes), bvh.nodes);
            recordUpdate(cmd, scene_.buffer(SceneBuffer::BvhVertices), bvh.vertices);
            recordUpdate(cmd, scene_.buffer(SceneBuffer::BvhIds), bvh.ids);
            accel::shaderWriteBarrier(cmd);
        }
    }

private:
    vk::Buffer buffer(SceneBuffer which) const { return scene_.buffer(which).handle(); }

    static void dispatch(vk::CommandBuffer cmd, const gpu::ComputePipeline& pipeline,
                         const gpu::DescriptorWrites& writes, std::size_t count) {
        pipeline.bind(cmd);
        pipeline.pushDescriptors(cmd, writes);
        pipeline.pushConstants(cmd, static_cast<std::uint32_t>(count));
        cmd.dispatch(static_cast<std::uint32_t>((count + 63) / 64), 1, 1);
    }

    // Each moving instance's transform from its time-0 pose to now, and from now to the
    // previous frame (the scene's instance-motion buffer, read for motion vectors).
    void writeMotion(vk::CommandBuffer cmd, float time, float previousTime) const {
        const scene::Scene& scene = scene_.scene();
        std::vector<InstanceMotion> motion;
        for (const std::uint32_t i : moving_.instances) {
            const scene::Instance& instance = scene.instances[i];
            const glm::mat4 now = instance.transformAt(time);
            const glm::mat4 fromRest = now * glm::inverse(instance.transform);
            motion.push_back(
                {fromRest, glm::mat4(glm::transpose(glm::inverse(glm::mat3(fromRest))))});
            const std::vector<glm::mat4> toPrevious = {instance.transformAt(previousTime) *
                                                       glm::inverse(now)};
            recordUpdate(cmd, scene_.buffer(SceneBuffer::InstanceMotion), toPrevious,
                         i * sizeof(glm::mat4));
        }
        recordUpdate(cmd, motion_, motion);
    }

    const GpuScene& scene_;
    const MovingGeometry& moving_;
    gpu::ComputePipeline transform_, copyVertices_;
    gpu::Buffer rest_, movingTriangles_, movingReferences_, motion_;
    std::optional<accel::BvhRefit> refit_; // absent: rebuild
};

std::unique_ptr<Pass> create(gpu::Context& gpu, const FrameResources& resources,
                             const Settings& settings) {
    if (!settings.getBool("objects.animate") || !resources.scene || !resources.scene->moving())
        return nullptr; // nothing moves: no pass, no cost
    return std::make_unique<AccelUpdatePass>(gpu, *resources.scene,
                                             settings.getChoice("accel.update.mode") == "rebuild");
}

} // namespace

PassRegistration registration() {
    return {"accel.update",
            "moves the scene's moving instances to the frame's time and refits or rebuilds the "
            "BVH (with objects.animate=1)",
            frames::kHybrid,
            false,
            {},
            &create,
            {choiceSetting("accel.update.mode", {"refit", "rebuild"}, 0,
                           "refit: recompute the BVH's boxes above moved triangles on the GPU "
                           "(topology kept); rebuild: build the tree anew on the host each frame "
                           "(no spatial splits) and upload it")}};
}

} // namespace glint::accel_update
