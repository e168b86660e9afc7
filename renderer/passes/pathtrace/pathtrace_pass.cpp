#include "passes/pathtrace/pathtrace_pass.hpp"

#include "image/components.hpp"
#include "passes/pathtrace/pathtrace.comp.h"
#include "pipeline/gpu_scene.hpp"

#include <cstring>

namespace glint::pathtrace {

namespace {

// vec4s per pixel in the accumulation buffer (pathtrace.comp's kStride): mean, M2, and one per
// path component.
constexpr std::size_t kStride = 2 + image::kPathComponents.size();

struct Parameters {
    glm::vec4 position, forward, right, up;
    glm::uvec4 samples;
};
static_assert(sizeof(Parameters) == 80, "must match the push-constant block");

gpu::PipelineInterface pathTraceInterface(const GpuScene* scene) {
    std::vector<vk::DescriptorType> bindings = GpuScene::bindingTypes();
    bindings.push_back(vk::DescriptorType::eStorageBuffer); // accumulation
    bindings.push_back(vk::DescriptorType::eStorageImage);  // HDR output
    return {.bindings = bindings,
            .pushConstantBytes = sizeof(Parameters),
            .sharedSpecialization = sceneSpecialization(scene)};
}

class PathTracePass : public Pass {
public:
    PathTracePass(gpu::Context& gpu, const FrameResources& resources, const Settings& settings)
        : pipeline_(gpu, passes_pathtrace_pathtrace_comp, pathTraceInterface(resources.scene))
        , accumulation_(gpu,
                        vk::DeviceSize(resources.extent.width) * resources.extent.height * kStride *
                            sizeof(glm::vec4),
                        vk::BufferUsageFlagBits::eStorageBuffer |
                            vk::BufferUsageFlagBits::eTransferDst |
                            vk::BufferUsageFlagBits::eTransferSrc,
                        gpu::MemoryUse::DeviceLocal)
        , samplesPerFrame_(static_cast<std::uint32_t>(settings.getInt("pathtrace.spp_per_frame")))
        , maxDepth_(static_cast<std::uint32_t>(settings.getInt("pathtrace.max_depth")))
        , seed_(static_cast<std::uint32_t>(settings.get("seed"))) {}

    void record(PassContext& context) override {
        const CameraView& camera = context.resources.camera;
        vk::CommandBuffer cmd = context.cmd;
        // The accumulation restarts with the frame's history (first frame, camera cut, resize).
        const std::uint64_t frames = context.resources.targets.framesSinceReset();
        if (frames == 0)
            cmd.fillBuffer(accumulation_.handle(), 0, VK_WHOLE_SIZE, 0);
        // The previous frame's accumulation (or the clear) must be complete before this one
        // reads it.
        const vk::MemoryBarrier2 accumulate(
            vk::PipelineStageFlagBits2::eAllCommands, vk::AccessFlagBits2::eMemoryWrite,
            vk::PipelineStageFlagBits2::eComputeShader,
            vk::AccessFlagBits2::eShaderStorageRead | vk::AccessFlagBits2::eShaderStorageWrite);
        cmd.pipelineBarrier2(vk::DependencyInfo({}, accumulate));
        gpu::Texture& color = context.target(kColorTarget);
        color.transition(cmd, gpu::states::computeWrite());
        const Parameters parameters{
            glm::vec4(camera.position, 0.0f), glm::vec4(camera.forward, 0.0f),
            glm::vec4(camera.right * camera.tanHalfFov * camera.aspect, 0.0f),
            glm::vec4(camera.up * camera.tanHalfFov, 0.0f),
            glm::uvec4(static_cast<std::uint32_t>(frames) * samplesPerFrame_, samplesPerFrame_,
                       seed_, maxDepth_)};
        gpu::DescriptorWrites writes;
        context.resources.scene->bind(writes, 0);
        writes.storageBuffer(GpuScene::kBindingCount, accumulation_.handle())
            .storageImage(GpuScene::kBindingCount + 1, color.view());
        pipeline_.bind(cmd);
        pipeline_.pushDescriptors(cmd, writes);
        pipeline_.pushConstants(cmd, parameters);
        pipeline_.dispatch2D(cmd, context.resources.extent.width, context.resources.extent.height);
    }

    void addOutputChannels(gpu::Context& gpu, image::Image& image) override {
        const std::vector<std::byte> bytes = gpu::readBuffer(gpu, accumulation_);
        std::vector<glm::vec4> accumulated(bytes.size() / sizeof(glm::vec4));
        std::memcpy(accumulated.data(), bytes.data(), bytes.size());
        std::vector<std::string> channels = {"R", "G", "B", "var.R", "var.G", "var.B", "spp"};
        for (std::string_view component : image::kPathComponents)
            for (const std::string& channel : image::componentChannels(component))
                channels.push_back(channel);
        const std::size_t stride = channels.size();
        image::Image out(image.width, image.height, channels);
        for (std::size_t p = 0; p < image.pixelCount(); ++p) {
            const glm::vec4* pixel = &accumulated[kStride * p];
            const float n = pixel[0].w;
            float* row = &out.pixels[p * stride];
            for (int c = 0; c < 3; ++c) {
                row[c] = image.pixels[p * 3 + c];
                row[3 + c] = n > 1.0f ? pixel[1][c] / (n - 1.0f) : 0.0f;
            }
            row[6] = n;
            for (std::size_t k = 0; k < image::kPathComponents.size(); ++k)
                for (int c = 0; c < 3; ++c)
                    row[7 + 3 * k + c] = pixel[2 + k][c];
        }
        out.attributes = image.attributes;
        image = std::move(out);
    }

private:
    gpu::ComputePipeline pipeline_;
    gpu::Buffer accumulation_;
    std::uint32_t samplesPerFrame_;
    std::uint32_t maxDepth_;
    std::uint32_t seed_;
};

} // namespace

PassRegistration registration() {
    return {"pathtrace",
            "progressive GPU path tracer (compute)",
            frames::kPathTrace,
            false,
            {.creates = {}, .reads = {}, .modifies = {kColorTarget}},
            &constructPass<PathTracePass>,
            {{"pathtrace.spp_per_frame", SettingType::Int, 1.0, 1.0, 256.0,
              "samples per pixel added each frame"},
             {"pathtrace.max_depth", SettingType::Int, 64.0, 1.0, 256.0,
              "most path vertices (Russian roulette ends most paths sooner)"}}};
}

} // namespace glint::pathtrace
