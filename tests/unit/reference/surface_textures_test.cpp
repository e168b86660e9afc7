// The shared surface function (shading/surface.glsl, here in its C++ build) applies each
// material texture to the parameter its slot names: emission, the clearcoat's coverage and
// roughness, and the roughness texture to every layer but a clearcoat.
#include "../accel/test_geometry.hpp"
#include "reference/cpu_integrator.hpp"

#include <gtest/gtest.h>

using namespace glint;

namespace {

// One quad whose material is clearcoat over a specular coat over a diffuse base: the roughness
// and emission textures are a 1 x 1 texture of (0.5, 0.25, 0.75), the clearcoat's one of
// (0.3, 0.6, 0.9).
scene::Scene texturedLacquerQuad(bool clearcoat) {
    scene::Scene s;
    scene::Mesh quad = groundGrid(1, 2.0f);
    for (const glm::vec3& p : quad.positions)
        quad.uvs.emplace_back(p.x, p.z);
    s.meshes = {quad};
    scene::Material material;
    material.layers.resize(3);
    material.layers[0].kind = material.layers[1].kind = scene::LayerKind::DielectricCoat;
    material.layers[0].roughness = 0.8f;
    material.layers[0].coverage = 0.9f;
    material.layers[1].roughness = 0.6f;
    material.layers[2].roughness = 0.4f;
    material.emission = glm::vec3(2.0f, 4.0f, 8.0f);
    material.clearcoat = clearcoat;
    scene::MaterialTextures& t = material.textures;
    t.roughness = t.emission = 0;
    if (clearcoat)
        t.clearcoat = t.clearcoatRoughness = 1;
    s.materials = {material};
    s.textures = {{"texel", 1, 1, 3, false, {0.5f, 0.25f, 0.75f}},
                  {"coat", 1, 1, 3, false, {0.3f, 0.6f, 0.9f}}};
    s.instances = {{0, glm::mat4(1.0f)}};
    return s;
}

shading::Surface surfaceOfQuad(const scene::Scene& scene) {
    const reference::RenderScene prepared(scene);
    return shading::surfaceOfTriangle(reference::viewOf(prepared), glm::vec3(0.0f, -1.0f, 0.0f), 0u,
                                      glm::vec2(0.25f, 0.25f));
}

} // namespace

TEST(SurfaceTextures, EmissionIsTheMaterialsTimesItsTexture) {
    const shading::Surface s = surfaceOfQuad(texturedLacquerQuad(false));
    EXPECT_EQ(s.emission, glm::vec3(1.0f, 1.0f, 6.0f));
}

TEST(SurfaceTextures, ClearcoatTexturesScaleTheClearcoatAndTheRoughnessTextureTheRest) {
    // Green is the roughness channels', red the clearcoat coverage's.
    const shading::Surface coated = surfaceOfQuad(texturedLacquerQuad(true));
    EXPECT_FLOAT_EQ(coated.material.layers[0].parameters.w, 0.9f * 0.3f);
    EXPECT_FLOAT_EQ(coated.material.layers[0].parameters.y, 0.8f * 0.6f)
        << "by the clearcoat roughness texture alone";
    EXPECT_FLOAT_EQ(coated.material.layers[1].parameters.y, 0.6f * 0.25f);
    EXPECT_FLOAT_EQ(coated.material.layers[2].parameters.y, 0.4f * 0.25f);
    // Not a clearcoat: the top coat is roughened like every layer and keeps its coverage.
    const shading::Surface plain = surfaceOfQuad(texturedLacquerQuad(false));
    EXPECT_FLOAT_EQ(plain.material.layers[0].parameters.w, 0.9f);
    EXPECT_FLOAT_EQ(plain.material.layers[0].parameters.y, 0.8f * 0.25f);
    EXPECT_FLOAT_EQ(plain.material.layers[1].parameters.y, 0.6f * 0.25f);
}

