// The hybrid passes on lavapipe, each against an expectation computed independently of the GPU
// code: Embree visibility and occlusion, the cosine law, a supersampled image, the committed
// Embree reference.
#include "../accel/test_geometry.hpp"
#include "gpu_test_fixture.hpp"
#include "hybrid_render.hpp"
#include "image/compare.hpp"
#include "image/image_io.hpp"
#include "pipeline/frame_loop.hpp"
#include "reference/render_scene.hpp"
#include "scene/loader.hpp"
#include "shading/sampling.glsl"

#include <numbers>

using namespace glint;

namespace {

scene::Material diffuse(glm::vec3 albedo) {
    scene::Material m;
    m.layers = {scene::MaterialLayer{}};
    m.layers[0].kind = scene::LayerKind::Diffuse;
    m.layers[0].albedo = albedo;
    return m;
}

// Embree's closest hits of the camera rays through every pixel centre.
std::vector<shading::Hit> embreePrimaryHits(const reference::RenderScene& prepared,
                                            vk::Extent2D extent, std::vector<shading::Ray>& rays) {
    const shading::PinholeCamera camera = pinholeCamera(cameraView(prepared.scene.camera, extent));
    rays.clear();
    for (std::uint32_t y = 0; y < extent.height; ++y)
        for (std::uint32_t x = 0; x < extent.width; ++x) {
            const glm::vec2 ndc =
                (glm::vec2(x, y) + 0.5f) / glm::vec2(extent.width, extent.height) * 2.0f - 1.0f;
            rays.push_back({glm::vec3(camera.position), 0.0f,
                            shading::cameraRayDirection(camera, ndc), 1e30f});
        }
    std::vector<shading::Hit> hits(rays.size());
    prepared.embree->intersectAll(rays, hits);
    return hits;
}

glm::vec3 hitPoint(const shading::Ray& ray, const shading::Hit& hit) {
    return ray.origin + ray.direction * hit.t;
}

glm::vec3 geometricNormal(const reference::RenderScene& prepared, const shading::Hit& hit,
                          const glm::vec3& towardsViewer) {
    const shading::TriangleData& t =
        prepared.data.triangles[prepared.data.instanceFirstTriangle[hit.instance] + hit.primitive];
    glm::vec3 n = glm::normalize(
        glm::cross(glm::vec3(t.position1 - t.position0), glm::vec3(t.position2 - t.position0)));
    return glm::dot(n, towardsViewer) < 0.0f ? -n : n;
}

// The G-buffer's view depth and Embree's hit agree: both see the same surface at this pixel.
bool sameSurface(const image::Image& normalDepth, std::size_t pixel, const shading::Ray& ray,
                 const shading::Hit& hit, const glm::vec3& forward) {
    if (hit.instance == shading::kNoHit)
        return false;
    const float depth = glm::dot(ray.direction * hit.t, forward);
    const float gpuDepth = normalDepth.pixels[pixel * 4 + 3];
    return gpuDepth > 0.0f && std::abs(gpuDepth - depth) < 1e-3f * depth;
}

} // namespace

// Outside the anonymous namespace: the test classes derived from it have external linkage.
class ShadowModes : public GpuTest, public ::testing::WithParamInterface<const char*> {};

