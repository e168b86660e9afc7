#include "shading/scene_data.hpp"

#include "shading/color.glsl"
#include "shading/material_from_scene.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace glint::shading {

static_assert(sizeof(TriangleData) == 160 && sizeof(MaterialTextures) == 48 &&
                  sizeof(TextureInfo) == 16 && sizeof(LocalLight) == 64 &&
                  sizeof(SceneLights) == 128,
              "must match the std430 layouts of scene_layout.glsl");
static_assert(sizeof(TriangleData) == kTriangleDataTexels * 16 &&
                  sizeof(Material) == kMaterialTexels * 16 &&
                  sizeof(MaterialTextures) == kMaterialTexturesTexels * 16 &&
                  sizeof(LocalLight) == kLocalLightTexels * 16,
              "the texel buffers read these records as whole vec4s");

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
        const float cutoff = material.alphaBlend ? -1.0f : material.alphaCutoff;
        data.materialTextures.push_back(
            {glm::ivec4(t.baseColor, t.roughness, t.metalness, t.normal),
             glm::ivec4(t.emission, t.clearcoat, t.clearcoatRoughness, material.clearcoat ? 1 : 0),
             glm::vec4(t.normalScale, material.doubleSided ? 1.0f : 0.0f, cutoff, material.alpha)});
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

// Selection weight of each local light: its power over pi (a one-sided emitter of radiance L
// and area A sends pi L A; a point light of intensity I sends 4 pi I; a directional light is
// weighed by what crosses the scene's bounding sphere).
float punctualWeight(const scene::PunctualLight& light, float sceneRadius) {
    const float intensity = luminance(light.intensity);
    switch (light.kind) {
    case scene::LightKind::Point:
        return 4.0f * intensity;
    case scene::LightKind::Spot:
        return 2.0f * (1.0f - std::cos(glm::radians(light.outerConeDegrees))) * intensity;
    case scene::LightKind::Directional:
        return sceneRadius * sceneRadius * intensity;
    }
    return 0.0f;
}

LocalLight punctualRecord(const scene::PunctualLight& light) {
    const float kinds[] = {kLightPoint, kLightSpot, kLightDirectional};
    const bool spot = light.kind == scene::LightKind::Spot;
    return {
        glm::vec4(light.intensity, spot ? std::cos(glm::radians(light.innerConeDegrees)) : 0.0f),
        glm::vec4(0.0f, -1.0f, 0.0f, kinds[static_cast<int>(light.kind)]),
        glm::vec4(light.position, light.range),
        glm::vec4(glm::normalize(light.direction),
                  spot ? std::cos(glm::radians(light.outerConeDegrees)) : 0.0f)};
}

// Per material: the mean colour of its emission texture as the shaders read it, 1 without one.
std::vector<glm::vec3> emissionTextureMeans(const scene::Scene& scene, const SceneData& data) {
    std::vector<glm::vec3> means;
    for (const scene::Material& material : scene.materials) {
        glm::dvec3 sum(1.0);
        if (const int index = material.textures.emission; index >= 0) {
            const glm::uvec4 placement = data.textures[std::size_t(index)].placement;
            const std::size_t texels = std::size_t(placement.y) * placement.z;
            sum = glm::dvec3(0.0);
            for (std::size_t p = 0; p < texels; ++p)
                sum += glm::dvec3(data.texels[placement.x + p]);
            sum /= double(std::max<std::size_t>(texels, 1));
        }
        means.emplace_back(sum);
    }
    return means;
}

void addLocalLights(const scene::Scene& scene, SceneData& data) {
    const std::vector<glm::vec3> textureMeans = emissionTextureMeans(scene, data);
    double total = 0.0;
    std::vector<double> cumulative;
    const auto add = [&](const LocalLight& light, float weight) {
        data.localLights.push_back(light);
        total += weight;
        cumulative.push_back(total);
    };
    for (std::uint32_t t = 0; t < data.triangles.size(); ++t) {
        TriangleData& triangle = data.triangles[t];
        const scene::Material& material = scene.materials[std::size_t(triangle.info.x)];
        const glm::vec3 a(triangle.position0), b(triangle.position1), c(triangle.position2);
        const float area = 0.5f * glm::length(glm::cross(b - a, c - a));
        // A textured emitter is weighed by its texture's mean: any weight that is positive
        // wherever the triangle emits keeps the estimate unbiased.
        const float power =
            area * luminance(material.emission * textureMeans[std::size_t(triangle.info.x)]);
        if (power <= 0.0f)
            continue;
        triangle.info.y = float(data.localLights.size());
        add({glm::vec4(material.emission, area),
             glm::vec4(0.0f, float(t), material.doubleSided ? 1.0f : 0.0f, kLightTriangle),
             glm::vec4(0.0f), glm::vec4(0.0f)},
            power);
    }
    const float sceneRadius = 0.5f * scene.worldBounds().extent();
    data.lights.punctual.x = float(data.localLights.size());
    for (const scene::PunctualLight& light : scene.lights)
        if (const float weight = punctualWeight(light, sceneRadius); weight > 0.0f)
            add(punctualRecord(light), weight);
    data.lights.punctual.y = float(data.localLights.size()) - data.lights.punctual.x;
    for (std::size_t i = 0; i < data.localLights.size(); ++i)
        data.localLights[i].info.x =
            i + 1 == data.localLights.size() ? 1.0f : float(cumulative[i] / total);
}

SceneLights makeLights(const scene::Scene& scene, std::size_t localCount) {
    SceneLights lights{};
    const float distant = localCount > 0 ? 0.5f : 1.0f;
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
        glm::vec4(distant, sunShare, float(localCount),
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
    addLocalLights(scene, data);
    const glm::vec4 punctual = data.lights.punctual;
    data.lights = makeLights(scene, data.localLights.size());
    data.lights.punctual = punctual;
    if (data.localLights.empty()) // keeps the GPU buffer non-empty; never chosen (count 0)
        data.localLights.push_back(
            {glm::vec4(0.0f), glm::vec4(0.0f), glm::vec4(0.0f), glm::vec4(0.0f)});
    return data;
}

std::uint32_t sceneFeatures(const SceneData& data) {
    std::uint32_t features = 0;
    const auto uses = [&](bool used, std::uint32_t feature) {
        if (used)
            features |= feature;
    };
    for (const MaterialTextures& m : data.materialTextures) {
        uses(m.textures.x >= 0, kUsesBaseColorTexture);
        uses(m.textures.y >= 0, kUsesRoughnessTexture);
        uses(m.textures.z >= 0, kUsesMetalnessTexture);
        uses(m.textures.w >= 0, kUsesNormalTexture);
        uses(m.coatAndEmission.x >= 0, kUsesEmissionTexture);
        uses(m.coatAndEmission.y >= 0, kUsesClearcoatTexture);
        uses(m.coatAndEmission.z >= 0, kUsesClearcoatRoughnessTexture);
        uses(m.options.z != 0.0f, kUsesAlpha);
    }
    for (const Material& m : data.materials)
        uses(materialIsTransmissive(m), kUsesGlass);
    uses(data.lights.probabilities.z > 0.5f, kUsesLocalLights);
    uses(data.lights.probabilities.y > 0.0f, kUsesSun);
    uses(data.lights.probabilities.w > 0.5f, kUsesGradientSky);
    return features;
}

} // namespace glint::shading
