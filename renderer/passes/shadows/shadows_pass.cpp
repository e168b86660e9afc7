#include "passes/shadows/shadows_pass.hpp"

#include "passes/common/rated_trace.hpp"
#include "passes/common/ray_rate.hpp"
#include "passes/denoise/signal_denoiser.hpp"
#include "passes/shadows/shadow_map.frag.h"
#include "passes/shadows/shadow_map.vert.h"
#include "passes/shadows/shadows_trace.comp.h"
#include "pipeline/gpu_scene.hpp"

#include <limits>

namespace glint::shadows {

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
    SunShadowMap(gpu::Context& gpu, const GpuScene* scene, std::uint32_t size)
        : pipeline_(gpu, passes_shadows_shadow_map_vert, passes_shadows_shadow_map_frag,
                    {.bindings = FrameResources::frameBindingTypes(),
                     .pushConstantBytes = sizeof(SunView),
                     .sharedSpecialization = sceneSpecialization(scene)},
                    {.colors = {kMapFormat}, .depth = vk::Format::eD32Sfloat},
                    {.depthTest = true, .depthWrite = true})
        , map_(gpu, {size, size}, kMapFormat,
               vk::ImageUsageFlagBits::eColorAttachment | vk::ImageUsageFlagBits::eStorage)
        , depth_(gpu, {size, size}, vk::Format::eD32Sfloat,
                 vk::ImageUsageFlagBits::eDepthStencilAttachment) {}

    gpu::Texture& render(PassContext& context, const SunView& sun) {
        vk::CommandBuffer cmd = context.cmd;
        // Cleared to "nothing in the way": the far side of the scene's sphere.
        const float far = 2.0f * sun.direction.w;
        beginRaster(cmd, map_, vk::ClearColorValue(std::array<float, 4>{far, 0, 0, 0}), &depth_);
        bindSceneRaster(cmd, pipeline_, context.resources);
        pipeline_.pushConstants(cmd, sun);
        cmd.draw(3 * context.resources.scene->triangleCount(), 1, 0, 0);
        cmd.endRendering();
        return map_;
    }

private:
    gpu::GraphicsPipeline pipeline_;
    gpu::Texture map_, depth_;
};

const std::string kRaw = "shadows.raw";
const std::string kVisibility = "shadows.visibility";

class ShadowsPass : public Pass {
public:
    ShadowsPass(gpu::Context& gpu, const FrameResources& resources, const Settings& settings)
        : rate_(rayRate(settings, "shadows.rpp"))
        , rasterSun_(settings.getChoice("shadows.mode") == "raster")
        , trace_(gpu, passes_shadows_shadows_trace_comp, {"gbuffer.visibility", kRaw},
                 {.pushConstantBytes = sizeof(TraceParameters),
                  .specialization = {rasterSun_ ? 1u : 0u},
                  .ownImages = 1,
                  .scene = resources.scene})
        , fill_(gpu, kRaw, glm::vec4(1.0f, 1.0f, 0.0f, 1.0f), rate_.second)
        , denoiser_(gpu, settings, "shadows", kRaw, kVisibility, rate_.second)
        , mapDistance_(settings.getFloat("shadows.map_distance")) {
        if (rasterSun_)
            shadowMap_ = std::make_unique<SunShadowMap>(
                gpu, resources.scene,
                static_cast<std::uint32_t>(settings.getInt("shadows.map_size")));
        else // the trace shader's map binding still needs an image
            placeholder_ = std::make_unique<gpu::Texture>(gpu, vk::Extent2D(1, 1), kMapFormat,
                                                          vk::ImageUsageFlagBits::eStorage);
    }

    void record(PassContext& context) override {
        FrameResources& resources = context.resources;
        // Refitted every frame: the camera may move.
        const SunView sun = sunView(*resources.scene, resources.camera, mapDistance_);
        gpu::Texture* map = placeholder_.get();
        if (shadowMap_) {
            auto scope = context.subScope("shadow_map");
            map = &shadowMap_->render(context, sun);
        }
        {
            auto scope = context.subScope("trace");
            trace_.dispatch(context,
                            TraceParameters{glm::uvec4(rate_.first, rate_.second, 0, 0), sun},
                            tracedDispatchExtent(resources.extent, rate_.second), {map});
            fill_.record(context);
        }
        denoiser_.record(context);
    }

private:
    std::pair<std::uint32_t, std::uint32_t> rate_;
    bool rasterSun_;
    ComputeStage trace_;
    RateFill fill_;
    SignalDenoiser denoiser_;
    float mapDistance_;
    std::unique_ptr<SunShadowMap> shadowMap_;
    std::unique_ptr<gpu::Texture> placeholder_;
};

} // namespace

// Shadow rays mostly agree (the sun's disc is small, an umbra or a lit floor is unanimous), so
// clipping the history to them shows a moved shadow at once and only the penumbra keeps its
// history.
constexpr double kShadowClipGamma = 1.0;

PassRegistration registration() {
    return SignalDenoiser::addTo(
        {"shadows",
         "soft shadows from the sun, area and punctual lights, ray traced or shadow-mapped",
         frames::kHybrid,
         true,
         {.creates = {{kRaw, kSignalFormat, TargetScale::Full, false,
                       vk::ImageUsageFlagBits::eStorage,
                       "traced visibility before denoising (.w: traced this frame)"},
                      {kVisibility, kSignalFormat, TargetScale::Full, false,
                       vk::ImageUsageFlagBits::eStorage,
                       "denoised visibility: .x sun, .y local lights"}},
          .reads = {required("gbuffer.visibility")}},
         &constructPass<ShadowsPass>,
         {raysPerPixelSetting("shadows.rpp"),
          choiceSetting("shadows.mode", {"raytrace", "raster"}, 0,
                        "sun shadows by rays or by a shadow map (local lights always by rays)"),
          {"shadows.map_size", SettingType::Int, 2048.0, 256.0, 8192.0,
           "shadow map resolution (raster mode)"},
          {"shadows.map_distance", SettingType::Float, 30.0, 0.1, 1e6,
           "view distance the shadow map covers (raster mode); beyond it the sun is unshadowed"}}},
        2, kShadowClipGamma);
}

} // namespace glint::shadows
