#include "passes/ao/ao_pass.hpp"
#include "passes/gbuffer/gbuffer_pass.hpp"
#include "passes/lighting/lighting_pass.hpp"
#include "passes/pathtrace/pathtrace_pass.hpp"
#include "passes/shadows/shadows_pass.hpp"
#include "passes/sky/sky_pass.hpp"
#include "passes/taa/taa_pass.hpp"
#include "passes/test_triangle/test_triangle_pass.hpp"
#include "passes/tonemap/tonemap_pass.hpp"
#include "pipeline/pass.hpp"

namespace glint {

namespace {

using frames::kHybrid;
using frames::kPathTrace;
using frames::kTest;

// The keys of a denoiser (passes/denoise/) owned by pass `name`.
std::vector<SettingDefinition> denoiseSettings(const std::string& name) {
    return {{name + ".denoise", SettingType::Bool, 1.0, 0.0, 1.0,
             "temporal + spatial denoising of the " + name + " signal"},
            {name + ".denoise.temporal_alpha", SettingType::Float, 0.1, 0.01, 1.0,
             "weight of the new frame in the temporal average (1: no history)"},
            {name + ".denoise.spatial_passes", SettingType::Int, 2.0, 0.0, 4.0,
             "edge-aware a-trous filter iterations (0: temporal only)"}};
}

std::vector<SettingDefinition> concatenate(std::vector<SettingDefinition> a,
                                           const std::vector<SettingDefinition>& b) {
    a.insert(a.end(), b.begin(), b.end());
    return a;
}

const char* const kRppDescription =
    "rays per pixel: 1..16, or 0.5, 0.25, 0.125, 0.0625 (one ray per 2, 4, 8, 16 pixels on a "
    "rotating ordered-dither pattern)";

} // namespace

const std::vector<PassRegistration>& passRegistry() {
    static const std::vector<PassRegistration> registry = {
        {"sky", "gradient sky background (compute), test frame", kTest, true, &createSkyPass, {}},
        {"test_triangle",
         "one flat triangle over the image (raster), test frame",
         kTest,
         true,
         &createTestTrianglePass,
         {}},
        {"gbuffer",
         "raster G-buffer: visibility, normals, depth, motion vectors",
         kHybrid,
         false,
         &createGBufferPass,
         {}},
        {"shadows", "soft shadows from the sun and area lights, ray traced or shadow-mapped",
         kHybrid, true, &createShadowsPass,
         concatenate({{"shadows.rpp", SettingType::Float, 1.0, 0.0625, 16.0, kRppDescription},
                      choiceSetting("shadows.mode", {"raytrace", "raster"}, 0,
                                    "sun shadows by rays or by a shadow map (area lights "
                                    "always by rays)"),
                      {"shadows.map_size", SettingType::Int, 2048.0, 256.0, 8192.0,
                       "shadow map resolution (raster mode)"},
                      {"shadows.map_distance", SettingType::Float, 30.0, 0.1, 1e6,
                       "view distance the shadow map covers (raster mode); beyond it the sun "
                       "is unshadowed"}},
                     denoiseSettings("shadows"))},
        {"ao", "ambient occlusion, ray traced or screen space", kHybrid, true, &createAoPass,
         concatenate({{"ao.rpp", SettingType::Float, 1.0, 0.0625, 16.0, kRppDescription},
                      {"ao.radius", SettingType::Float, 1.0, 0.01, 1000.0,
                       "occlusion distance, scene units"},
                      choiceSetting("ao.mode", {"raytrace", "ssao"}, 0,
                                    "rays against the BVH or samples of the depth buffer")},
                     denoiseSettings("ao"))},
        {"lighting",
         "direct lighting of the layered materials: sun, area lights, sky, emission",
         kHybrid,
         false,
         &createLightingPass,
         {{"lighting.area_samples", SettingType::Int, 1.0, 0.0, 64.0,
           "area-light samples per pixel for the unshadowed estimate"},
          {"lighting.sky_samples", SettingType::Int, 1.0, 0.0, 64.0,
           "BSDF samples of the sky per pixel (its visibility is the AO)"},
          choiceSetting("lighting.view",
                        {"final", "sun_visibility", "area_visibility", "ao", "normal", "motion"}, 0,
                        "what the lighting pass writes: the lit image or one of its inputs")}},
        {"taa",
         "temporal anti-aliasing: jitter, reprojection, YCoCg variance clipping",
         kHybrid,
         true,
         &createTaaPass,
         {{"taa.alpha", SettingType::Float, 0.1, 0.01, 1.0,
           "weight of the new frame in the history"},
          {"taa.clip_gamma", SettingType::Float, 1.0, 0.25, 4.0,
           "half-width of the colour clip box, in standard deviations"}}},
        {"pathtrace",
         "progressive GPU path tracer (compute)",
         kPathTrace,
         false,
         &createPathTracePass,
         {{"pathtrace.spp_per_frame", SettingType::Int, 1.0, 1.0, 256.0,
           "samples per pixel added each frame"},
          {"pathtrace.max_depth", SettingType::Int, 64.0, 1.0, 256.0,
           "most path vertices (Russian roulette ends most paths sooner)"}}},
        {"tonemap",
         "exposure and filmic curve to the sRGB display image (--preview)",
         kTest | kHybrid | kPathTrace,
         false,
         &createTonemapPass,
         {{"tonemap.exposure", SettingType::Float, 0.0, -20.0, 20.0, "exposure, stops"}}},
    };
    return registry;
}

Settings defaultSettings() {
    std::vector<SettingDefinition> definitions = {
        {"camera.fov", SettingType::Float, 60.0, 1.0, 179.0,
         "vertical field of view, degrees, without a scene (scenes bring their camera)"},
        {"camera.animate", SettingType::Bool, 0.0, 0.0, 1.0,
         "follow the scene's camera path, frame i at i/30 s (off: the static camera the "
         "references use)"},
        {"seed", SettingType::Int, 1.0, 0.0, 4294967295.0, "seed of every random sequence"},
    };
    for (const PassRegistration& pass : passRegistry()) {
        if (pass.optional)
            definitions.push_back({pass.name, SettingType::Bool, 1.0, 0.0, 1.0,
                                   "enable the pass: " + pass.description});
        definitions.insert(definitions.end(), pass.settings.begin(), pass.settings.end());
    }
    return Settings(std::move(definitions));
}

} // namespace glint
