#include "scene/assembly.hpp"
#include "scene/builtin_scenes.hpp"
#include "scene/materials.hpp"
#include "scene/shapes.hpp"
#include "scene/texture_gen.hpp"

#include <algorithm>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>

namespace glint::scene {

namespace {

constexpr int roughnessSteps = 9; // spheres per row: roughness 0, 1/8, ..., 1
constexpr float kShinySphereRadius = 0.35f;
constexpr float sphereSpacing = 0.8f;
constexpr int tilesPerTexture = 4;
constexpr float floorSize = 24.0f;
constexpr float floorTextureRepeat = 6.0f; // one texture spans 4 m: 1 m tiles

// Raised tiles with bevelled edges and grout lines, plus fine noise (heights in texture widths).
float tileHeight(const TileableNoise& noise, float u, float v) {
    const float fu = u * tilesPerTexture - std::floor(u * tilesPerTexture);
    const float fv = v * tilesPerTexture - std::floor(v * tilesPerTexture);
    const float edgeDistance = std::min({fu, 1.0f - fu, fv, 1.0f - fv});
    const float bevel = glm::smoothstep(0.0f, 0.08f, edgeDistance);
    return 0.004f * bevel + 0.0015f * noise.fractal(u, v, 5);
}

// The upper half steps through roughness in eight bands, the lower half is a noisy field, so
// reflections cross both sharp and gradual changes.
float wallRoughness(const TileableNoise& noise, float u, float v) {
    if (v < 0.5f)
        return (std::floor(u * 8.0f) + 0.5f) / 8.0f;
    return glm::smoothstep(0.3f, 0.7f, noise.fractal(u, v, 4));
}

void addRoughnessRow(Scene& scene, const Mesh& sphere, float z, const char* prefix,
                     Material (*make)(std::string, float)) {
    for (int i = 0; i < roughnessSteps; ++i) {
        const float roughness = static_cast<float>(i) / (roughnessSteps - 1);
        const std::uint32_t material =
            addMaterial(scene, make(prefix + std::to_string(i), roughness));
        const float x = (static_cast<float>(i) - 0.5f * (roughnessSteps - 1)) * sphereSpacing;
        addInstance(scene, addMesh(scene, sphere, material), placement({x, kShinySphereRadius, z}));
    }
}

Material silver(std::string name, float roughness) {
    return metalMaterial(std::move(name), {0.95f, 0.93f, 0.88f}, roughness);
}

Material redPlastic(std::string name, float roughness) {
    return coatedDiffuseMaterial(std::move(name), {0.7f, 0.05f, 0.04f}, roughness);
}

} // namespace

Scene makeShiny(std::uint32_t seed) {
    Scene scene;
    scene.name = "shiny";
    const TileableNoise noise(seed, 16);

    Material tiles = coatedDiffuseMaterial("glossy tiles", {0.05f, 0.05f, 0.06f}, 0.05f);
    tiles.textures.normal = static_cast<int>(
        addTexture(scene, normalMapTexture(
                              "tile normals", 512, 512,
                              [&](float u, float v) { return tileHeight(noise, u, v); }, 1.0f)));
    addInstance(scene,
                addMesh(scene, makePlane({floorSize, floorSize}, floorTextureRepeat),
                        addMaterial(scene, tiles)),
                glm::mat4(1.0f));

    Material wall = metalMaterial("varying roughness metal", {0.91f, 0.92f, 0.92f}, 1.0f);
    wall.textures.roughness = static_cast<int>(
        addTexture(scene, roughnessTexture("wall roughness", 512, 256, [&](float u, float v) {
                       return wallRoughness(noise, u, v);
                   })));
    // The plane faces +y; turned about x it stands upright, facing +z.
    const glm::mat4 upright = glm::rotate(glm::translate(glm::mat4(1.0f), {0.0f, 2.0f, -2.5f}),
                                          glm::radians(90.0f), glm::vec3(1, 0, 0));
    addInstance(scene, addMesh(scene, makePlane({12.0f, 4.0f}), addMaterial(scene, wall)), upright);

    const Mesh sphere = makeSphere(kShinySphereRadius, 64, 32);
    addRoughnessRow(scene, sphere, 0.0f, "metal roughness step ", silver);
    addRoughnessRow(scene, sphere, -1.0f, "plastic roughness step ", redPlastic);

    scene.camera.position = {0.0f, 1.4f, 5.5f};
    scene.camera.target = {0.0f, 0.6f, -1.0f};
    scene.camera.verticalFovDegrees = 45.0f;
    Sun sun;
    sun.direction = glm::normalize(glm::vec3(0.6f, 0.55f, 0.35f));
    sun.irradiance = glm::vec3(3.0f, 2.85f, 2.6f);
    scene.sun = sun;
    finishScene(scene);
    return scene;
}

} // namespace glint::scene