// The scene's features (the specialisation that lets a GPU pipeline leave out what the scene does
// not use) name exactly the texture slots that some material fills, alpha where one is cut out,
// glass, local lights and a sun where there are some, and a gradient sky.
TEST(SceneFeatures, NameWhatTheSceneUses) {
    scene::Scene s = texturedLacquerQuad(true);
    s.environment.kind = scene::EnvironmentKind::Constant;
    const auto features = [&] {
        const reference::RenderScene prepared(s);
        return shading::sceneFeatures(prepared.data);
    };
    EXPECT_EQ(features(), shading::kUsesRoughnessTexture | shading::kUsesEmissionTexture |
                              shading::kUsesClearcoatTexture |
                              shading::kUsesClearcoatRoughnessTexture | shading::kUsesLocalLights)
        << "the emissive quad is a local light";
    s.materials[0].emission = glm::vec3(0.0f);
    scene::MaterialTextures& t = s.materials[0].textures;
    t = {};
    t.baseColor = t.metalness = t.normal = 0;
    s.materials[0].alphaCutoff = 0.5f;
    EXPECT_EQ(features(), shading::kUsesBaseColorTexture | shading::kUsesMetalnessTexture |
                              shading::kUsesNormalTexture | shading::kUsesAlpha);
    s.materials[0].textures = {};
    s.materials[0].alphaCutoff = 0.0f;
    s.materials[0].alphaBlend = true;
    EXPECT_EQ(features(), shading::kUsesAlpha) << "a blended material is cut out by its alpha too";
    s.materials[0].alphaBlend = false;
    EXPECT_EQ(features(), 0u);
    // Glass (a Dielectric base), and the local lights: emissive triangles or punctual lights.
    s.materials[0].layers.back().kind = scene::LayerKind::Dielectric;
    EXPECT_EQ(features(), shading::kUsesGlass);
    s.materials[0].layers.back().kind = scene::LayerKind::Diffuse;
    s.lights.push_back({});
    EXPECT_EQ(features(), shading::kUsesLocalLights);
    s.lights.clear();
    s.materials[0].emission = glm::vec3(1.0f);
    EXPECT_EQ(features(), shading::kUsesLocalLights);
    s.materials[0].emission = glm::vec3(0.0f);
    // The distant lights: a sun, and a gradient sky rather than a constant environment.
    s.sun = scene::Sun{};
    EXPECT_EQ(features(), shading::kUsesSun);
    s.sun.reset();
    s.environment.kind = scene::EnvironmentKind::GradientSky;
    EXPECT_EQ(features(), shading::kUsesGradientSky);
}

// sampleTexture wraps its bilinear footprint around every edge (a repeating texture), also for
// coordinates outside [0, 1): a 3 x 2 texture of distinct texels, read directly.
TEST(TextureSampling, BilinearFootprintWrapsAroundEveryEdge) {
    shading::SceneData data;
    data.textures = {shading::TextureInfo{glm::uvec4(0u, 3u, 2u, 0u)}};
    for (int i = 0; i < 6; ++i)
        data.texels.emplace_back(float(i), float(i * i), 0.0f, 1.0f);
    const shading::CpuSceneView view{&data, nullptr};
    const auto texel = [&](int x, int y) { return data.texels[std::size_t(y * 3 + x)]; };
    // A texel centre reads that texel alone.
    EXPECT_EQ(shading::sampleTexture(view, 0, glm::vec2(1.5f / 3.0f, 0.25f)), texel(1, 0));
    // The corner (0, 0) lies between the last and first column and row: the mean of the four
    // corner texels.
    const glm::vec4 corner = (texel(2, 1) + texel(0, 1) + texel(2, 0) + texel(0, 0)) * 0.25f;
    const glm::vec4 atCorner = shading::sampleTexture(view, 0, glm::vec2(0.0f, 0.0f));
    for (int k = 0; k < 4; ++k)
        EXPECT_NEAR(atCorner[k], corner[k], 1e-5f) << k;
    // Whole periods away, negative or positive, read the same.
    const glm::vec2 uv(0.9f, 0.6f);
    const glm::vec4 inside = shading::sampleTexture(view, 0, uv);
    for (const glm::vec2& shift : {glm::vec2(-2.0f, 3.0f), glm::vec2(5.0f, -1.0f)}) {
        const glm::vec4 shifted = shading::sampleTexture(view, 0, uv + shift);
        for (int k = 0; k < 4; ++k)
            EXPECT_NEAR(shifted[k], inside[k], 1e-4f) << k;
    }
}
