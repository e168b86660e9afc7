#include "accel/gpu_tracer.hpp"

#include "accel/trace_rays.comp.h"
#include "gpu/profiler.hpp"

#include <cstring>

namespace glint::accel {

namespace {

struct RayRecord {
    glm::vec4 originTMin;
    glm::vec4 directionTMax;
};
struct HitRecord {
    float t;
    std::uint32_t instance, primitive, nodesVisited;
    glm::vec2 barycentrics, unused;
};
static_assert(sizeof(RayRecord) == 32 && sizeof(HitRecord) == 32, "std430 layouts");

constexpr auto kStorage = vk::BufferUsageFlagBits::eStorageBuffer;

gpu::PipelineInterface traceInterface(bool anyHit) {
    using T = vk::DescriptorType;
    return {.bindings = {T::eUniformTexelBuffer, T::eUniformTexelBuffer, T::eStorageBuffer,
                         T::eStorageBuffer, T::eStorageBuffer},
            .pushConstantBytes = 4,
            .specialization = {anyHit ? 1u : 0u}};
}

} // namespace

GpuRayTracer::GpuRayTracer(gpu::Context& gpu, const GpuBvh& bvh)
    : gpu_(gpu)
    , nodes_(gpu::storageBufferWith(gpu, bvh.nodes, 0, gpu::kTexelBufferUsage))
    , vertices_(gpu::storageBufferWith(gpu, bvh.vertices, 0, gpu::kTexelBufferUsage))
    , nodeTexels_(gpu, nodes_, vk::Format::eR32G32B32A32Uint)
    , vertexTexels_(gpu, vertices_, vk::Format::eR32G32B32A32Sfloat)
    , ids_(gpu::storageBufferWith(gpu, bvh.ids))
    , closest_(gpu, accel_trace_rays_comp, traceInterface(false))
    , any_(gpu, accel_trace_rays_comp, traceInterface(true)) {}

GpuRayTracer::~GpuRayTracer() = default;

std::uint32_t GpuRayTracer::subgroupSize() const {
    return gpu_.physicalDevice()
        .getProperties2<vk::PhysicalDeviceProperties2, vk::PhysicalDeviceSubgroupProperties>()
        .get<vk::PhysicalDeviceSubgroupProperties>()
        .subgroupSize;
}

TraceRun GpuRayTracer::trace(std::span<const shading::Ray> rays, TraceMode mode, int repetitions) {
    std::vector<RayRecord> rayRecords(rays.size());
    for (std::size_t i = 0; i < rays.size(); ++i)
        rayRecords[i] = {glm::vec4(rays[i].origin, rays[i].tMin),
                         glm::vec4(rays[i].direction, rays[i].tMax)};
    const gpu::Buffer rayBuffer = gpu::storageBufferWith(gpu_, rayRecords);
    const gpu::Buffer hitBuffer(gpu_, std::max<std::size_t>(rays.size(), 1) * sizeof(HitRecord),
                                kStorage | vk::BufferUsageFlagBits::eTransferSrc,
                                gpu::MemoryUse::DeviceLocal);
    const gpu::ComputePipeline& pipeline = mode == TraceMode::Any ? any_ : closest_;
    const auto count = static_cast<std::uint32_t>(rays.size());

    TraceRun run;
    gpu::GpuProfiler profiler(gpu_, 1, 1);
    for (int r = 0; r < repetitions; ++r) {
        gpu_.submitAndWait([&](vk::CommandBuffer cmd) {
            profiler.beginFrame(cmd, r);
            {
                gpu::GpuProfiler::Scope scope(profiler, cmd, "trace");
                pipeline.bind(cmd);
                pipeline.pushDescriptors(cmd, gpu::DescriptorWrites()
                                                  .texelBuffer(0, nodeTexels_.handle())
                                                  .texelBuffer(1, vertexTexels_.handle())
                                                  .storageBuffer(2, ids_.handle())
                                                  .storageBuffer(3, rayBuffer.handle())
                                                  .storageBuffer(4, hitBuffer.handle()));
                pipeline.pushConstants(cmd, count);
                cmd.dispatch((count + 63) / 64, 1, 1);
            }
            profiler.endFrame(cmd);
        });
        run.gpuMs.push_back(profiler.collect(r).scopes.at(0).gpuMs);
    }

    const std::vector<std::byte> bytes = gpu::readBuffer(gpu_, hitBuffer);
    std::vector<HitRecord> hitRecords(rays.size());
    std::memcpy(hitRecords.data(), bytes.data(), hitRecords.size() * sizeof(HitRecord));
    run.hits.reserve(rays.size());
    for (const HitRecord& h : hitRecords)
        run.hits.push_back({h.t, h.instance, h.primitive, h.barycentrics, h.nodesVisited});
    return run;
}

std::vector<double> GpuRayTracer::refit(const GpuBvh& bvh, const RefitPlan& plan,
                                        const WorldTriangles& moved, int repetitions) {
    const std::vector<glm::vec4> vertices = leafOrderedVertices(bvh, moved);
    gpu::uploadToBuffer(gpu_, vertices_, std::as_bytes(std::span(vertices)));
    const BvhRefit refit(gpu_, plan);
    gpu::GpuProfiler profiler(gpu_, 1, 1);
    std::vector<double> gpuMs;
    for (int r = 0; r < repetitions; ++r) { // refitting the same positions again changes nothing
        gpu_.submitAndWait([&](vk::CommandBuffer cmd) {
            profiler.beginFrame(cmd, r);
            {
                gpu::GpuProfiler::Scope scope(profiler, cmd, "refit");
                refit.record(cmd, nodes_, vertices_);
            }
            profiler.endFrame(cmd);
        });
        gpuMs.push_back(profiler.collect(r).scopes.at(0).gpuMs);
    }
    return gpuMs;
}

} // namespace glint::accel
