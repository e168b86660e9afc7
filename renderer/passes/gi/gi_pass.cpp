#include "passes/gi/gi_pass.hpp"

#include "passes/common/component_channels.hpp"
#include "passes/gi/gi_apply.comp.h"
#include "passes/gi/gi_distance.comp.h"
#include "passes/gi/gi_follow.comp.h"
#include "passes/gi/gi_irradiance.comp.h"
#include "passes/gi/gi_trace.comp.h"
#include "passes/gi/probe_grid.glsl"
#include "pipeline/compute_stage.hpp"
#include "pipeline/gpu_scene.hpp"
#include "shading/sampling.glsl"

#include <algorithm>
#include <cmath>

namespace glint::gi {

namespace {

constexpr auto kFormat = vk::Format::eR32G32B32A32Sfloat;
const std::string kResult = "gi.result";
// Octahedral texels per side of a probe's distance tile; a multiple of the 8x8 workgroups of
// gi_distance.comp, which load one probe's rays for a whole workgroup.
constexpr int kDistanceTile = 16;
static_assert(kDistanceTile % 8 == 0);
// Exponent of the cosine that spreads a ray's distance over the tile's texels.
constexpr float kDistanceSharpness = 50.0f;
// The visibility keeps distances up to this many cell diagonals.
constexpr float kDistanceRange = 1.5f;
constexpr std::uint32_t kMaxProbes = 16384;

// Push constants of every stage (gi_cache.glsl's Parameters).
struct CacheParameters {
    glm::vec4 grid;
    glm::ivec4 counts;
    glm::vec4 rotation[3];
    glm::vec4 tuning;
    glm::uvec4 sizes;
    glm::uvec4 tracing;
};

// Cubic cells over the scene's detail bounds and the camera (inside the scene's bounds) grown
// by 5%, `perAxis` probes along the longest side, at least two along every other (probe centres
// in the cells), at most kMaxProbes. The camera's side matters: the ground between the camera
// and the detail fills the lower part of the view, and a point outside the grid would take the
// irradiance of the border probes, beside the detail and lit by it (on `glass`, 4x the
// reference's GI on the near floor).
shading::ProbeGrid probeGrid(const GpuScene& scene, glm::vec3 camera, int perAxis) {
    const glm::vec3 eye = glm::clamp(camera, scene.boundsMin(), scene.boundsMax());
    glm::vec3 low = glm::min(scene.detailMin(), eye);
    glm::vec3 high = glm::max(scene.detailMax(), eye);
    const glm::vec3 margin = 0.05f * (high - low);
    low -= margin;
    high += margin;
    const glm::vec3 extent = high - low;
    float spacing = std::max({extent.x, extent.y, extent.z, 1e-3f}) / float(perAxis);
    glm::ivec3 counts;
    for (;;) {
        for (int axis = 0; axis < 3; ++axis)
            counts[axis] = std::max(2, int(std::ceil(extent[axis] / spacing)));
        if (std::uint32_t(counts.x * counts.y * counts.z) <= kMaxProbes)
            break;
        spacing *= 1.1f;
    }
    const glm::vec3 centre = 0.5f * (low + high);
    return {centre - 0.5f * spacing * glm::vec3(counts - 1), spacing, counts};
}

class GiPass : public Pass {
public:
    GiPass(gpu::Context& gpu, const FrameResources& resources, const Settings& settings)
        : targets_(&resources.targets)
        // Sized once, for the camera the pass starts with: a camera cut keeps the grid.
        , grid_(
              probeGrid(*resources.scene, resources.camera.position, settings.getInt("gi.probes")))
        , probeCount_(std::uint32_t(grid_.counts.x * grid_.counts.y * grid_.counts.z))
        , raysPerProbe_(std::uint32_t(settings.getInt("gi.rays_per_probe")))
        , hysteresis_(settings.getFloat("gi.hysteresis"))
        , changeThreshold_(settings.getFloat("gi.change_threshold"))
        , bias_(settings.getFloat("gi.bias"))
        , depth_(std::uint32_t(settings.getInt("gi.depth")))
        // Lambertian hits have no lobe to follow (gi_trace.comp writes none).
        , follows_(depth_ > 0 && !resources.scene->allLambertian())
        , resetUpdates_(std::uint32_t(settings.getInt("gi.reset_updates")))
        , irradiance_(image(gpu, {probeCount_, shading::kShCoefficients}))
        , distance_(image(gpu, atlasExtent()))
        , rays_(image(gpu, {raysPerProbe_, probeCount_}))
        , follow_(image(gpu, {3 * raysPerProbe_, probeCount_}))
        , trace_(gpu, passes_gi_gi_trace_comp, {},
                 {.pushConstantBytes = sizeof(CacheParameters),
                  .ownImages = 4,
                  .scene = resources.scene})
        , followStage_(gpu, passes_gi_gi_follow_comp, {},
                       {.pushConstantBytes = sizeof(CacheParameters),
                        .ownImages = 4,
                        .scene = resources.scene})
        , projectIrradiance_(gpu, passes_gi_gi_irradiance_comp, {},
                             {.pushConstantBytes = sizeof(CacheParameters), .ownImages = 3})
        , projectDistance_(gpu, passes_gi_gi_distance_comp, {},
                           {.pushConstantBytes = sizeof(CacheParameters), .ownImages = 3})
        , apply_(gpu, passes_gi_gi_apply_comp, {"gbuffer.visibility", kColorTarget, kResult},
                 {.pushConstantBytes = sizeof(CacheParameters),
                  .specialization = {std::uint32_t(settings.getInt("gi.albedo_samples"))},
                  .ownImages = 2,
                  .scene = resources.scene}) {}

