#include "scene/loader.hpp"

#include "core/error.hpp"
#include "scene/assembly.hpp"
#include "scene/builtin_scenes.hpp"
#include "scene/gltf_import.hpp"
#include "scene/scene_file.hpp"

#include <algorithm>
#include <filesystem>
#include <functional>
#include <iostream>

namespace glint::scene {

namespace {

struct BuiltinScene {
    const char* name;
    std::function<Scene()> make;
};

const std::vector<BuiltinScene>& builtinScenes() {
    static const std::vector<BuiltinScene> scenes = {
        {"cornell", [] { return makeCornell(); }},
        {"picapica", [] { return makePicapica(defaultSeed); }},
        {"shiny", [] { return makeShiny(defaultSeed); }},
        {"glass", [] { return makeGlass(defaultSeed); }},
    };
    return scenes;
}

std::size_t emissiveMaterialCount(const Scene& scene) {
    return static_cast<std::size_t>(
        std::count_if(scene.materials.begin(), scene.materials.end(), [](const Material& m) {
            return m.emission.r > 0.0f || m.emission.g > 0.0f || m.emission.b > 0.0f;
        }));
}

// The file's own camera, else one that frames the scene. Lighting as authored: a file with
// punctual lights or emissive materials is lit by them alone (no sun, a black environment);
// one with no light of its own gets the default sun and sky, so it is not rendered black. The
// log says which rule applied.
Scene openGltf(const std::filesystem::path& path) {
    GltfScene file = importGltfScene(path);
    Scene& scene = file.scene;
    scene.name = path.stem().string();
    scene.camera = file.camera ? *file.camera : cameraFraming(scene.worldBounds());
    const std::size_t emissive = emissiveMaterialCount(scene);
    if (!scene.lights.empty() || emissive > 0) {
        scene.sun.reset();
        scene.environment =
            Environment{.kind = EnvironmentKind::Constant, .constant = glm::vec3(0.0f)};
        std::clog << path.string() << ": lit by its own " << scene.lights.size()
                  << " punctual light(s) and " << emissive
                  << " emissive material(s) alone (no default sun and sky)\n";
    } else {
        scene.sun = defaultSun();
        std::clog << path.string()
                  << ": no punctual light and no emissive material: lit by the default sun and "
                     "sky\n";
    }
    return std::move(scene);
}

} // namespace

std::vector<std::string> builtinSceneNames() {
    std::vector<std::string> names;
    for (const BuiltinScene& scene : builtinScenes())
        names.emplace_back(scene.name);
    return names;
}

Scene loadScene(const std::string& nameOrPath) {
    for (const BuiltinScene& scene : builtinScenes())
        if (nameOrPath == scene.name)
            return scene.make();
    const std::filesystem::path path(nameOrPath);
    const std::string extension = path.extension().string();
    if (extension == ".json")
        return loadSceneFile(path);
    if (extension == ".gltf" || extension == ".glb")
        return openGltf(path);
    std::string names;
    for (const std::string& name : builtinSceneNames())
        names += (names.empty() ? "" : ", ") + name;
    throw InputError("unknown scene '" + nameOrPath + "': neither a built-in scene (" + names +
                     ") nor a .json, .gltf or .glb file");
}

} // namespace glint::scene
