#include "gltf_documents.hpp"
#include "scene/gltf_import.hpp"
#include "scene/loader.hpp"
#include "scene/scene_file.hpp"
#include "scene_checks.hpp"

#include <cmath>
#include <cstring>
#include <fstream>
#include <gtest/gtest.h>
#include <map>
#include <nlohmann/json.hpp>
#include <numbers>
#include <unistd.h>

namespace glint::scene {
namespace {

using nlohmann::json;
using testing::assimpModels;
using testing::base64;
using testing::expectInputError;
using testing::expectNear;
using testing::expectValidScene;
using testing::importDocument;
using testing::importWithViewing;
using testing::stripDocument;

struct BrokenFile {
    const char* path; // under /usr/share/assimp/models
    const char* problem;
};

// Every broken glTF of assimp-testmodels, with the problem its message must name.
const BrokenFile brokenFiles[] = {
    {"glTF2/IndexOutOfRange/IndexOutOfRange.gltf",
     "meshes[0].primitives[0].indices: index 0 is 255, but POSITION has 24 vertices"},
    {"glTF2/IndexOutOfRange/AllIndicesOutOfRange.gltf", "meshes[0].primitives[0].indices: index 0"},
    {"glTF2/MissingBin/BoxTextured.gltf", "buffers[0].uri: referenced file"},
    {"glTF2/wrongTypes/badArray.gltf", "meshes[0].primitives: expected an array, got an object"},
    {"glTF2/wrongTypes/badExtension.gltf",
     "baseColorTexture.extensions.KHR_texture_transform: expected an object, got a string"},
    {"glTF2/wrongTypes/badNumber.gltf", "materials[0].normalTexture: missing required property"},
    {"glTF2/wrongTypes/badObject.gltf",
     "materials[0].pbrMetallicRoughness: expected an object, got an array"},
    {"glTF2/wrongTypes/badString.gltf", "scenes[0].name: expected a string, got a number"},
    {"glTF2/wrongTypes/badUint.gltf", "baseColorTexture.index: -1 is out of range"},
    {"glTF2/SchemaFailures/sceneWrongType.gltf", "scene: expected an integer, got a string"},
    {"glTF2/IncorrectVertexArrays/Cube.gltf",
     "meshes[5].primitives[0]: 35 indices do not form whole triangles"},
    {"glTF2/BoxWithInfinites-glTF-Binary/BoxWithInfinites.glb", "is not finite"},
    {"glTF2/RecursiveNodes/RecursiveNodes.gltf", "nodes[0]: the node is its own ancestor"},
    {"glTF2/TestNoRootNode/NoScene.gltf", "scenes: the file defines no scene"},
    {"glTF2/TestNoRootNode/SceneWithoutNodes.gltf", "scenes[0]: the scene contains no triangles"},
    {"glTF2/draco/2CylinderEngine.gltf", "'KHR_draco_mesh_compression' is not supported"},
    {"glTF2/BoxTextured-glTF-techniqueWebGL/BoxTextured.gltf", "'KHR_technique_webgl' is not"},
    {"glTF2/issue_3269/texcoord_crash.gltf", "the primitive has no TEXCOORD_0"},
    {"glTF2/BoxTexcoords-glTF/boxTexcoords.gltf", "reads other texture coordinates than"},
    {"glTF/IncorrectVertexArrays/Cube_v1.gltf", "do not form whole triangles"},
    {"glTF/BoxTextured-glTF-Binary/BoxTextured.glb", "container version 1 is not supported"},
};

TEST(GltfImport, EveryBrokenFileGivesAClearError) {
    for (const BrokenFile& broken : brokenFiles) {
        const std::filesystem::path path = assimpModels / broken.path;
        ASSERT_TRUE(std::filesystem::exists(path)) << path;
        expectInputError([&path] { loadScene(path.string()); }, {path.string(), broken.problem});
    }
}

// No file of the package may crash the importer: each loads or gives InputError.
TEST(GltfImport, EveryPackagedFileLoadsOrFailsCleanly) {
    int loaded = 0;
    for (const auto& entry : std::filesystem::recursive_directory_iterator(assimpModels)) {
        const std::string extension = entry.path().extension().string();
        if (extension != ".gltf" && extension != ".glb")
            continue;
        try {
            expectValidScene(importGltf(entry.path()));
            ++loaded;
        } catch (const InputError&) {
        }
    }
    EXPECT_GE(loaded, 20);
}

TEST(GltfImport, TwoCylinderEngine) {
    const Scene scene = loadScene(
        (assimpModels / "glTF2/2CylinderEngine-glTF-Binary/2CylinderEngine.glb").string());
    expectValidScene(scene);
    EXPECT_GT(scene.triangleCount(), 100'000u);
    EXPECT_LT(scene.triangleCount(), 120'000u);
    EXPECT_GT(scene.instances.size(), scene.meshes.size()); // shared meshes are instanced
    const glm::vec3 size = scene.worldBounds().max - scene.worldBounds().min;
    EXPECT_NEAR(size.x, 743.4f, 1.0f); // millimetres, as authored
    EXPECT_NEAR(size.y, 273.0f, 1.0f);
    EXPECT_NEAR(size.z, 268.0f, 1.0f);
    EXPECT_TRUE(scene.sun.has_value());
}

TEST(GltfImport, CesiumMilkTruckFromGltf1) {
    const Scene scene =
        loadScene((assimpModels / "glTF/CesiumMilkTruck/CesiumMilkTruck.gltf").string());
    expectValidScene(scene);
    EXPECT_GT(scene.triangleCount(), 3000u);
    EXPECT_LT(scene.triangleCount(), 5000u);
    const glm::vec3 size = scene.worldBounds().max - scene.worldBounds().min;
    EXPECT_NEAR(size.x, 4.87f, 0.02f);
    EXPECT_NEAR(size.y, 2.58f, 0.02f);
    EXPECT_NEAR(size.z, 2.79f, 0.02f);
    ASSERT_EQ(scene.textures.size(), 1u);
    EXPECT_EQ(scene.textures[0].width, 2048);
    EXPECT_TRUE(scene.textures[0].srgb);
    int textured = 0;
    for (const Material& material : scene.materials) {
        textured += material.textures.baseColor >= 0;
        // shininess 256 becomes roughness (2 / 258)^(1/4)
        EXPECT_NEAR(material.layers.front().roughness, 0.2967f, 1e-3f);
    }
    EXPECT_EQ(textured, 2);                // the truck body and the wheels
    EXPECT_EQ(scene.instances.size(), 5u); // the wheel mesh is placed twice
}

TEST(GltfImport, ClearcoatAddsATopLayer) {
    const Scene scene = importGltf(assimpModels / "glTF2/ClearCoat-glTF/ClearCoatTest.gltf");
    const auto coated = std::find_if(scene.materials.begin(), scene.materials.end(),
                                     [](const Material& m) { return m.name == "Simple_Coated"; });
    ASSERT_NE(coated, scene.materials.end());
    ASSERT_EQ(coated->layers.size(), 3u);
    EXPECT_EQ(coated->layers[0].kind, LayerKind::DielectricCoat);
    EXPECT_FLOAT_EQ(coated->layers[0].coverage, 1.0f);
    EXPECT_NEAR(coated->layers[0].roughness, 0.03f, 1e-6f);
    EXPECT_NEAR(coated->layers[1].roughness, 0.44f, 1e-6f);
    EXPECT_EQ(coated->layers[2].kind, LayerKind::Diffuse);
    EXPECT_NEAR(coated->layers[2].albedo.x, 0.5f, 1e-6f);
}

TEST(GltfImport, DirectlyOpenedFilesAreFramedByTheCamera) {
    const Scene scene =
        loadScene((assimpModels / "glTF2/BoxTextured-glTF/BoxTextured.gltf").string());
    const Bounds bounds = scene.worldBounds();
    const glm::vec3 forward = glm::normalize(scene.camera.target - scene.camera.position);
    const float halfFov = glm::radians(scene.camera.verticalFovDegrees) * 0.5f;
    for (int corner = 0; corner < 8; ++corner) {
        const glm::vec3 p(corner & 1 ? bounds.max.x : bounds.min.x,
                          corner & 2 ? bounds.max.y : bounds.min.y,
                          corner & 4 ? bounds.max.z : bounds.min.z);
        const glm::vec3 towards = glm::normalize(p - scene.camera.position);
        EXPECT_LT(std::acos(glm::dot(towards, forward)), halfFov);
    }
    EXPECT_EQ(scene.materials[0].textures.baseColor, 0);
}

TEST(GltfImport, StripsBecomeTrianglesWithFlatNormalsAndNodeTransforms) {
    const Scene scene = importDocument(stripDocument());
    expectValidScene(scene);
    ASSERT_EQ(scene.meshes.size(), 1u);
    ASSERT_EQ(scene.meshes[0].triangles.size(), 2u);
    for (const glm::vec3& n : scene.meshes[0].normals)
        EXPECT_EQ(n, glm::vec3(0, 0, 1)); // the strip keeps one winding
    EXPECT_EQ(scene.worldBounds().min, glm::vec3(5, 0, 0));
    EXPECT_EQ(scene.worldBounds().max, glm::vec3(7, 2, 0));
    // The default material of glTF: white and fully metallic.
    EXPECT_EQ(scene.materials[0].layers.back().metalness, 1.0f);
}

// The strip, with camera nodes: `cameras` (each {node index, translation, rotation, camera index})
// and the cameras themselves.
json withCameras(json document, const json& cameras, const json& nodes) {
    document["cameras"] = cameras;
    for (const json& node : nodes) {
        document["nodes"].push_back(node);
        document["scenes"][0]["nodes"].push_back(document["nodes"].size() - 1);
    }
    return document;
}

json perspective(double yfov) {
    return {{"type", "perspective"}, {"perspective", {{"yfov", yfov}, {"znear", 0.01}}}};
}

TEST(GltfImport, TheFirstCameraNodeInNodeOrderIsTheScenesCamera) {
    // Node 1: turned 90 degrees about +y (it looks down -x); node 2: another camera, later.
    const double s = std::sqrt(0.5);
    const json document =
        withCameras(stripDocument(), {perspective(0.5), perspective(1.0)},
                    {{{"camera", 0}, {"translation", {1, 2, 3}}, {"rotation", {0, s, 0, s}}},
                     {{"camera", 1}, {"translation", {9, 9, 9}}}});
    const GltfScene file = importWithViewing(document);
    ASSERT_TRUE(file.camera);
    EXPECT_EQ(file.camera->position, glm::vec3(1, 2, 3));
    const glm::vec3 forward = file.camera->target - file.camera->position;
    EXPECT_NEAR(forward.x, -1.0f, 1e-6f);
    EXPECT_NEAR(forward.y, 0.0f, 1e-6f);
    EXPECT_NEAR(forward.z, 0.0f, 1e-6f);
    EXPECT_NEAR(file.camera->up.y, 1.0f, 1e-6f);
    EXPECT_NEAR(file.camera->verticalFovDegrees, 0.5 * 180.0 / std::numbers::pi, 1e-4);
    EXPECT_FALSE(importWithViewing(stripDocument()).camera);
}

TEST(GltfImport, AnOrthographicOrBadFirstCameraIsNamed) {
    const json orthographic = {
        {"type", "orthographic"},
        {"orthographic", {{"xmag", 1}, {"ymag", 1}, {"zfar", 10}, {"znear", 0.1}}}};
    expectInputError(
        [&] {
            importWithViewing(withCameras(stripDocument(), json::array({orthographic}),
                                          json::array({{{"camera", 0}}})));
        },
        {"memory.gltf: ", "cameras[0]: camera type 'orthographic' is not supported"});
    expectInputError(
        [&] {
            importWithViewing(withCameras(stripDocument(), json::array({perspective(4.0)}),
                                          json::array({{{"camera", 0}}})));
        },
        {"memory.gltf: ", "cameras[0].perspective.yfov: must be in (0, pi) radians"});
    // Included by a scene file, the camera is not read, so it is no error there.
    expectValidScene(importDocument(
        withCameras(stripDocument(), json::array({orthographic}), json::array({{{"camera", 0}}}))));
}

// A file opened directly: its camera when it has one, and lighting as authored.
TEST(GltfImport, AnOpenedFileKeepsItsCameraAndIsLitOnlyByItsOwnEmission) {
    const auto dir = std::filesystem::temp_directory_path() / "glint-gltf-camera";
    std::filesystem::create_directories(dir);
    const auto write = [&](const std::string& name, const json& document) {
        std::ofstream(dir / name) << document.dump();
        return loadScene((dir / name).string());
    };
    json lamp = withCameras(stripDocument(), json::array({perspective(0.7)}),
                            json::array({{{"camera", 0}, {"translation", {0, 1, 10}}}}));
    lamp["materials"] = {{{"emissiveFactor", {1, 1, 1}}}};
    lamp["meshes"][0]["primitives"][0]["material"] = 0;
    const Scene lit = write("lamp.gltf", lamp);
    EXPECT_EQ(lit.camera.position, glm::vec3(0, 1, 10));
    EXPECT_FALSE(lit.sun) << "no sun the file does not have";
    EXPECT_EQ(lit.environment.kind, EnvironmentKind::Constant);
    EXPECT_EQ(lit.environment.constant, glm::vec3(0.0f));

    const Scene dark = write("dark.gltf", stripDocument());
    EXPECT_TRUE(dark.sun) << "a file with no light of its own gets the default sun and sky";
    EXPECT_EQ(dark.environment.kind, EnvironmentKind::GradientSky);
    EXPECT_NE(dark.camera.position, glm::vec3(0, 1, 10)) << "framed, not a file camera";
    std::filesystem::remove_all(dir);
}

TEST(GltfImport, MalformedDocumentsAreNamed) {
    const auto expectProblem = [](const std::function<void(json&)>& change,
                                  const std::string& problem) {
        json document = stripDocument();
        change(document);
        expectInputError([&document] { importDocument(document); }, {"memory.gltf: ", problem});
    };
    expectProblem([](json& d) { d["accessors"][0]["count"] = 5; },
                  "meshes[0].primitives[0].attributes.POSITION: accessors[0] reads 5 elements");
    expectProblem([](json& d) { d["bufferViews"][0]["byteLength"] = 200; },
                  "uses bufferViews[0] (bytes 0 + 200), which overruns its buffer of 48 bytes");
    expectProblem([](json& d) { d["accessors"][0]["type"] = "VEC2"; },
                  "accessors[0] has 2 components per element, expected 3");
    expectProblem([](json& d) { d["accessors"][0]["componentType"] = 5123; },
                  "expected 5126 (float)");
    expectProblem([](json& d) { d["meshes"][0]["primitives"][0]["mode"] = 9; },
                  "meshes[0].primitives[0].mode: unknown primitive mode 9");
    expectProblem([](json& d) { d["nodes"][0]["mesh"] = 3; },
                  "nodes[0].mesh: meshes[3] does not exist (there are 1)");
    expectProblem(
        [](json& d) {
            d["nodes"][0]["rotation"] = {0, 0, 0, 0};
        },
        "nodes[0].rotation: the quaternion has no direction");
    expectProblem(
        [](json& d) {
            d["nodes"][0]["children"] = {1, 1};
            d["nodes"].push_back(json::object());
        },
        "nodes[1]: the node is reached twice");
    expectProblem(
        [](json& d) { // each scale fits a float, their product does not
            d["nodes"][0] = {{"scale", {1e30, 1, 1}}, {"children", {1}}};
            d["nodes"].push_back({{"scale", {1e30, 1, 1}}, {"mesh", 0}});
        },
        "nodes[1]: the world transform is not finite");
    expectProblem([](json& d) { d["asset"]["version"] = "3.0"; },
                  "asset.version: glTF version '3.0' is not supported");
    expectProblem([](json& d) { d.erase("asset"); }, "missing required property 'asset'");
}

TEST(GltfImport, TruncatedBinaryContainersAreNamed) {
    const std::filesystem::path engine =
        assimpModels / "glTF2/2CylinderEngine-glTF-Binary/2CylinderEngine.glb";
    std::ifstream stream(engine, std::ios::binary);
    std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(stream)), {});
    ASSERT_GT(bytes.size(), 1000u);
    const std::vector<std::uint8_t> header(bytes.begin(), bytes.begin() + 12);
    expectInputError([&header] { importGltf(header, "cut.glb"); },
                     {"cut.glb: binary glTF: the file is 12 bytes, shorter than the header"});
    const std::vector<std::uint8_t> half(bytes.begin(), bytes.begin() + bytes.size() / 2);
    expectInputError([&half] { importGltf(half, "half.glb"); },
                     {"half.glb: binary glTF: the header gives a length of"});
}

} // namespace
} // namespace glint::scene