TEST_P(ShadowModes, SunShadowsMatchEmbreeVisibility) {
    const std::string mode = GetParam();
    const scene::Scene scene = scene::loadScene("picapica");
    const vk::Extent2D extent(128, 72);
    const HybridRender render = renderHybrid(
        gpu(), scene, extent,
        {"shadows.mode=" + mode, "shadows.rpp=4", "shadows.denoise=0", "taa=0", "ao=0"}, 1,
        {"shadows.visibility", "gbuffer.normal_depth"});
    const image::Image& visibility = render.targets.at("shadows.visibility");
    const image::Image& normalDepth = render.targets.at("gbuffer.normal_depth");

    const reference::RenderScene prepared(scene);
    std::vector<shading::Ray> rays;
    const std::vector<shading::Hit> hits = embreePrimaryHits(prepared, extent, rays);
    const glm::vec3 sun = glm::normalize(scene.sun->direction);
    const glm::vec3 forward = cameraView(scene.camera, extent).forward;
    int compared = 0, agreed = 0, lit = 0;
    for (std::size_t p = 0; p < hits.size(); ++p) {
        const float v = visibility.pixels[p * 4];
        // Penumbrae are neither lit nor shadowed: compare where the GPU is certain.
        if (!sameSurface(normalDepth, p, rays[p], hits[p], forward) || (v > 0.0f && v < 1.0f))
            continue;
        const glm::vec3 n = geometricNormal(prepared, hits[p], -rays[p].direction);
        const glm::vec3 origin = shading::offsetRayOrigin(hitPoint(rays[p], hits[p]), n);
        const bool embreeLit =
            glm::dot(n, sun) > 0.0f && !prepared.embree->occluded({origin, 0.0f, sun, 1e30f});
        ++compared;
        agreed += embreeLit == (v == 1.0f);
        lit += embreeLit;
    }
    ASSERT_GT(compared, int(hits.size()) / 2);
    EXPECT_GT(lit, compared / 10) << "the view must show lit surfaces";
    EXPECT_LT(lit, compared * 9 / 10) << "the view must show shadowed surfaces";
    // Rays see exactly what Embree sees up to the sun disc's width; a 2048 shadow map over the
    // whole scene misses thin occluders and blurs contact shadows.
    const double agreement = double(agreed) / compared;
    EXPECT_GT(agreement, mode == "raytrace" ? 0.995 : 0.93) << mode;
}

INSTANTIATE_TEST_SUITE_P(Modes, ShadowModes, ::testing::Values("raytrace", "raster"));

TEST_F(GpuTest, DiffusePlaneUnderTheSunFollowsTheCosineLaw) {
    const glm::vec3 albedo(0.2f, 0.5f, 0.8f), irradiance(3.0f, 2.0f, 1.0f);
    for (const float cosine : {1.0f, 0.7f, 0.3f}) {
        scene::Scene s;
        s.environment.kind = scene::EnvironmentKind::Constant;
        s.environment.constant = glm::vec3(0.0f);
        s.meshes = {groundGrid(2, 100.0f)};
        s.materials = {diffuse(albedo)};
        s.instances = {{0, glm::mat4(1.0f)}};
        s.sun = scene::Sun{glm::vec3(std::sqrt(1.0f - cosine * cosine), cosine, 0.0f), 0.27f,
                           irradiance};
        s.camera.position = {0.0f, 2.0f, 0.0f};
        s.camera.target = {0.0f, 0.0f, 0.0f};
        s.camera.up = {0.0f, 0.0f, -1.0f};
        s.camera.verticalFovDegrees = 30.0f;
        // Reflections stay on: a Lambertian plane has no specular lobe for them to add.
        const image::Image image =
            renderHybrid(gpu(), s, {16, 16}, {}, 2).hdr.withChannels({"R", "G", "B"});
        const glm::vec3 expected = albedo / std::numbers::pi_v<float> * irradiance * cosine;
        for (std::size_t p = 0; p < image.pixelCount(); ++p)
            for (int c = 0; c < 3; ++c)
                // The sun disc is stored as the cosine of its radius in float: at cos = 0.99999
                // its ulp (6e-8) fixes 1 - cos, hence the disc's solid angle and irradiance, only
                // to 0.3%; the renderer integrates the disc it stores, as the path tracer does.
                ASSERT_NEAR(image.pixels[p * 3 + c], expected[c], 3e-3f * expected[c])
                    << "cos " << cosine << " pixel " << p << " channel " << c;
    }
}

