// Scripted motion: key interpolation, posing a scene at a time, the content hash of a moving
// scene, motion in scene files and the built-in picapica.
#include "scene/builtin_scenes.hpp"
#include "scene/content_hash.hpp"
#include "scene/loader.hpp"
#include "scene/scene_file.hpp"
#include "scene/scene_writer.hpp"
#include "scene_checks.hpp"

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace glint::scene {
namespace {

using testing::expectInputError;
using testing::expectNear;

glm::vec3 moved(const glm::mat4& transform, const glm::vec3& p) {
    return glm::vec3(transform * glm::vec4(p, 1.0f));
}

MotionKey translationKey(float time, glm::vec3 translation) {
    return {time, Trs{.translation = translation}};
}

TEST(Motion, PosesInterpolateBetweenKeysAndHoldBeyondThem) {
    InstanceMotion motion;
    motion.keys = {translationKey(1.0f, glm::vec3(0.0f)), translationKey(3.0f, {2.0f, 0.0f, 4.0f})};
    expectNear(motion.poseAt(2.0f).translation, {1.0f, 0.0f, 2.0f});
    expectNear(motion.poseAt(2.5f).translation, {1.5f, 0.0f, 3.0f});
    expectNear(motion.poseAt(0.0f).translation, glm::vec3(0.0f));
    expectNear(motion.poseAt(9.0f).translation, {2.0f, 0.0f, 4.0f});
}

TEST(Motion, RotationsInterpolateAlongTheShortArc) {
    InstanceMotion motion;
    const glm::vec3 up(0.0f, 1.0f, 0.0f);
    motion.keys = {{0.0f, Trs{}},
                   {1.0f, Trs{.rotation = glm::angleAxis(glm::half_pi<float>(), up)}}};
    // Halfway: 45 degrees about +y takes +x to (cos 45, 0, -sin 45).
    const float half = std::sqrt(0.5f);
    expectNear(moved(motion.transformAt(0.5f), {1.0f, 0.0f, 0.0f}), {half, 0.0f, -half});
}

TEST(Motion, RepeatedMotionStartsOverAfterItsLastKey) {
    InstanceMotion motion;
    motion.keys = {translationKey(0.0f, glm::vec3(0.0f)), translationKey(1.0f, {0.0f, 1.0f, 0.0f}),
                   translationKey(2.0f, glm::vec3(0.0f))};
    motion.repeat = true;
    expectNear(motion.poseAt(2.25f).translation, motion.poseAt(0.25f).translation);
    expectNear(motion.poseAt(5.5f).translation, {0.0f, 0.5f, 0.0f});
    motion.repeat = false;
    expectNear(motion.poseAt(5.5f).translation, glm::vec3(0.0f));
}

TEST(Motion, TwoKeysAtOneTimeAreAStep) {
    InstanceMotion motion;
    motion.keys = {translationKey(1.0f, glm::vec3(0.0f)), translationKey(1.0f, {5.0f, 0.0f, 0.0f})};
    expectNear(motion.poseAt(0.999f).translation, glm::vec3(0.0f));
    expectNear(motion.poseAt(1.001f).translation, {5.0f, 0.0f, 0.0f});
}

TEST(Motion, TheKeyedPoseSitsBetweenThePlacementAndTheObject) {
    InstanceMotion motion;
    motion.outer = glm::translate(glm::mat4(1.0f), {5.0f, 0.0f, 0.0f});
    motion.inner = glm::scale(glm::mat4(1.0f), glm::vec3(2.0f));
    motion.keys = {translationKey(0.0f, {0.0f, 1.0f, 0.0f})};
    expectNear(moved(motion.transformAt(0.0f), {1.0f, 0.0f, 0.0f}), {7.0f, 1.0f, 0.0f});
}

Scene movingBoxScene() {
    Scene scene;
    scene.meshes.push_back({.name = "triangle",
                            .positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}},
                            .normals = {{0, 0, 1}, {0, 0, 1}, {0, 0, 1}},
                            .triangles = {{0, 1, 2}}});
    scene.materials.push_back({.name = "white", .layers = {MaterialLayer{}}});
    InstanceMotion motion;
    motion.keys = {translationKey(0.0f, glm::vec3(0.0f)), translationKey(1.0f, {3.0f, 0.0f, 0.0f})};
    scene.instances.push_back({0, motion.transformAt(0.0f), motion});
    scene.instances.push_back({0, glm::translate(glm::mat4(1.0f), {0.0f, 0.0f, -2.0f})});
    scene.camera.path = {{0.0f, {0.0f, 1.0f, 5.0f}, glm::vec3(0.0f)},
                         {1.0f, {2.0f, 1.0f, 5.0f}, glm::vec3(0.0f)}};
    return scene;
}

