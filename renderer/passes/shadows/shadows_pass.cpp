#include "passes/shadows/shadows_pass.hpp"

#include "core/error.hpp"
#include "gpu/pipelines.hpp"
#include "passes/denoise/signal_denoiser.hpp"
#include "passes/shadows/shadow_map.frag.h"
#include "passes/shadows/shadow_map.vert.h"
#include "passes/shadows/shadows_trace.comp.h"
#include "pipeline/gpu_scene.hpp"

#include <cmath>
#include <limits>

namespace glint {

namespace {

constexpr auto kSignalFormat = vk::Format::eR32G32B32A32Sfloat;
constexpr auto kMapFormat = vk::Format::eR32Sfloat;

struct SunView {
    glm::vec4 tangent, bitangent, direction, centre;
};

struct TraceParameters {
    glm::uvec4 rays;
    SunView sun;
};
static_assert(sizeof(TraceParameters) == 80, "must match the push-constant block");

// Fits the map across to the camera's view up to `distance` and along to the scene's bounds.
SunView sunView(const GpuScene& scene, const CameraView& camera, float distance) {
    const glm::vec3 direction = glm::normalize(glm::vec3(scene.lights().sunDirection));
    glm::vec3 tangent, bitangent;
    shading::orthonormalBasis(direction, tangent, bitangent);
    const glm::vec3 sceneCentre = 0.5f * (scene.boundsMin() + scene.boundsMax());
    const float sceneRadius =
        std::max(0.5f * glm::length(scene.boundsMax() - scene.boundsMin()), 1e-3f);
    const float far = std::min(distance, glm::length(sceneCentre - camera.position) + sceneRadius);
    glm::vec2 low(std::numeric_limits<float>::max()), high(-std::numeric_limits<float>::max());
    const glm::vec3 across = camera.right * camera.tanHalfFov * camera.aspect;
    const glm::vec3 upwards = camera.up * camera.tanHalfFov;
    for (const float d : {0.0f, far})
        for (const float sx : {-1.0f, 1.0f})
            for (const float sy : {-1.0f, 1.0f}) {
                const glm::vec3 corner =
                    camera.position + d * (camera.forward + sx * across + sy * upwards);
                const glm::vec2 light(glm::dot(corner, tangent), glm::dot(corner, bitangent));
                low = glm::min(low, light);
                high = glm::max(high, light);
            }
    const glm::vec2 middle = 0.5f * (low + high);
    const float halfWidth = std::max(0.5f * std::max(high.x - low.x, high.y - low.y), 1e-3f);
    const glm::vec3 centre =
        middle.x * tangent + middle.y * bitangent + glm::dot(sceneCentre, direction) * direction;
    return {glm::vec4(tangent, 0.0f), glm::vec4(bitangent, 0.0f), glm::vec4(direction, sceneRadius),
            glm::vec4(centre, halfWidth)};
}

// The sun's shadow map: depth along the sun direction of the nearest surface, per texel.
class SunShadowMap {
public:
    SunShadowMap(gpu::Context& gpu, std::uint32_t size)
        : pipeline_(gpu, passes_shadows_shadow_map_vert, passes_shadows_shadow_map_frag,
                    {.bindings = FrameResources::frameBindingTypes(),
                     .pushConstantBytes = sizeof(SunView)},
                    {.colors = {kMapFormat}, .depth = vk::Format::eD32Sfloat},
                    {.depthTest = true, .depthWrite = true})
        , map_(gpu, {size, size}, kMapFormat,
               vk::ImageUsageFlagBits::eColorAttachment | vk::ImageUsageFlagBits::eStorage)
        , depth_(gpu, {size, size}, vk::Format::eD32Sfloat,
                 vk::ImageUsageFlagBits::eDepthStencilAttachment) {}

