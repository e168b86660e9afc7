#include "scene/loader.hpp"
#include "scene/scene_file.hpp"
#include "scene_checks.hpp"

#include <fstream>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <unistd.h>

namespace glint::scene {
namespace {

using nlohmann::json;
using testing::expectInputError;
namespace fs = std::filesystem;

// A small valid scene; each test breaks one thing in a copy of it.
json validScene() {
    return json::parse(R"({
      "textures": [{"name": "logo", "file": "/usr/share/assimp/models/glTF2/BoxTextured-glTF/CesiumLogoFlat.png", "srgb": true}],
      "materials": [
        {"name": "white", "layers": [{"kind": "diffuse", "albedo": [0.8, 0.8, 0.8]}]},
        {"name": "gold", "layers": [{"kind": "conductor", "f0": [1, 0.8, 0.3], "roughness": 0.2}]},
        {"name": "plastic", "layers": [{"kind": "coat", "roughness": 0.1}, {"kind": "diffuse"}],
         "textures": {"base_color": "logo"}}
      ],
      "meshes": [
        {"name": "floor", "material": "white", "plane": {"size": [4, 4]}},
        {"name": "ball", "material": "gold", "sphere": {"radius": 0.5}},
        {"name": "tri", "material": "white",
         "inline": {"positions": [[0, 0, 0], [1, 0, 0], [0, 1, 0]], "triangles": [[0, 1, 2]]}}
      ],
      "instances": [{"mesh": "floor"}, {"mesh": "ball", "translate": [0, 0.5, 0]}, {"mesh": "tri"}],
      "camera": {"position": [0, 1, 4], "target": [0, 0.5, 0]}
    })");
}

class SceneFileTest : public ::testing::Test {
protected:
    void SetUp() override {
        directory_ =
            fs::temp_directory_path() / ("glint-scene-file-test-" + std::to_string(::getpid()));
        fs::create_directories(directory_);
    }
    void TearDown() override { fs::remove_all(directory_); }

    fs::path write(const std::string& text, const std::string& name = "broken.json") const {
        const fs::path path = directory_ / name;
        std::ofstream(path) << text;
        return path;
    }

    // Breaks the valid scene with `change`, loads it, and expects an InputError naming the file,
    // `jsonPath` and `problem`.
    void expectError(const std::function<void(json&)>& change, const std::string& jsonPath,
                     const std::string& problem) const {
        json scene = validScene();
        change(scene);
        const fs::path path = write(scene.dump());
        expectInputError([&path] { loadScene(path.string()); },
                         {path.string() + ": " + jsonPath + ": ", problem});
    }