TEST(Motion, APosedSceneIsStillWithEverythingWhereItIsAtThatTime) {
    const Scene scene = movingBoxScene();
    EXPECT_TRUE(scene.hasMotion());
    const Scene posed = posedAt(scene, 0.5f);
    EXPECT_FALSE(posed.hasMotion());
    EXPECT_TRUE(posed.camera.path.empty());
    expectNear(moved(posed.instances[0].transform, glm::vec3(0.0f)), {1.5f, 0.0f, 0.0f});
    EXPECT_EQ(posed.instances[1].transform, scene.instances[1].transform);
    expectNear(posed.camera.position, {1.0f, 1.0f, 5.0f});
}

TEST(Motion, TheContentHashIsThatOfTheSceneAsItStands) {
    // The still image a reference holds does not depend on how things would move: a moving
    // scene hashes as its time-0 pose, and each posed time hashes differently.
    const Scene scene = movingBoxScene();
    Scene still = scene;
    for (Instance& instance : still.instances)
        instance.motion = {};
    EXPECT_EQ(contentHash(scene), contentHash(still));
    EXPECT_NE(contentHash(posedAt(scene, 0.5f)), contentHash(posedAt(scene, 0.25f)));
    EXPECT_NE(contentHash(posedAt(scene, 0.5f)), contentHash(scene));
}

TEST(Motion, PicapicaHasMovingAgentsThatStartWhereTheyStand) {
    const Scene scene = makePicapica(defaultSeed);
    std::size_t moving = 0;
    for (const Instance& instance : scene.instances) {
        if (!instance.moves())
            continue;
        ++moving;
        for (int column = 0; column < 4; ++column)
            expectNear(glm::vec3(instance.transformAt(0.0f)[column]),
                       glm::vec3(instance.transform[column]));
        EXPECT_GT(glm::length(moved(instance.transformAt(0.5f), glm::vec3(0.5f)) -
                              moved(instance.transform, glm::vec3(0.5f))),
                  0.1f);
    }
    EXPECT_EQ(moving, 3u);
}

TEST(Motion, SceneFilesScriptInstancesAndWriteThemBack) {
    const Scene scene = loadSceneFile(testing::sceneDirectory / "showcase.json");
    std::size_t moving = 0;
    for (const Instance& instance : scene.instances)
        moving += instance.moves();
    EXPECT_GE(moving, 2u); // the ball and the glTF box
    const Scene reread = parseSceneFile(formatSceneFile(scene), "round-trip.json");
    ASSERT_EQ(reread.instances.size(), scene.instances.size());
    for (std::size_t i = 0; i < scene.instances.size(); ++i)
        for (const float time : {0.0f, 0.7f, 1.5f, 3.2f})
            for (int column = 0; column < 4; ++column)
                expectNear(glm::vec3(reread.instances[i].transformAt(time)[column]),
                           glm::vec3(scene.instances[i].transformAt(time)[column]), 1e-4f);
}

TEST(Motion, BadMotionInAFileIsNamed) {
    using nlohmann::json;
    const auto sceneWith = [](json motion, const std::string& material) {
        return json{
            {"materials",
             {{{"name", "white"}, {"layers", {{{"kind", "diffuse"}}}}},
              {{"name", "lamp"}, {"layers", {{{"kind", "diffuse"}}}}, {"emission", {4, 4, 4}}}}},
            {"meshes", {{{"name", "ball"}, {"material", material}, {"sphere", {{"radius", 0.5}}}}}},
            {"instances", {{{"mesh", "ball"}, {"motion", motion}}}}}
            .dump();
    };
    const auto expectProblem = [&](json motion, const std::string& material,
                                   const std::string& where, const std::string& problem) {
        expectInputError([&] { parseSceneFile(sceneWith(motion, material), "moving.json"); },
                         {"moving.json: " + where + ": ", problem});
    };
    expectProblem({{"keys", {{{"time", 1}}, {{"time", 0.5}}}}}, "white",
                  "instances[0].motion.keys[1].time", "key times must not decrease");
    expectProblem({{"keys", {{{"time", 0}, {"spin", 1}}}}}, "white", "instances[0].motion.keys[0]",
                  "unknown key 'spin'");
    expectProblem({{"keys", json::array()}}, "white", "instances[0].motion.keys", "at least 1");
    expectProblem({{"keys", {{{"time", 0}}, {{"time", 1}, {"scale", 2}}}}}, "lamp",
                  "instances[0].motion", "an emissive instance cannot change its scale");
    // A growing ball that does not glow is fine.
    EXPECT_TRUE(
        parseSceneFile(sceneWith({{"keys", {{{"time", 0}}, {{"time", 1}, {"scale", 2}}}}}, "white"),
                       "moving.json")
            .hasMotion());
}

} // namespace
} // namespace glint::scene