namespace glint::scene {
namespace {

// The strip of stripDocument on node 0, with node 1 above it (translated by (0, 10, 0)), and one
// animation channel on `animatedNode`: `path` keyed at `times` with `values` (floats).
json animatedStrip(int animatedNode, const std::string& path, const std::string& interpolation,
                   const std::vector<float>& times, const std::vector<float>& values) {
    json document = stripDocument();
    const float positions[] = {0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0};
    std::vector<float> floats(std::begin(positions), std::end(positions));
    floats.insert(floats.end(), times.begin(), times.end());
    floats.insert(floats.end(), values.begin(), values.end());
    std::vector<std::uint8_t> bytes(floats.size() * 4);
    std::memcpy(bytes.data(), floats.data(), bytes.size());
    document["buffers"][0] = {{"byteLength", bytes.size()},
                              {"uri", "data:application/octet-stream;base64," + base64(bytes)}};
    const std::size_t timesBytes = times.size() * 4, valuesBytes = values.size() * 4;
    document["bufferViews"] = {
        {{"buffer", 0}, {"byteLength", 48}},
        {{"buffer", 0}, {"byteOffset", 48}, {"byteLength", timesBytes}},
        {{"buffer", 0}, {"byteOffset", 48 + timesBytes}, {"byteLength", valuesBytes}}};
    const int width = path == "rotation" ? 4 : 3;
    document["accessors"].push_back(
        {{"bufferView", 1}, {"componentType", 5126}, {"count", times.size()}, {"type", "SCALAR"}});
    document["accessors"].push_back({{"bufferView", 2},
                                     {"componentType", 5126},
                                     {"count", values.size() / width},
                                     {"type", width == 4 ? "VEC4" : "VEC3"}});
    document["nodes"].push_back({{"children", {0}}, {"translation", {0, 10, 0}}});
    document["scenes"][0]["nodes"] = {1};
    document["animations"] = {
        {{"channels", {{{"sampler", 0}, {"target", {{"node", animatedNode}, {"path", path}}}}}},
         {"samplers", {{{"input", 1}, {"output", 2}, {"interpolation", interpolation}}}}}};
    return document;
}

glm::vec3 cornerAt(const Scene& scene, float time, glm::vec3 corner = glm::vec3(0.0f)) {
    return glm::vec3(scene.instances.at(0).transformAt(time) * glm::vec4(corner, 1.0f));
}

TEST(GltfAnimation, LinearTranslationMovesTheNodeInsideItsParent) {
    // Node 0 keeps its scale 2; its translation goes from 0 to (4, 0, 0) over 2 s.
    const Scene scene =
        importDocument(animatedStrip(0, "translation", "LINEAR", {0, 2}, {0, 0, 0, 4, 0, 0}));
    ASSERT_TRUE(scene.instances.at(0).moves());
    expectNear(cornerAt(scene, 0.0f), {0, 10, 0});
    expectNear(cornerAt(scene, 1.0f), {2, 10, 0});
    expectNear(cornerAt(scene, 1.0f, {1, 0, 0}), {4, 10, 0}); // scaled by 2
    expectNear(cornerAt(scene, 5.0f), {4, 10, 0});
    EXPECT_EQ(scene.instances[0].transform, scene.instances[0].transformAt(0.0f));
}

TEST(GltfAnimation, StepRotationJumpsAtItsKeys) {
    const float s = std::sqrt(0.5f); // 90 degrees about +z at 1 s
    const Scene scene =
        importDocument(animatedStrip(0, "rotation", "STEP", {0, 1}, {0, 0, 0, 1, 0, 0, s, s}));
    // Node 0: translation (5, 0, 0) kept, scale 2; corner (1, 0, 0) -> (2, 0, 0) or (0, 2, 0).
    expectNear(cornerAt(scene, 0.99f, {1, 0, 0}), {7, 10, 0});
    expectNear(cornerAt(scene, 1.01f, {1, 0, 0}), {5, 12, 0});
}

TEST(GltfAnimation, CubicSplinesAreExactAtFrameTimes) {
    // Zero tangents: the Hermite spline from 0 to 3 over 1 s is 3 (3 s^2 - 2 s^3).
    const Scene scene =
        importDocument(animatedStrip(1, "translation", "CUBICSPLINE", {0, 1},
                                     {0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 3, 0, 0, 0, 0, 0}));
    for (const int frame : {5, 10, 20}) {
        const float s = float(frame) / 30.0f;
        // Node 1 is animated (its translation replaced); node 0 rides on it at (5, 0, 0).
        expectNear(cornerAt(scene, s), {5.0f + 3.0f * (3 * s * s - 2 * s * s * s), 0, 0});
    }
}

TEST(GltfAnimation, AnIncludedFileMovesInsideItsPlacement) {
    const std::filesystem::path file = std::filesystem::temp_directory_path() /
                                       ("glint-animated-" + std::to_string(::getpid()) + ".gltf");
    std::ofstream(file)
        << animatedStrip(0, "translation", "LINEAR", {0, 2}, {0, 0, 0, 4, 0, 0}).dump();
    const json document = {{"instances", {{{"gltf", file.string()}, {"translate", {0, 0, -3}}}}}};
    const Scene scene = parseSceneFile(document.dump(), "placed.json");
    expectNear(cornerAt(scene, 1.0f), {2, 10, -3});
    json twice = document;
    twice["instances"][0]["motion"] = {{"keys", {{{"time", 0}}}}};
    expectInputError([&twice] { parseSceneFile(twice.dump(), "placed.json"); },
                     {"placed.json: instances[0].motion: ", "nested motion is not supported"});
    std::filesystem::remove(file);
}

TEST(GltfAnimation, UnsupportedOrBrokenAnimationsAreNamed) {
    expectInputError(
        [] {
            importDocument(animatedStrip(0, "translation", "LINEAR", {1, 0}, {0, 0, 0, 1, 1, 1}));
        },
        {"memory.gltf: animations[0].samplers[0].input: ", "increasing"});
    expectInputError(
        [] {
            importDocument(animatedStrip(0, "translation", "SMOOTH", {0, 1}, {0, 0, 0, 1, 1, 1}));
        },
        {"animations[0].samplers[0].interpolation", "unknown interpolation 'SMOOTH'"});
    expectInputError(
        [] {
            importDocument(animatedStrip(0, "translation", "LINEAR", {0, 1}, {0, 0, 0}));
        },
        {"animations[0].samplers[0].output", "value(s) per key time"});
    json nested = animatedStrip(0, "translation", "LINEAR", {0, 1}, {0, 0, 0, 1, 1, 1});
    nested["animations"][0]["channels"].push_back(
        {{"sampler", 0}, {"target", {{"node", 1}, {"path", "translation"}}}});
    expectInputError([&nested] { importDocument(nested); },
                     {"memory.gltf: nodes[0]: ", "nested animation is not supported"});
}

} // namespace
} // namespace glint::scene

