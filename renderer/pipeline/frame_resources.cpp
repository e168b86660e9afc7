#include "pipeline/gpu_scene.hpp"
#include "pipeline/pass.hpp"

#include <cmath>

namespace glint {

std::vector<vk::DescriptorType> FrameResources::frameBindingTypes() {
    std::vector<vk::DescriptorType> types = GpuScene::bindingTypes();
    types.push_back(vk::DescriptorType::eStorageBuffer);
    return types;
}

void FrameResources::bindFrame(gpu::DescriptorWrites& writes) const {
    scene->bind(writes, 0);
    writes.storageBuffer(GpuScene::kBindingCount, frameConstants->handle());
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
