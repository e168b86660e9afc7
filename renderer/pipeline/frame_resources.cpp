#include "pipeline/gpu_scene.hpp"
#include "pipeline/pass.hpp"

#include <cmath>
#include <stdexcept>

namespace glint {

gpu::Texture& FrameResources::createTarget(gpu::Context& gpu, const std::string& name,
                                           vk::Format format, vk::ImageUsageFlags usage) {
    auto& slot = targets[name];
    if (slot)
        throw std::logic_error("render target '" + name + "' is created twice");
    // Every target can be read back (tests, debug views).
    slot = std::make_unique<gpu::Texture>(gpu, extent, format,
                                          usage | vk::ImageUsageFlagBits::eTransferSrc);
    return *slot;
}

gpu::Texture* FrameResources::target(const std::string& name) const {
    const auto found = targets.find(name);
    return found == targets.end() ? nullptr : found->second.get();
}

gpu::Texture& FrameResources::requireTarget(const std::string& name) const {
    gpu::Texture* texture = target(name);
    if (!texture)
        throw std::logic_error("render target '" + name + "' is missing: its pass did not run");
    return *texture;
}

std::vector<vk::DescriptorType> FrameResources::frameBindingTypes() {
    std::vector<vk::DescriptorType> types = GpuScene::bindingTypes();
    types.push_back(vk::DescriptorType::eStorageBuffer);
    return types;
}

void FrameResources::bindFrame(gpu::DescriptorWrites& writes) const {
    scene->bind(writes, 0);
    writes.storageBuffer(GpuScene::kBindingCount, frameConstants->handle());
}

gpu::DescriptorWrites PassContext::frameWrites(std::initializer_list<gpu::Texture*> images) {
    gpu::DescriptorWrites writes;
    resources.bindFrame(writes);
    std::uint32_t binding = FrameResources::kFirstPassBinding;
    for (gpu::Texture* image : images) {
        image->transition(cmd, gpu::states::computeWrite());
        writes.storageImage(binding++, image->view());
    }
    return writes;
}

gpu::PipelineInterface frameComputeInterface(std::uint32_t storageImages,
                                             std::uint32_t pushConstantBytes,
                                             std::vector<std::uint32_t> specialization) {
    std::vector<vk::DescriptorType> types = FrameResources::frameBindingTypes();
    types.insert(types.end(), storageImages, vk::DescriptorType::eStorageImage);
    return {.bindings = types,
            .pushConstantBytes = pushConstantBytes,
            .specialization = std::move(specialization)};
}

CameraView cameraView(const scene::Camera& camera, vk::Extent2D extent) {
    CameraView view;
    view.position = camera.position;
    view.forward = glm::normalize(camera.target - camera.position);
    view.right = glm::normalize(glm::cross(view.forward, camera.up));
    view.up = glm::cross(view.right, view.forward);
    view.tanHalfFov = std::tan(glm::radians(camera.verticalFovDegrees) * 0.5f);
    view.aspect = float(extent.width) / float(extent.height);
    return view;
}

shading::PinholeCamera pinholeCamera(const CameraView& view) {
    // The raster's near plane: far enough for depth precision, near enough for any scene here.
    constexpr float kNear = 0.01f;
    return {glm::vec4(view.position, kNear), glm::vec4(view.forward, 0.0f),
            glm::vec4(view.right * view.tanHalfFov * view.aspect, 0.0f),
            glm::vec4(view.up * view.tanHalfFov, 0.0f)};
}

} // namespace glint