namespace glint::scene {
namespace {

// scenes/README.md's table of assimp-testmodels: every packaged glTF file, whether it loads, and
// for an error the problem its message names.
TEST(GltfImport, TheAssimpTableIsTrue) {
    std::ifstream readme(testing::sceneDirectory / "README.md");
    std::map<std::string, std::string> expected; // file -> "" (loads) or the problem
    std::string line;
    while (std::getline(readme, line)) {
        if (line.rfind("| `glTF", 0) != 0)
            continue;
        std::vector<std::string> cells;
        std::size_t start = 1;
        for (std::size_t bar; (bar = line.find(" |", start)) != std::string::npos; start = bar + 2)
            cells.push_back(line.substr(start + 1, bar - start - 1));
        ASSERT_EQ(cells.size(), 3u) << line;
        const auto unquoted = [](std::string cell) {
            return cell.size() >= 2 && cell.front() == '`' ? cell.substr(1, cell.size() - 2) : cell;
        };
        ASSERT_TRUE(cells[1] == "loads" || cells[1] == "error") << line;
        expected[unquoted(cells[0])] = cells[1] == "loads" ? "" : unquoted(cells[2]);
    }
    std::size_t files = 0;
    for (const auto& entry : std::filesystem::recursive_directory_iterator(assimpModels)) {
        const std::string extension = entry.path().extension().string();
        if (extension != ".gltf" && extension != ".glb")
            continue;
        ++files;
        const std::string name = std::filesystem::relative(entry.path(), assimpModels).string();
        const auto row = expected.find(name);
        ASSERT_NE(row, expected.end()) << name << " is missing from the table";
        if (row->second.empty()) {
            EXPECT_NO_THROW(expectValidScene(loadScene(entry.path().string()))) << name;
        } else {
            expectInputError([&entry] { loadScene(entry.path().string()); }, {row->second});
        }
    }
    EXPECT_EQ(files, expected.size()) << "the table lists files the package does not have";
}

} // namespace
} // namespace glint::scene
