#pragma once
// Compute and graphics pipelines with push descriptors: a pass declares its bindings once
// (PipelineInterface) and pushes the resources it uses while recording, so there are no
// descriptor pools or set lifetimes to manage across frames in flight.

#include "gpu/context.hpp"

#include <deque>
#include <span>
#include <utility>
#include <vector>

namespace glint::gpu {

struct PipelineInterface {
    std::vector<vk::DescriptorType> bindings{}; // binding i has type bindings[i]
    std::uint32_t pushConstantBytes = 0;
    // Specialisation constant values, constant_id i = specialization[i] (shader permutations).
    std::vector<std::uint32_t> specialization{};
    // (constant_id, value) of constants that many shaders share, outside 0..specialization's size
    // (the scene's features, shading/scene_features.glsl).
    std::vector<std::pair<std::uint32_t, std::uint32_t>> sharedSpecialization{};
};

// Collects descriptor writes for one push; keeps the info structs alive until `push`.
class DescriptorWrites {
public:
    DescriptorWrites& storageImage(std::uint32_t binding, vk::ImageView view);
    DescriptorWrites& storageBuffer(std::uint32_t binding, vk::Buffer buffer,
                                    vk::DeviceSize range = VK_WHOLE_SIZE);

    DescriptorWrites& texelBuffer(std::uint32_t binding, vk::BufferView view);

    const std::vector<vk::WriteDescriptorSet>& writes() const { return writes_; }

private:
    std::deque<vk::DescriptorImageInfo> images_;
    std::deque<vk::DescriptorBufferInfo> buffers_;
    std::deque<vk::BufferView> texelViews_;
    std::vector<vk::WriteDescriptorSet> writes_;
};

class Pipeline {
public:
    void bind(vk::CommandBuffer cmd) const;
    void pushDescriptors(vk::CommandBuffer cmd, const DescriptorWrites& writes) const;
    void pushConstantBytes(vk::CommandBuffer cmd, std::span<const std::byte> bytes) const;
    template <typename T> void pushConstants(vk::CommandBuffer cmd, const T& value) const {
        pushConstantBytes(cmd, std::as_bytes(std::span(&value, 1)));
    }

protected:
    Pipeline(Context& context, const PipelineInterface& interface, vk::ShaderStageFlags stages,
             vk::PipelineBindPoint bindPoint);

    Context* context_;
    vk::ShaderStageFlags stages_;
    vk::PipelineBindPoint bindPoint_;
    vk::raii::DescriptorSetLayout setLayout_{nullptr};
    vk::raii::PipelineLayout layout_{nullptr};
    vk::raii::Pipeline pipeline_{nullptr};
};

class ComputePipeline : public Pipeline {
public:
    ComputePipeline(Context& context, std::span<const std::uint32_t> spirv,
                    const PipelineInterface& interface);
    // Dispatches enough workgroups of `groupSize` to cover width x height.
    void dispatch2D(vk::CommandBuffer cmd, std::uint32_t width, std::uint32_t height,
                    std::uint32_t groupSize = 8) const;
};

struct RenderTargets {
    std::vector<vk::Format> colors{};
    vk::Format depth = vk::Format::eUndefined;
};

struct RasterState {
    bool depthTest = false;
    bool depthWrite = false;
    vk::CullModeFlags cull = vk::CullModeFlagBits::eNone;
};

// Vertices are pulled from storage buffers in the vertex shader, so there is no vertex input.
class GraphicsPipeline : public Pipeline {
public:
    GraphicsPipeline(Context& context, std::span<const std::uint32_t> vertexSpirv,
                     std::span<const std::uint32_t> fragmentSpirv,
                     const PipelineInterface& interface, const RenderTargets& targets,
                     const RasterState& state = {});
};

} // namespace glint::gpu