    void record(PassContext& context) override {
        // The cache is in world space: a camera cut keeps it. It starts anew with the pass,
        // which the frame creates again on a resize or a new scene.
        if (updates_ == 0 && resetUpdates_ > 1) {
            // After a reset the cache starts with this many bounces (each update adds one),
            // timed apart from the frames that follow.
            auto scope = context.subScope("warmup");
            for (std::uint32_t i = 1; i < resetUpdates_; ++i) {
                trace(context);
                fold(context);
            }
        }
        {
            auto scope = context.subScope("trace");
            trace(context);
        }
        {
            auto scope = context.subScope("update");
            fold(context);
        }
        auto scope = context.subScope("apply");
        apply_.dispatch(context, parameters(), context.resources.extent,
                        {irradiance_.get(), distance_.get()});
    }

    void addOutputChannels(gpu::Context& gpu, image::Image& image) override {
        appendComponentChannels(gpu, image, targets_->get(kResult), "gi");
    }

private:
    static std::unique_ptr<gpu::Texture> image(gpu::Context& gpu, vk::Extent2D extent) {
        return std::make_unique<gpu::Texture>(gpu, extent, kFormat,
                                              vk::ImageUsageFlagBits::eStorage);
    }

    vk::Extent2D atlasExtent() const {
        const std::uint32_t perRow = shading::kAtlasProbesPerRow;
        const std::uint32_t rows = (probeCount_ + perRow - 1) / perRow;
        return {perRow * kDistanceTile, rows * kDistanceTile};
    }

    CacheParameters parameters() const {
        // Each update's rays are the spherical Fibonacci set under a new random rotation.
        shading::Rng rng = shading::makeRng(updates_, 0x9e3779b9u, 0x1b873593u);
        const float u0 = shading::nextFloat(rng), u1 = shading::nextFloat(rng);
        const glm::mat3 rotation = shading::randomRotation({u0, u1, shading::nextFloat(rng)});
        // The updates of a reset each replace the cache, one bounce more each time; then a
        // running mean, until it is the exponential one of the hysteresis.
        const float weight =
            updates_ < resetUpdates_
                ? 1.0f
                : std::max(1.0f - hysteresis_, 1.0f / float(updates_ - resetUpdates_ + 2));
        const float range = kDistanceRange * std::sqrt(3.0f) * grid_.spacing;
        return {glm::vec4(grid_.origin, grid_.spacing),
                glm::ivec4(grid_.counts, int(probeCount_)),
                {glm::vec4(rotation[0], 0.0f), glm::vec4(rotation[1], 0.0f),
                 glm::vec4(rotation[2], 0.0f)},
                glm::vec4(weight, bias_, range, kDistanceSharpness),
                glm::uvec4(raysPerProbe_, std::uint32_t(kDistanceTile), updates_ > 0 ? 1u : 0u,
                           updates_),
                glm::uvec4(depth_, glm::floatBitsToUint(changeThreshold_), 0u, 0u)};
    }

