#include "gpu/resources.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace glint::gpu {

namespace {

vk::MemoryPropertyFlags requiredProperties(MemoryUse use) {
    using P = vk::MemoryPropertyFlagBits;
    switch (use) {
    case MemoryUse::DeviceLocal:
        return P::eDeviceLocal;
    case MemoryUse::Upload:
    case MemoryUse::Readback:
        return P::eHostVisible | P::eHostCoherent;
    }
    return {};
}

bool isDepthFormat(vk::Format format) {
    return format == vk::Format::eD32Sfloat || format == vk::Format::eD16Unorm ||
           format == vk::Format::eD24UnormS8Uint || format == vk::Format::eD32SfloatS8Uint;
}

} // namespace

std::uint32_t bytesPerPixel(vk::Format format) {
    switch (format) {
    case vk::Format::eR32G32B32A32Sfloat:
    case vk::Format::eR32G32B32A32Uint:
        return 16;
    case vk::Format::eR16G16B16A16Sfloat:
        return 8;
    case vk::Format::eR32Sfloat:
    case vk::Format::eR32Uint:
    case vk::Format::eD32Sfloat:
    case vk::Format::eR8G8B8A8Unorm:
    case vk::Format::eR8G8B8A8Srgb:
        return 4;
    default:
        throw std::invalid_argument("bytesPerPixel: format not supported by glint");
    }
}

Buffer::Buffer(Context& context, vk::DeviceSize size, vk::BufferUsageFlags usage, MemoryUse use)
    : context_(&context)
    , size_(size)
    , buffer_(context.device(), vk::BufferCreateInfo({}, size, usage)) {
    allocation_ = context.memory().allocate(buffer_.getMemoryRequirements(),
                                            requiredProperties(use), ResourceTiling::Linear);
    buffer_.bindMemory(allocation_.memory, allocation_.offset);
}

Buffer::Buffer(Buffer&& other) noexcept
    : context_(other.context_)
    , size_(other.size_)
    , buffer_(std::move(other.buffer_))
    , allocation_(std::exchange(other.allocation_, {})) {}

Buffer::~Buffer() {
    buffer_.clear();
    context_->memory().free(allocation_);
}

namespace {

vk::raii::BufferView createTexelView(Context& context, const Buffer& buffer, vk::Format format) {
    constexpr vk::DeviceSize kTexelBytes = 16;
    const vk::DeviceSize texels = buffer.size() / kTexelBytes;
    if (buffer.size() % kTexelBytes != 0 || texels > context.limits().maxTexelBufferElements)
        throw std::runtime_error("a texel buffer of " + std::to_string(buffer.size()) +
                                 " bytes is not 16-byte texels within the device's limit of " +
                                 std::to_string(context.limits().maxTexelBufferElements));
    return vk::raii::BufferView(
        context.device(), vk::BufferViewCreateInfo({}, buffer.handle(), format, 0, VK_WHOLE_SIZE));
}

} // namespace

TexelView::TexelView(Context& context, const Buffer& buffer, vk::Format format)
    : view_(createTexelView(context, buffer, format)) {}

Texture::Texture(Context& context, vk::Extent2D extent, vk::Format format,
                 vk::ImageUsageFlags usage)
    : context_(&context)
    , extent_(extent)
    , format_(format)
    , aspect_(isDepthFormat(format) ? vk::ImageAspectFlagBits::eDepth
                                    : vk::ImageAspectFlagBits::eColor)
    , image_(context.device(),
             vk::ImageCreateInfo({}, vk::ImageType::e2D, format,
                                 vk::Extent3D(extent.width, extent.height, 1), 1, 1,
                                 vk::SampleCountFlagBits::e1, vk::ImageTiling::eOptimal, usage)) {
    allocation_ = context.memory().allocate(image_.getMemoryRequirements(),
                                            vk::MemoryPropertyFlagBits::eDeviceLocal,
                                            ResourceTiling::Optimal);
    image_.bindMemory(allocation_.memory, allocation_.offset);
    view_ = vk::raii::ImageView(
        context.device(), vk::ImageViewCreateInfo({}, *image_, vk::ImageViewType::e2D, format, {},
                                                  vk::ImageSubresourceRange(aspect_, 0, 1, 0, 1)));
}

Texture::~Texture() {
    view_.clear();
    image_.clear();
    context_->memory().free(allocation_);
}

vk::ImageMemoryBarrier2 Texture::barrierTo(const ImageState& next) {
    const vk::ImageMemoryBarrier2 barrier(state_.stage, state_.access, next.stage, next.access,
                                          state_.layout, next.layout, VK_QUEUE_FAMILY_IGNORED,
                                          VK_QUEUE_FAMILY_IGNORED, *image_,
                                          vk::ImageSubresourceRange(aspect_, 0, 1, 0, 1));
    state_ = next;
    return barrier;
}

void Texture::transition(vk::CommandBuffer cmd, const ImageState& next) {
    const vk::ImageMemoryBarrier2 barrier = barrierTo(next);
    cmd.pipelineBarrier2(vk::DependencyInfo({}, {}, {}, barrier));
}

void transition(vk::CommandBuffer cmd, std::span<Texture* const> textures, const ImageState& next) {
    std::vector<vk::ImageMemoryBarrier2> barriers;
    for (std::size_t i = 0; i < textures.size(); ++i)
        if (std::find(textures.begin(), textures.begin() + i, textures[i]) == textures.begin() + i)
            barriers.push_back(textures[i]->barrierTo(next));
    if (!barriers.empty())
        cmd.pipelineBarrier2(vk::DependencyInfo({}, {}, {}, barriers));
}

