// The reference's split of each path at its first vertex (direct, reflections, gi,
// transmission): scenes where a component is zero or known exactly, and the split adding up.
#include "../accel/test_geometry.hpp"
#include "image/components.hpp"
#include "reference/path_tracer.hpp"
#include "scene/loader.hpp"

#include <gtest/gtest.h>

using namespace glint;

namespace {

scene::Scene sphereUnderUniformSky(scene::MaterialLayer layer) {
    scene::Scene s;
    s.environment.kind = scene::EnvironmentKind::Constant;
    s.environment.constant = glm::vec3(1.0f, 0.8f, 0.6f);
    s.meshes = {tessellatedSphere(32, 64)};
    scene::Material m;
    m.layers = {layer};
    s.materials = {m};
    s.instances = {{0, glm::mat4(1.0f)}};
    s.camera.position = {0.0f, 0.0f, 4.0f};
    s.camera.target = {0.0f, 0.0f, 0.0f};
    s.camera.verticalFovDegrees = 20.0f; // the sphere fills the central window
    return s;
}

image::Image render(const scene::Scene& scene, int size, std::uint32_t spp,
                    std::uint32_t maxDepth = 64) {
    const reference::RenderScene prepared(scene);
    reference::ReferenceOptions options;
    options.width = options.height = size;
    options.spp = spp;
    options.maxDepth = maxDepth;
    reference::ReferenceStatistics statistics;
    return reference::renderReference(prepared, options, statistics);
}

// Mean of a component's channel over the central window of half the image's size.
glm::dvec3 windowMean(const image::Image& image, std::string_view component) {
    const image::Image rgb = image::componentImage(image, component, "test image");
    glm::dvec3 sum(0.0);
    int count = 0;
    for (int y = image.height / 4; y < image.height * 3 / 4; ++y)
        for (int x = image.width / 4; x < image.width * 3 / 4; ++x, ++count)
            for (int c = 0; c < 3; ++c)
                sum[c] += rgb.at(x, y, c);
    return sum / double(count);
}

} // namespace

TEST(PathComponents, TheComponentsAddUpToTheImageOnEveryBuiltInScene) {
    for (const char* name : {"cornell", "picapica", "shiny", "glass"}) {
        SCOPED_TRACE(name);
        const image::Image image = render(scene::loadScene(name), 24, 4);
        glm::dvec3 largest(0.0);
        for (std::string_view component : image::kPathComponents)
            largest = glm::max(largest, windowMean(image, component));
        for (int y = 0; y < image.height; ++y)
            for (int x = 0; x < image.width; ++x)
                for (int c = 0; c < 3; ++c) {
                    double sum = 0.0;
                    for (std::string_view component : image::kPathComponents)
                        sum += image.at(x, y,
                                        *image.findChannel(image::componentChannels(component)[c]));
                    const double total = image.at(x, y, c);
                    ASSERT_NEAR(sum, total, 1e-5 * (1.0 + total)) << x << "," << y << "," << c;
                }
        EXPECT_GT(largest.x + largest.y + largest.z, 0.0);
    }
}

TEST(PathComponents, AConvexDiffuseSphereUnderASkyIsAllDirectLight) {
    // Every ray leaving a convex object escapes: nothing bounces twice, so there is no GI, and a
    // Lambertian surface has no specular or transmission lobe.
    scene::MaterialLayer lambert;
    lambert.albedo = glm::vec3(0.5f);
    const image::Image image = render(sphereUnderUniformSky(lambert), 16, 64);
    EXPECT_EQ(windowMean(image, "gi"), glm::dvec3(0.0));
    EXPECT_EQ(windowMean(image, "reflections"), glm::dvec3(0.0));
    EXPECT_EQ(windowMean(image, "transmission"), glm::dvec3(0.0));
    // Radiance of a diffuse surface under a uniform sky L: albedo x L, within the noise of
    // 64 x 64 samples of a bounded estimator.
    const glm::dvec3 direct = windowMean(image, "direct");
    EXPECT_NEAR(direct.x, 0.5, 0.02);
    EXPECT_NEAR(direct.z, 0.3, 0.02);
}

TEST(PathComponents, AMetalSphereIsAllReflectionsAndGlassTransmitsMost) {
    scene::MaterialLayer metal;
    metal.kind = scene::LayerKind::Conductor;
    metal.roughness = 0.3f;
    const image::Image metallic = render(sphereUnderUniformSky(metal), 16, 16);
    EXPECT_EQ(windowMean(metallic, "direct"), glm::dvec3(0.0));
    EXPECT_EQ(windowMean(metallic, "gi"), glm::dvec3(0.0));
    EXPECT_EQ(windowMean(metallic, "transmission"), glm::dvec3(0.0));
    EXPECT_GT(windowMean(metallic, "reflections").x, 0.5);

    scene::MaterialLayer glass;
    glass.kind = scene::LayerKind::Dielectric;
    glass.roughness = 0.0f;
    const image::Image clear = render(sphereUnderUniformSky(glass), 16, 64);
    const glm::dvec3 reflected = windowMean(clear, "reflections");
    const glm::dvec3 transmitted = windowMean(clear, "transmission");
    // Fresnel at index 1.5 reflects 4% head on and more towards the rim; through a clear ball
    // the sky comes back almost whole.
    EXPECT_GT(reflected.x, 0.02);
    EXPECT_LT(reflected.x, 0.25);
    EXPECT_GT(transmitted.x, 0.75);
    EXPECT_EQ(windowMean(clear, "direct"), glm::dvec3(0.0));
}

TEST(PathComponents, OneVertexPathsHaveNoGlobalIllumination) {
    // A path of one vertex samples its lights and ends: the diffuse lobe gives direct light only.
    const image::Image image = render(scene::loadScene("cornell"), 16, 4, 1);
    EXPECT_EQ(windowMean(image, "gi"), glm::dvec3(0.0));
    EXPECT_GT(windowMean(image, "direct").x, 0.0);
    const image::Image full = render(scene::loadScene("cornell"), 16, 4);
    EXPECT_GT(windowMean(full, "gi").x, 0.0) << "the Cornell box's walls light each other";
}
