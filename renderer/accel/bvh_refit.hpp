#pragma once
// Refitting a GpuBvh on the GPU after some instances moved: the tree keeps its topology and
// leaf order, and every box above a moved triangle is recomputed bottom-up, one dispatch per
// tree level (bvh_refit.comp). Boxes above static geometry only are left as built, so spatial
// splits keep their tight boxes there. A refit tree stays correct however far things move; it
// only gets slower to traverse as the moved boxes grow and overlap (rebuild then).

#include "accel/bvh.hpp"
#include "gpu/pipelines.hpp"
#include "gpu/resources.hpp"

#include <vector>

namespace glint::accel {

struct RefitPlan {
    // (node, mask of the child slots to recompute), deepest tree level first.
    std::vector<glm::uvec2> entries;
    // Level i covers entries [levelStarts[i], levelStarts[i + 1]).
    std::vector<std::uint32_t> levelStarts;
    // The triangle references (index into GpuBvh::ids) of moving instances, in leaf order.
    std::vector<std::uint32_t> movingReferences;

    bool empty() const { return entries.empty(); }
};

// `moves[i]`: whether instance i moves.
RefitPlan planRefit(const GpuBvh& bvh, const std::vector<bool>& moves);

// The BVH's vertex buffer for triangles at other positions (same ids): 3 per reference.
std::vector<glm::vec4> leafOrderedVertices(const GpuBvh& bvh, const WorldTriangles& triangles);

class BvhRefit {
public:
    BvhRefit(gpu::Context& gpu, const RefitPlan& plan);

    // Recomputes the planned boxes of `nodes` from `vertices` (already at the new positions),
    // with a barrier before (the vertices' writes, earlier reads of the nodes) and after.
    void record(vk::CommandBuffer cmd, const gpu::Buffer& nodes, const gpu::Buffer& vertices) const;

private:
    std::vector<std::uint32_t> levelStarts_;
    gpu::Buffer entries_;
    gpu::ComputePipeline pipeline_;
};

// A barrier from every earlier shader write and transfer to every later shader read (storage or
// texel buffer) and write.
void shaderWriteBarrier(vk::CommandBuffer cmd);

} // namespace glint::accel
