// The sky light's visibility from the AO signal (passes/ao/sky_visibility.glsl) against a closed
// form: a wall standing on a floor under a sky whose ground colour is black. The floor hides
// only directions that carry no light, so the wall receives all of the open upper hemisphere's
// sky, as if nothing occluded it; the unweighted open fraction would take away the blocked
// lower directions as well.
#include "../accel/test_geometry.hpp"
#include "gpu_test_fixture.hpp"
#include "hybrid_render.hpp"

#include <cstdio>
#include <glm/gtc/matrix_transform.hpp>

using namespace glint;

namespace {

scene::Scene wallOnAFloor() {
    scene::Scene s;
    s.environment.kind = scene::EnvironmentKind::GradientSky;
    s.environment.ground = glm::vec3(0.0f);
    s.meshes = {groundGrid(2, 100.0f), groundGrid(1, 2.0f)};
    s.materials.resize(1);
    s.materials[0].layers = {scene::MaterialLayer{}};
    s.materials[0].layers[0].albedo = glm::vec3(0.8f);
    // The 2 m square turned upright (facing +z), standing on the floor: y from 0 to 2.
    const glm::mat4 upright =
        glm::rotate(glm::translate(glm::mat4(1.0f), glm::vec3(0.0f, 1.0f, 0.0f)),
                    glm::radians(90.0f), glm::vec3(1.0f, 0.0f, 0.0f));
    s.instances = {{0, glm::mat4(1.0f)}, {1, upright}};
    // The wall fills the view, 1.2 m in front of it.
    s.camera.position = {0.0f, 1.0f, 1.2f};
    s.camera.target = {0.0f, 1.0f, 0.0f};
    s.camera.verticalFovDegrees = 40.0f;
    return s;
}

double meanLuminance(const image::Image& hdr) {
    const image::Image rgb = hdr.withChannels({"R", "G", "B"});
    return 0.2126 * channelMean(rgb, 0) + 0.7152 * channelMean(rgb, 1) +
           0.0722 * channelMean(rgb, 2);
}

} // namespace

TEST_F(GpuTest, SkyLightOnAWallIsDimmedOnlyByTheDirectionsThatCarrySky) {
    const scene::Scene scene = wallOnAFloor();
    const vk::Extent2D extent(48, 27);
    const std::vector<std::string> common = {"gi=0", "reflections=0", "taa=0"};
    auto with = [&](const std::string& extra) {
        std::vector<std::string> assignments = common;
        assignments.push_back(extra);
        return meanLuminance(renderHybrid(gpu(), scene, extent, assignments, 8).hdr);
    };
    const double occluded = with("ao=1");
    const double open = with("ao=0"); // no AO: the sky is fully visible
    // The floor does occlude: the plain open fraction over the wall is well below 1.
    const HybridRender ao = renderHybrid(gpu(), scene, extent, common, 8, {"ao.visibility"});
    const image::Image& visibility = ao.targets.at("ao.visibility");
    double openFraction = 0.0;
    for (std::size_t p = 0; p < visibility.pixelCount(); ++p)
        openFraction += visibility.pixels[p * 4] / double(visibility.pixelCount());
    std::printf("[wall] open fraction %.3f\n", openFraction);
    EXPECT_LT(openFraction, 0.85);
    std::printf("[wall] with AO %.5f, without %.5f: %.3f\n", occluded, open, occluded / open);
    ASSERT_GT(open, 0.0);
    // Measured 1.000: every direction the floor hides carries none of the sky's light. Dimmed
    // by the open fraction instead, the wall would lose a quarter of it or more.
    EXPECT_GT(occluded, 0.95 * open);
    EXPECT_LT(occluded, 1.01 * open);
}
