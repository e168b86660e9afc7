// glTF materials: texture coordinates (a second set, KHR_texture_transform, applied to the
// mesh's coordinates; the named error when a material's textures disagree), emissive and
// clearcoat textures, transmission (KHR_materials_transmission, _ior, _volume onto the
// Dielectric base) and alpha modes.
#include "gltf_documents.hpp"
#include "scene/scene_file.hpp"
#include "scene/scene_writer.hpp"
#include "scene_checks.hpp"

#include <cmath>
#include <gtest/gtest.h>
#include <numbers>

namespace glint::scene {
namespace {

using nlohmann::json;

// A 2x2 PNG.
const char* const kPngUri = "data:image/png;base64,iVBORw0KGgoAAAANSUhEUgAAAAIAAAACCAIAAAD91JpzAAAA"
                            "EklEQVR4nGP4z8DAAMIM/4EAAB/uBfsL2WiLAAAAAElFTkSuQmCC";

// The strip with two coordinate sets, TEXCOORD_0 = (x, y) of each corner and TEXCOORD_1 =
// (10 + x, 20 + y), and one material whose textures are `baseColor` and `normal` (texture infos).
json texturedStrip(const json& baseColor, const json& normal = nullptr) {
    json document = testing::stripDocument();
    const std::vector<float> floats = {0,  0,  0,  1,  0,  0,  0,  1, 0, 1, 1, 0, // POSITION
                                       0,  0,  1,  0,  0,  1,  1,  1,             // TEXCOORD_0
                                       10, 20, 11, 20, 10, 21, 11, 21};           // TEXCOORD_1
    std::vector<std::uint8_t> bytes(floats.size() * 4);
    std::memcpy(bytes.data(), floats.data(), bytes.size());
    document["buffers"][0] = {
        {"byteLength", bytes.size()},
        {"uri", "data:application/octet-stream;base64," + testing::base64(bytes)}};
    document["bufferViews"] = {{{"buffer", 0}, {"byteLength", 48}},
                               {{"buffer", 0}, {"byteOffset", 48}, {"byteLength", 32}},
                               {{"buffer", 0}, {"byteOffset", 80}, {"byteLength", 32}}};
    for (int view : {1, 2})
        document["accessors"].push_back(
            {{"bufferView", view}, {"componentType", 5126}, {"count", 4}, {"type", "VEC2"}});
    json& primitive = document["meshes"][0]["primitives"][0];
    primitive["attributes"]["TEXCOORD_0"] = 1;
    primitive["attributes"]["TEXCOORD_1"] = 2;
    primitive["material"] = 0;
    json material = {{"pbrMetallicRoughness", {{"baseColorTexture", baseColor}}}};
    if (!normal.is_null())
        material["normalTexture"] = normal;
    document["materials"] = json::array({material});
    document["textures"] = json::array({{{"source", 0}}});
    document["images"] = json::array({{{"uri", kPngUri}}});
    return document;
}

// The coordinates of the strip's corner at `position` (the import splits corners for flat
// normals, so they are found by position).
glm::vec2 uvAt(const Scene& scene, glm::vec3 position) {
    const Mesh& mesh = scene.meshes.at(0);
    for (std::size_t i = 0; i < mesh.positions.size(); ++i)
        if (mesh.positions[i] == position)
            return mesh.uvs.at(i);
    ADD_FAILURE() << "no corner at that position";
    return glm::vec2(-1.0f);
}

TEST(GltfTexcoords, ASecondSetIsReadWhereTheMaterialsTexturesUseIt) {
    const Scene first = testing::importDocument(texturedStrip({{"index", 0}}));
    EXPECT_EQ(uvAt(first, {1, 1, 0}), glm::vec2(1, 1));
    const Scene second = testing::importDocument(texturedStrip({{"index", 0}, {"texCoord", 1}}));
    EXPECT_EQ(uvAt(second, {1, 1, 0}), glm::vec2(11, 21));
}

TEST(GltfTexcoords, TextureTransformsScaleRotateAndOffsetTheCoordinates) {
    // The extension's own example: the lower left quadrant, turned: (1, 0) -> (0, 0.5),
    // (0, 1) -> (0.5, 1), (0, 0) -> (0, 1).
    const json transform = {
        {"KHR_texture_transform",
         {{"offset", {0, 1}}, {"rotation", std::numbers::pi / 2}, {"scale", {0.5, 0.5}}}}};
    const Scene scene =
        testing::importDocument(texturedStrip({{"index", 0}, {"extensions", transform}}));
    const auto expectUv = [](glm::vec2 actual, glm::vec2 expected) {
        EXPECT_NEAR(actual.x, expected.x, 1e-6f);
        EXPECT_NEAR(actual.y, expected.y, 1e-6f);
    };
    expectUv(uvAt(scene, {0, 0, 0}), {0.0f, 1.0f});
    expectUv(uvAt(scene, {1, 0, 0}), {0.0f, 0.5f});
    expectUv(uvAt(scene, {0, 1, 0}), {0.5f, 1.0f});
    // The extension's texCoord picks the set.
    json withSet = transform;
    withSet["KHR_texture_transform"] = {{"texCoord", 1}, {"scale", {2, 3}}};
    expectUv(uvAt(testing::importDocument(texturedStrip({{"index", 0}, {"extensions", withSet}})),
                  {1, 1, 0}),
             {22.0f, 63.0f});
}

TEST(GltfTexcoords, TexturesOfOneMaterialReadingDifferentCoordinatesAreNamed) {
    testing::expectInputError(
        [] {
            testing::importDocument(texturedStrip({{"index", 0}}, {{"index", 0}, {"texCoord", 1}}));
        },
        {"memory.gltf: materials[0].normalTexture: ",
         "reads other texture coordinates than "
         "materials[0].pbrMetallicRoughness.baseColorTexture"});
    const json shifted = {{"KHR_texture_transform", {{"offset", {0.5, 0}}}}};
    testing::expectInputError(
        [&] {
            testing::importDocument(
                texturedStrip({{"index", 0}}, {{"index", 0}, {"extensions", shifted}}));
        },
        {"materials[0].normalTexture: ", "KHR_texture_transform"});
    testing::expectInputError(
        [] {
            testing::importDocument(texturedStrip({{"index", 0}, {"texCoord", 2}}));
        },
        {"meshes[0].primitives[0]: ", "has no TEXCOORD_2"});
    const json broken = {{"KHR_texture_transform", {{"scale", {1}}}}};
    testing::expectInputError(
        [&] {
            testing::importDocument(texturedStrip({{"index", 0}, {"extensions", broken}}));
        },
        {"KHR_texture_transform.scale", "2"});
}

// The strip's material with an emissive texture and a clearcoat with both of its textures, all
// reading texture 0 through `info`.
json emissiveClearcoatStrip(const json& info, double emissive = 2.0) {
    json document = texturedStrip({{"index", 0}});
    json& material = document["materials"][0];
    material["emissiveFactor"] = {emissive, emissive, emissive};
    material["emissiveTexture"] = info;
    material["extensions"] = {{"KHR_materials_clearcoat",
                               {{"clearcoatFactor", 0.9},
                                {"clearcoatRoughnessFactor", 0.4},
                                {"clearcoatTexture", info},
                                {"clearcoatRoughnessTexture", info}}}};
    return document;
}

TEST(GltfTextures, EmissiveAndClearcoatTexturesFillTheirSlotsOnTheClearcoat) {
    const Scene scene = testing::importDocument(emissiveClearcoatStrip({{"index", 0}}));
    testing::expectValidScene(scene);
    const Material& material = scene.materials.at(0);
    const MaterialTextures& t = material.textures;
    ASSERT_GE(t.emission, 0);
    EXPECT_TRUE(scene.textures.at(t.emission).srgb) << "emissive textures are sRGB-encoded";
    EXPECT_EQ(t.emission, t.baseColor) << "one decoding of the image serves both";
    ASSERT_GE(t.clearcoat, 0);
    EXPECT_FALSE(scene.textures.at(t.clearcoat).srgb);
    EXPECT_EQ(t.clearcoatRoughness, t.clearcoat);
    EXPECT_TRUE(material.clearcoat);
    ASSERT_EQ(material.layers.size(), 3u) << "clearcoat, specular coat, diffuse base";
    EXPECT_FLOAT_EQ(material.layers[0].coverage, 0.9f);
    EXPECT_FLOAT_EQ(material.layers[0].roughness, 0.4f);
    // glTF's emissive factor defaults to black: then the texture is not read.
    const Scene dark = testing::importDocument(emissiveClearcoatStrip({{"index", 0}}, 0.0));
    EXPECT_EQ(dark.materials.at(0).textures.emission, -1);
    // Without a clearcoat the material is not marked and has no clearcoat textures.
    const Scene plain = testing::importDocument(texturedStrip({{"index", 0}}));
    EXPECT_FALSE(plain.materials.at(0).clearcoat);
    EXPECT_EQ(plain.materials.at(0).textures.clearcoat, -1);
}

TEST(GltfTextures, EmissiveAndClearcoatTexturesShareTheMaterialsCoordinates) {
    testing::expectInputError(
        [] {
            testing::importDocument(emissiveClearcoatStrip({{"index", 0}, {"texCoord", 1}}));
        },
        {"memory.gltf: materials[0].emissiveTexture: ",
         "reads other texture coordinates than "
         "materials[0].pbrMetallicRoughness.baseColorTexture"});
    json document = emissiveClearcoatStrip({{"index", 0}});
    document["materials"][0]["extensions"]["KHR_materials_clearcoat"]["clearcoatRoughnessTexture"]
            ["extensions"] = {{"KHR_texture_transform", {{"rotation", 1.0}}}};
    testing::expectInputError(
        [&] { testing::importDocument(document); },
        {"materials[0].extensions.KHR_materials_clearcoat.clearcoatRoughnessTexture: ",
         "reads other texture coordinates"});
}

json glassMaterial(double transmission, const json& more = json::object()) {
    json extensions = {{"KHR_materials_transmission", {{"transmissionFactor", transmission}}}};
    extensions.update(more);
    return {{"pbrMetallicRoughness", {{"roughnessFactor", 0.25}}}, {"extensions", extensions}};
}

Scene importWithMaterial(const json& material) {
    json document = testing::stripDocument();
    document["materials"] = json::array({material});
    document["meshes"][0]["primitives"][0]["material"] = 0;
    return testing::importDocument(document);
}

TEST(GltfTransmission, TransmissiveMaterialsBecomeGlassWithTheirIorAndAttenuation) {
    const Scene glass = importWithMaterial(glassMaterial(
        1.0, {{"KHR_materials_ior", {{"ior", 1.33}}},
              {"KHR_materials_volume",
               {{"attenuationDistance", 2.0}, {"attenuationColor", {0.5, 1.0, 0.25}}}}}));
    const std::vector<MaterialLayer>& layers = glass.materials[0].layers;
    ASSERT_EQ(layers.size(), 1u) << "the glass's own Fresnel replaces the specular coat";
    EXPECT_EQ(layers[0].kind, LayerKind::Dielectric);
    EXPECT_FLOAT_EQ(layers[0].ior, 1.33f);
    EXPECT_FLOAT_EQ(layers[0].roughness, 0.25f);
    // exp(-sigma * 2 m) is the attenuation colour.
    EXPECT_NEAR(std::exp(-layers[0].absorption.x * 2.0f), 0.5f, 1e-6f);
    EXPECT_EQ(layers[0].absorption.y, 0.0f);
    EXPECT_NEAR(std::exp(-layers[0].absorption.z * 2.0f), 0.25f, 1e-6f);
    // Without _ior and _volume: glTF's defaults, ior 1.5 and no absorption.
    const Scene plain = importWithMaterial(glassMaterial(0.8));
    EXPECT_EQ(plain.materials[0].layers.back().kind, LayerKind::Dielectric);
    EXPECT_FLOAT_EQ(plain.materials[0].layers.back().ior, 1.5f);
    // Mostly opaque stays opaque.
    EXPECT_EQ(importWithMaterial(glassMaterial(0.3)).materials[0].layers.back().kind,
              LayerKind::Diffuse);
}

TEST(GltfTransmission, ImpossibleIorsAndAttenuationsAreNamed) {
    testing::expectInputError(
        [] {
            importWithMaterial(glassMaterial(1.0, {{"KHR_materials_ior", {{"ior", 0.5}}}}));
        },
        {"memory.gltf: materials[0].extensions.KHR_materials_ior.ior: ", "must be in [1, 4]"});
    testing::expectInputError(
        [] {
            importWithMaterial(
                glassMaterial(1.0, {{"KHR_materials_volume", {{"attenuationDistance", 0}}}}));
        },
        {"KHR_materials_volume.attenuationDistance: ", "must be greater than 0"});
    testing::expectInputError(
        [] {
            importWithMaterial(glassMaterial(
                1.0, {{"KHR_materials_volume", {{"attenuationColor", {2, 0.5, 0.5}}}}}));
        },
        {"KHR_materials_volume.attenuationColor: ", "must be in [0, 1]"});
}

TEST(GltfAlpha, MaskBecomesAnAlphaMaskBlendStochasticTransparencyAndOpaqueStaysOpaque) {
    const auto imported = [](const json& modes) {
        json material = {{"pbrMetallicRoughness", {{"baseColorFactor", {1, 1, 1, 0.7}}}}};
        material.update(modes);
        return importWithMaterial(material).materials[0];
    };
    const Material mask = imported({{"alphaMode", "MASK"}, {"alphaCutoff", 0.3}});
    EXPECT_TRUE(mask.masked());
    EXPECT_FLOAT_EQ(mask.alphaCutoff, 0.3f);
    EXPECT_FLOAT_EQ(mask.alpha, 0.7f);
    EXPECT_FLOAT_EQ(imported({{"alphaMode", "MASK"}}).alphaCutoff, 0.5f) << "glTF's default";
    const Material blend = imported({{"alphaMode", "BLEND"}, {"alphaCutoff", 0.3}});
    EXPECT_TRUE(blend.alphaBlend);
    EXPECT_FALSE(blend.masked()) << "a blend has no cutoff";
    EXPECT_TRUE(blend.seeThrough());
    EXPECT_FLOAT_EQ(blend.alpha, 0.7f);
    EXPECT_FALSE(mask.alphaBlend);
    EXPECT_FALSE(imported({{"alphaMode", "OPAQUE"}, {"alphaCutoff", 0.3}}).masked());
    EXPECT_FALSE(imported(json::object()).seeThrough());
    testing::expectInputError(
        [&] {
            imported({{"alphaMode", "CLIP"}});
        },
        {"memory.gltf: materials[0].alphaMode: ", "unknown alpha mode 'CLIP'"});
    testing::expectInputError(
        [&] {
            imported({{"alphaMode", "MASK"}, {"alphaCutoff", -1}});
        },
        {"materials[0].alphaCutoff: ", "must be in [0, 1]"});
}

TEST(GltfAlpha, SceneFilesReadAndWriteAlphaMasks) {
    const json document = {
        {"materials",
         {{{"name", "leaf"},
           {"layers", {{{"kind", "diffuse"}}}},
           {"alpha_cutoff", 0.4},
           {"alpha", 0.9}}}},
        {"meshes", {{{"name", "leaf"}, {"material", "leaf"}, {"plane", {{"size", {1, 1}}}}}}},
        {"instances", {{{"mesh", "leaf"}}}}};
    const Scene scene = parseSceneFile(document.dump(), "leaf.json");
    EXPECT_FLOAT_EQ(scene.materials[0].alphaCutoff, 0.4f);
    EXPECT_FLOAT_EQ(scene.materials[0].alpha, 0.9f);
    const Scene again = parseSceneFile(formatSceneFile(scene), "again.json");
    EXPECT_EQ(again.materials[0].alphaCutoff, scene.materials[0].alphaCutoff);
    EXPECT_EQ(again.materials[0].alpha, scene.materials[0].alpha);
    json broken = document;
    broken["materials"][0]["alpha_cutoff"] = 1.5;
    testing::expectInputError([&] { parseSceneFile(broken.dump(), "leaf.json"); },
                              {"leaf.json: materials[0].alpha_cutoff: ", "out of range"});

    json blended = document;
    blended["materials"][0].erase("alpha_cutoff");
    blended["materials"][0]["alpha_blend"] = true;
    const Scene sheet = parseSceneFile(blended.dump(), "sheet.json");
    EXPECT_TRUE(sheet.materials[0].alphaBlend);
    const Scene sheetAgain = parseSceneFile(formatSceneFile(sheet), "again.json");
    EXPECT_TRUE(sheetAgain.materials[0].alphaBlend);
    EXPECT_EQ(sheetAgain.materials[0].alpha, 0.9f);
    json both = document;
    both["materials"][0]["alpha_blend"] = true;
    testing::expectInputError([&] { parseSceneFile(both.dump(), "leaf.json"); },
                              {"leaf.json: materials[0].alpha_blend: ", "not both"});
}

TEST(GltfTextures, SceneFilesReadAndWriteEmissiveAndClearcoatTextures) {
    const json texture = {{"name", "dots"},
                          {"width", 1},
                          {"height", 1},
                          {"channels", 3},
                          {"texels", {0.5, 0.25, 1.0}}};
    const json document = {
        {"textures", {texture}},
        {"materials",
         {{{"name", "lacquer"},
           {"layers", {{{"kind", "coat"}}, {{"kind", "diffuse"}}}},
           {"emission", {1, 1, 1}},
           {"clearcoat", true},
           {"textures",
            {{"emission", "dots"}, {"clearcoat", "dots"}, {"clearcoat_roughness", "dots"}}}}}},
        {"meshes", {{{"name", "panel"}, {"material", "lacquer"}, {"plane", {{"size", {1, 1}}}}}}},
        {"instances", {{{"mesh", "panel"}}}}};
    const Scene scene = parseSceneFile(document.dump(), "lacquer.json");
    const Material& material = scene.materials.at(0);
    EXPECT_TRUE(material.clearcoat);
    EXPECT_EQ(material.textures.emission, 0);
    EXPECT_EQ(material.textures.clearcoat, 0);
    EXPECT_EQ(material.textures.clearcoatRoughness, 0);
    const Scene again = parseSceneFile(formatSceneFile(scene), "again.json");
    EXPECT_TRUE(again.materials.at(0).clearcoat);
    for (const auto& [key, slot] : kTextureSlots)
        EXPECT_EQ(again.materials.at(0).textures.*slot, material.textures.*slot) << key;

    json unmarked = document;
    unmarked["materials"][0].erase("clearcoat");
    testing::expectInputError([&] { parseSceneFile(unmarked.dump(), "lacquer.json"); },
                              {"lacquer.json: materials[0].textures: ", "\"clearcoat\": true"});
    json bare = document;
    bare["materials"][0]["layers"] = {{{"kind", "diffuse"}}};
    testing::expectInputError([&] { parseSceneFile(bare.dump(), "lacquer.json"); },
                              {"lacquer.json: materials[0].clearcoat: ", "needs a coat"});
}

} // namespace
} // namespace glint::scene
