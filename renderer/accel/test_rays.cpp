#include "accel/test_rays.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

namespace glint::accel {

std::vector<shading::Ray> cameraRays(const scene::Camera& camera, std::size_t count,
                                     std::uint32_t seed) {
    const auto height =
        std::max<std::size_t>(1, static_cast<std::size_t>(std::sqrt(count * 9.0 / 16.0)));
    const std::size_t width = (count + height - 1) / height;
    const glm::vec3 forward = glm::normalize(camera.target - camera.position);
    const glm::vec3 right = glm::normalize(glm::cross(forward, camera.up));
    const glm::vec3 up = glm::cross(right, forward);
    const float tanHalf = std::tan(glm::radians(camera.verticalFovDegrees) * 0.5f);
    const float aspect = float(width) / float(height);
    std::mt19937 random(seed);
    std::uniform_real_distribution<float> jitter(0.0f, 1.0f);
    std::vector<shading::Ray> rays;
    rays.reserve(count);
    for (std::size_t i = 0; i < count; ++i) {
        const float x = (float(i % width) + jitter(random)) / float(width) * 2.0f - 1.0f;
        const float y = (float(i / width) + jitter(random)) / float(height) * 2.0f - 1.0f;
        const glm::vec3 direction =
            glm::normalize(forward + x * tanHalf * aspect * right - y * tanHalf * up);
        rays.push_back({camera.position, 0.0f, direction, std::numeric_limits<float>::infinity()});
    }
    return rays;
}

std::vector<shading::Ray> surfaceRays(const WorldTriangles& triangles, std::size_t count,
                                      std::uint32_t seed) {
    std::vector<double> cumulativeArea(triangles.size());
    double total = 0.0;
    for (std::size_t t = 0; t < triangles.size(); ++t) {
        const glm::vec3 a = triangles.vertex(t, 0), b = triangles.vertex(t, 1),
                        c = triangles.vertex(t, 2);
        total += 0.5 * glm::length(glm::cross(b - a, c - a));
        cumulativeArea[t] = total;
    }
    std::mt19937 random(seed);
    std::uniform_real_distribution<double> pickArea(0.0, total);
    std::uniform_real_distribution<float> uniform(0.0f, 1.0f);
    std::vector<shading::Ray> rays;
    rays.reserve(count);
    while (rays.size() < count && total > 0.0) {
        const std::size_t t = std::min<std::size_t>(
            std::lower_bound(cumulativeArea.begin(), cumulativeArea.end(), pickArea(random)) -
                cumulativeArea.begin(),
            triangles.size() - 1);
        const glm::vec3 a = triangles.vertex(t, 0), b = triangles.vertex(t, 1),
                        c = triangles.vertex(t, 2);
        const glm::vec3 normal = glm::cross(b - a, c - a);
        if (glm::dot(normal, normal) == 0.0f)
            continue; // degenerate: no surface to leave from
        // Uniform point on the triangle, uniform direction on the sphere.
        const float su = std::sqrt(uniform(random)), v = uniform(random);
        const glm::vec3 point = (1.0f - su) * a + su * (1.0f - v) * b + su * v * c;
        const float z = 1.0f - 2.0f * uniform(random);
        const float phi = 2.0f * std::numbers::pi_v<float> * uniform(random);
        const float r = std::sqrt(std::max(0.0f, 1.0f - z * z));
        const glm::vec3 direction(r * std::cos(phi), r * std::sin(phi), z);
        const glm::vec3 side = glm::dot(normal, direction) >= 0.0f ? normal : -normal;
        rays.push_back({shading::offsetRayOrigin(point, glm::normalize(side)), 0.0f, direction,
                        std::numeric_limits<float>::infinity()});
    }
    return rays;
}

namespace {

// The 9 low bits of v spread to every third bit.
std::uint32_t spreadBits(std::uint32_t v) {
    std::uint32_t spread = 0;
    for (int bit = 0; bit < 9; ++bit)
        spread |= ((v >> bit) & 1u) << (3 * bit);
    return spread;
}

} // namespace

std::vector<shading::Ray> coherenceSorted(std::vector<shading::Ray> rays,
                                          const glm::vec3& boundsMin, const glm::vec3& boundsMax) {
    const glm::vec3 scale = 511.0f / glm::max(boundsMax - boundsMin, glm::vec3(1e-20f));
    auto key = [&](const shading::Ray& ray) {
        const glm::uvec3 cell(glm::clamp((ray.origin - boundsMin) * scale, 0.0f, 511.0f));
        const std::uint32_t octant = (ray.direction.x < 0.0f ? 1u : 0u) |
                                     (ray.direction.y < 0.0f ? 2u : 0u) |
                                     (ray.direction.z < 0.0f ? 4u : 0u);
        return octant << 27 | spreadBits(cell.x) | spreadBits(cell.y) << 1 |
               spreadBits(cell.z) << 2;
    };
    std::stable_sort(rays.begin(), rays.end(),
                     [&](const shading::Ray& a, const shading::Ray& b) { return key(a) < key(b); });
    return rays;
}

bool hitsAgree(const shading::Hit& a, const shading::Hit& b, float tolerance) {
    const bool aHit = a.instance != shading::kNoHit, bHit = b.instance != shading::kNoHit;
    if (aHit != bHit)
        return false;
    if (!aHit)
        return true;
    return (a.instance == b.instance && a.primitive == b.primitive) ||
           std::abs(a.t - b.t) <= tolerance;
}

} // namespace glint::accel
