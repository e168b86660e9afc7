#include "passes/reflections/reflections_pass.hpp"

#include "core/error.hpp"
#include "passes/common/component_channels.hpp"
#include "passes/reflections/reflections_composite.comp.h"
#include "passes/reflections/reflections_depth_pyramid.comp.h"
#include "passes/reflections/reflections_generate.comp.h"
#include "passes/reflections/reflections_resolve.comp.h"
#include "passes/reflections/reflections_temporal.comp.h"
#include "passes/reflections/reflections_trace.comp.h"
#include "pipeline/compute_stage.hpp"
#include "pipeline/gpu_scene.hpp"
#include "shading/blue_noise/blue_noise_file.hpp"
#include "shading/material.glsl"
#include "shading/specular_albedo_table.hpp"

namespace glint::reflections {

namespace {

constexpr auto kFormat = vk::Format::eR32G32B32A32Sfloat;
const std::string kRawColor = "reflections.raw.color";
const std::string kRawRay = "reflections.raw.ray";
const std::string kReconstructed = "reflections.reconstructed";
const std::string kHitDistance = "reflections.hit_distance";
const std::string kAccumulated = "reflections.accumulated";
const std::string kVariance = "reflections.variance";
const std::string kResult = "reflections.result";
const std::string kNormalDepth = "gbuffer.normal_depth";

// Levels of the depth pyramid above the G-buffer (depth_pyramid.glsl): the coarsest cells are
// 128 pixels wide, about the largest empty stretch a march crosses in one step.
constexpr std::uint32_t kPyramidLevels = 7;

// Generate and trace share the layout (reflections_generate.comp, reflections_trace.comp).
struct RayParameters {
    glm::vec4 sampling;
    glm::ivec4 rays;
    glm::uvec4 layers;
};

// The frame padded to whole cells of the pyramid's coarsest level.
vk::Extent2D paddedExtent(vk::Extent2D extent) {
    constexpr std::uint32_t cell = 1u << kPyramidLevels;
    return {(extent.width + cell - 1) / cell * cell, (extent.height + cell - 1) / cell * cell};
}

// The pyramid image: levels 1 and up of the padded frame, level 1 beside the column of the
// others (depth_pyramid.glsl).
std::unique_ptr<gpu::Texture> depthPyramid(gpu::Context& gpu, vk::Extent2D padded) {
    return std::make_unique<gpu::Texture>(
        gpu, vk::Extent2D(padded.width / 2 + padded.width / 4, padded.height / 2),
        vk::Format::eR32Sfloat, vk::ImageUsageFlagBits::eStorage);
}

// reflections.rpp: the raw targets are the frame's size, so several rays of a ray pixel fit
// only at half resolution, four at most.
std::uint32_t raysPerPixel(const Settings& settings, std::uint32_t stride) {
    const auto rpp = std::uint32_t(settings.getInt("reflections.rpp"));
    if (rpp > 1 && stride == 1)
        throw InputError("reflections.rpp=" + std::to_string(rpp) +
                         " needs reflections.half_res=1 (at full resolution a ray pixel has room "
                         "for one ray)");
    return rpp;
}

vk::Extent2D rayExtent(vk::Extent2D extent, std::uint32_t stride) {
    return {(extent.width + stride - 1) / stride, (extent.height + stride - 1) / stride};
}

struct ResolveParameters {
    glm::vec4 disk;
    glm::uvec4 counts;
    glm::uvec4 layers;
};

struct TemporalParameters {
    float alpha;
    float gamma;
    std::uint32_t historyValid;
    float distanceReset;
    std::int32_t stride;
};

struct CompositeParameters {
    float maxRadius;
    float threshold;
};

// The stored blue-noise tile as an R32F image of values (rank + 0.5) / N^2.
std::unique_ptr<gpu::Texture> blueNoiseTexture(gpu::Context& gpu) {
    const shading::BlueNoiseTile tile = shading::storedBlueNoise();
    const auto size = static_cast<std::uint32_t>(tile.size);
    auto texture = std::make_unique<gpu::Texture>(
        gpu, vk::Extent2D(size, size), vk::Format::eR32Sfloat,
        vk::ImageUsageFlagBits::eStorage | vk::ImageUsageFlagBits::eTransferDst);
    std::vector<float> values(tile.ranks.size());
    for (std::size_t i = 0; i < values.size(); ++i)
        values[i] = (float(tile.ranks[i]) + 0.5f) / float(values.size());
    gpu::uploadToTexture(gpu, *texture, std::as_bytes(std::span(values)));
    return texture;
}

// shading/specular_albedo.glsl's (A, B) table as an RGBA32F image (A, B, mean cos_i in .xyz).
std::unique_ptr<gpu::Texture> splitSumTexture(gpu::Context& gpu) {
    const shading::SpecularAlbedoTable& table = shading::specularAlbedoTable();
    const auto size = std::uint32_t(shading::kSpecularAlbedoTableSize);
    auto texture = std::make_unique<gpu::Texture>(
        gpu, vk::Extent2D(size, size), vk::Format::eR32G32B32A32Sfloat,
        vk::ImageUsageFlagBits::eStorage | vk::ImageUsageFlagBits::eTransferDst);
    std::vector<glm::vec4> texels;
    texels.reserve(table.terms.size());
    for (const glm::vec3& terms : table.terms)
        texels.emplace_back(terms, 0.0f);
    gpu::uploadToTexture(gpu, *texture, std::as_bytes(std::span(texels)));
    return texture;
}

class ReflectionsPass : public Pass {
public:
    ReflectionsPass(gpu::Context& gpu, const FrameResources& resources, const Settings& settings)
        : targets_(&resources.targets)
        , present_(resources.scene->hasSpecular())
        , stride_(settings.getBool("reflections.half_res") ? 2 : 1)
        , rpp_(raysPerPixel(settings, stride_))
        , sharpLayers_(stride_ == 2 && rpp_ == 1 && settings.getBool("reflections.sharp"))
        , sharpAlpha_(shading::ggxAlpha(settings.getFloat("reflections.sharp.roughness")))
        , ssrSteps_(settings.getBool("reflections.ssr") ? settings.getInt("reflections.ssr.steps")
                                                        : 0)
        , ssrThickness_(settings.getFloat("reflections.ssr.thickness"))
        , ssrMaxSpecular_(settings.getFloat("reflections.ssr.max_specular"))
        , sampleBias_(settings.getFloat("reflections.sample_bias"))
        , depth_(settings.getInt("reflections.depth"))
        , spatialSamples_(settings.getBool("reflections.spatial")
                              ? std::uint32_t(settings.getInt("reflections.spatial.samples"))
                              : 0u)
        , radius_(settings.getFloat("reflections.spatial.radius"))
        , gapFill_(settings.getBool("reflections.gap_fill"))
        , temporal_(settings.getBool("reflections.temporal"))
        , alpha_(settings.getFloat("reflections.temporal.alpha"))
        , clipGamma_(settings.getFloat("reflections.temporal.clip_gamma"))
        , distanceReset_(settings.getFloat("reflections.temporal.distance_reset"))
        , bilateralRadius_(settings.getBool("reflections.bilateral")
                               ? settings.getFloat("reflections.bilateral.radius")
                               : 0.0f)
        , bilateralThreshold_(settings.getFloat("reflections.bilateral.threshold"))
        , blueNoise_(blueNoiseTexture(gpu))
        , splitSumTable_(splitSumTexture(gpu))
        , padded_(paddedExtent(resources.extent))
        , pyramid_(depthPyramid(gpu, padded_))
        , untraced_(gpu, resources.extent) // room for four layers at half resolution
        , pyramidLevel_(gpu, passes_reflections_reflections_depth_pyramid_comp, {kNormalDepth},
                        {.pushConstantBytes = sizeof(glm::ivec4),
                         .specialization = {kPyramidLevels},
                         .ownImages = 1})
        , generate_(gpu, passes_reflections_reflections_generate_comp,
                    {"gbuffer.visibility", kNormalDepth, kColorTarget, "gbuffer.motion",
                     kAccumulated + kPreviousSuffix, kRawColor, kRawRay},
                    {.pushConstantBytes = sizeof(RayParameters),
                     .specialization = {kPyramidLevels},
                     .ownImages = 1,
                     .ownBuffers = 1,
                     .scene = resources.scene})
        , trace_(gpu, passes_reflections_reflections_trace_comp, {kRawColor, kRawRay},
                 {.pushConstantBytes = sizeof(RayParameters),
                  .ownBuffers = 1,
                  .scene = resources.scene})
        , resolve_(gpu, passes_reflections_reflections_resolve_comp,
                   {"gbuffer.visibility", kNormalDepth, kRawColor, kRawRay, "shadows.visibility",
                    "ao.visibility", kReconstructed, kHitDistance},
                   {.pushConstantBytes = sizeof(ResolveParameters),
                    .specialization = {sharpLayers_ ? 1u : 0u},
                    .ownImages = 2,
                    .scene = resources.scene})
        , temporalStage_(gpu, passes_reflections_reflections_temporal_comp,
                         {kReconstructed, kHitDistance, kNormalDepth,
                          kNormalDepth + kPreviousSuffix, "gbuffer.motion",
                          kAccumulated + kPreviousSuffix, kAccumulated, kVariance + kPreviousSuffix,
                          kVariance},
                         {.pushConstantBytes = sizeof(TemporalParameters)})
        , composite_(gpu, passes_reflections_reflections_composite_comp,
                     {kAccumulated, kVariance, kNormalDepth, kColorTarget, kResult, kHitDistance},
                     {.pushConstantBytes = sizeof(CompositeParameters)}) {}

