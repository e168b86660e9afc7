#include "pipeline/compute_stage.hpp"

#include "pipeline/gpu_scene.hpp"

#include <stdexcept>

namespace glint {

namespace {

gpu::PipelineInterface stageInterface(std::size_t targets, const StageOptions& options) {
    std::vector<vk::DescriptorType> types;
    if (options.frame == FrameBinding::Scene)
        types = FrameResources::frameBindingTypes();
    types.insert(types.end(), targets + options.ownImages, vk::DescriptorType::eStorageImage);
    types.insert(types.end(), options.ownBuffers, vk::DescriptorType::eStorageBuffer);
    return {.bindings = types,
            .pushConstantBytes = options.pushConstantBytes,
            .specialization = options.specialization,
            .sharedSpecialization = sceneSpecialization(options.scene)};
}

} // namespace

ComputeStage::ComputeStage(gpu::Context& gpu, std::span<const std::uint32_t> spirv,
                           std::vector<std::string> targets, StageOptions options)
    : targets_(std::move(targets))
    , options_(std::move(options))
    , pipeline_(gpu, spirv, stageInterface(targets_.size(), options_)) {}

void ComputeStage::record(PassContext& context, const std::vector<std::string>& targets,
                          std::initializer_list<gpu::Texture*> ownImages,
                          std::initializer_list<vk::Buffer> ownBuffers,
                          std::span<const std::byte> constants, const Grid& grid) const {
    if (targets.size() != targets_.size() || ownImages.size() != options_.ownImages ||
        ownBuffers.size() != options_.ownBuffers)
        throw std::logic_error("a compute stage binds " + std::to_string(targets_.size()) +
                               " targets, " + std::to_string(options_.ownImages) +
                               " own images and " + std::to_string(options_.ownBuffers) +
                               " own buffers, not " + std::to_string(targets.size()) + ", " +
                               std::to_string(ownImages.size()) + " and " +
                               std::to_string(ownBuffers.size()));
    std::vector<gpu::Texture*> images;
    for (const std::string& name : targets)
        images.push_back(&context.target(name));
    images.insert(images.end(), ownImages.begin(), ownImages.end());
    gpu::transition(context.cmd, images, gpu::states::computeWrite());

    gpu::DescriptorWrites writes;
    std::uint32_t binding = 0;
    if (options_.frame == FrameBinding::Scene) {
        context.resources.bindFrame(writes);
        binding = FrameResources::kFirstPassBinding;
    }
    for (gpu::Texture* image : images)
        writes.storageImage(binding++, image->view());
    for (vk::Buffer buffer : ownBuffers)
        writes.storageBuffer(binding++, buffer);
    pipeline_.bind(context.cmd);
    pipeline_.pushDescriptors(context.cmd, writes);
    if (!constants.empty())
        pipeline_.pushConstantBytes(context.cmd, constants);
    if (grid.indirect)
        context.cmd.dispatchIndirect(grid.indirect, 0);
    else
        pipeline_.dispatch2D(context.cmd, grid.extent.width, grid.extent.height);
}

void beginRaster(vk::CommandBuffer cmd, gpu::Texture& color,
                 std::optional<vk::ClearColorValue> clear, gpu::Texture* depth) {
    color.transition(cmd, gpu::states::colorAttachment());
    const vk::RenderingAttachmentInfo colorAttachment(
        color.view(), vk::ImageLayout::eColorAttachmentOptimal, {}, {}, {},
        clear ? vk::AttachmentLoadOp::eClear : vk::AttachmentLoadOp::eLoad,
        vk::AttachmentStoreOp::eStore, vk::ClearValue(clear.value_or(vk::ClearColorValue())));
    std::optional<vk::RenderingAttachmentInfo> depthAttachment;
    if (depth) {
        depth->transition(cmd, gpu::states::depthAttachment());
        depthAttachment = vk::RenderingAttachmentInfo(
            depth->view(), vk::ImageLayout::eDepthAttachmentOptimal, {}, {}, {},
            vk::AttachmentLoadOp::eClear, vk::AttachmentStoreOp::eDontCare,
            vk::ClearValue(vk::ClearDepthStencilValue(1.0f, 0)));
    }
    const vk::Extent2D extent = color.extent();
    cmd.beginRendering(vk::RenderingInfo({}, vk::Rect2D({0, 0}, extent), 1, 0, colorAttachment,
                                         depthAttachment ? &*depthAttachment : nullptr));
    cmd.setViewport(
        0, vk::Viewport(0.0f, 0.0f, float(extent.width), float(extent.height), 0.0f, 1.0f));
    cmd.setScissor(0, vk::Rect2D({0, 0}, extent));
}

void bindSceneRaster(vk::CommandBuffer cmd, const gpu::GraphicsPipeline& pipeline,
                     const FrameResources& resources) {
    pipeline.bind(cmd);
    gpu::DescriptorWrites writes;
    resources.bindFrame(writes);
    pipeline.pushDescriptors(cmd, writes);
}

} // namespace glint