TEST_F(GpuTest, AmbientOcclusionIsOneInTheOpenLowerInACornerAndMatchesEmbree) {
    // A floor and a wall meeting along x = 0, seen from above at an angle.
    scene::Scene s;
    s.environment.kind = scene::EnvironmentKind::Constant;
    s.environment.constant = glm::vec3(1.0f);
    scene::Mesh wall = groundGrid(4, 20.0f);
    for (glm::vec3& p : wall.positions)
        p = glm::vec3(0.0f, p.x + 10.0f, p.z);
    for (glm::vec3& n : wall.normals)
        n = glm::vec3(1.0f, 0.0f, 0.0f);
    s.meshes = {groundGrid(4, 20.0f), wall};
    s.materials = {diffuse(glm::vec3(0.5f))};
    s.instances = {{0, glm::mat4(1.0f)}, {1, glm::mat4(1.0f)}};
    s.camera.position = {4.0f, 3.0f, 0.0f};
    s.camera.target = {0.5f, 0.0f, 0.0f};
    s.camera.verticalFovDegrees = 60.0f;
    const vk::Extent2D extent(48, 32);
    const float radius = 1.0f;
    const HybridRender render = renderHybrid(
        gpu(), s, extent, {"ao.rpp=16", "ao.radius=1", "ao.denoise=0", "taa=0", "shadows=0"}, 1,
        {"ao.visibility", "gbuffer.normal_depth"});
    const image::Image& ao = render.targets.at("ao.visibility");

    // Embree's estimate at the same points: 1024 cosine-distributed rays of the same length.
    const reference::RenderScene prepared(s);
    std::vector<shading::Ray> rays;
    const std::vector<shading::Hit> hits = embreePrimaryHits(prepared, extent, rays);
    const glm::vec3 forward = cameraView(s.camera, extent).forward;
    double absoluteError = 0.0, openMin = 1.0, cornerSum = 0.0;
    int compared = 0, cornerCount = 0;
    for (std::size_t p = 0; p < hits.size(); ++p) {
        if (!sameSurface(render.targets.at("gbuffer.normal_depth"), p, rays[p], hits[p], forward))
            continue;
        const glm::vec3 point = hitPoint(rays[p], hits[p]);
        const glm::vec3 n = geometricNormal(prepared, hits[p], -rays[p].direction);
        glm::vec3 t, b;
        shading::orthonormalBasis(n, t, b);
        int open = 0;
        const int kRays = 1024;
        for (int i = 0; i < kRays; ++i) {
            const glm::vec3 local = shading::sampleCosineHemisphere(
                glm::vec2(shading::halton(0, i + 1), shading::halton(1, i + 1)));
            const glm::vec3 d = local.x * t + local.y * b + local.z * n;
            open +=
                !prepared.embree->occluded({shading::offsetRayOrigin(point, n), 0.0f, d, radius});
        }
        const double embree = double(open) / kRays;
        const double gpuAo = ao.pixels[p * 4];
        absoluteError += std::abs(gpuAo - embree);
        ++compared;
        // Floor points have y = 0 and wall points x = 0: the other coordinate is the distance.
        const float distanceToCorner = std::max(point.x, point.y);
        if (distanceToCorner > radius + 0.05f)
            openMin = std::min(openMin, gpuAo);
        if (distanceToCorner < 0.1f) {
            cornerSum += gpuAo;
            ++cornerCount;
        }
    }
    ASSERT_GT(compared, int(hits.size()) / 2);
    EXPECT_EQ(openMin, 1.0) << "nothing within the radius: fully open";
    // Next to an infinite perpendicular wall half of the cosine-weighted hemisphere is blocked;
    // 0.1 away, with a radius of 1, a little less.
    ASSERT_GT(cornerCount, 5);
    EXPECT_LT(cornerSum / cornerCount, 0.7) << "near the corner the wall occludes";
    // 16 rays per pixel: a binomial standard deviation of at most 0.125 per pixel, about 0.1 on
    // average; the mean absolute error of an unbiased estimate stays near 0.08.
    EXPECT_LT(absoluteError / compared, 0.1);
}

TEST_F(GpuTest, ScreenSpaceAoIsOneInTheOpenAndLowerInACorner) {
    scene::Scene s = scene::loadScene("cornell");
    const HybridRender render =
        renderHybrid(gpu(), s, {64, 64}, {"ao.mode=ssao", "ao.rpp=16", "ao.denoise=0", "taa=0"}, 1,
                     {"ao.visibility"});
    const image::Image& ao = render.targets.at("ao.visibility");
    const auto at = [&](int x, int y) { return ao.pixels[(y * 64 + x) * 4]; };
    double mean = 0.0;
    for (std::size_t p = 0; p < ao.pixelCount(); ++p)
        mean += ao.pixels[p * 4];
    mean /= double(ao.pixelCount());
    EXPECT_GT(mean, 0.6);
    EXPECT_LT(mean, 0.999) << "some of the box is occluded";
    // Far corners of the box's back wall are darker than its centre.
    EXPECT_LT(std::min({at(14, 14), at(49, 14)}), at(32, 20));
}