    fs::path directory_;
};

TEST_F(SceneFileTest, ValidSceneLoads) {
    const Scene scene = loadSceneFile(write(validScene().dump(), "valid.json"));
    testing::expectValidScene(scene);
    EXPECT_EQ(scene.name, "valid");
    EXPECT_EQ(scene.meshes.size(), 3u);
    ASSERT_EQ(scene.textures.size(), 1u);
    EXPECT_TRUE(scene.textures[0].srgb);
    EXPECT_EQ(scene.materials[2].textures.baseColor, 0);
    EXPECT_EQ(scene.meshes[2].normals[0], glm::vec3(0, 0, 1)); // generated from the winding
    EXPECT_FALSE(scene.sun.has_value());
    EXPECT_EQ(scene.environment.kind, EnvironmentKind::GradientSky);
}

TEST_F(SceneFileTest, UnknownKeysAreNamedWithTheAllowedOnes) {
    expectError([](json& s) { s["fog"] = json::array(); }, "top level", "unknown key 'fog'");
    expectError([](json& s) { s["materials"][1]["layers"][0]["rougness"] = 0.3; },
                "materials[1].layers[0]", "unknown key 'rougness' (allowed: kind, roughness");
    // Keys of one layer kind are unknown in another.
    expectError([](json& s) { s["materials"][0]["layers"][0]["ior"] = 1.4; },
                "materials[0].layers[0]", "unknown key 'ior'");
}

TEST_F(SceneFileTest, WrongTypesAreNamed) {
    expectError([](json& s) { s["materials"][1]["layers"][0]["roughness"] = "0.2"; },
                "materials[1].layers[0].roughness", "expected a number, got a string");
    expectError([](json& s) { s["meshes"][1]["sphere"]["segments"] = 12.5; },
                "meshes[1].sphere.segments", "expected an integer, got a number");
    expectError(
        [](json& s) {
            s["camera"]["position"] = json::array({0, 1});
        },
        "camera.position", "expected an array of 3 numbers");
    expectError([](json& s) { s["instances"] = json::object(); }, "instances",
                "expected an array, got an object");
}

TEST_F(SceneFileTest, OutOfRangeValuesAreNamed) {
    expectError([](json& s) { s["materials"][2]["layers"][0]["roughness"] = 1.5; },
                "materials[2].layers[0].roughness", "1.5 is out of range [0, 1]");
    expectError([](json& s) { s["materials"][0]["layers"][0]["albedo"][1] = -0.1; },
                "materials[0].layers[0].albedo[1]", "-0.1 is out of range [0, 1]");
    expectError([](json& s) { s["meshes"][1]["sphere"]["radius"] = 0; }, "meshes[1].sphere.radius",
                "0 is out of range (must be greater than 0)");
    expectError([](json& s) { s["meshes"][1]["sphere"]["segments"] = 100000; },
                "meshes[1].sphere.segments", "100000 is out of range [3, 1024]");
    expectError([](json& s) { s["camera"]["fov_degrees"] = 180; }, "camera.fov_degrees",
                "180 is out of range [1, 179]");
}

TEST_F(SceneFileTest, MissingReferencedFilesAreNamed) {
    expectError([](json& s) { s["textures"][0]["file"] = "missing.png"; }, "textures[0].file",
                "referenced file '" + (directory_ / "missing.png").string() + "' does not exist");
    expectError(
        [](json& s) {
            s["instances"][0] = {{"gltf", "models/missing.glb"}};
        },
        "instances[0].gltf", "models/missing.glb' does not exist");
    expectInputError([this] { loadScene((directory_ / "absent.json").string()); },
                     {"absent.json: does not exist"});
}

TEST_F(SceneFileTest, UnknownAndDuplicateNamesAreNamed) {
    expectError([](json& s) { s["meshes"][0]["material"] = "chrome"; }, "meshes[0].material",
                "no entry of materials is named 'chrome' (defined: gold, plastic, white)");
    expectError([](json& s) { s["instances"][1]["mesh"] = "cube"; }, "instances[1].mesh",
                "no entry of meshes is named 'cube'");
    expectError([](json& s) { s["materials"][2]["name"] = "white"; }, "materials[2].name",
                "the name 'white' is already used by materials[0]");
}

TEST_F(SceneFileTest, AFileOfGltfIncludesNeedsNoMaterialsOfItsOwn) {
    const std::string box =
        (testing::assimpModels / "glTF2/BoxTextured-glTF/BoxTextured.gltf").string();
    const json scene = {{"instances", {{{"gltf", box}}}}};
    const Scene loaded = loadSceneFile(write(scene.dump(), "includes.json"));
    testing::expectValidScene(loaded);
    EXPECT_FALSE(loaded.materials.empty()) << "the glTF's materials come with it";
    // A mesh still names one.
    expectError([](json& s) { s.erase("materials"); }, "meshes[0].material",
                "no entry of materials is named 'white' (there are none)");
}

TEST_F(SceneFileTest, StructuralProblemsAreNamed) {
    expectError([](json& s) { s["materials"][0].erase("layers"); }, "materials[0]",
                "missing required key 'layers'");
    expectError(
        [](json& s) {
            s["materials"][2]["layers"] = {{{"kind", "coat"}}};
        },
        "materials[2].layers[0]", "the last layer must be a base");
    expectError(
        [](json& s) {
            s["materials"][2]["layers"] = {{{"kind", "diffuse"}}, {{"kind", "coat"}}};
        },
        "materials[2].layers[0]", "only the last layer may be a base");
    expectError([](json& s) { s["materials"][0]["layers"][0]["kind"] = "velvet"; },
                "materials[0].layers[0].kind", "unknown layer kind 'velvet'");
    expectError([](json& s) { s["meshes"][2]["inline"]["triangles"][0][2] = 7; },
                "meshes[2].inline", "triangle 0 uses vertex 7, but there are 3 vertices");
    expectError(
        [](json& s) {
            s["meshes"][1]["box"] = {{"size", {1, 1, 1}}};
        },
        "meshes[1].sphere", "a mesh has exactly one of box, sphere");
    expectError([](json& s) { s["meshes"][2]["material"] = "plastic"; }, "meshes[2]",
                "material 'plastic' is textured, but the mesh has no uvs");
    expectError([](json& s) { s["camera"]["target"] = s["camera"]["position"]; }, "camera.target",
                "the target equals the position");
    expectError(
        [](json& s) {
            s["camera"]["path"] = {{{"time", 1}, {"position", {0, 1, 4}}, {"target", {0, 0, 0}}},
                                   {{"time", 1}, {"position", {1, 1, 4}}, {"target", {0, 0, 0}}}};
        },
        "camera.path[1].time", "key times must increase strictly");
    expectError(
        [](json& s) {
            s["materials"][1]["layers"][0]["eta"] = {1, 1, 1};
        },
        "materials[1].layers[0]", "give either 'f0' or 'eta' and 'k'");
}

TEST_F(SceneFileTest, SyntaxErrorsAndDeepNestingAreRejected) {
    const fs::path path = write("{\"materials\": [}");
    expectInputError([&path] { loadSceneFile(path); }, {path.string(), "invalid JSON", "line 1"});
    const fs::path deep = write(std::string(100, '[') + std::string(100, ']'), "deep.json");
    expectInputError([&deep] { loadSceneFile(deep); }, {"nested deeper than 64 levels"});
}

TEST_F(SceneFileTest, ProblemsInsideAnIncludedGltfNameBothFiles) {
    const std::string broken =
        (testing::assimpModels / "glTF2/IndexOutOfRange/IndexOutOfRange.gltf").string();
    expectError(
        [&broken](json& s) {
            s["instances"][0] = {{"gltf", broken}};
        },
        "instances[0].gltf", broken + ": meshes[0].primitives[0].indices");
}

TEST_F(SceneFileTest, ShowcaseUsesEveryFeature) {
    const Scene scene = loadSceneFile(testing::sceneDirectory / "showcase.json");
    testing::expectValidScene(scene);
    EXPECT_EQ(scene.camera.path.size(), 3u);
    EXPECT_EQ(scene.textures.size(), 4u); // three files and the included glTF's texture
    bool kinds[4] = {};
    for (const Material& material : scene.materials)
        for (const MaterialLayer& layer : material.layers)
            kinds[static_cast<int>(layer.kind)] = true;
    EXPECT_TRUE(kinds[0] && kinds[1] && kinds[2] && kinds[3]);
    const Mesh& lamp = scene.meshes[6];
    EXPECT_EQ(lamp.normals[0], glm::vec3(0, -1, 0));
    EXPECT_NEAR(scene.instances[6].transform[3].y, 2.5f, 0.0f); // the matrix form
}

TEST(SceneFiles, ShippedScenesLoad) {
    for (const char* name : {"engine.json", "milktruck.json", "showcase.json"}) {
        const Scene scene = loadScene((testing::sceneDirectory / name).string());
        testing::expectValidScene(scene);
        EXPECT_TRUE(scene.sun.has_value()) << name;
    }
    const Scene lamps = loadScene((testing::sceneDirectory / "lamps.json").string());
    testing::expectValidScene(lamps);
    EXPECT_FALSE(lamps.sun.has_value()) << "lamps.json is lit by its punctual lights alone";
    EXPECT_EQ(lamps.lights.size(), 3u);
}

} // namespace
} // namespace glint::scene
