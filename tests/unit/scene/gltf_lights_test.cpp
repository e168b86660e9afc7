// Punctual lights: KHR_lights_punctual in glTF files, "lights" in scene files, the writer's
// round trip, and which lighting a directly opened file gets.
#include "gltf_documents.hpp"
#include "scene/loader.hpp"
#include "scene/scene_file.hpp"
#include "scene/scene_writer.hpp"
#include "scene_checks.hpp"

#include <cmath>
#include <fstream>
#include <gtest/gtest.h>
#include <numbers>
#include <unistd.h>

namespace glint::scene {
namespace {

using nlohmann::json;

// The strip, with `lights` defined and node `i` of `lightNodes` carrying light i.
json withLights(const json& lights, const json& lightNodes) {
    json document = testing::stripDocument();
    document["extensionsUsed"] = {"KHR_lights_punctual"};
    document["extensions"] = {{"KHR_lights_punctual", {{"lights", lights}}}};
    for (std::size_t i = 0; i < lightNodes.size(); ++i) {
        json node = lightNodes[i];
        node["extensions"] = {{"KHR_lights_punctual", {{"light", i}}}};
        document["nodes"].push_back(node);
        document["scenes"][0]["nodes"].push_back(document["nodes"].size() - 1);
    }
    return document;
}

const json kPoint = {
    {"type", "point"}, {"color", {1.0, 0.5, 0.25}}, {"intensity", 8}, {"range", 5}};

// Quaternion (x, y, z, w) of -90 degrees about +x: the node's -Z turns into -Y (down).
const json kPointDown = {-std::sqrt(0.5), 0, 0, std::sqrt(0.5)};

std::filesystem::path temporaryFile(const std::string& name) {
    return std::filesystem::temp_directory_path() /
           ("glint-lights-" + std::to_string(::getpid()) + "-" + name);
}

TEST(GltfLights, EachTypeBecomesAPunctualLightPlacedByItsNode) {
    const json spot = {{"type", "spot"},
                       {"intensity", 2},
                       {"spot", {{"innerConeAngle", 0.2}, {"outerConeAngle", 0.5}}}};
    const json sun = {{"type", "directional"}, {"intensity", 3}};
    const Scene scene = testing::importDocument(
        withLights(json::array({kPoint, spot, sun}),
                   json::array({{{"translation", {1, 2, 3}}},
                                {{"translation", {0, 4, 0}}, {"rotation", kPointDown}},
                                json::object()})));
    ASSERT_EQ(scene.lights.size(), 3u);
    const PunctualLight& point = scene.lights[0];
    EXPECT_EQ(point.kind, LightKind::Point);
    EXPECT_EQ(point.position, glm::vec3(1, 2, 3));
    EXPECT_EQ(point.intensity, glm::vec3(8, 4, 2)) << "colour times intensity";
    EXPECT_EQ(point.range, 5.0f);
    const PunctualLight& cone = scene.lights[1];
    EXPECT_EQ(cone.kind, LightKind::Spot);
    testing::expectNear(cone.position, {0, 4, 0});
    testing::expectNear(cone.direction, {0, -1, 0});
    EXPECT_NEAR(cone.innerConeDegrees, 0.2 * 180 / std::numbers::pi, 1e-4);
    EXPECT_NEAR(cone.outerConeDegrees, 0.5 * 180 / std::numbers::pi, 1e-4);
    EXPECT_EQ(scene.lights[2].kind, LightKind::Directional);
    testing::expectNear(scene.lights[2].direction, {0, 0, -1}); // glTF lights shine along -Z
    EXPECT_EQ(scene.lights[2].intensity, glm::vec3(3));
}

TEST(GltfLights, UnsupportedOrBrokenLightsAreNamed) {
    const auto expectProblem = [](const json& light, const std::string& problem) {
        testing::expectInputError(
            [&] {
                testing::importDocument(
                    withLights(json::array({light}), json::array({json::object()})));
            },
            {"memory.gltf: ", problem});
    };
    expectProblem({{"type", "area"}}, "light type 'area' is not supported");
    expectProblem({{"type", "point"}, {"intensity", -1}},
                  "KHR_lights_punctual.lights[0].intensity: must be finite and not negative");
    expectProblem({{"type", "point"}, {"color", {1, -1, 1}}}, "lights[0].color");
    expectProblem({{"type", "point"}, {"range", -2}}, "lights[0].range: must be greater than 0");
    expectProblem({{"type", "spot"}, {"spot", {{"innerConeAngle", 0.6}, {"outerConeAngle", 0.5}}}},
                  "lights[0].spot.innerConeAngle: must be at least 0 and less than outerConeAngle");
    expectProblem({{"type", "spot"}, {"spot", {{"outerConeAngle", 2.0}}}},
                  "lights[0].spot.outerConeAngle: must be in (0, pi/2] radians");
    expectProblem({{"type", "point"}, {"intensity", "bright"}}, "intensity");
    json missing = withLights(json::array({kPoint}), json::array({json::object()}));
    missing["nodes"].back()["extensions"]["KHR_lights_punctual"]["light"] = 3;
    testing::expectInputError([&] { testing::importDocument(missing); },
                              {"nodes[1].extensions.KHR_lights_punctual.light: ",
                               "light 3 does not exist (the file defines 1)"});
}

TEST(GltfLights, AnOpenedFileWithOnlyPunctualLightsGetsNoSunOrSky) {
    const std::filesystem::path file = temporaryFile("point.gltf");
    std::ofstream(file)
        << withLights(json::array({kPoint}), json::array({{{"translation", {0, 2, 0}}}})).dump();
    const Scene scene = loadScene(file.string());
    EXPECT_FALSE(scene.sun);
    EXPECT_EQ(scene.environment.kind, EnvironmentKind::Constant);
    EXPECT_EQ(scene.environment.constant, glm::vec3(0.0f));
    ASSERT_EQ(scene.lights.size(), 1u);
    std::filesystem::remove(file);
}

TEST(GltfLights, AnIncludeBringsTheFilesLightsInsideItsPlacementUnlessToldNot) {
    const std::filesystem::path file = temporaryFile("include.gltf");
    std::ofstream(file)
        << withLights(json::array({kPoint}), json::array({{{"translation", {0, 2, 0}}}})).dump();
    json document = {{"instances", {{{"gltf", file.string()}, {"translate", {5, 0, 0}}}}}};
    const Scene placed = parseSceneFile(document.dump(), "placed.json");
    ASSERT_EQ(placed.lights.size(), 1u);
    EXPECT_EQ(placed.lights[0].position, glm::vec3(5, 2, 0));
    document["instances"][0]["lights"] = false;
    EXPECT_TRUE(parseSceneFile(document.dump(), "placed.json").lights.empty());
    document["instances"][0].erase("lights");
    document["instances"][0]["motion"] = {{"keys", {{{"time", 0}}, {{"time", 1}}}}};
    testing::expectInputError([&] { parseSceneFile(document.dump(), "placed.json"); },
                              {"placed.json: instances[0].motion: ", "lights, which cannot move"});
    std::filesystem::remove(file);
}

json sceneWithLights(const json& lights) {
    return {{"materials", {{{"name", "white"}, {"layers", {{{"kind", "diffuse"}}}}}}},
            {"meshes",
             {{{"name", "tri"},
               {"material", "white"},
               {"inline",
                {{"positions", {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}}, {"triangles", {{0, 1, 2}}}}}}}},
            {"instances", {{{"mesh", "tri"}}}},
            {"lights", lights}};
}

TEST(SceneFileLights, LightsReadAndWriteBackUnchanged) {
    const json lights = {
        {{"type", "point"},
         {"position", {1, 2, 3}},
         {"intensity", {4, 5, 6}},
         {"range", 7},
         {"name", "bulb"}},
        {{"type", "spot"},
         {"position", {0, 3, 0}},
         {"direction", {0, -2, 0}},
         {"intensity", {1, 1, 1}},
         {"inner_cone_degrees", 10},
         {"outer_cone_degrees", 20}},
        {{"type", "directional"}, {"direction", {1, -1, 0}}, {"intensity", {2, 2, 2}}}};
    const Scene scene = parseSceneFile(sceneWithLights(lights).dump(), "lit.json");
    ASSERT_EQ(scene.lights.size(), 3u);
    EXPECT_EQ(scene.lights[0].name, "bulb");
    EXPECT_EQ(scene.lights[0].range, 7.0f);
    EXPECT_EQ(scene.lights[1].direction, glm::vec3(0, -1, 0)) << "normalised";
    EXPECT_EQ(scene.lights[1].outerConeDegrees, 20.0f);
    EXPECT_EQ(scene.lights[2].kind, LightKind::Directional);
    const Scene again = parseSceneFile(formatSceneFile(scene), "again.json");
    ASSERT_EQ(again.lights.size(), scene.lights.size());
    for (std::size_t i = 0; i < scene.lights.size(); ++i) {
        EXPECT_EQ(again.lights[i].kind, scene.lights[i].kind);
        EXPECT_EQ(again.lights[i].position, scene.lights[i].position);
        EXPECT_EQ(again.lights[i].direction, scene.lights[i].direction);
        EXPECT_EQ(again.lights[i].intensity, scene.lights[i].intensity);
        EXPECT_EQ(again.lights[i].range, scene.lights[i].range);
        EXPECT_EQ(again.lights[i].innerConeDegrees, scene.lights[i].innerConeDegrees);
        EXPECT_EQ(again.lights[i].outerConeDegrees, scene.lights[i].outerConeDegrees);
    }
}

TEST(SceneFileLights, BadLightsAreNamed) {
    const auto expectProblem = [](const json& light, const std::string& problem) {
        testing::expectInputError(
            [&] { parseSceneFile(sceneWithLights(json::array({light})).dump(), "lit.json"); },
            {"lit.json: lights[0]", problem});
    };
    expectProblem({{"type", "area"}, {"intensity", {1, 1, 1}}},
                  "unknown light type 'area' (allowed: point, spot, directional)");
    expectProblem({{"type", "point"}, {"intensity", {1, 1, 1}}}, "'position'");
    expectProblem({{"type", "directional"}, {"intensity", {1, 1, 1}}, {"direction", {0, 0, 0}}},
                  "the direction has zero length");
    expectProblem({{"type", "spot"},
                   {"position", {0, 1, 0}},
                   {"direction", {0, -1, 0}},
                   {"intensity", {1, 1, 1}},
                   {"inner_cone_degrees", 30},
                   {"outer_cone_degrees", 20}},
                  "must be less than outer_cone_degrees");
    expectProblem({{"type", "point"},
                   {"position", {0, 1, 0}},
                   {"intensity", {1, 1, 1}},
                   {"direction", {0, -1, 0}}},
                  "direction");
}

} // namespace
} // namespace glint::scene
