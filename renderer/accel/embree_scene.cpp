#include "accel/embree_scene.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <tbb/parallel_for.h>

namespace glint::accel {

namespace {

void throwOnError(RTCDevice device, const char* what) {
    if (const RTCError error = rtcGetDeviceError(device); error != RTC_ERROR_NONE)
        throw std::runtime_error(std::string("Embree: ") + what + " failed (error " +
                                 std::to_string(error) + ")");
}

RTCRay toEmbree(const shading::Ray& ray) {
    RTCRay r{};
    r.org_x = ray.origin.x, r.org_y = ray.origin.y, r.org_z = ray.origin.z;
    r.dir_x = ray.direction.x, r.dir_y = ray.direction.y, r.dir_z = ray.direction.z;
    r.tnear = ray.tMin;
    r.tfar = ray.tMax;
    r.mask = 0xFFFFFFFFu;
    return r;
}

constexpr std::size_t kGrain = 1024; // rays per task: amortises scheduling, keeps cores busy

} // namespace

// Embree calls this for every candidate hit of a filtered geometry; rejected hits are skipped
// as if the triangle were not there (closest and any hit alike).
void EmbreeScene::filterHits(const RTCFilterFunctionNArguments* arguments) {
    const auto* self = static_cast<const EmbreeScene*>(arguments->geometryUserPtr);
    for (unsigned i = 0; i < arguments->N; ++i) {
        if (arguments->valid[i] != -1)
            continue;
        const glm::vec2 barycentrics(RTCHitN_u(arguments->hit, arguments->N, i),
                                     RTCHitN_v(arguments->hit, arguments->N, i));
        shading::Ray ray{};
        ray.origin = glm::vec3(RTCRayN_org_x(arguments->ray, arguments->N, i),
                               RTCRayN_org_y(arguments->ray, arguments->N, i),
                               RTCRayN_org_z(arguments->ray, arguments->N, i));
        ray.direction = glm::vec3(RTCRayN_dir_x(arguments->ray, arguments->N, i),
                                  RTCRayN_dir_y(arguments->ray, arguments->N, i),
                                  RTCRayN_dir_z(arguments->ray, arguments->N, i));
        if (!self->filter_(ray, RTCHitN_geomID(arguments->hit, arguments->N, i),
                           RTCHitN_primID(arguments->hit, arguments->N, i), barycentrics))
            arguments->valid[i] = 0;
    }
}

EmbreeScene::EmbreeScene(const WorldTriangles& triangles, SurfaceFilter filter)
    : device_(rtcNewDevice(nullptr))
    , scene_(nullptr)
    , filter_(std::move(filter)) {
    if (!device_)
        throw std::runtime_error("Embree: rtcNewDevice failed");
    scene_ = rtcNewScene(device_);
    rtcSetSceneFlags(scene_, RTC_SCENE_FLAG_ROBUST);
    rtcSetSceneBuildQuality(scene_, RTC_BUILD_QUALITY_HIGH);
    // Triangles come grouped by instance in instance order (flattenTriangles).
    std::size_t begin = 0;
    while (begin < triangles.size()) {
        const std::uint32_t instance = triangles.ids[begin].instance;
        std::size_t end = begin;
        while (end < triangles.size() && triangles.ids[end].instance == instance)
            ++end;
        const std::size_t count = end - begin;
        RTCGeometry geometry = rtcNewGeometry(device_, RTC_GEOMETRY_TYPE_TRIANGLE);
        auto* vertices = static_cast<float*>(rtcSetNewGeometryBuffer(
            geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), 3 * count));
        auto* indices = static_cast<unsigned*>(rtcSetNewGeometryBuffer(
            geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned), count));
        for (std::size_t t = 0; t < count; ++t)
            for (int corner = 0; corner < 3; ++corner) {
                const glm::vec3 p = triangles.vertex(begin + t, corner);
                const std::size_t v = 3 * t + corner;
                vertices[3 * v] = p.x, vertices[3 * v + 1] = p.y, vertices[3 * v + 2] = p.z;
                indices[v] = static_cast<unsigned>(v);
            }
        if (filter_) {
            rtcSetGeometryUserData(geometry, this);
            rtcSetGeometryIntersectFilterFunction(geometry, filterHits);
            rtcSetGeometryOccludedFilterFunction(geometry, filterHits);
        }
        rtcCommitGeometry(geometry);
        rtcAttachGeometryByID(scene_, geometry, instance);
        rtcReleaseGeometry(geometry);
        begin = end;
    }
    rtcCommitScene(scene_);
    throwOnError(device_, "building the scene");
}