    gpu::Texture& render(PassContext& context, const SunView& sun) {
        vk::CommandBuffer cmd = context.cmd;
        map_.transition(cmd, gpu::states::colorAttachment());
        depth_.transition(cmd, gpu::states::depthAttachment());
        // Cleared to "nothing in the way": the far side of the scene's sphere.
        const float far = 2.0f * sun.direction.w;
        const vk::RenderingAttachmentInfo color(
            map_.view(), vk::ImageLayout::eColorAttachmentOptimal, {}, {}, {},
            vk::AttachmentLoadOp::eClear, vk::AttachmentStoreOp::eStore,
            vk::ClearValue(vk::ClearColorValue(std::array<float, 4>{far, 0, 0, 0})));
        const vk::RenderingAttachmentInfo depth(
            depth_.view(), vk::ImageLayout::eDepthAttachmentOptimal, {}, {}, {},
            vk::AttachmentLoadOp::eClear, vk::AttachmentStoreOp::eDontCare,
            vk::ClearValue(vk::ClearDepthStencilValue(1.0f, 0)));
        const vk::Extent2D extent = map_.extent();
        cmd.beginRendering(vk::RenderingInfo({}, vk::Rect2D({0, 0}, extent), 1, 0, color, &depth));
        cmd.setViewport(
            0, vk::Viewport(0.0f, 0.0f, float(extent.width), float(extent.height), 0.0f, 1.0f));
        cmd.setScissor(0, vk::Rect2D({0, 0}, extent));
        pipeline_.bind(cmd);
        gpu::DescriptorWrites writes;
        context.resources.bindFrame(writes);
        pipeline_.pushDescriptors(cmd, writes);
        pipeline_.pushConstants(cmd, sun);
        cmd.draw(3 * context.resources.scene->triangleCount(), 1, 0, 0);
        cmd.endRendering();
        return map_;
    }

private:
    gpu::GraphicsPipeline pipeline_;
    gpu::Texture map_, depth_;
};

class ShadowsPass : public Pass {
public:
    ShadowsPass(gpu::Context& gpu, FrameResources& resources, const Settings& settings)
        : rate_(rayRate(settings, "shadows.rpp"))
        , rasterSun_(settings.getChoice("shadows.mode") == "raster")
        , trace_(gpu, passes_shadows_shadows_trace_comp,
                 frameComputeInterface(3, sizeof(TraceParameters), {rasterSun_ ? 1u : 0u}))
        , denoiser_(gpu, resources, settings, "shadows", rate_.second)
        , raw_(gpu, resources.extent, kSignalFormat, vk::ImageUsageFlagBits::eStorage)
        , mapDistance_(settings.getFloat("shadows.map_distance")) {
        if (rasterSun_)
            shadowMap_ = std::make_unique<SunShadowMap>(
                gpu, static_cast<std::uint32_t>(settings.getInt("shadows.map_size")));
        else // the trace shader's map binding still needs an image
            placeholder_ = std::make_unique<gpu::Texture>(gpu, vk::Extent2D(1, 1), kMapFormat,
                                                          vk::ImageUsageFlagBits::eStorage);
        resources.createTarget(gpu, "shadows.visibility", kSignalFormat);
    }

    void record(PassContext& context) override {
        FrameResources& resources = context.resources;
        vk::CommandBuffer cmd = context.cmd;
        // Refitted every frame: the camera may move.
        const SunView sun = sunView(*resources.scene, resources.camera, mapDistance_);
        gpu::Texture* map = placeholder_.get();
        if (shadowMap_) {
            auto scope = context.subScope("shadow_map");
            map = &shadowMap_->render(context, sun);
        }
        {
            auto scope = context.subScope("trace");
            const gpu::DescriptorWrites writes =
                context.frameWrites({&resources.requireTarget("gbuffer.visibility"), &raw_, map});
            trace_.bind(cmd);
            trace_.pushDescriptors(cmd, writes);
            trace_.pushConstants(cmd,
                                 TraceParameters{glm::uvec4(rate_.first, rate_.second, 0, 0), sun});
            trace_.dispatch2D(cmd, resources.extent.width, resources.extent.height);
        }
        denoiser_.record(context, raw_, resources.requireTarget("shadows.visibility"));
    }

private:
    std::pair<std::uint32_t, std::uint32_t> rate_;
    bool rasterSun_;
    gpu::ComputePipeline trace_;
    SignalDenoiser denoiser_;
    gpu::Texture raw_;
    float mapDistance_;
    std::unique_ptr<SunShadowMap> shadowMap_;
    std::unique_ptr<gpu::Texture> placeholder_;
};

} // namespace

std::pair<std::uint32_t, std::uint32_t> rayRate(const Settings& settings, const std::string& key) {
    const double rpp = settings.get(key);
    if (rpp >= 1.0 && std::floor(rpp) == rpp)
        return {static_cast<std::uint32_t>(rpp), 1u};
    for (std::uint32_t period : {2u, 4u, 8u, 16u})
        if (rpp == 1.0 / period)
            return {1u, period};
    throw InputError("setting '" + key + "': " + std::to_string(rpp) +
                     " rays per pixel is neither a whole number nor 1/2, 1/4, 1/8 or 1/16");
}

std::unique_ptr<Pass> createShadowsPass(gpu::Context& gpu, FrameResources& resources,
                                        const Settings& settings) {
    return std::make_unique<ShadowsPass>(gpu, resources, settings);
}

} // namespace glint