TEST_F(GpuTest, TaaReducesEdgeAliasingAgainstASupersampledRender) {
    const scene::Scene scene = scene::loadScene("picapica");
    // Deterministic lighting (sun only, unshadowed): what differs is how edges are sampled.
    const std::vector<std::string> base = {
        "shadows=0",      "ao=0",           "reflections=0",          "gi=0",
        "transparency=0", "translucency=0", "lighting.sky_samples=0", "lighting.area_samples=0"};
    auto with = [&](std::string extra) {
        std::vector<std::string> a = base;
        a.push_back(extra);
        return a;
    };
    const int factor = 4;
    const image::Image fine =
        renderHybrid(gpu(), scene, {96 * factor, 54 * factor}, with("taa=0"), 1).hdr;
    // The box-filtered linear image: what jittered accumulation converges to.
    image::Image truth(96, 54, {"R", "G", "B"});
    for (int y = 0; y < fine.height; ++y)
        for (int x = 0; x < fine.width; ++x)
            for (int c = 0; c < 3; ++c)
                truth.at(x / factor, y / factor, c) += fine.at(x, y, c) / float(factor * factor);
    const image::Image aliased = renderHybrid(gpu(), scene, {96, 54}, with("taa=0"), 1).hdr;
    const image::Image resolved = renderHybrid(gpu(), scene, {96, 54}, with("taa=1"), 32).hdr;
    auto rmse = [&](const image::Image& image) {
        double sum = 0.0;
        for (std::size_t i = 0; i < image.pixels.size(); ++i) {
            // Compared after the display curve, where edge errors are visible.
            const double a = std::min(image.pixels[i], 1.0f), b = std::min(truth.pixels[i], 1.0f);
            sum += (a - b) * (a - b);
        }
        return std::sqrt(sum / double(image.pixels.size()));
    };
    const double aliasedError = rmse(aliased), resolvedError = rmse(resolved);
    // Measured: aliased 0.084, TAA 0.055 (an ideal average of 16 jittered frames: 0.024; the
    // exponential history keeps part of the HDR edges' variance).
    EXPECT_LT(resolvedError, 0.75 * aliasedError)
        << "aliased " << aliasedError << ", TAA " << resolvedError;
}

TEST_F(GpuTest, HybridErrorAgainstTheReferenceFallsAsRaysPerPixelRise) {
    const scene::Scene scene = scene::loadScene("picapica");
    const image::Image reference = image::readImage(std::string(GLINT_SOURCE_DIR) +
                                                    "/baselines/references/picapica_320x180.exr");
    std::vector<double> flips;
    for (const char* rpp : {"0.25", "1", "4"}) {
        const image::Image image =
            renderHybrid(gpu(), scene, {320, 180},
                         {std::string("shadows.rpp=") + rpp, std::string("ao.rpp=") + rpp,
                          "shadows.denoise=0", "ao.denoise=0", "taa=0"},
                         1)
                .hdr;
        flips.push_back(
            image::compareImages(reference, image, {.range = image::DynamicRange::Hdr}).flip.mean);
    }
    EXPECT_GT(flips[0], flips[1]);
    EXPECT_GT(flips[1], flips[2]);
}

TEST_F(GpuTest, HybridRerenderIsBitIdentical) {
    const scene::Scene scene = scene::loadScene("picapica");
    const std::vector<std::string> settings = {"shadows.rpp=0.25"};
    const image::Image first = renderHybrid(gpu(), scene, {64, 36}, settings, 4).hdr;
    const image::Image second = renderHybrid(gpu(), scene, {64, 36}, settings, 4).hdr;
    EXPECT_EQ(first.pixels, second.pixels);
    const image::Image otherSeed =
        renderHybrid(gpu(), scene, {64, 36}, {"shadows.rpp=0.25", "seed=2"}, 4).hdr;
    EXPECT_NE(first.pixels, otherSeed.pixels) << "the seed reaches the random sequences";
}
