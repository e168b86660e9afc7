// The C++ build of the shared traversal (the code the GPU runs) against Embree.
#include "accel/bvh.hpp"
#include "accel/bvh_traversal.hpp"
#include "accel/embree_scene.hpp"
#include "accel/test_rays.hpp"
#include "test_geometry.hpp"

#include <algorithm>
#include <gtest/gtest.h>
#include <tuple>

using namespace glint;

namespace {

struct Fixture {
    scene::Scene scene = tracerTestScene();
    accel::WorldTriangles triangles = accel::flattenTriangles(scene);
    accel::GpuBvh bvh = accel::buildBvh(triangles);
    accel::EmbreeScene embree{triangles};
    float tolerance = 1e-4f * scene.worldBounds().extent();
};

double agreement(const Fixture& f, const std::vector<shading::Ray>& rays) {
    std::size_t agree = 0;
    for (const shading::Ray& ray : rays)
        agree += accel::hitsAgree(shading::traceClosest(accel::viewOf(f.bvh), ray),
                                  f.embree.intersect(ray), f.tolerance);
    return double(agree) / rays.size();
}

} // namespace

TEST(Bvh, StructureIsConsistent) {
    const Fixture f;
    const auto& stats = f.bvh.stats;
    EXPECT_EQ(f.bvh.nodes.size(), stats.nodes * shading::kBvhNodeWords);
    EXPECT_GE(stats.triangleReferences, f.triangles.size()) << "every triangle is referenced";
    EXPECT_EQ(f.bvh.ids.size(), stats.triangleReferences);
    EXPECT_LE(stats.depth, shading::kBvhMaxDepth);
    // Every triangle appears in some leaf.
    std::vector<bool> seen(f.triangles.size());
    std::vector<std::size_t> firstOfInstance(f.scene.instances.size() + 1, 0);
    for (std::size_t t = 0; t < f.triangles.size(); ++t)
        if (t == 0 || f.triangles.ids[t].instance != f.triangles.ids[t - 1].instance)
            firstOfInstance[f.triangles.ids[t].instance] = t;
    for (const glm::uvec2& id : f.bvh.ids)
        seen[firstOfInstance[id.x] + id.y] = true;
    EXPECT_EQ(std::count(seen.begin(), seen.end(), false), 0);
}

TEST(Bvh, ClosestHitAgreesWithEmbreeForCameraAndSurfaceRays) {
    const Fixture f;
    EXPECT_GE(agreement(f, accel::cameraRays(f.scene.camera, 20000, 1)), 0.9999);
    EXPECT_GE(agreement(f, accel::surfaceRays(f.triangles, 20000, 2)), 0.9999);
}

TEST(Bvh, AnyHitMatchesClosestHitVisibilityAndEmbreeOcclusion) {
    const Fixture f;
    std::size_t mismatches = 0, occludedCount = 0;
    for (shading::Ray ray : accel::surfaceRays(f.triangles, 20000, 3)) {
        ray.tMax = 2.0f; // finite shadow-ray length: both outcomes occur
        const bool any = shading::traceAny(accel::viewOf(f.bvh), ray);
        const bool closest =
            shading::traceClosest(accel::viewOf(f.bvh), ray).instance != shading::kNoHit;
        mismatches += any != closest;
        mismatches += any != f.embree.occluded(ray);
        occludedCount += any;
    }
    EXPECT_LE(mismatches, 4u);
    EXPECT_GT(occludedCount, 1000u);
    EXPECT_LT(occludedCount, 19000u);
}

TEST(Bvh, ClosedSphereIsWatertightAlongItsEdges) {
    // Rays from the sphere's centre aimed exactly at its vertices and edge midpoints must all
    // hit it: a gap between neighbouring triangles would let them escape.
    scene::Scene scene;
    scene.meshes = {tessellatedSphere(16, 32)};
    scene.materials.resize(1);
    scene.instances.push_back({0, glm::mat4(1.0f)});
    const accel::WorldTriangles triangles = accel::flattenTriangles(scene);
    const accel::GpuBvh bvh = accel::buildBvh(triangles);
    int misses = 0;
    for (std::size_t t = 0; t < triangles.size(); ++t)
        for (int k = 0; k < 3; ++k) {
            const glm::vec3 a = triangles.vertex(t, k), b = triangles.vertex(t, (k + 1) % 3);
            for (const glm::vec3& target : {a, 0.5f * (a + b)}) {
                const shading::Ray ray{glm::vec3(0.0f), 0.0f, target, 10.0f};
                misses +=
                    shading::traceClosest(accel::viewOf(bvh), ray).instance == shading::kNoHit;
            }
        }
    EXPECT_EQ(misses, 0);
}

