#include "accel/bvh.hpp"
#include "accel/embree_scene.hpp"
#include "accel/gpu_tracer.hpp"
#include "accel/test_rays.hpp"
#include "cli/commands.hpp"
#include "core/error.hpp"
#include "core/quantile.hpp"
#include "pipeline/timings_report.hpp"
#include "scene/loader.hpp"

#include <algorithm>
#include <chrono>
#include <iostream>
#include <optional>

namespace glint::cli {

namespace {

using nlohmann::json;

struct TraceTestOptions {
    GpuOptions gpu;
    std::string scene;
    std::size_t rays = 200000;
    std::uint32_t seed = 1;
    int repetitions = 5;
    double minAgreement = 0.9999;
    bool json = false;
    std::optional<float> time; // refit to the scene's pose at this time
};

template <typename F> double wallMs(F&& f) {
    const auto start = std::chrono::steady_clock::now();
    f();
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
        .count();
}

template <typename F> double medianWallMs(int repetitions, F&& f) {
    std::vector<double> times;
    for (int r = 0; r < repetitions; ++r)
        times.push_back(wallMs(f));
    return median(times);
}

struct SubsetResult {
    std::size_t rays = 0;
    std::size_t agreeing = 0;
    double gpuMs = 0.0;    // median over repetitions, GPU timestamps
    double embreeMs = 0.0; // median over repetitions, wall clock, all cores
    std::uint64_t nodesVisited = 0;
    // Inner-node steps of whole subgroups: each subgroup of rays steps as often as its longest
    // traversal needs, so nodesVisited / subgroupNodeSteps is the share of lanes doing work.
    std::uint64_t subgroupNodeSteps = 0;

