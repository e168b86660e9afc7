#include "passes/accel_update/accel_update_pass.hpp"
#include "passes/ao/ao_pass.hpp"
#include "passes/gbuffer/gbuffer_pass.hpp"
#include "passes/gi/gi_pass.hpp"
#include "passes/lighting/lighting_pass.hpp"
#include "passes/pathtrace/pathtrace_pass.hpp"
#include "passes/reflections/reflections_pass.hpp"
#include "passes/shadows/shadows_pass.hpp"
#include "passes/sky/sky_pass.hpp"
#include "passes/taa/taa_pass.hpp"
#include "passes/test_triangle/test_triangle_pass.hpp"
#include "passes/tonemap/tonemap_pass.hpp"
#include "passes/transparency/transmission_passes.hpp"
#include "pipeline/pass.hpp"

#include <iomanip>
#include <sstream>

namespace glint {

// Frame order: a pass reads only what earlier passes write (checked when a frame is built).
const std::vector<PassRegistration>& passRegistry() {
    static const std::vector<PassRegistration> registry = {
        sky::registration(),           // test frame: background
        test_triangle::registration(), // test frame: one raster triangle
        accel_update::registration(),  // hybrid: moving instances posed, BVH refitted or rebuilt
        gbuffer::registration(),       // hybrid: visibility buffer, normals, depth, motion
        shadows::registration(),       // hybrid: sun and area-light visibility
        ao::registration(),            // hybrid: ambient occlusion
        lighting::registration(),      // hybrid: direct lighting into the colour
        gi::registration(),            // hybrid: diffuse global illumination added to the colour
        transparency::registration(),  // hybrid: light through glass added to the colour
        translucency::registration(),  // hybrid: light through translucent surfaces
        reflections::registration(),   // hybrid: ray-traced reflections added to the colour
        taa::registration(),           // hybrid: temporal anti-aliasing of the colour
        pathtrace::registration(),     // path tracer
        tonemap::registration(),       // every frame: the display image
    };
    return registry;
}

namespace {

std::vector<std::string> debugViewChoices(const std::vector<PassRegistration>& registry) {
    std::vector<std::string> choices = {"final", kColorTarget};
    for (const PassRegistration& pass : registry)
        for (const TargetDeclaration& target : pass.io.creates)
            choices.push_back(target.name);
    return choices;
}

} // namespace

std::string describeTargets(const std::vector<PassRegistration>& registry) {
    std::vector<std::pair<std::string, TargetDeclaration>> rows = {
        {"frame", colorTargetDeclaration()}};
    for (const PassRegistration& pass : registry)
        for (const TargetDeclaration& target : pass.io.creates)
            rows.emplace_back(pass.name, target);
    std::ostringstream out;
    out << std::left << std::setw(30) << "target" << std::setw(14) << "pass" << std::setw(22)
        << "format" << std::setw(8) << "scale"
        << "description\n";
    for (const auto& [pass, target] : rows) {
        const auto divisor = static_cast<unsigned>(target.scale);
        out << std::setw(30) << target.name << std::setw(14) << pass << std::setw(22)
            << vk::to_string(target.format) << std::setw(8)
            << (divisor == 1 ? std::string("1") : "1/" + std::to_string(divisor))
            << target.description << (target.history ? " (+ .previous)" : "") << "\n";
    }
    return out.str();
}

Settings defaultSettings(const std::vector<PassRegistration>& registry) {
    std::vector<SettingDefinition> definitions = {
        {"camera.fov", SettingType::Float, 60.0, 1.0, 179.0,
         "vertical field of view, degrees, without a scene (scenes bring their camera)"},
        {"camera.animate", SettingType::Bool, 0.0, 0.0, 1.0,
         "follow the scene's camera path, frame i at i/30 s (off: the static camera the "
         "references use)"},
        {"objects.animate", SettingType::Bool, 0.0, 0.0, 1.0,
         "move the scene's moving instances, frame i at i/30 s (pass accel.update; off: "
         "everything stands at its time-0 pose, as in the references)"},
        {"seed", SettingType::Int, 1.0, 0.0, 4294967295.0, "seed of every random sequence"},
        choiceSetting("debug.view", debugViewChoices(registry), 0,
                      "what --out writes: the final image, or any render target by name "
                      "(glint render --list-targets)"),
    };
    for (const PassRegistration& pass : registry) {
        if (pass.optional)
            definitions.push_back({pass.name, SettingType::Bool, 1.0, 0.0, 1.0,
                                   "enable the pass: " + pass.description});
        definitions.insert(definitions.end(), pass.settings.begin(), pass.settings.end());
    }
    return Settings(std::move(definitions));
}

} // namespace glint
