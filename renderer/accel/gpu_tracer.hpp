#pragma once
// Runs the compute traversal (trace_rays.comp) over a batch of rays and times each run with GPU
// timestamps. The BVH is uploaded once; ray and hit buffers are sized per batch.

#include "accel/bvh.hpp"
#include "accel/bvh_refit.hpp"
#include "gpu/pipelines.hpp"
#include "gpu/resources.hpp"
#include "shading/ray.glsl"

#include <memory>
#include <span>

namespace glint::accel {

enum class TraceMode { Closest, Any };

struct TraceRun {
    std::vector<shading::Hit> hits; // Any mode: instance != kNoHit means occluded
    std::vector<double> gpuMs;      // one entry per repetition
};

class GpuRayTracer {
public:
    GpuRayTracer(gpu::Context& gpu, const GpuBvh& bvh);
    ~GpuRayTracer();

    TraceRun trace(std::span<const shading::Ray> rays, TraceMode mode, int repetitions = 1);
    // The device's subgroup size: how many consecutive rays of `trace` step together.
    std::uint32_t subgroupSize() const;
    // Moves the triangles of `bvh` (the tree this tracer was made with) to `moved` (the same
    // triangles elsewhere) and refits the uploaded tree on the GPU by `plan`; returns the GPU
    // time of each of `repetitions` refits, ms.
    std::vector<double> refit(const GpuBvh& bvh, const RefitPlan& plan, const WorldTriangles& moved,
                              int repetitions = 1);

private:
    gpu::Context& gpu_;
    gpu::Buffer nodes_;
    gpu::Buffer vertices_;
    gpu::TexelView nodeTexels_;
    gpu::TexelView vertexTexels_;
    gpu::Buffer ids_;
    gpu::ComputePipeline closest_;
    gpu::ComputePipeline any_;
};

} // namespace glint::accel