    void add(const SubsetResult& other) {
        rays += other.rays, agreeing += other.agreeing, gpuMs += other.gpuMs;
        embreeMs += other.embreeMs, nodesVisited += other.nodesVisited;
        subgroupNodeSteps += other.subgroupNodeSteps;
    }
    json toJson() const {
        const double gpuRate = gpuMs > 0 ? rays / (gpuMs * 1e3) : 0.0;
        const double embreeRate = embreeMs > 0 ? rays / (embreeMs * 1e3) : 0.0;
        return {{"rays", rays},
                {"agree_fraction", rays ? double(agreeing) / rays : 1.0},
                {"gpu_mrays_per_s", gpuRate},
                {"embree_mrays_per_s", embreeRate},
                {"ratio", embreeRate > 0 ? gpuRate / embreeRate : 0.0},
                {"gpu_nodes_per_ray", rays ? double(nodesVisited) / rays : 0.0},
                {"gpu_lane_utilization",
                 subgroupNodeSteps ? double(nodesVisited) / double(subgroupNodeSteps) : 1.0}};
    }
};

std::uint64_t subgroupNodeSteps(const std::vector<shading::Hit>& hits, std::uint32_t subgroup) {
    std::uint64_t steps = 0;
    for (std::size_t first = 0; first < hits.size(); first += subgroup) {
        std::uint32_t longest = 0;
        for (std::size_t i = first; i < std::min(hits.size(), first + subgroup); ++i)
            longest = std::max(longest, hits[i].nodesVisited);
        steps += std::uint64_t(longest) * subgroup;
    }
    return steps;
}

SubsetResult compareClosest(accel::GpuRayTracer& gpu, const accel::EmbreeScene& embree,
                            const std::vector<shading::Ray>& rays, float tolerance,
                            int repetitions) {
    SubsetResult result;
    result.rays = rays.size();
    const accel::TraceRun run = gpu.trace(rays, accel::TraceMode::Closest, repetitions);
    std::vector<shading::Hit> reference(rays.size());
    result.embreeMs = medianWallMs(repetitions, [&] { embree.intersectAll(rays, reference); });
    for (std::size_t i = 0; i < rays.size(); ++i) {
        result.agreeing += accel::hitsAgree(run.hits[i], reference[i], tolerance);
        result.nodesVisited += run.hits[i].nodesVisited;
    }
    result.subgroupNodeSteps = subgroupNodeSteps(run.hits, gpu.subgroupSize());
    result.gpuMs = median(run.gpuMs);
    return result;
}

SubsetResult compareAny(accel::GpuRayTracer& gpu, const accel::EmbreeScene& embree,
                        const std::vector<shading::Ray>& rays, int repetitions) {
    SubsetResult result;
    result.rays = rays.size();
    const accel::TraceRun run = gpu.trace(rays, accel::TraceMode::Any, repetitions);
    std::vector<std::uint8_t> occluded(rays.size());
    result.embreeMs = medianWallMs(repetitions, [&] { embree.occludedAll(rays, occluded); });
    for (std::size_t i = 0; i < rays.size(); ++i) {
        result.agreeing += (run.hits[i].instance != shading::kNoHit) == (occluded[i] != 0);
        result.nodesVisited += run.hits[i].nodesVisited;
    }
    result.subgroupNodeSteps = subgroupNodeSteps(run.hits, gpu.subgroupSize());
    result.gpuMs = median(run.gpuMs);
    return result;
}

void run(const TraceTestOptions& options) {
    const scene::Scene loaded = scene::loadScene(options.scene);
    const accel::WorldTriangles rest = accel::flattenTriangles(loaded);
    if (rest.size() == 0)
        throw InputError(options.scene + ": the scene has no triangles to trace");
    accel::GpuBvh bvh;
    const double buildMs = wallMs([&] { bvh = accel::buildBvh(rest); });
    gpu::Context context(options.gpu.contextOptions());
    accel::GpuRayTracer tracer(context, bvh);
    // With --time the tree built at rest is refitted to the pose at that time, and Embree
    // builds the posed scene afresh.
    const scene::Scene scene = options.time ? scene::posedAt(loaded, *options.time) : loaded;
    const accel::WorldTriangles triangles = options.time ? accel::flattenTriangles(scene) : rest;
    json refit;
    if (options.time) {
        std::vector<bool> moves;
        for (const scene::Instance& instance : loaded.instances)
            moves.push_back(instance.moves());
        const accel::RefitPlan plan = accel::planRefit(bvh, moves);
        const double refitMs = median(tracer.refit(bvh, plan, triangles, options.repetitions));
        const double rebuildMs = medianWallMs(options.repetitions, [&] {
            accel::buildBvh(triangles, {.quality = accel::BuildQuality::Medium});
        });
        refit = {{"time", *options.time},
                 {"refitted_nodes", plan.entries.size()},
                 {"moving_references", plan.movingReferences.size()},
                 {"refit_gpu_ms", refitMs},
                 {"rebuild_ms", rebuildMs}};
    }
    const accel::EmbreeScene embree(triangles);

    const float tolerance = 1e-4f * scene.worldBounds().extent();
    const std::size_t coherentCount = options.rays / 2;
    const auto coherentRays = accel::cameraRays(scene.camera, coherentCount, options.seed);
    const auto incoherentRays =
        accel::surfaceRays(triangles, options.rays - coherentCount, options.seed + 1);
    const SubsetResult coherent =
        compareClosest(tracer, embree, coherentRays, tolerance, options.repetitions);
    // Embree's packet API on the camera rays, the fair CPU limit for coherent rays; its hits
    // must be rtcIntersect1's.
    std::vector<shading::Hit> single(coherentRays.size()), packets(coherentRays.size());
    embree.intersectAll(coherentRays, single);
    const double packetMs = medianWallMs(
        options.repetitions, [&] { embree.intersectAllInPackets(coherentRays, packets); });
    std::size_t packetsAgreeing = 0;
    for (std::size_t i = 0; i < coherentRays.size(); ++i)
        packetsAgreeing += accel::hitsAgree(packets[i], single[i], tolerance);
    const SubsetResult incoherent =
        compareClosest(tracer, embree, incoherentRays, tolerance, options.repetitions);
    // What binning would buy: the incoherent rays in coherenceSorted order (not in "all").
    const SubsetResult binned = compareClosest(
        tracer, embree,
        accel::coherenceSorted(incoherentRays, scene.worldBounds().min, scene.worldBounds().max),
        tolerance, options.repetitions);
    SubsetResult all = coherent;
    all.add(incoherent);
    // Shadow-style rays: the incoherent rays cut to a tenth of the scene's extent.
    std::vector<shading::Ray> shadowRays = incoherentRays;
    for (shading::Ray& ray : shadowRays)
        ray.tMax = 0.1f * scene.worldBounds().extent();
    const SubsetResult any = compareAny(tracer, embree, shadowRays, options.repetitions);

    json result = all.toJson();
    result["scene"] = options.scene;
    result["triangles"] = triangles.size();
    result["seed"] = options.seed;
    result["repetitions"] = options.repetitions;
    result["coherent"] = coherent.toJson();
    {
        json& c = result["coherent"];
        const double packetRate = packetMs > 0 ? coherent.rays / (packetMs * 1e3) : 0.0;
        c["embree_packet8_mrays_per_s"] = packetRate;
        c["ratio_to_packet8"] =
            packetRate > 0 ? c["gpu_mrays_per_s"].get<double>() / packetRate : 0.0;
        c["packet8_agree_fraction"] =
            coherent.rays ? double(packetsAgreeing) / double(coherent.rays) : 1.0;
    }
    result["incoherent"] = incoherent.toJson();
    result["incoherent_binned"] = binned.toJson();
    result["any_hit"] = any.toJson();
    result["device"] = deviceJson(context.info());
    result["bvh"] = {{"nodes", bvh.stats.nodes},
                     {"leaves", bvh.stats.leaves},
                     {"triangle_references", bvh.stats.triangleReferences},
                     {"depth", bvh.stats.depth},
                     {"sah_cost", bvh.stats.sahCost},
                     {"build_ms", buildMs}};
    if (options.time)
        result["refit"] = refit;
    if (options.json) {
        std::cout << result.dump(2) << "\n";
    } else {
        auto line = [](const char* label, const json& j) {
            std::cout << label << ": " << j["rays"] << " rays, agree " << j["agree_fraction"]
                      << ", GPU " << j["gpu_mrays_per_s"] << " Mrays/s, Embree "
                      << j["embree_mrays_per_s"] << " Mrays/s, ratio " << j["ratio"]
                      << ", nodes per ray " << j["gpu_nodes_per_ray"] << ", lane utilization "
                      << j["gpu_lane_utilization"] << "\n";
        };
        std::cout << options.scene << ": " << triangles.size() << " triangles, BVH "
                  << bvh.stats.nodes << " nodes, depth " << bvh.stats.depth << ", built in "
                  << buildMs << " ms\n";
        line("all", result);
        line("coherent", result["coherent"]);
        std::cout << "coherent, Embree rtcIntersect8 (coherent flag): "
                  << result["coherent"]["embree_packet8_mrays_per_s"] << " Mrays/s, GPU ratio "
                  << result["coherent"]["ratio_to_packet8"] << ", agree with rtcIntersect1 "
                  << result["coherent"]["packet8_agree_fraction"] << "\n";
        line("incoherent", result["incoherent"]);
        line("incoherent, binned", result["incoherent_binned"]);
        line("any-hit", result["any_hit"]);
        if (options.time)
            std::cout << "refitted to t = " << *options.time << " s: " << refit["refitted_nodes"]
                      << " nodes over " << refit["moving_references"]
                      << " moving triangle references in " << refit["refit_gpu_ms"]
                      << " ms (GPU, median); a rebuild without spatial splits takes "
                      << refit["rebuild_ms"] << " ms (host)\n";
    }
    const double worst = std::min({result["agree_fraction"].get<double>(),
                                   result["coherent"]["packet8_agree_fraction"].get<double>(),
                                   result["incoherent_binned"]["agree_fraction"].get<double>(),
                                   result["any_hit"]["agree_fraction"].get<double>()});
    if (worst < options.minAgreement)
        throw CheckFailed("GPU and Embree agree on " + std::to_string(worst) +
                          " of rays, below --min-agreement " +
                          std::to_string(options.minAgreement));
}

} // namespace

void registerTraceTestCommand(CLI::App& app) {
    auto options = std::make_shared<TraceTestOptions>();
    auto* command = app.add_subcommand(
        "trace-test", "Trace seeded rays on the GPU and with Embree; report agreement and speed");
    options->gpu.addTo(*command);
    command->add_option("--scene", options->scene, "built-in scene name or scene/glTF path")
        ->required();
    command->add_option("--rays", options->rays, "rays: half camera rays, half surface rays")
        ->check(CLI::Range(std::size_t(2), std::size_t(100000000)))
        ->capture_default_str();
    command->add_option("--seed", options->seed, "random seed")->capture_default_str();
    command->add_option("--repetitions", options->repetitions, "timed runs per tracer (median)")
        ->check(CLI::Range(1, 1000))
        ->capture_default_str();
    command
        ->add_option("--min-agreement", options->minAgreement,
                     "exit 1 when the agreeing fraction is below this")
        ->check(CLI::Range(0.0, 1.0))
        ->capture_default_str();
    command
        ->add_option("--time", options->time,
                     "refit the tree to the scene's pose at this animation time, s, and trace that")
        ->check(CLI::NonNegativeNumber);
    command->add_flag("--json", options->json, "print JSON");
    command->callback([options] { run(*options); });
}

} // namespace glint::cli
