#pragma once
// Procedural geometry for tracer tests: tessellated spheres (closed meshes with shared edges, so
// a leak through an edge shows up), a ground grid, and a soup of random thin triangles, spread
// over several instances with transforms; an alpha-masked quad over a floor.

#include "scene/scene.hpp"

#include <glm/gtc/matrix_transform.hpp>
#include <numbers>
#include <random>

inline glint::scene::Mesh tessellatedSphere(int rings, int segments) {
    glint::scene::Mesh mesh;
    for (int r = 0; r <= rings; ++r)
        for (int s = 0; s <= segments; ++s) {
            const float theta = std::numbers::pi_v<float> * r / rings;
            const float phi = 2.0f * std::numbers::pi_v<float> * s / segments;
            const glm::vec3 p(std::sin(theta) * std::cos(phi), std::cos(theta),
                              std::sin(theta) * std::sin(phi));
            mesh.positions.push_back(p);
            mesh.normals.push_back(p);
        }
    for (int r = 0; r < rings; ++r)
        for (int s = 0; s < segments; ++s) {
            const unsigned a = r * (segments + 1) + s, b = a + segments + 1;
            mesh.triangles.push_back({a, b, a + 1});
            mesh.triangles.push_back({a + 1, b, b + 1});
        }
    return mesh;
}

inline glint::scene::Mesh groundGrid(int cells, float size) {
    glint::scene::Mesh mesh;
    for (int z = 0; z <= cells; ++z)
        for (int x = 0; x <= cells; ++x) {
            mesh.positions.emplace_back(size * (float(x) / cells - 0.5f), 0.0f,
                                        size * (float(z) / cells - 0.5f));
            mesh.normals.emplace_back(0.0f, 1.0f, 0.0f);
        }
    for (int z = 0; z < cells; ++z)
        for (int x = 0; x < cells; ++x) {
            const unsigned a = z * (cells + 1) + x, b = a + cells + 1;
            mesh.triangles.push_back({a, b, a + 1});
            mesh.triangles.push_back({a + 1, b, b + 1});
        }
    return mesh;
}

inline glint::scene::Mesh triangleSoup(int count, std::uint32_t seed) {
    glint::scene::Mesh mesh;
    std::mt19937 random(seed);
    std::uniform_real_distribution<float> centre(-4.0f, 4.0f), offset(-0.6f, 0.6f);
    for (int t = 0; t < count; ++t) {
        const glm::vec3 c(centre(random), 0.5f + 0.3f * (centre(random) + 4.0f), centre(random));
        for (int k = 0; k < 3; ++k) {
            mesh.positions.push_back(c + glm::vec3(offset(random), offset(random), offset(random)));
            mesh.normals.emplace_back(0.0f, 1.0f, 0.0f);
        }
        mesh.triangles.push_back({3u * t, 3u * t + 1, 3u * t + 2});
    }
    return mesh;
}

inline glint::scene::Scene tracerTestScene() {
    glint::scene::Scene scene;
    scene.name = "tracer-test";
    scene.meshes = {tessellatedSphere(24, 48), groundGrid(40, 12.0f), triangleSoup(3000, 11)};
    scene.materials.resize(1);
    std::mt19937 random(5);
    std::uniform_real_distribution<float> position(-4.0f, 4.0f), radius(0.2f, 0.9f);
    for (int i = 0; i < 12; ++i) {
        const float r = radius(random);
        glm::mat4 transform =
            glm::translate(glm::mat4(1.0f), glm::vec3(position(random), r, position(random)));
        scene.instances.push_back({0, glm::scale(transform, glm::vec3(r))});
    }
    scene.instances.push_back({1, glm::mat4(1.0f)});
    scene.instances.push_back({2, glm::mat4(1.0f)});
    scene.camera.position = {0.0f, 3.0f, 9.0f};
    scene.camera.target = {0.0f, 0.5f, 0.0f};
    return scene;
}

// A 2 m black square at height 1 over a floor of albedo 0.8 (y = 0), alpha-masked by a 4 x 1
// texture whose left two texels are transparent: the holes cover x < -0.25 (u = (x + 1) / 2
// below 0.375, where the bilinear lookup reads only transparent texels), the surface x > 0.25.
// Lit by a directional light of irradiance 2 straight down, in a black world: the floor is
// 0.8 / pi * 2 where lit, and being black the quad bounces no light.
inline glint::scene::Scene maskedQuadOverFloor() {
    using namespace glint::scene;
    Scene s;
    s.environment.kind = EnvironmentKind::Constant;
    s.environment.constant = glm::vec3(0.0f);
    Mesh quad = groundGrid(1, 2.0f);
    for (const glm::vec3& p : quad.positions)
        quad.uvs.emplace_back((p.x + 1.0f) / 2.0f, (p.z + 1.0f) / 2.0f);
    quad.material = 1;
    s.meshes = {groundGrid(2, 100.0f), quad};
    s.materials.resize(2);
    for (Material& m : s.materials)
        m.layers = {MaterialLayer{}};
    s.materials[0].layers[0].albedo = glm::vec3(0.8f);
    s.materials[1].layers[0].albedo = glm::vec3(0.0f);
    s.materials[1].alphaCutoff = 0.5f;
    s.materials[1].textures.baseColor = 0;
    s.textures = {{"mask", 4, 1, 4, false, {1, 1, 1, 0, 1, 1, 1, 0, 1, 1, 1, 1, 1, 1, 1, 1}}};
    s.instances = {{0, glm::mat4(1.0f)},
                   {1, glm::translate(glm::mat4(1.0f), glm::vec3(0.0f, 1.0f, 0.0f))}};
    PunctualLight sun;
    sun.kind = LightKind::Directional;
    sun.direction = {0.0f, -1.0f, 0.0f};
    sun.intensity = glm::vec3(2.0f);
    s.lights = {sun};
    return s;
}
