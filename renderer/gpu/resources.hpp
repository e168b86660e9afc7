#pragma once
// Buffers and images with their memory, plus staging upload and readback. Images track the
// layout and last access recorded for them, so barriers come from one helper (`transition`)
// instead of hand-written stage masks in every pass.

#include "gpu/context.hpp"

#include <algorithm>
#include <cstring>
#include <span>
#include <vector>

namespace glint::gpu {

enum class MemoryUse {
    DeviceLocal, // GPU only
    Upload,      // host-visible, written by the CPU
    Readback,    // host-visible, read by the CPU
};

class Buffer {
public:
    Buffer(Context& context, vk::DeviceSize size, vk::BufferUsageFlags usage, MemoryUse use);
    ~Buffer();
    Buffer(Buffer&& other) noexcept;
    Buffer& operator=(Buffer&&) = delete;
    Buffer(const Buffer&) = delete;

    vk::Buffer handle() const { return *buffer_; }
    vk::DeviceSize size() const { return size_; }
    // Host pointer for Upload/Readback buffers; null for DeviceLocal.
    void* mapped() const { return allocation_.mapped; }

    template <typename T> std::span<T> mappedAs() const {
        return {static_cast<T*>(mapped()), static_cast<std::size_t>(size_ / sizeof(T))};
    }

private:
    Context* context_;
    vk::DeviceSize size_;
    vk::raii::Buffer buffer_;
    Allocation allocation_;
};

// A buffer of 16-byte elements read as a uniform texel buffer (GLSL `usamplerBuffer` or
// `samplerBuffer` with texelFetch). lavapipe turns a storage-buffer load into a loop over the SIMD
// lanes with a bounds check per lane and word, but a texel fetch into one vector gather: about 3x
// cheaper for the divergent loads of BVH traversal and texture lookups. The buffer needs
// kTexelBufferUsage; the view covers all of it.
inline constexpr vk::BufferUsageFlags kTexelBufferUsage =
    vk::BufferUsageFlagBits::eUniformTexelBuffer;

class TexelView {
public:
    // `format` is a 4 x 32-bit format (eR32G32B32A32Uint or eR32G32B32A32Sfloat).
    TexelView(Context& context, const Buffer& buffer, vk::Format format);

    vk::BufferView handle() const { return *view_; }

private:
    vk::raii::BufferView view_;
};

struct ImageState {
    vk::ImageLayout layout = vk::ImageLayout::eUndefined;
    vk::PipelineStageFlags2 stage = vk::PipelineStageFlagBits2::eNone;
    vk::AccessFlags2 access = vk::AccessFlagBits2::eNone;
};

class Texture {
public:
    Texture(Context& context, vk::Extent2D extent, vk::Format format, vk::ImageUsageFlags usage);
    ~Texture();
    Texture(const Texture&) = delete;
    Texture& operator=(const Texture&) = delete;

    vk::Image image() const { return *image_; }
    vk::ImageView view() const { return *view_; }
    vk::Format format() const { return format_; }
    vk::Extent2D extent() const { return extent_; }
    vk::ImageAspectFlags aspect() const { return aspect_; }

    // Records a barrier from the last recorded use to `next` and remembers `next`.
    void transition(vk::CommandBuffer cmd, const ImageState& next);
    // The barrier `transition` would record, for batching several into one; remembers `next`.
    vk::ImageMemoryBarrier2 barrierTo(const ImageState& next);

private:
    Context* context_;
    vk::Extent2D extent_;
    vk::Format format_;
    vk::ImageAspectFlags aspect_;
    vk::raii::Image image_;
    Allocation allocation_;
    vk::raii::ImageView view_{nullptr};
    ImageState state_;
};

// Common states for Texture::transition.
namespace states {
ImageState computeWrite();
ImageState colorAttachment();
ImageState depthAttachment();
ImageState transferSource();
ImageState transferDestination();
} // namespace states

// Moves every texture of `textures` to `next` with one barrier command (a texture listed twice
// gets one barrier).
void transition(vk::CommandBuffer cmd, std::span<Texture* const> textures, const ImageState& next);

// Copies bytes into a DeviceLocal buffer through a staging buffer and waits.
void uploadToBuffer(Context& context, const Buffer& destination, std::span<const std::byte> data);

// A DeviceLocal storage buffer (also a transfer destination) holding `data`, with room for
// `capacity` elements when that is more, and at least 16 bytes (a buffer may not be empty).
// `extraUsage` adds usages, such as a texel buffer's (see TexelView).
template <typename T>
Buffer storageBufferWith(Context& context, const std::vector<T>& data, std::size_t capacity = 0,
                         vk::BufferUsageFlags extraUsage = {}) {
    const std::size_t bytes =
        std::max<std::size_t>(std::max(data.size(), capacity) * sizeof(T), 16);
    Buffer buffer(context, bytes,
                  vk::BufferUsageFlagBits::eStorageBuffer | vk::BufferUsageFlagBits::eTransferDst |
                      extraUsage,
                  MemoryUse::DeviceLocal);
    if (!data.empty())
        uploadToBuffer(context, buffer, std::as_bytes(std::span(data)));
    return buffer;
}

// Records writes of `data` into `destination` at `offset` inside the command buffer (no staging
// buffer to keep alive: the bytes travel with the commands), 64 KiB per command as Vulkan allows.
// The caller orders it with barriers.
void recordBufferUpdate(vk::CommandBuffer cmd, const Buffer& destination,
                        std::span<const std::byte> data, vk::DeviceSize offset = 0);

// Copies tightly packed texels into the whole of a colour texture (created with eTransferDst)
// through a staging buffer and waits.
void uploadToTexture(Context& context, Texture& destination, std::span<const std::byte> texels);

// Copies a whole DeviceLocal buffer to the host and waits.
std::vector<std::byte> readBuffer(Context& context, const Buffer& source);

// Copies a colour texture (any layout) to the host, tightly packed rows, and waits.
std::vector<std::byte> readTexture(Context& context, Texture& source);

std::uint32_t bytesPerPixel(vk::Format format);

} // namespace glint::gpu