namespace states {
using S = vk::PipelineStageFlagBits2;
using A = vk::AccessFlagBits2;
using L = vk::ImageLayout;
ImageState computeWrite() {
    return {L::eGeneral, S::eComputeShader, A::eShaderStorageWrite | A::eShaderStorageRead};
}
ImageState colorAttachment() {
    return {L::eColorAttachmentOptimal, S::eColorAttachmentOutput,
            A::eColorAttachmentWrite | A::eColorAttachmentRead};
}
ImageState depthAttachment() {
    return {L::eDepthAttachmentOptimal, S::eEarlyFragmentTests | S::eLateFragmentTests,
            A::eDepthStencilAttachmentWrite | A::eDepthStencilAttachmentRead};
}
ImageState transferSource() {
    return {L::eTransferSrcOptimal, S::eCopy, A::eTransferRead};
}
ImageState transferDestination() {
    return {L::eTransferDstOptimal, S::eCopy, A::eTransferWrite};
}
} // namespace states

void recordBufferUpdate(vk::CommandBuffer cmd, const Buffer& destination,
                        std::span<const std::byte> data, vk::DeviceSize offset) {
    if (offset + data.size() > destination.size())
        throw std::invalid_argument("recordBufferUpdate: data beyond the buffer's end");
    constexpr std::size_t kMaxUpdateBytes = 65536; // vkCmdUpdateBuffer's limit
    for (std::size_t done = 0; done < data.size(); done += kMaxUpdateBytes) {
        const std::size_t bytes = std::min(kMaxUpdateBytes, data.size() - done);
        cmd.updateBuffer(destination.handle(), offset + done, bytes, data.data() + done);
    }
}

void uploadToBuffer(Context& context, const Buffer& destination, std::span<const std::byte> data) {
    if (data.size() > destination.size())
        throw std::invalid_argument("uploadToBuffer: data larger than the buffer");
    Buffer staging(context, data.size(), vk::BufferUsageFlagBits::eTransferSrc, MemoryUse::Upload);
    std::memcpy(staging.mapped(), data.data(), data.size());
    context.submitAndWait([&](vk::CommandBuffer cmd) {
        cmd.copyBuffer(staging.handle(), destination.handle(), vk::BufferCopy(0, 0, data.size()));
    });
}

void uploadToTexture(Context& context, Texture& destination, std::span<const std::byte> texels) {
    const vk::Extent2D extent = destination.extent();
    const std::size_t size =
        std::size_t(extent.width) * extent.height * bytesPerPixel(destination.format());
    if (texels.size() != size)
        throw std::invalid_argument("uploadToTexture: texel data does not match the texture");
    Buffer staging(context, size, vk::BufferUsageFlagBits::eTransferSrc, MemoryUse::Upload);
    std::memcpy(staging.mapped(), texels.data(), size);
    context.submitAndWait([&](vk::CommandBuffer cmd) {
        destination.transition(cmd, states::transferDestination());
        const vk::BufferImageCopy region(0, 0, 0,
                                         vk::ImageSubresourceLayers(destination.aspect(), 0, 0, 1),
                                         {0, 0, 0}, vk::Extent3D(extent.width, extent.height, 1));
        cmd.copyBufferToImage(staging.handle(), destination.image(),
                              vk::ImageLayout::eTransferDstOptimal, region);
    });
}

std::vector<std::byte> readBuffer(Context& context, const Buffer& source) {
    Buffer staging(context, source.size(), vk::BufferUsageFlagBits::eTransferDst,
                   MemoryUse::Readback);
    context.submitAndWait([&](vk::CommandBuffer cmd) {
        const vk::MemoryBarrier2 before(
            vk::PipelineStageFlagBits2::eAllCommands, vk::AccessFlagBits2::eMemoryWrite,
            vk::PipelineStageFlagBits2::eCopy, vk::AccessFlagBits2::eTransferRead);
        cmd.pipelineBarrier2(vk::DependencyInfo({}, before));
        cmd.copyBuffer(source.handle(), staging.handle(), vk::BufferCopy(0, 0, source.size()));
        const vk::MemoryBarrier2 after(
            vk::PipelineStageFlagBits2::eCopy, vk::AccessFlagBits2::eTransferWrite,
            vk::PipelineStageFlagBits2::eHost, vk::AccessFlagBits2::eHostRead);
        cmd.pipelineBarrier2(vk::DependencyInfo({}, after));
    });
    const auto* bytes = static_cast<const std::byte*>(staging.mapped());
    return {bytes, bytes + source.size()};
}

std::vector<std::byte> readTexture(Context& context, Texture& source) {
    const vk::Extent2D extent = source.extent();
    const vk::DeviceSize size =
        vk::DeviceSize(extent.width) * extent.height * bytesPerPixel(source.format());
    Buffer staging(context, size, vk::BufferUsageFlagBits::eTransferDst, MemoryUse::Readback);
    context.submitAndWait([&](vk::CommandBuffer cmd) {
        source.transition(cmd, states::transferSource());
        const vk::BufferImageCopy region(0, 0, 0,
                                         vk::ImageSubresourceLayers(source.aspect(), 0, 0, 1),
                                         {0, 0, 0}, vk::Extent3D(extent.width, extent.height, 1));
        cmd.copyImageToBuffer(source.image(), vk::ImageLayout::eTransferSrcOptimal,
                              staging.handle(), region);
        const vk::MemoryBarrier2 after(
            vk::PipelineStageFlagBits2::eCopy, vk::AccessFlagBits2::eTransferWrite,
            vk::PipelineStageFlagBits2::eHost, vk::AccessFlagBits2::eHostRead);
        cmd.pipelineBarrier2(vk::DependencyInfo({}, after));
    });
    const auto* bytes = static_cast<const std::byte*>(staging.mapped());
    return {bytes, bytes + size};
}

} // namespace glint::gpu