// Rays leaving points of a tilted plane far from the origin, where a point computed on the
// surface is off it by rounding: without the offset some rays would hit the plane they leave.
namespace {
int selfHits(bool offset) {
    scene::Scene scene;
    scene.meshes = {groundGrid(4, 2.0f)};
    scene.materials.resize(1);
    const glm::mat4 placed =
        glm::rotate(glm::translate(glm::mat4(1.0f), glm::vec3(1000.0f, 500.0f, -800.0f)), 0.7f,
                    glm::normalize(glm::vec3(1.0f, 0.3f, 0.2f)));
    scene.instances.push_back({0, placed});
    const accel::WorldTriangles triangles = accel::flattenTriangles(scene);
    const accel::GpuBvh bvh = accel::buildBvh(triangles);
    int hits = 0;
    std::mt19937 random(9);
    std::uniform_real_distribution<float> u(0.05f, 0.95f);
    for (int i = 0; i < 4000; ++i) {
        const std::size_t t = random() % triangles.size();
        const glm::vec3 a = triangles.vertex(t, 0), b = triangles.vertex(t, 1),
                        c = triangles.vertex(t, 2);
        const float s = u(random) * 0.5f, r = u(random) * 0.5f;
        const glm::vec3 point = a + s * (b - a) + r * (c - a);
        const glm::vec3 normal = glm::normalize(glm::cross(b - a, c - a));
        // Grazing directions just above the surface.
        const glm::vec3 tangent = glm::normalize(b - a);
        const glm::vec3 direction = glm::normalize(tangent + 0.02f * normal);
        const glm::vec3 origin = offset ? shading::offsetRayOrigin(point, normal) : point;
        const shading::Ray ray{origin, 0.0f, direction, 1e30f};
        hits += shading::traceClosest(accel::viewOf(bvh), ray).instance != shading::kNoHit;
    }
    return hits;
}
} // namespace

TEST(Bvh, OffsetOriginAvoidsSelfIntersectionFarFromTheOrigin) {
    EXPECT_EQ(selfHits(true), 0);
    EXPECT_GT(selfHits(false), 100) << "the test must be able to see self-intersection";
}

TEST(Bvh, EmptyAndSingleTriangleScenes) {
    const accel::GpuBvh empty = accel::buildBvh({});
    const shading::Ray ray{glm::vec3(0.0f), 0.0f, glm::vec3(0, 0, -1), 100.0f};
    EXPECT_EQ(shading::traceClosest(accel::viewOf(empty), ray).instance, shading::kNoHit);

    accel::WorldTriangles one;
    one.vertices = {{-1, -1, -5}, {1, -1, -5}, {0, 1, -5}};
    one.ids = {{0, 0}};
    const accel::GpuBvh single = accel::buildBvh(one);
    const shading::Hit hit = shading::traceClosest(accel::viewOf(single), ray);
    EXPECT_EQ(hit.instance, 0u);
    EXPECT_NEAR(hit.t, 5.0f, 1e-5f);
    // The hit point rebuilt from the barycentrics is where the ray meets the plane.
    const glm::vec3 p = (1 - hit.barycentrics.x - hit.barycentrics.y) * one.vertices[0] +
                        hit.barycentrics.x * one.vertices[1] + hit.barycentrics.y * one.vertices[2];
    EXPECT_NEAR(glm::length(p - glm::vec3(0, 0, -5)), 0.0f, 1e-5f);
}

TEST(TestRays, CoherenceSortingKeepsEveryRayAndGroupsThemByOctantAndPlace) {
    const Fixture f;
    const std::vector<shading::Ray> rays = accel::surfaceRays(f.triangles, 40000, 4);
    const scene::Bounds bounds = f.scene.worldBounds();
    const std::vector<shading::Ray> sorted = accel::coherenceSorted(rays, bounds.min, bounds.max);
    ASSERT_EQ(sorted.size(), rays.size());
    auto ordered = [](std::vector<shading::Ray> v) {
        std::sort(v.begin(), v.end(), [](const shading::Ray& a, const shading::Ray& b) {
            return std::tie(a.origin.x, a.origin.y, a.origin.z, a.direction.x) <
                   std::tie(b.origin.x, b.origin.y, b.origin.z, b.direction.x);
        });
        return v;
    };
    const auto a = ordered(rays), b = ordered(sorted);
    for (std::size_t i = 0; i < a.size(); ++i)
        ASSERT_TRUE(a[i].origin == b[i].origin && a[i].direction == b[i].direction) << i;
    // Octants come in order, each one contiguous.
    auto octant = [](const shading::Ray& r) {
        return (r.direction.x < 0.0f ? 1 : 0) | (r.direction.y < 0.0f ? 2 : 0) |
               (r.direction.z < 0.0f ? 4 : 0);
    };
    for (std::size_t i = 1; i < sorted.size(); ++i)
        ASSERT_LE(octant(sorted[i - 1]), octant(sorted[i])) << i;
    // Within an octant the origins follow a space-filling curve: consecutive rays start much
    // closer together than in the unsorted batch.
    auto meanStep = [&](const std::vector<shading::Ray>& v) {
        double sum = 0.0;
        for (std::size_t i = 1; i < v.size(); ++i)
            sum += glm::length(v[i].origin - v[i - 1].origin);
        return sum / double(v.size() - 1);
    };
    EXPECT_LT(meanStep(sorted), 0.25 * meanStep(rays));
}
