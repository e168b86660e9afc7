#include "shading/scene_data.hpp"

#include "shading/color.glsl"
#include "shading/material_from_scene.hpp"

#include <cmath>
#include <numbers>

namespace glint::shading {

static_assert(sizeof(TriangleData) == 160 && sizeof(MaterialTextures) == 32 &&
                  sizeof(TextureInfo) == 16 && sizeof(EmissiveTriangle) == 32 &&
                  sizeof(SceneLights) == 112,
              "must match the std430 layouts of scene_layout.glsl");

namespace {

void addTriangles(const scene::Scene& scene, const accel::WorldTriangles& world, SceneData& data) {
    data.triangles.reserve(world.size());
    for (std::uint32_t i = 0; i < scene.instances.size(); ++i) {
        const scene::Instance& instance = scene.instances[i];
        const scene::Mesh& mesh = scene.meshes[instance.mesh];
        const glm::mat3 normalMatrix = glm::transpose(glm::inverse(glm::mat3(instance.transform)));
        data.instanceFirstTriangle.push_back(static_cast<std::uint32_t>(data.triangles.size()));
        for (std::uint32_t t = 0; t < mesh.triangles.size(); ++t) {
            const std::size_t worldIndex = data.triangles.size();
            const glm::vec3 p0 = world.vertex(worldIndex, 0), p1 = world.vertex(worldIndex, 1),
                            p2 = world.vertex(worldIndex, 2);
            const glm::vec3 faceNormal = glm::cross(p1 - p0, p2 - p0);
            glm::vec4 position[3], normal[3], tangent[3];
            for (int c = 0; c < 3; ++c) {
                const std::uint32_t v = mesh.triangles[t][c];
                const glm::vec2 uv = mesh.uvs.empty() ? glm::vec2(0.0f) : mesh.uvs[v];
                position[c] = glm::vec4(world.vertex(worldIndex, c), uv.x);
                glm::vec3 n = mesh.normals.empty() ? faceNormal : normalMatrix * mesh.normals[v];
                const float length = glm::length(n);
                n = length > 0.0f ? n / length : glm::vec3(0.0f, 1.0f, 0.0f);
                normal[c] = glm::vec4(n, uv.y);
                tangent[c] =
                    mesh.tangents.empty()
                        ? glm::vec4(0.0f)
                        : glm::vec4(glm::mat3(instance.transform) * glm::vec3(mesh.tangents[v]),
                                    mesh.tangents[v].w < 0.0f ? -1.0f : 1.0f);
            }
            data.triangles.push_back({position[0], position[1], position[2], normal[0], normal[1],
                                      normal[2], tangent[0], tangent[1], tangent[2],
                                      glm::vec4(float(mesh.material), -1.0f, float(i), 0.0f)});
        }
    }
}

void addMaterialsAndTextures(const scene::Scene& scene, SceneData& data) {
    for (const scene::Material& material : scene.materials) {
        data.materials.push_back(toShadingMaterial(material));
        const scene::MaterialTextures& t = material.textures;
        data.materialTextures.push_back(
            {glm::ivec4(t.baseColor, t.roughness, t.metalness, t.normal),
             glm::vec4(t.normalScale, material.doubleSided ? 1.0f : 0.0f, 0.0f, 0.0f)});
    }
    for (const scene::TextureImage& texture : scene.textures) {
        data.textures.push_back({glm::uvec4(static_cast<std::uint32_t>(data.texels.size()),
                                            texture.width, texture.height, texture.channels)});
        for (int p = 0; p < texture.width * texture.height; ++p) {
            glm::vec4 texel(0.0f, 0.0f, 0.0f, 1.0f);
            for (int c = 0; c < texture.channels; ++c)
                texel[c] = texture.texels[std::size_t(p) * texture.channels + c];
            if (texture.channels == 1)
                texel = glm::vec4(texel.x, texel.x, texel.x, 1.0f);
            data.texels.push_back(texel);
        }
    }
    if (data.texels.empty())
        data.texels.emplace_back(0.0f); // keeps the GPU buffer non-empty
}

void addEmissive(const scene::Scene& scene, SceneData& data) {
    double total = 0.0;
    std::vector<double> cumulative;
    for (std::uint32_t t = 0; t < data.triangles.size(); ++t) {
        TriangleData& triangle = data.triangles[t];
        const scene::Material& material = scene.materials[std::size_t(triangle.info.x)];
        const glm::vec3 a(triangle.position0), b(triangle.position1), c(triangle.position2);
        const float area = 0.5f * glm::length(glm::cross(b - a, c - a));
        if (luminance(material.emission) <= 0.0f || area <= 0.0f)
            continue;
        triangle.info.y = float(data.emissive.size());
        data.emissive.push_back(
            {glm::vec4(material.emission, area),
             glm::vec4(0.0f, float(t), material.doubleSided ? 1.0f : 0.0f, 0.0f)});
        total += area * luminance(material.emission);
        cumulative.push_back(total);
    }
    for (std::size_t i = 0; i < data.emissive.size(); ++i)
        data.emissive[i].info.x =
            i + 1 == data.emissive.size() ? 1.0f : float(cumulative[i] / total);
    if (data.emissive.empty())
        data.emissive.push_back({glm::vec4(0.0f), glm::vec4(0.0f)}); // never selected: count 0
}

SceneLights makeLights(const scene::Scene& scene, std::size_t emissiveCount) {
    SceneLights lights{};
    const float distant = emissiveCount > 0 ? 0.5f : 1.0f;
    float sunShare = 0.0f;
    if (scene.sun) {
        const float radius = glm::radians(scene.sun->angularRadiusDegrees);
        const float cosMax = std::cos(radius);
        // A uniform disc of radiance L and angular radius r gives irradiance L pi sin^2 r.
        const float sinSquared = std::sin(radius) * std::sin(radius);
        lights.sunDirection = glm::vec4(glm::normalize(scene.sun->direction), cosMax);
        lights.sunRadiance =
            glm::vec4(scene.sun->irradiance / (std::numbers::pi_v<float> * sinSquared),
                      2.0f * std::numbers::pi_v<float> * (1.0f - cosMax));
        sunShare = 0.5f;
    }
    const scene::Environment& environment = scene.environment;
    lights.probabilities =
        glm::vec4(distant, sunShare, float(emissiveCount),
                  environment.kind == scene::EnvironmentKind::GradientSky ? 1.0f : 0.0f);
    lights.environment = glm::vec4(environment.constant, 0.0f);
    lights.skyZenith = glm::vec4(environment.zenith, 0.0f);
    lights.skyHorizon = glm::vec4(environment.horizon, 0.0f);
    lights.skyGround = glm::vec4(environment.ground, 0.0f);
    return lights;
}

} // namespace

SceneData buildSceneData(const scene::Scene& scene, const accel::WorldTriangles& triangles) {
    SceneData data;
    addTriangles(scene, triangles, data);
    addMaterialsAndTextures(scene, data);
    addEmissive(scene, data);
    const bool hasEmissive = !(data.emissive.size() == 1 && data.emissive[0].emission.w == 0.0f);
    data.lights = makeLights(scene, hasEmissive ? data.emissive.size() : 0);
    return data;
}

} // namespace glint::shading
