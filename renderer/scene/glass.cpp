#include "scene/assembly.hpp"
#include "scene/builtin_scenes.hpp"
#include "scene/materials.hpp"
#include "scene/random.hpp"
#include "scene/shapes.hpp"
#include "scene/texture_gen.hpp"

#include <glm/gtc/matrix_transform.hpp>

namespace glint::scene {

namespace {

constexpr float kGlassSphereRadius = 0.45f;

// Absorption coefficients (1/m) of a random hue: light crossing half a metre keeps between about
// 5% and 90% per channel.
glm::vec3 randomTint(Pcg32& random) {
    return {random.uniform(0.2f, 6.0f), random.uniform(0.2f, 6.0f), random.uniform(0.2f, 6.0f)};
}

glm::vec3 jitter(Pcg32& random) {
    return {random.uniform(-0.05f, 0.05f), 0.0f, random.uniform(-0.05f, 0.05f)};
}

void place(Scene& scene, const Mesh& mesh, Material material, const glm::mat4& transform) {
    addInstance(scene, addMesh(scene, mesh, addMaterial(scene, std::move(material))), transform);
}

// A plane turned upright (facing +z), then turned by `yawDegrees` about +y and moved to `at`.
glm::mat4 upright(const glm::vec3& at, float yawDegrees) {
    const glm::mat4 turned = glm::rotate(glm::translate(glm::mat4(1.0f), at),
                                         glm::radians(yawDegrees), glm::vec3(0, 1, 0));
    return glm::rotate(turned, glm::radians(90.0f), glm::vec3(1, 0, 0));
}

} // namespace

Scene makeGlass(std::uint32_t seed) {
    Scene scene;
    scene.name = "glass";
    Pcg32 random(seed);

    Material checker = diffuseMaterial("checker floor", glm::vec3(1.0f));
    checker.textures.baseColor = static_cast<int>(
        addTexture(scene, checkerTexture("checker", 256, 8, glm::vec3(0.8f), glm::vec3(0.15f))));
    place(scene, makePlane({20.0f, 20.0f}, 5.0f), checker, glm::mat4(1.0f));
    place(scene, makePlane({12.0f, 5.0f}), diffuseMaterial("back wall", glm::vec3(0.7f)),
          upright({0.0f, 2.5f, -3.0f}, 0.0f));

    const Mesh sphere = makeSphere(kGlassSphereRadius, 64, 32);
    const Material spheres[] = {
        glassMaterial("clear glass", 0.0f),
        glassMaterial("frosted glass", 0.3f),
        glassMaterial("diamond", 0.0f, 2.42f),
        glassMaterial("tinted glass A", 0.0f, 1.5f, randomTint(random)),
        glassMaterial("tinted glass B", 0.05f, 1.5f, randomTint(random)),
    };
    for (std::size_t i = 0; i < std::size(spheres); ++i) {
        const float x = (static_cast<float>(i) - 2.0f) * 1.2f;
        place(scene, sphere, spheres[i],
              placement(glm::vec3(x, kGlassSphereRadius, 0.0f) + jitter(random)));
    }

    // One random draw per statement: the order of evaluation of function arguments is
    // unspecified, and the scene must not depend on the compiler.
    const glm::vec3 blockTint = randomTint(random);
    place(scene, makeBox(glm::vec3(0.8f)), glassMaterial("clear block", 0.0f),
          placement(glm::vec3(-1.8f, 0.4f, -1.4f) + jitter(random), glm::radians(25.0f)));
    place(scene, makeBox(glm::vec3(0.7f, 1.0f, 0.7f)),
          glassMaterial("tinted block", 0.0f, 1.5f, blockTint),
          placement(glm::vec3(0.0f, 0.5f, -1.5f) + jitter(random), glm::radians(-15.0f)));
    place(scene, makeBox({1.2f, 0.6f, 0.15f}), glassMaterial("frosted slab", 0.25f),
          placement(glm::vec3(1.8f, 0.3f, -1.4f) + jitter(random), glm::radians(10.0f)));
    place(scene, makeCylinder(0.3f, 1.0f, 64),
          glassMaterial("glass cylinder", 0.0f, 1.5f, {1.5f, 0.4f, 0.2f}),
          placement(glm::vec3(3.0f, 0.5f, -0.6f) + jitter(random)));

    // Thin sheets: single planes that pass part of the diffusely scattered light to their back.
    const Mesh sheet = makePlane({1.0f, 1.4f});
    place(scene, sheet, translucentMaterial("paper sheet", glm::vec3(0.85f), 0.6f, 0.5f),
          upright(glm::vec3(-1.5f, 0.7f, 1.3f) + jitter(random), 20.0f));
    place(scene, sheet, translucentMaterial("red sheet", {0.8f, 0.1f, 0.1f}, 0.7f, 0.1f),
          upright(glm::vec3(0.0f, 0.7f, 1.5f) + jitter(random), 0.0f));
    place(scene, sheet, translucentMaterial("blue sheet", {0.1f, 0.2f, 0.8f}, 0.7f, 0.1f),
          upright(glm::vec3(1.5f, 0.7f, 1.3f) + jitter(random), -20.0f));

    scene.camera.position = {0.0f, 1.6f, 6.5f};
    scene.camera.target = {0.0f, 0.5f, -0.5f};
    scene.camera.verticalFovDegrees = 40.0f;
    Sun sun;
    sun.direction = glm::normalize(glm::vec3(-0.4f, 0.7f, 0.6f));
    scene.sun = sun;
    finishScene(scene);
    return scene;
}

} // namespace glint::scene