EmbreeScene::~EmbreeScene() {
    rtcReleaseScene(scene_);
    rtcReleaseDevice(device_);
}

shading::Hit EmbreeScene::intersect(const shading::Ray& ray) const {
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    RTCRayHit rayHit{};
    rayHit.ray = toEmbree(ray);
    rayHit.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    rtcIntersect1(scene_, &context, &rayHit);
    shading::Hit hit{ray.tMax, shading::kNoHit, shading::kNoHit, glm::vec2(0.0f), 0u};
    if (rayHit.hit.geomID != RTC_INVALID_GEOMETRY_ID) {
        hit.t = rayHit.ray.tfar;
        hit.instance = rayHit.hit.geomID;
        hit.primitive = rayHit.hit.primID;
        hit.barycentrics = glm::vec2(rayHit.hit.u, rayHit.hit.v);
    }
    return hit;
}

bool EmbreeScene::occluded(const shading::Ray& ray) const {
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    RTCRay r = toEmbree(ray);
    rtcOccluded1(scene_, &context, &r);
    return r.tfar < 0.0f; // Embree sets tfar to -inf when something blocks the ray
}

void EmbreeScene::intersectAll(std::span<const shading::Ray> rays,
                               std::span<shading::Hit> hits) const {
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, rays.size(), kGrain), [&](auto range) {
        for (std::size_t i = range.begin(); i != range.end(); ++i)
            hits[i] = intersect(rays[i]);
    });
}

void EmbreeScene::occludedAll(std::span<const shading::Ray> rays,
                              std::span<std::uint8_t> occluded) const {
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, rays.size(), kGrain), [&](auto range) {
        for (std::size_t i = range.begin(); i != range.end(); ++i)
            occluded[i] = this->occluded(rays[i]) ? 1 : 0;
    });
}

void EmbreeScene::intersectAllInPackets(std::span<const shading::Ray> rays,
                                        std::span<shading::Hit> hits) const {
    constexpr std::size_t kWidth = 8;
    const std::size_t packets = (rays.size() + kWidth - 1) / kWidth;
    tbb::parallel_for(
        tbb::blocked_range<std::size_t>(0, packets, kGrain / kWidth), [&](auto range) {
            RTCIntersectContext context;
            rtcInitIntersectContext(&context);
            context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
            for (std::size_t p = range.begin(); p != range.end(); ++p) {
                alignas(32) int valid[kWidth];
                alignas(32) RTCRayHit8 packet{};
                for (std::size_t lane = 0; lane < kWidth; ++lane) {
                    const std::size_t i = p * kWidth + lane;
                    valid[lane] = i < rays.size() ? -1 : 0;
                    const shading::Ray& ray = rays[std::min(i, rays.size() - 1)];
                    packet.ray.org_x[lane] = ray.origin.x;
                    packet.ray.org_y[lane] = ray.origin.y;
                    packet.ray.org_z[lane] = ray.origin.z;
                    packet.ray.dir_x[lane] = ray.direction.x;
                    packet.ray.dir_y[lane] = ray.direction.y;
                    packet.ray.dir_z[lane] = ray.direction.z;
                    packet.ray.tnear[lane] = ray.tMin;
                    packet.ray.tfar[lane] = ray.tMax;
                    packet.ray.mask[lane] = 0xFFFFFFFFu;
                    packet.hit.geomID[lane] = RTC_INVALID_GEOMETRY_ID;
                }
                rtcIntersect8(valid, scene_, &context, &packet);
                for (std::size_t lane = 0; lane < kWidth && p * kWidth + lane < rays.size();
                     ++lane) {
                    const std::size_t i = p * kWidth + lane;
                    shading::Hit hit{rays[i].tMax, shading::kNoHit, shading::kNoHit,
                                     glm::vec2(0.0f), 0u};
                    if (packet.hit.geomID[lane] != RTC_INVALID_GEOMETRY_ID) {
                        hit.t = packet.ray.tfar[lane];
                        hit.instance = packet.hit.geomID[lane];
                        hit.primitive = packet.hit.primID[lane];
                        hit.barycentrics = glm::vec2(packet.hit.u[lane], packet.hit.v[lane]);
                    }
                    hits[i] = hit;
                }
            }
        });
}

} // namespace glint::accel