    void record(PassContext& context) override {
        // A scene without specular lobes reflects nothing: its first frame writes zeros to the
        // pass's targets (the resolve finds no specular albedo anywhere) and adds them to the
        // colour; later frames would only do the same again, so they record nothing.
        if (!present_ && cleared_)
            return;
        cleared_ = true;
        const vk::Extent2D extent = context.resources.extent;
        const vk::Extent2D rays = rayExtent(extent, stride_);
        if (ssrSteps_ > 0) {
            auto scope = context.subScope("depth_pyramid");
            for (std::uint32_t level = 1; level <= kPyramidLevels; ++level)
                pyramidLevel_.dispatch(context, glm::ivec4(level, 0, 0, 0),
                                       {padded_.width >> level, padded_.height >> level},
                                       {pyramid_.get()});
        }
        {
            // Screen space first; the rays it leaves are listed for the trace.
            auto scope = context.subScope("generate");
            const bool history = context.historyValid(kAccumulated);
            untraced_.reset(context.cmd);
            const std::uint32_t layers = sharpLayers_ ? 4u : rpp_;
            generate_.dispatch(
                context,
                RayParameters{glm::vec4(sampleBias_, ssrThickness_, ssrMaxSpecular_, sharpAlpha_),
                              glm::ivec4(stride_, rays.width, rays.height, ssrSteps_),
                              glm::uvec4(rpp_, history ? 1u : 0u, layers, 0u)},
                {rays.width, rays.height * layers}, {pyramid_.get()}, {untraced_.buffer()});
            untraced_.finish(context.cmd);
        }
        {
            auto scope = context.subScope("trace");
            trace_.dispatchOverList(
                context,
                RayParameters{glm::vec4(sampleBias_, 0.0f, 0.0f, 0.0f),
                              glm::ivec4(stride_, rays.width, rays.height, depth_),
                              glm::uvec4(rpp_, 0u, 0u, 0u)},
                untraced_);
        }
        {
            auto scope = context.subScope("spatial");
            resolve_.dispatch(context,
                              ResolveParameters{glm::vec4(radius_, sharpAlpha_, 0.0f, 0.0f),
                                                glm::uvec4(spatialSamples_, std::uint32_t(stride_),
                                                           gapFill_ ? 1u : 0u, 0u),
                                                glm::uvec4(rpp_, 0u, 0u, 0u)},
                              extent, {blueNoise_.get(), splitSumTable_.get()});
        }
        {
            // Off: history is never valid, so the stage passes the reconstruction through.
            auto scope = context.subScope("temporal");
            const bool valid = temporal_ && context.historyValid(kAccumulated);
            temporalStage_.dispatch(context,
                                    TemporalParameters{alpha_, clipGamma_, valid ? 1u : 0u,
                                                       distanceReset_, std::int32_t(stride_)},
                                    extent);
        }
        {
            auto scope = context.subScope("bilateral");
            composite_.dispatch(context, CompositeParameters{bilateralRadius_, bilateralThreshold_},
                                extent);
        }
    }

