#include "pipeline/pixel_list.hpp"

#include <array>

namespace glint {

namespace {

constexpr vk::DeviceSize kHeaderBytes = 16;

} // namespace

PixelList::PixelList(gpu::Context& gpu, vk::Extent2D extent)
    : buffer_(gpu, kHeaderBytes + vk::DeviceSize(extent.width) * extent.height * 4,
              vk::BufferUsageFlagBits::eStorageBuffer | vk::BufferUsageFlagBits::eIndirectBuffer |
                  vk::BufferUsageFlagBits::eTransferDst,
              gpu::MemoryUse::DeviceLocal) {}

void PixelList::reset(vk::CommandBuffer cmd) const {
    // The previous frame's dispatch and reads of the list are done before it changes.
    const vk::MemoryBarrier2 before(
        vk::PipelineStageFlagBits2::eAllCommands,
        vk::AccessFlagBits2::eIndirectCommandRead | vk::AccessFlagBits2::eShaderStorageRead,
        vk::PipelineStageFlagBits2::eTransfer, vk::AccessFlagBits2::eTransferWrite);
    cmd.pipelineBarrier2(vk::DependencyInfo({}, before));
    const std::array<std::uint32_t, 4> empty{0, 1, 1, 0};
    cmd.updateBuffer(buffer_.handle(), 0, kHeaderBytes, empty.data());
    const vk::MemoryBarrier2 after(
        vk::PipelineStageFlagBits2::eTransfer, vk::AccessFlagBits2::eTransferWrite,
        vk::PipelineStageFlagBits2::eComputeShader,
        vk::AccessFlagBits2::eShaderStorageRead | vk::AccessFlagBits2::eShaderStorageWrite);
    cmd.pipelineBarrier2(vk::DependencyInfo({}, after));
}

void PixelList::finish(vk::CommandBuffer cmd) const {
    const vk::MemoryBarrier2 appended(
        vk::PipelineStageFlagBits2::eComputeShader, vk::AccessFlagBits2::eShaderStorageWrite,
        vk::PipelineStageFlagBits2::eDrawIndirect | vk::PipelineStageFlagBits2::eComputeShader,
        vk::AccessFlagBits2::eIndirectCommandRead | vk::AccessFlagBits2::eShaderStorageRead);
    cmd.pipelineBarrier2(vk::DependencyInfo({}, appended));
}

} // namespace glint
