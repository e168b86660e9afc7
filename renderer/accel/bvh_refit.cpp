#include "accel/bvh_refit.hpp"

#include "accel/bvh_refit.comp.h"

#include <algorithm>

namespace glint::accel {

namespace {

// Walks the tree depth first; returns whether the subtree below `node` holds a moving triangle,
// and adds the node to its level when it does.
class RefitPlanner {
public:
    RefitPlanner(const GpuBvh& bvh, const std::vector<bool>& moves)
        : bvh_(bvh)
        , moves_(moves) {}

    RefitPlan plan() {
        visit(0, 0);
        RefitPlan plan;
        for (auto level = levels_.rbegin(); level != levels_.rend(); ++level) {
            plan.levelStarts.push_back(static_cast<std::uint32_t>(plan.entries.size()));
            plan.entries.insert(plan.entries.end(), level->begin(), level->end());
        }
        plan.levelStarts.push_back(static_cast<std::uint32_t>(plan.entries.size()));
        std::sort(moving_.begin(), moving_.end());
        plan.movingReferences = std::move(moving_);
        return plan;
    }

private:
    bool visit(std::uint32_t node, std::size_t depth) {
        const glm::uvec4 children = bvh_.nodes[node * shading::kBvhNodeWords + 6];
        std::uint32_t mask = 0;
        for (int c = 0; c < 4; ++c) {
            const std::uint32_t child = children[c];
            if (child == shading::kBvhEmptyChild)
                continue;
            if (shading::bvhIsLeaf(child) ? leafMoves(child) : visit(child, depth + 1))
                mask |= 1u << c;
        }
        if (mask == 0)
            return false;
        if (levels_.size() <= depth)
            levels_.resize(depth + 1);
        levels_[depth].emplace_back(node, mask);
        return true;
    }

    bool leafMoves(std::uint32_t leaf) {
        bool any = false;
        const std::uint32_t first = shading::bvhLeafFirst(leaf);
        for (std::uint32_t r = first; r < first + shading::bvhLeafCount(leaf); ++r)
            if (moves_[bvh_.ids[r].x]) {
                moving_.push_back(r);
                any = true;
            }
        return any;
    }

    const GpuBvh& bvh_;
    const std::vector<bool>& moves_;
    std::vector<std::vector<glm::uvec2>> levels_;
    std::vector<std::uint32_t> moving_;
};

} // namespace

RefitPlan planRefit(const GpuBvh& bvh, const std::vector<bool>& moves) {
    return RefitPlanner(bvh, moves).plan();
}

std::vector<glm::vec4> leafOrderedVertices(const GpuBvh& bvh, const WorldTriangles& triangles) {
    std::vector<std::uint32_t> instanceFirst; // WorldTriangles lists instances in order
    for (std::uint32_t t = 0; t < triangles.size(); ++t)
        if (const TriangleId& id = triangles.ids[t]; id.primitive == 0) {
            if (instanceFirst.size() <= id.instance)
                instanceFirst.resize(id.instance + 1);
            instanceFirst[id.instance] = t;
        }
    std::vector<glm::vec4> vertices;
    vertices.reserve(3 * bvh.ids.size());
    for (const glm::uvec2& id : bvh.ids)
        for (int corner = 0; corner < 3; ++corner)
            vertices.emplace_back(triangles.vertex(instanceFirst[id.x] + id.y, corner), 0.0f);
    return vertices;
}

BvhRefit::BvhRefit(gpu::Context& gpu, const RefitPlan& plan)
    : levelStarts_(plan.levelStarts)
    , entries_(gpu::storageBufferWith(gpu, plan.entries))
    , pipeline_(gpu, accel_bvh_refit_comp,
                {.bindings = std::vector<vk::DescriptorType>(3, vk::DescriptorType::eStorageBuffer),
                 .pushConstantBytes = 8}) {}

void BvhRefit::record(vk::CommandBuffer cmd, const gpu::Buffer& nodes,
                      const gpu::Buffer& vertices) const {
    pipeline_.bind(cmd);
    pipeline_.pushDescriptors(cmd, gpu::DescriptorWrites()
                                       .storageBuffer(0, nodes.handle())
                                       .storageBuffer(1, vertices.handle())
                                       .storageBuffer(2, entries_.handle()));
    for (std::size_t level = 0; level + 1 < levelStarts_.size(); ++level) {
        shaderWriteBarrier(cmd);
        const glm::uvec2 range(levelStarts_[level], levelStarts_[level + 1] - levelStarts_[level]);
        pipeline_.pushConstants(cmd, range);
        cmd.dispatch((range.y + 63) / 64, 1, 1);
    }
    shaderWriteBarrier(cmd);
}

void shaderWriteBarrier(vk::CommandBuffer cmd) {
    const vk::MemoryBarrier2 barrier(
        vk::PipelineStageFlagBits2::eAllCommands,
        vk::AccessFlagBits2::eShaderStorageWrite | vk::AccessFlagBits2::eTransferWrite,
        vk::PipelineStageFlagBits2::eAllCommands,
        vk::AccessFlagBits2::eShaderStorageRead | vk::AccessFlagBits2::eShaderSampledRead |
            vk::AccessFlagBits2::eShaderStorageWrite | vk::AccessFlagBits2::eTransferWrite);
    cmd.pipelineBarrier2(vk::DependencyInfo({}, barrier));
}

} // namespace glint::accel