    void addOutputChannels(gpu::Context& gpu, image::Image& image) override {
        appendComponentChannels(gpu, image, targets_->get(kResult), "reflections");
    }

private:
    const FrameTargets* targets_;
    bool present_;         // the scene has specular lobes
    bool cleared_ = false; // the targets have been written once
    std::uint32_t stride_;
    std::uint32_t rpp_;
    // Sharp reflectors' other quad pixels trace their own rays in the free layers 1 to 3.
    bool sharpLayers_;
    float sharpAlpha_;
    int ssrSteps_; // 0: no screen-space march
    float ssrThickness_;
    float ssrMaxSpecular_;
    float sampleBias_;
    int depth_;
    std::uint32_t spatialSamples_;
    float radius_;
    bool gapFill_;
    bool temporal_;
    float alpha_;
    float clipGamma_;
    float distanceReset_;
    float bilateralRadius_, bilateralThreshold_;
    std::unique_ptr<gpu::Texture> blueNoise_;
    std::unique_ptr<gpu::Texture> splitSumTable_;
    vk::Extent2D padded_;
    std::unique_ptr<gpu::Texture> pyramid_;
    PixelList untraced_; // the ray pixels screen space leaves to the trace
    ComputeStage pyramidLevel_, generate_, trace_, resolve_, temporalStage_, composite_;
};

TargetDeclaration target(const std::string& name, bool history, std::string description) {
    return {name,
            kFormat,
            TargetScale::Full,
            history,
            vk::ImageUsageFlagBits::eStorage,
            std::move(description)};
}

} // namespace

PassRegistration registration() {
    return {"reflections",
            "reflections: half-resolution rays, screen space first and traced where it fails, "
            "spatial reconstruction, temporal accumulation, bilateral cleanup",
            frames::kHybrid,
            true,
            {.creates =
                 {// Full size so that reflections.half_res=0 can use them whole; at half resolution
                  // the rays fill the top-left quarter.
                  target(kRawColor, false,
                         "reflection rays: radiance found, depth of the traced pixel"),
                  target(kRawRay, false, "reflection rays: direction x hit distance, 1 / pdf"),
                  target(kReconstructed, false,
                         "spatially reconstructed reflections, relative variance (.w)"),
                  target(kHitDistance, false,
                         "mean reflected hit distance (.x), lobe footprint in pixels (.y), the own "
                         "ray's distance where the pixel traced its quad's (.z)"),
                  target(kAccumulated, true, "temporally accumulated reflections, frames (.w)"),
                  target(kVariance, true,
                         "relative variance smoothed over time (.x), of the accumulated mean (.y); "
                         "the distance of the pixel's own last ray (.w)"),
                  target(kResult, false, "the reflection component added to the colour")},
             .reads = {required("gbuffer.visibility"), required(kNormalDepth),
                       required(kNormalDepth + kPreviousSuffix), required("gbuffer.motion"),
                       optional("shadows.visibility", Fallback::White),
                       optional("ao.visibility", Fallback::White), required(kColorTarget)},
             .modifies = {kColorTarget}},
            &constructPass<ReflectionsPass>,
            {{"reflections.half_res", SettingType::Bool, 1.0, 0.0, 1.0,
              "one ray per 2x2 quad, each pixel in turn (off: one ray per pixel)"},
             {"reflections.rpp", SettingType::Int, 1.0, 1.0, 4.0,
              "reflection rays per ray pixel and frame (more than 1 only at half resolution)"},
             {"reflections.sharp", SettingType::Bool, 0.0, 0.0, 1.0,
              "at half resolution with one ray per ray pixel, pixels whose lobes are all sharp "
              "trace their own ray every frame (no neighbour's direction is close enough to "
              "reuse): mirrors keep their detail, at the cost of their rays"},
             {"reflections.sharp.roughness", SettingType::Float, 0.1, 0.0, 1.0,
              "largest perceptual roughness of a sharp lobe (before textures)"},
             {"reflections.ssr", SettingType::Bool, 1.0, 0.0, 1.0,
              "screen-space reflection first (depth-pyramid march); rays it cannot resolve are "
              "traced"},
             {"reflections.ssr.steps", SettingType::Int, 48.0, 4.0, 512.0,
              "most steps of a screen-space march"},
             {"reflections.ssr.thickness", SettingType::Float, 0.03, 0.001, 1.0,
              "depth a surface is taken to have behind its front, a share of its depth"},
             {"reflections.ssr.max_specular", SettingType::Float, 0.25, 0.0, 1.0,
              "largest share of a screen-space hit's light its own reflections may carry (they "
              "are seen from the camera, not from the reflector)"},
             {"reflections.sample_bias", SettingType::Float, 0.0, 0.0, 0.9,
              "share of the GGX lobe's tail left unsampled: less noise, some lost glossy spread"},
             {"reflections.depth", SettingType::Int, 4.0, 1.0, 8.0,
              "path vertices a reflection ray follows (1: the light at its hit only; 4 keeps "
              "mirrors seen in mirrors lit)"},
             {"reflections.spatial", SettingType::Bool, 1.0, 0.0, 1.0,
              "spatial reconstruction from neighbouring hits (off: each pixel its quad's own hit)"},
             {"reflections.spatial.samples", SettingType::Int, 16.0, 1.0, 16.0,
              "hits reused per pixel, from its disjoint set"},
             {"reflections.spatial.radius", SettingType::Float, 8.0, 1.0, 64.0,
              "radius of the reuse disk, full-resolution pixels"},
             {"reflections.gap_fill", SettingType::Bool, 1.0, 0.0, 1.0,
              "the environment in the mirror direction where no hit is usable (off: black)"},
             {"reflections.temporal", SettingType::Bool, 1.0, 0.0, 1.0,
              "temporal accumulation reprojected by surface and by reflected hit"},
             {"reflections.temporal.alpha", SettingType::Float, 0.1, 0.01, 1.0,
              "weight of the new frame in the history"},
             {"reflections.temporal.clip_gamma", SettingType::Float, 4.0, 0.25, 8.0,
              "half-width of the history's clip box, in standard deviations of the neighbourhood "
              "(narrower boxes clip the reconstruction's rare bright hits and darken it)"},
             {"reflections.temporal.distance_reset", SettingType::Float, 0.25, 0.0, 1.0,
              "relative change of a sharp lobe's hit distance at which its history restarts: "
              "another object moved into the reflection or out of it (0: never)"},
             {"reflections.bilateral", SettingType::Bool, 1.0, 0.0, 1.0,
              "bilateral cleanup where the variance is high"},
             {"reflections.bilateral.radius", SettingType::Float, 4.0, 1.0, 16.0,
              "largest cleanup radius, pixels"},
             {"reflections.bilateral.threshold", SettingType::Float, 0.05, 0.0, 100.0,
              "relative variance of the accumulated mean above which the cleanup runs"}}};
}

} // namespace glint::reflections
