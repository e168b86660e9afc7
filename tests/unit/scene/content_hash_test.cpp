#include "core/hash.hpp"
#include "scene/builtin_scenes.hpp"
#include "scene/content_hash.hpp"
#include "scene/scene_file.hpp"
#include "scene_checks.hpp"

#include <cmath>
#include <functional>
#include <gtest/gtest.h>
#include <set>

namespace glint::scene {
namespace {

TEST(ContentHasher, IsOrderAndSplitSensitive) {
    EXPECT_NE(ContentHasher().add(1u).add(2u).value(), ContentHasher().add(2u).add(1u).value());
    EXPECT_NE(ContentHasher().add("ab").add("c").value(),
              ContentHasher().add("a").add("bc").value());
    EXPECT_NE(ContentHasher().add(0.0f).value(), ContentHasher().add(-0.0f).value());
    EXPECT_EQ(ContentHasher().add("glint").value(), ContentHasher().add("glint").value());
}

TEST(ContentHasher, HexHasSixteenDigits) {
    EXPECT_EQ(hashHex(0x0123456789abcdefull), "0123456789abcdef");
    EXPECT_EQ(hashHex(0), "0000000000000000");
}

TEST(ContentHash, SceneBuiltTwiceIndependentlyHashesTheSame) {
    EXPECT_EQ(contentHashHex(makePicapica(3)), contentHashHex(makePicapica(3)));
    const std::filesystem::path file = testing::sceneDirectory / "showcase.json";
    EXPECT_EQ(contentHash(loadSceneFile(file)), contentHash(loadSceneFile(file)));
    EXPECT_EQ(contentHashHex(makeCornell()).size(), 16u);
}

TEST(ContentHash, NamesDoNotChangeIt) {
    Scene scene = makeCornell();
    const std::uint64_t original = contentHash(scene);
    scene.name = "renamed";
    scene.meshes[0].name = "renamed";
    scene.materials[0].name = "renamed";
    EXPECT_EQ(contentHash(scene), original);
}

float nudged(float v) {
    return std::nextafter(v, 1e9f);
}

// Every kind of input, changed by the smallest step, must change the hash, and no two changes
// may collide.
TEST(ContentHash, EveryKindOfInputChangesIt) {
    const Scene base = loadSceneFile(testing::sceneDirectory / "showcase.json");
    ASSERT_TRUE(base.sun.has_value());
    ASSERT_FALSE(base.camera.path.empty());
    ASSERT_FALSE(base.textures.empty());
    ASSERT_FALSE(base.meshes[0].tangents.empty());
    const std::vector<std::pair<const char*, std::function<void(Scene&)>>> changes = {
        {"position",
         [](Scene& s) { s.meshes[1].positions[3].y = nudged(s.meshes[1].positions[3].y); }},
        {"normal", [](Scene& s) { s.meshes[1].normals[0].x = nudged(s.meshes[1].normals[0].x); }},
        {"tangent", [](Scene& s) { s.meshes[0].tangents[0].w = -s.meshes[0].tangents[0].w; }},
        {"uv", [](Scene& s) { s.meshes[1].uvs[2].x = nudged(s.meshes[1].uvs[2].x); }},
        {"triangle",
         [](Scene& s) { std::swap(s.meshes[1].triangles[0].x, s.meshes[1].triangles[0].y); }},
        {"mesh material", [](Scene& s) { s.meshes[1].material = 3; }},
        {"instance mesh", [](Scene& s) { s.instances[1].mesh = 3; }},
        {"instance transform",
         [](Scene& s) { s.instances[1].transform[3].x = nudged(s.instances[1].transform[3].x); }},
        {"layer kind", [](Scene& s) { s.materials[0].layers[1].kind = LayerKind::Dielectric; }},
        {"roughness",
         [](Scene& s) {
             s.materials[0].layers[0].roughness = nudged(s.materials[0].layers[0].roughness);
         }},
        {"ior",
         [](Scene& s) { s.materials[0].layers[0].ior = nudged(s.materials[0].layers[0].ior); }},
        {"f0",
         [](Scene& s) {
             s.materials[2].layers[0].conductorF0.z =
                 nudged(s.materials[2].layers[0].conductorF0.z);
         }},
        {"complex ior flag", [](Scene& s) { s.materials[3].layers[0].complexIor = false; }},
        {"eta",
         [](Scene& s) {
             s.materials[3].layers[0].conductorEta.y =
                 nudged(s.materials[3].layers[0].conductorEta.y);
         }},
        {"k",
         [](Scene& s) {
             s.materials[3].layers[0].conductorK.x = nudged(s.materials[3].layers[0].conductorK.x);
         }},
        {"albedo",
         [](Scene& s) {
             s.materials[0].layers[1].albedo.y = nudged(s.materials[0].layers[1].albedo.y);
         }},
        {"translucency",
         [](Scene& s) {
             s.materials[5].layers[1].translucency = nudged(s.materials[5].layers[1].translucency);
         }},
        {"metalness", [](Scene& s) { s.materials[0].layers[1].metalness = nudged(0.0f); }},
        {"coverage",
         [](Scene& s) {
             s.materials[1].layers[0].coverage = nudged(s.materials[1].layers[0].coverage);
         }},
        {"absorption",
         [](Scene& s) {
             s.materials[4].layers[0].absorption.z = nudged(s.materials[4].layers[0].absorption.z);
         }},
        {"thickness",
         [](Scene& s) {
             s.materials[5].layers[0].thickness = nudged(s.materials[5].layers[0].thickness);
         }},
        {"layer count",
         [](Scene& s) { s.materials[0].layers.erase(s.materials[0].layers.begin()); }},
        {"emission",
         [](Scene& s) { s.materials[6].emission.x = nudged(s.materials[6].emission.x); }},
        {"texture slot", [](Scene& s) { s.materials[1].textures.baseColor = 1; }},
        {"normal scale",
         [](Scene& s) {
             s.materials[0].textures.normalScale = nudged(s.materials[0].textures.normalScale);
         }},
        {"double sided", [](Scene& s) { s.materials[6].doubleSided = true; }},
        {"texel",
         [](Scene& s) { s.textures[0].texels[1234] = nudged(s.textures[0].texels[1234]); }},
        {"texture srgb", [](Scene& s) { s.textures[1].srgb = true; }},
        {"texture shape",
         [](Scene& s) {
             s.textures[2].width /= 2;
             s.textures[2].height *= 2;
         }},
        {"camera position", [](Scene& s) { s.camera.position.z = nudged(s.camera.position.z); }},
        {"camera target", [](Scene& s) { s.camera.target.x = nudged(s.camera.target.x); }},
        {"camera up", [](Scene& s) { s.camera.up.x = nudged(s.camera.up.x); }},
        {"field of view",
         [](Scene& s) { s.camera.verticalFovDegrees = nudged(s.camera.verticalFovDegrees); }},
        {"camera key time",
         [](Scene& s) { s.camera.path[1].time = nudged(s.camera.path[1].time); }},
        {"camera key position",
         [](Scene& s) { s.camera.path[2].position.y = nudged(s.camera.path[2].position.y); }},
        {"sun direction", [](Scene& s) { s.sun->direction.x = nudged(s.sun->direction.x); }},
        {"sun radius",
         [](Scene& s) { s.sun->angularRadiusDegrees = nudged(s.sun->angularRadiusDegrees); }},
        {"sun irradiance", [](Scene& s) { s.sun->irradiance.y = nudged(s.sun->irradiance.y); }},
        {"no sun", [](Scene& s) { s.sun.reset(); }},
        {"environment kind", [](Scene& s) { s.environment.kind = EnvironmentKind::Constant; }},
        {"sky zenith", [](Scene& s) { s.environment.zenith.z = nudged(s.environment.zenith.z); }},
        {"sky ground", [](Scene& s) { s.environment.ground.x = nudged(s.environment.ground.x); }},
        {"constant colour",
         [](Scene& s) { s.environment.constant.x = nudged(s.environment.constant.x); }},
        {"extra instance", [](Scene& s) { s.instances.push_back(s.instances[0]); }},
        {"alpha mask", [](Scene& s) { s.materials[0].alphaCutoff = 0.5f; }},
        {"alpha mask and alpha",
         [](Scene& s) {
             s.materials[0].alphaCutoff = 0.5f;
             s.materials[0].alpha = 0.75f;
         }},
        {"point light", [](Scene& s) { s.lights.push_back(PunctualLight{}); }},
        {"point light intensity",
         [](Scene& s) {
             s.lights.push_back(PunctualLight{});
             s.lights[0].intensity.y = 2.0f;
         }},
        {"spot light",
         [](Scene& s) {
             s.lights.push_back(PunctualLight{});
             s.lights[0].kind = LightKind::Spot;
         }},
    };
    std::set<std::uint64_t> seen = {contentHash(base)};
    for (const auto& [what, change] : changes) {
        Scene changed = base;
        change(changed);
        EXPECT_TRUE(seen.insert(contentHash(changed)).second) << what;
    }
}

} // namespace
} // namespace glint::scene
