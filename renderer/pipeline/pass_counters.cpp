#include "pipeline/pass_counters.hpp"

#include <stdexcept>

namespace glint {

namespace {

constexpr std::uint32_t kRayWords = 4; // rays (low, high), nodes (low, high)

using Statistic = vk::QueryPipelineStatisticFlagBits;
// Results come in the order of the flags' bits.
constexpr Statistic kStatistics[] = {
    Statistic::eVertexShaderInvocations, Statistic::eClippingPrimitives,
    Statistic::eFragmentShaderInvocations, Statistic::eComputeShaderInvocations};
constexpr const char* kStatisticNames[] = {"vertex_invocations", "clipping_primitives",
                                           "fragment_invocations", "compute_invocations"};
constexpr std::uint32_t kStatisticCount = std::size(kStatistics);

vk::QueryPipelineStatisticFlags statisticFlags() {
    vk::QueryPipelineStatisticFlags flags;
    for (Statistic statistic : kStatistics)
        flags |= statistic;
    return flags;
}

} // namespace

PassCounters::PassCounters(gpu::Context& gpu, std::uint32_t framesInFlight,
                           std::vector<std::string> passNames, const GpuScene* scene)
    : passNames_(std::move(passNames))
    , passCount_(std::max(static_cast<std::uint32_t>(passNames_.size()), 1u))
    , scene_(scene)
    , gpu_(gpu)
    , statistics_(gpu.pipelineStatistics())
    , readback_(gpu,
                vk::DeviceSize(framesInFlight) * passCount_ * kRayWords * sizeof(std::uint32_t),
                vk::BufferUsageFlagBits::eTransferDst, gpu::MemoryUse::Readback) {
    if (statistics_)
        queries_.emplace(gpu.device(),
                         vk::QueryPoolCreateInfo({}, vk::QueryType::ePipelineStatistics,
                                                 framesInFlight * passCount_, statisticFlags()));
}

void PassCounters::beginFrame(vk::CommandBuffer cmd, std::uint32_t slot) {
    if (queries_)
        queries_->reset(slot * passCount_, passCount_); // host reset: the slot's frame is retired
    if (scene_)
        cmd.fillBuffer(scene_->rayCounters().handle(), 0, VK_WHOLE_SIZE, 0);
    // The clear lands before any pass's shader counts.
    const vk::MemoryBarrier2 cleared(
        vk::PipelineStageFlagBits2::eTransfer, vk::AccessFlagBits2::eTransferWrite,
        vk::PipelineStageFlagBits2::eAllCommands,
        vk::AccessFlagBits2::eShaderStorageRead | vk::AccessFlagBits2::eShaderStorageWrite);
    cmd.pipelineBarrier2(vk::DependencyInfo({}, cleared));
}

void PassCounters::beginPass(vk::CommandBuffer cmd, std::uint32_t slot, std::uint32_t pass) {
    if (queries_)
        cmd.beginQuery(**queries_, slot * passCount_ + pass, {});
}

void PassCounters::endPass(vk::CommandBuffer cmd, std::uint32_t slot, std::uint32_t pass) {
    if (queries_)
        cmd.endQuery(**queries_, slot * passCount_ + pass);
    if (!scene_)
        return;
    // The pass's counting is done before the copy reads it and the clear resets it; the clear
    // lands before the next pass counts.
    const vk::MemoryBarrier2 counted(
        vk::PipelineStageFlagBits2::eAllCommands,
        vk::AccessFlagBits2::eShaderStorageWrite | vk::AccessFlagBits2::eShaderStorageRead,
        vk::PipelineStageFlagBits2::eTransfer,
        vk::AccessFlagBits2::eTransferRead | vk::AccessFlagBits2::eTransferWrite);
    cmd.pipelineBarrier2(vk::DependencyInfo({}, counted));
    const vk::DeviceSize bytes = kRayWords * sizeof(std::uint32_t);
    cmd.copyBuffer(scene_->rayCounters().handle(), readback_.handle(),
                   vk::BufferCopy(0, (vk::DeviceSize(slot) * passCount_ + pass) * bytes, bytes));
    // The copy reads before the clear writes (a transfer-to-transfer dependency).
    const vk::MemoryBarrier2 copied(
        vk::PipelineStageFlagBits2::eTransfer, vk::AccessFlagBits2::eTransferRead,
        vk::PipelineStageFlagBits2::eTransfer, vk::AccessFlagBits2::eTransferWrite);
    cmd.pipelineBarrier2(vk::DependencyInfo({}, copied));
    cmd.fillBuffer(scene_->rayCounters().handle(), 0, VK_WHOLE_SIZE, 0);
    const vk::MemoryBarrier2 cleared(
        vk::PipelineStageFlagBits2::eTransfer, vk::AccessFlagBits2::eTransferWrite,
        vk::PipelineStageFlagBits2::eAllCommands,
        vk::AccessFlagBits2::eShaderStorageRead | vk::AccessFlagBits2::eShaderStorageWrite);
    cmd.pipelineBarrier2(vk::DependencyInfo({}, cleared));
}

void PassCounters::endFrame(vk::CommandBuffer cmd) {
    const vk::MemoryBarrier2 toHost(
        vk::PipelineStageFlagBits2::eTransfer, vk::AccessFlagBits2::eTransferWrite,
        vk::PipelineStageFlagBits2::eHost, vk::AccessFlagBits2::eHostRead);
    cmd.pipelineBarrier2(vk::DependencyInfo({}, toHost));
}

FrameCounts PassCounters::collect(std::uint32_t slot) const {
    FrameCounts counts;
    if (queries_) {
        std::vector<std::uint64_t> values(passCount_ * kStatisticCount);
        const vk::Result result =
            (*gpu_.device())
                .getQueryPoolResults(**queries_, slot * passCount_, passCount_,
                                     values.size() * sizeof(std::uint64_t), values.data(),
                                     kStatisticCount * sizeof(std::uint64_t),
                                     vk::QueryResultFlagBits::e64 | vk::QueryResultFlagBits::eWait);
        if (result != vk::Result::eSuccess)
            throw std::runtime_error("pipeline statistics of a frame are not available");
        for (std::uint32_t pass = 0; pass < passNames_.size(); ++pass)
            for (std::uint32_t s = 0; s < kStatisticCount; ++s)
                counts[passNames_[pass]][kStatisticNames[s]] = values[pass * kStatisticCount + s];
    }
    if (scene_) {
        const std::span<const std::uint32_t> words = readback_.mappedAs<const std::uint32_t>();
        const auto wide = [](std::uint32_t low, std::uint32_t high) {
            return std::uint64_t(high) << 32 | low;
        };
        for (std::uint32_t pass = 0; pass < passNames_.size(); ++pass) {
            const std::size_t first = (std::size_t(slot) * passCount_ + pass) * kRayWords;
            PassCounts& passCounts = counts[passNames_[pass]];
            passCounts["rays"] = wide(words[first], words[first + 1]);
            passCounts["bvh_nodes"] = wide(words[first + 2], words[first + 3]);
        }
    }
    return counts;
}

} // namespace glint
