#pragma once
// Procedural geometry for tracer tests: tessellated spheres (closed meshes with shared edges, so
// a leak through an edge shows up), a ground grid, and a soup of random thin triangles, spread
// over several instances with transforms; an alpha-masked quad and a textured emitter over a
// floor.

#include "scene/scene.hpp"

#include <cmath>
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

// A 2 m black square (material 1) at height 1 over a floor of albedo 0.8 (y = 0), in a black
// world; the square's texture coordinates are u = (x + 1) / 2, v = (z + 1) / 2.
inline glint::scene::Scene squareOverFloor() {
    using namespace glint::scene;
    Scene s;
    s.environment.kind = EnvironmentKind::Constant;
    s.environment.constant = glm::vec3(0.0f);
    Mesh square = groundGrid(1, 2.0f);
    for (const glm::vec3& p : square.positions)
        square.uvs.emplace_back((p.x + 1.0f) / 2.0f, (p.z + 1.0f) / 2.0f);
    square.material = 1;
    s.meshes = {groundGrid(2, 100.0f), square};
    s.materials.resize(2);
    for (Material& m : s.materials)
        m.layers = {MaterialLayer{}};
    s.materials[0].layers[0].albedo = glm::vec3(0.8f);
    s.materials[1].layers[0].albedo = glm::vec3(0.0f);
    s.instances = {{0, glm::mat4(1.0f)},
                   {1, glm::translate(glm::mat4(1.0f), glm::vec3(0.0f, 1.0f, 0.0f))}};
    return s;
}

// The square alpha-masked by a 4 x 1 texture whose left two texels are transparent: the holes
// cover x < -0.25 (u below 0.375, where the bilinear lookup reads only transparent texels), the
// surface x > 0.25. Lit by a directional light of irradiance 2 straight down: the floor is
// 0.8 / pi * 2 where lit, and being black the quad bounces no light.
inline glint::scene::Scene maskedQuadOverFloor() {
    using namespace glint::scene;
    Scene s = squareOverFloor();
    s.materials[1].alphaCutoff = 0.5f;
    s.materials[1].textures.baseColor = 0;
    s.textures = {{"mask", 4, 1, 4, false, {1, 1, 1, 0, 1, 1, 1, 0, 1, 1, 1, 1, 1, 1, 1, 1}}};
    PunctualLight sun;
    sun.kind = LightKind::Directional;
    sun.direction = {0.0f, -1.0f, 0.0f};
    sun.intensity = glm::vec3(2.0f);
    s.lights = {sun};
    return s;
}

// The masked quad as a uniform alpha-blended sheet of alpha 0.3 (no texture).
inline glint::scene::Scene blendedSheetOverFloor() {
    glint::scene::Scene s = maskedQuadOverFloor();
    s.materials[1].alphaCutoff = 0.0f;
    s.materials[1].alphaBlend = true;
    s.materials[1].alpha = 0.3f;
    s.materials[1].textures.baseColor = -1;
    s.textures.clear();
    return s;
}

// The square as an emitter of radiance 3 whose emission is multiplied by a 2 x 1 texture:
// white texel on the left (x < 0), black on the right, read with bilinear wrapping, so that
// the emitted radiance is 3 * emitterTexture((x + 1) / 2). No other light.
inline glint::scene::Scene texturedEmitterOverFloor() {
    glint::scene::Scene s = squareOverFloor();
    s.materials[1].emission = glm::vec3(3.0f);
    s.materials[1].textures.emission = 0;
    s.textures = {{"halves", 2, 1, 3, false, {1, 1, 1, 0, 0, 0}}};
    return s;
}

// The texture of texturedEmitterOverFloor at u: bilinear between the texel centres 0.25 (1)
// and 0.75 (0), wrapping.
inline float emitterTexture(float u) {
    const float t = u - std::floor(u);
    return t < 0.25f ? 0.5f + 2.0f * t : t < 0.75f ? 1.0f - 2.0f * (t - 0.25f) : 2.0f * (t - 0.75f);
}

// Irradiance at (x, 0, z) on the floor from texturedEmitterOverFloor's panel, by the midpoint
// rule over the panel (cos theta cos theta' / r^2 = h^2 / r^4 for parallel planes h apart).
inline double texturedEmitterIrradiance(float x, float z) {
    constexpr int n = 800;
    constexpr double h = 1.0, cell = 2.0 / n;
    double sum = 0.0;
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
            const double px = -1.0 + (i + 0.5) * cell, pz = -1.0 + (j + 0.5) * cell;
            const double r2 = (px - x) * (px - x) + (pz - z) * (pz - z) + h * h;
            sum += 3.0 * emitterTexture(float((px + 1.0) / 2.0)) * h * h / (r2 * r2);
        }
    return sum * cell * cell;
}
