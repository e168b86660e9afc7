// Layer bake-down (renderer/shading/bake/): fits, their reported errors, determinism, and the
// scene file round trip of baked scenes.

#include "core/error.hpp"
#include "scene/content_hash.hpp"
#include "scene/loader.hpp"
#include "scene/scene_file.hpp"
#include "scene/scene_writer.hpp"
#include "shading/bake/bake_scene.hpp"
#include "test_materials.hpp"

#include <gtest/gtest.h>

namespace glint::shading::bake {
namespace {

using testing::coatLayer;
using testing::diffuseLayer;

// Elevations the albedo is checked at: indices into kViewElevationsDegrees (0, 45, 75 degrees).
constexpr std::array<std::size_t, 3> kCheckedViews{0, 2, 4};

scene::Material stackOf(std::string name, std::vector<scene::MaterialLayer> layers) {
    scene::Material material;
    material.name = std::move(name);
    material.layers = std::move(layers);
    return material;
}

constexpr glm::vec3 kLacquerAbsorption{10.0f, 25.0f, 60.0f}; // 1/m, over 1 cm: amber

// A varnish over a tinted, rougher lacquer over a coloured base: the two coat lobes differ in
// width and index, so one coat cannot reproduce both exactly.
scene::Material coatOverCoatOverDiffuse() {
    scene::Material material = stackOf(
        "lacquered wood", {coatLayer(0.1f), coatLayer(0.4f, 2.0f, 0.8f, kLacquerAbsorption, 0.01f),
                           diffuseLayer({0.6f, 0.3f, 0.15f})});
    material.emission = glm::vec3(0.25f);
    material.textures.baseColor = 0;
    return material;
}

TEST(Bake, StackWithinTheLimitIsReturnedUnchanged) {
    const scene::Material full =
        stackOf("plastic", {coatLayer(0.2f), diffuseLayer(glm::vec3(0.5f))});
    const BakeResult result = bakeMaterial(full, {});
    EXPECT_FALSE(result.fitted);
    EXPECT_EQ(result.layersBefore, 2u);
    EXPECT_EQ(result.layersAfter, 2u);
    EXPECT_EQ(result.error.relativeL2, 0.0f);
    EXPECT_EQ(result.error.relativeAlbedo, 0.0f);
    scene::Scene a, b;
    a.materials = {full};
    b.materials = {result.material};
    EXPECT_EQ(scene::contentHash(a), scene::contentHash(b));
}

TEST(Bake, ATexturedClearcoatIsKeptAndAPlainOneFittedIntoAnUnmarkedCoat) {
    scene::Material full = coatOverCoatOverDiffuse();
    full.clearcoat = true;
    full.textures.clearcoat = 1;
    const BakeResult kept = bakeMaterial(full, {});
    EXPECT_FALSE(kept.fitted) << "one fitted coat cannot follow the clearcoat's texture";
    EXPECT_EQ(kept.layersAfter, 3u);
    full.textures.clearcoat = -1;
    const BakeResult fitted = bakeMaterial(full, {});
    EXPECT_TRUE(fitted.fitted);
    EXPECT_EQ(fitted.layersAfter, 2u);
    EXPECT_FALSE(fitted.material.clearcoat) << "the fitted coat stands for both coats";
}

TEST(Bake, ThreeLayersBakeToTwoWithinTheMeasuredError) {
    const scene::Material full = coatOverCoatOverDiffuse();
    const BakeResult result = bakeMaterial(full, {});
    ASSERT_TRUE(result.fitted);
    EXPECT_EQ(result.layersBefore, 3u);
    EXPECT_EQ(result.layersAfter, 2u);
    EXPECT_EQ(result.material.layers.front().kind, scene::LayerKind::DielectricCoat);
    EXPECT_EQ(result.material.layers.back().kind, scene::LayerKind::Diffuse);
    // Measured 0.0068 and 0.0046 (renderer/shading/README.md, "Bake-down"): the model evaluates
    // every lobe with the outside directions, so the lacquer's lobe (F0 0.02 against the varnish)
    // is what one coat cannot reproduce, and it is faint. The bounds leave a factor of 3 to 4.
    EXPECT_LT(result.error.relativeL2, 0.02f);
    EXPECT_LT(result.error.relativeAlbedo, 0.02f);
    for (const std::size_t view : kCheckedViews) {
        const glm::vec3 difference =
            glm::abs(result.error.bakedAlbedo[view] - result.error.fullAlbedo[view]);
        EXPECT_LT(glm::max(difference.x, glm::max(difference.y, difference.z)), 0.01f)
            << "view " << kViewElevationsDegrees[view] << " degrees";
    }
    EXPECT_EQ(result.material.emission, full.emission);
    EXPECT_EQ(result.material.textures.baseColor, 0);
    EXPECT_EQ(result.material.name, full.name);
}

// A base alone cannot carry a coat's white reflection on top of a coloured base: the fit turns
// most of the base into a metal lobe (measured relative L2 0.27, albedo 0.043).
TEST(Bake, ABaseAloneIsAnHonestCompromise) {
    const BakeResult result = bakeMaterial(coatOverCoatOverDiffuse(), {1});
    ASSERT_EQ(result.layersAfter, 1u);
    EXPECT_LT(result.error.relativeL2, 0.35f);
    EXPECT_LT(result.error.relativeAlbedo, 0.1f);
}

TEST(Bake, TheFitIsDeterministic) {
    const BakeResult first = bakeMaterial(coatOverCoatOverDiffuse(), {});
    const BakeResult second = bakeMaterial(coatOverCoatOverDiffuse(), {});
    scene::Scene a, b;
    a.materials = {first.material};
    b.materials = {second.material};
    EXPECT_EQ(scene::contentHash(a), scene::contentHash(b));
    EXPECT_EQ(first.error.relativeL2, second.error.relativeL2);
}

TEST(Bake, InvalidInputIsAnInputError) {
    EXPECT_THROW(bakeMaterial(stackOf("coat only", {coatLayer(0.1f)}), {}), InputError);
    EXPECT_THROW(bakeMaterial(stackOf("empty", {}), {}), InputError);
    EXPECT_THROW(bakeMaterial(coatOverCoatOverDiffuse(), {0}), InputError);
}

void expectRoundTrip(const scene::Scene& scene) {
    const scene::Scene loaded =
        scene::parseSceneFile(scene::formatSceneFile(scene), "round-trip.json");
    EXPECT_EQ(scene::contentHashHex(loaded), scene::contentHashHex(scene)) << scene.name;
}

// The two large scenes (110k and 71k triangles) take about a second; under the sanitisers the
// small ones, which still cover inline textures and meshes, keep the test short.
TEST(SceneWriter, BuiltinScenesRoundTrip) {
    const std::vector<std::string> names =
        testing::kUnderSanitizers
            ? std::vector<std::string>{"cornell", "glass"}
            : std::vector<std::string>{"cornell", "picapica", "glass", "shiny"};
    for (const std::string& name : names)
        expectRoundTrip(scene::loadScene(name));
}

TEST(SceneWriter, BakedSceneRoundTrips) {
    scene::Scene full = scene::loadScene("cornell");
    full.materials.front() = coatOverCoatOverDiffuse();
    full.materials.front().textures.baseColor = -1; // the box has no textures
    std::vector<BakeResult> report;
    const scene::Scene baked = bakeScene(full, {}, report);
    ASSERT_EQ(report.size(), full.materials.size());
    EXPECT_EQ(baked.materials.front().layers.size(), 2u);
    EXPECT_NE(scene::contentHash(baked), scene::contentHash(full));
    expectRoundTrip(baked);
}

} // namespace
} // namespace glint::shading::bake