    void trace(PassContext& context) {
        const CacheParameters constants = parameters();
        const vk::Extent2D rays(raysPerProbe_, probeCount_);
        trace_.dispatch(context, constants, rays,
                        {irradiance_.get(), distance_.get(), rays_.get(), follow_.get()});
        if (follows_)
            followStage_.dispatch(context, constants, rays,
                                  {irradiance_.get(), distance_.get(), rays_.get(), follow_.get()});
    }

    // Folds the traced rays into the irradiance and the distances: the update is complete.
    void fold(PassContext& context) {
        const CacheParameters constants = parameters();
        projectIrradiance_.dispatch(context, constants, {8, (probeCount_ + 7) / 8},
                                    {irradiance_.get(), distance_.get(), rays_.get()});
        projectDistance_.dispatch(context, constants, atlasExtent(),
                                  {irradiance_.get(), distance_.get(), rays_.get()});
        ++updates_;
    }

    const FrameTargets* targets_;
    shading::ProbeGrid grid_;
    std::uint32_t probeCount_;
    std::uint32_t raysPerProbe_;
    float hysteresis_, changeThreshold_;
    float bias_;
    std::uint32_t depth_;
    bool follows_;
    std::uint32_t resetUpdates_;
    std::uint32_t updates_ = 0; // since the cache started
    std::unique_ptr<gpu::Texture> irradiance_, distance_, rays_, follow_;
    ComputeStage trace_, followStage_, projectIrradiance_, projectDistance_, apply_;
};

} // namespace

PassRegistration registration() {
    return {
        "gi",
        "dynamic diffuse global illumination: a probe grid updated by rays every frame, "
        "multi-bounce, visibility-weighted",
        frames::kHybrid,
        true,
        {.creates = {{kResult, kFormat, TargetScale::Full, false, vk::ImageUsageFlagBits::eStorage,
                      "the GI component (diffuse light from other surfaces) added to the "
                      "colour"}},
         .reads = {required("gbuffer.visibility"), required(kColorTarget)},
         .modifies = {kColorTarget}},
        &constructPass<GiPass>,
        {{"gi.probes", SettingType::Int, 8.0, 2.0, 32.0,
          "probes along the longest side of the scene's detail bounds (cubic cells)"},
         {"gi.rays_per_probe", SettingType::Int, 64.0, 8.0, 512.0,
          "rays each probe traces per frame"},
         {"gi.hysteresis", SettingType::Float, 0.85, 0.0, 0.99,
          "share of the cache kept per update (the rest is the new rays; a running mean "
          "while fewer updates than 1 / (1 - hysteresis) have run)"},
         {"gi.change_threshold", SettingType::Float, 0.25, 0.05, 1.0,
          "relative change of a probe's irradiance in one update above which the update's "
          "weight rises, to 1/2 at twice the threshold (the cache follows moving objects and "
          "lights faster; 1: never)"},
         {"gi.bias", SettingType::Float, 0.25, 0.0, 1.0,
          "offset of the shaded point off its surface, mostly towards the viewer, in probe "
          "spacings (keeps a surface from hiding itself from its probes)"},
         {"gi.depth", SettingType::Int, 2.0, 0.0, 8.0,
          "path vertices a probe ray follows past a specular or transmitting hit (0: "
          "diffuse light only)"},
         {"gi.reset_updates", SettingType::Int, 8.0, 1.0, 16.0,
          "cache updates in the first frame after a reset, each replacing the last: the bounces "
          "it starts with"},
         {"gi.albedo_samples", SettingType::Int, 4.0, 1.0, 16.0,
          "samples of the pixel's diffuse lobe for its albedo, per frame"}}};
}

} // namespace glint::gi
