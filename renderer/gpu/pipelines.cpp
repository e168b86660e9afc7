#include "gpu/pipelines.hpp"

namespace glint::gpu {

namespace {

vk::raii::ShaderModule createShaderModule(const vk::raii::Device& device,
                                          std::span<const std::uint32_t> spirv) {
    return vk::raii::ShaderModule(device,
                                  vk::ShaderModuleCreateInfo({}, spirv.size_bytes(), spirv.data()));
}

struct Specialization {
    std::vector<vk::SpecializationMapEntry> entries;
    std::vector<std::uint32_t> values;
    vk::SpecializationInfo info;

    explicit Specialization(const PipelineInterface& interface)
        : values(interface.specialization) {
        for (std::uint32_t i = 0; i < values.size(); ++i)
            entries.emplace_back(i, i * 4u, 4u);
        for (const auto& [id, value] : interface.sharedSpecialization) {
            entries.emplace_back(id, std::uint32_t(values.size() * 4u), 4u);
            values.push_back(value);
        }
        info = vk::SpecializationInfo(static_cast<std::uint32_t>(entries.size()), entries.data(),
                                      values.size() * 4u, values.data());
    }
    const vk::SpecializationInfo* get() const { return entries.empty() ? nullptr : &info; }
};

} // namespace

DescriptorWrites& DescriptorWrites::storageImage(std::uint32_t binding, vk::ImageView view) {
    images_.emplace_back(nullptr, view, vk::ImageLayout::eGeneral);
    writes_.emplace_back(nullptr, binding, 0, 1, vk::DescriptorType::eStorageImage,
                         &images_.back());
    return *this;
}

DescriptorWrites& DescriptorWrites::storageBuffer(std::uint32_t binding, vk::Buffer buffer,
                                                  vk::DeviceSize range) {
    buffers_.emplace_back(buffer, 0, range);
    writes_.emplace_back(nullptr, binding, 0, 1, vk::DescriptorType::eStorageBuffer, nullptr,
                         &buffers_.back());
    return *this;
}

DescriptorWrites& DescriptorWrites::texelBuffer(std::uint32_t binding, vk::BufferView view) {
    texelViews_.push_back(view);
    writes_.emplace_back(nullptr, binding, 0, 1, vk::DescriptorType::eUniformTexelBuffer, nullptr,
                         nullptr, &texelViews_.back());
    return *this;
}

Pipeline::Pipeline(Context& context, const PipelineInterface& interface,
                   vk::ShaderStageFlags stages, vk::PipelineBindPoint bindPoint)
    : context_(&context)
    , stages_(stages)
    , bindPoint_(bindPoint) {
    std::vector<vk::DescriptorSetLayoutBinding> bindings;
    for (std::uint32_t i = 0; i < interface.bindings.size(); ++i)
        bindings.emplace_back(i, interface.bindings[i], 1, stages);
    setLayout_ = vk::raii::DescriptorSetLayout(
        context.device(), vk::DescriptorSetLayoutCreateInfo(
                              vk::DescriptorSetLayoutCreateFlagBits::ePushDescriptorKHR, bindings));
    const vk::PushConstantRange range(stages, 0, interface.pushConstantBytes);
    vk::PipelineLayoutCreateInfo layoutInfo({}, *setLayout_);
    if (interface.pushConstantBytes > 0)
        layoutInfo.setPushConstantRanges(range);
    layout_ = vk::raii::PipelineLayout(context.device(), layoutInfo);
}

void Pipeline::bind(vk::CommandBuffer cmd) const {
    cmd.bindPipeline(bindPoint_, *pipeline_);
}

void Pipeline::pushDescriptors(vk::CommandBuffer cmd, const DescriptorWrites& writes) const {
    cmd.pushDescriptorSetKHR(bindPoint_, *layout_, 0, writes.writes(),
                             *context_->device().getDispatcher());
}

void Pipeline::pushConstantBytes(vk::CommandBuffer cmd, std::span<const std::byte> bytes) const {
    cmd.pushConstants(*layout_, stages_, 0, static_cast<std::uint32_t>(bytes.size()), bytes.data());
}

ComputePipeline::ComputePipeline(Context& context, std::span<const std::uint32_t> spirv,
                                 const PipelineInterface& interface)
    : Pipeline(context, interface, vk::ShaderStageFlagBits::eCompute,
               vk::PipelineBindPoint::eCompute) {
    const vk::raii::ShaderModule module = createShaderModule(context.device(), spirv);
    const Specialization specialization(interface);
    const vk::PipelineShaderStageCreateInfo stage({}, vk::ShaderStageFlagBits::eCompute, *module,
                                                  "main", specialization.get());
    pipeline_ = vk::raii::Pipeline(context.device(), nullptr,
                                   vk::ComputePipelineCreateInfo({}, stage, *layout_));
}

void ComputePipeline::dispatch2D(vk::CommandBuffer cmd, std::uint32_t width, std::uint32_t height,
                                 std::uint32_t groupSize) const {
    cmd.dispatch((width + groupSize - 1) / groupSize, (height + groupSize - 1) / groupSize, 1);
}

GraphicsPipeline::GraphicsPipeline(Context& context, std::span<const std::uint32_t> vertexSpirv,
                                   std::span<const std::uint32_t> fragmentSpirv,
                                   const PipelineInterface& interface, const RenderTargets& targets,
                                   const RasterState& state)
    : Pipeline(context, interface,
               vk::ShaderStageFlagBits::eVertex | vk::ShaderStageFlagBits::eFragment,
               vk::PipelineBindPoint::eGraphics) {
    const vk::raii::ShaderModule vertex = createShaderModule(context.device(), vertexSpirv);
    const vk::raii::ShaderModule fragment = createShaderModule(context.device(), fragmentSpirv);
    const Specialization specialization(interface);
    const std::array stages = {
        vk::PipelineShaderStageCreateInfo({}, vk::ShaderStageFlagBits::eVertex, *vertex, "main",
                                          specialization.get()),
        vk::PipelineShaderStageCreateInfo({}, vk::ShaderStageFlagBits::eFragment, *fragment, "main",
                                          specialization.get())};
    const vk::PipelineVertexInputStateCreateInfo vertexInput;
    const vk::PipelineInputAssemblyStateCreateInfo inputAssembly(
        {}, vk::PrimitiveTopology::eTriangleList);
    const vk::PipelineViewportStateCreateInfo viewport({}, 1, nullptr, 1, nullptr);
    const vk::PipelineRasterizationStateCreateInfo rasterization(
        {}, false, false, vk::PolygonMode::eFill, state.cull, vk::FrontFace::eCounterClockwise,
        false, 0.0f, 0.0f, 0.0f, 1.0f);
    const vk::PipelineMultisampleStateCreateInfo multisample;
    const vk::PipelineDepthStencilStateCreateInfo depthStencil(
        {}, state.depthTest, state.depthWrite, vk::CompareOp::eLessOrEqual);
    const std::vector<vk::PipelineColorBlendAttachmentState> blends(
        targets.colors.size(),
        vk::PipelineColorBlendAttachmentState().setColorWriteMask(
            vk::ColorComponentFlagBits::eR | vk::ColorComponentFlagBits::eG |
            vk::ColorComponentFlagBits::eB | vk::ColorComponentFlagBits::eA));
    const vk::PipelineColorBlendStateCreateInfo colorBlend({}, false, vk::LogicOp::eCopy, blends);
    const std::array dynamicStates = {vk::DynamicState::eViewport, vk::DynamicState::eScissor};
    const vk::PipelineDynamicStateCreateInfo dynamic({}, dynamicStates);

    vk::StructureChain<vk::GraphicsPipelineCreateInfo, vk::PipelineRenderingCreateInfo> chain(
        vk::GraphicsPipelineCreateInfo({}, stages, &vertexInput, &inputAssembly, nullptr, &viewport,
                                       &rasterization, &multisample, &depthStencil, &colorBlend,
                                       &dynamic, *layout_),
        vk::PipelineRenderingCreateInfo(0, targets.colors, targets.depth));
    pipeline_ =
        vk::raii::Pipeline(context.device(), nullptr, chain.get<vk::GraphicsPipelineCreateInfo>());
}

} // namespace glint::gpu
