#include "pipeline/timings_report.hpp"

#include "core/host_cpu.hpp"
#include "core/quantile.hpp"
#include "core/version.hpp"

#include <algorithm>
#include <cmath>
#include <map>

namespace glint {

namespace {

using nlohmann::json;

// Nearest-rank percentile of an unsorted sample (p in [0,1]).
double percentile(std::vector<double> values, double p) {
    std::sort(values.begin(), values.end());
    const auto rank = static_cast<std::size_t>(std::ceil(p * values.size()));
    return values[std::clamp<std::size_t>(rank, 1, values.size()) - 1];
}

std::string scopePath(const gpu::FrameTimings& frame, int index) {
    const gpu::ScopeTiming& scope = frame.scopes[index];
    return scope.parent < 0 ? scope.name : scopePath(frame, scope.parent) + "/" + scope.name;
}

json scopeTree(const gpu::FrameTimings& frame, int parent) {
    json children = json::array();
    for (int i = 0; i < static_cast<int>(frame.scopes.size()); ++i) {
        const gpu::ScopeTiming& scope = frame.scopes[i];
        if (scope.parent != parent)
            continue;
        json entry = {{"name", scope.name}, {"gpu_ms", scope.gpuMs}, {"cpu_ms", scope.cpuMs}};
        json nested = scopeTree(frame, i);
        if (!nested.empty())
            entry["scopes"] = std::move(nested);
        children.push_back(std::move(entry));
    }
    return children;
}

json summaryEntry(const std::string& name, const std::vector<double>& samples) {
    return {{"name", name},
            {"median_ms", median(samples)},
            {"p95_ms", percentile(samples, 0.95)},
            {"min_ms", *std::min_element(samples.begin(), samples.end())},
            {"samples", samples.size()}};
}

} // namespace

json deviceJson(const gpu::DeviceInfo& device) {
    json entry = {{"index", device.index},
                  {"name", device.name},
                  {"type", device.type},
                  {"driver_name", device.driverName},
                  {"driver_info", device.driverInfo},
                  {"api_version", device.apiVersion},
                  {"vendor_id", device.vendorId},
                  {"device_id", device.deviceId}};
    // A CPU device's speed is the host's: its model and the threads that render.
    if (device.type == "cpu") {
        entry["cpu_model"] = cpuModel();
        entry["cpu_threads"] = cpuDeviceThreads();
    }
    return entry;
}

json timingsJson(const gpu::DeviceInfo& device, vk::Extent2D extent, const json& settings,
                 const RunTimings& timings) {
    json frames = json::array();
    // Insertion-ordered sample lists, so the summary lists passes in frame order.
    std::vector<std::pair<std::string, std::vector<double>>> passSamples, scopeSamples;
    auto addSample = [](auto& list, const std::string& name, double value) {
        auto it = std::find_if(list.begin(), list.end(), [&](auto& e) { return e.first == name; });
        if (it == list.end())
            list.push_back({name, {value}});
        else
            it->second.push_back(value);
    };
    std::vector<double> frameSamples;
    std::map<std::string, std::map<std::string, std::vector<double>>> countSamples;
    for (std::size_t f = 0; f < timings.frames.size(); ++f) {
        const gpu::FrameTimings& frame = timings.frames[f];
        const bool warmup = f < timings.warmupFrames;
        json entry = {{"index", frame.index},
                      {"warmup", warmup},
                      {"passes", scopeTree(frame, -1)},
                      {"gpu_total_ms", frame.gpuTotalMs},
                      {"cpu_ms", frame.cpuMs}};
        if (f < timings.counts.size()) {
            entry["counts"] = timings.counts[f];
            if (!warmup)
                for (const auto& [pass, counters] : timings.counts[f])
                    for (const auto& [counter, value] : counters)
                        countSamples[pass][counter].push_back(double(value));
        }
        frames.push_back(std::move(entry));
        if (warmup)
            continue;
        frameSamples.push_back(frame.gpuTotalMs);
        for (int i = 0; i < static_cast<int>(frame.scopes.size()); ++i)
            addSample(frame.scopes[i].parent < 0 ? passSamples : scopeSamples, scopePath(frame, i),
                      frame.scopes[i].gpuMs);
    }
    json summary = {{"passes", json::array()}, {"scopes", json::array()}};
    for (const auto& [name, samples] : passSamples)
        summary["passes"].push_back(summaryEntry(name, samples));
    for (const auto& [name, samples] : scopeSamples)
        summary["scopes"].push_back(summaryEntry(name, samples));
    // Counts per pass: the median frame's (they differ between frames only where the work
    // does, e.g. with the raster jitter or a fractional ray rate's pattern).
    json counts = json::object();
    for (const auto& [pass, counters] : countSamples)
        for (const auto& [counter, samples] : counters)
            counts[pass][counter] = median(samples);
    summary["counts"] = std::move(counts);
    summary["median_frame_ms"] = frameSamples.empty() ? 0.0 : median(frameSamples);
    summary["frames"] = frameSamples.size();
    return {{"glint_version", buildInfo().version},
            {"git_commit", buildInfo().gitCommit},
            {"git_dirty", buildInfo().gitDirty},
            {"device", deviceJson(device)},
            {"width", extent.width},
            {"height", extent.height},
            {"settings", settings},
            {"warmup_frames", timings.warmupFrames},
            {"wall_ms", timings.wallMs},
            {"frames", std::move(frames)},
            {"summary", std::move(summary)}};
}

json traceJson(const gpu::DeviceInfo& device, const RunTimings& timings) {
    constexpr int kGpuTrack = 1, kCpuTrack = 2;
    json events = json::array();
    auto name = [&](const char* kind, int tid, const std::string& value) {
        events.push_back(
            {{"ph", "M"}, {"name", kind}, {"pid", 1}, {"tid", tid}, {"args", {{"name", value}}}});
    };
    events.push_back({{"ph", "M"},
                      {"name", "process_name"},
                      {"pid", 1},
                      {"args", {{"name", "glint on " + device.name}}}});
    name("thread_name", kGpuTrack, "GPU timestamps");
    name("thread_name", kCpuTrack, "CPU recording");
    // Trace-event times are microseconds.
    auto complete = [&](const std::string& label, int tid, double beginMs, double durationMs,
                        const json& args) {
        events.push_back({{"name", label},
                          {"cat", tid == kGpuTrack ? "gpu" : "cpu"},
                          {"ph", "X"},
                          {"pid", 1},
                          {"tid", tid},
                          {"ts", beginMs * 1000.0},
                          {"dur", durationMs * 1000.0},
                          {"args", args}});
    };
    for (const gpu::FrameTimings& frame : timings.frames) {
        const json frameArgs = {{"frame", frame.index}};
        const std::string frameLabel = "frame " + std::to_string(frame.index);
        complete(frameLabel, kGpuTrack, frame.gpuStartMs, frame.gpuTotalMs, frameArgs);
        complete(frameLabel, kCpuTrack, frame.cpuBeginMs, frame.cpuMs, frameArgs);
        for (const gpu::ScopeTiming& scope : frame.scopes) {
            complete(scope.name, kGpuTrack, frame.gpuStartMs + scope.gpuBeginMs, scope.gpuMs,
                     frameArgs);
            complete(scope.name, kCpuTrack, scope.cpuBeginMs, scope.cpuMs, frameArgs);
        }
    }
    return {{"traceEvents", std::move(events)}, {"displayTimeUnit", "ms"}};
}

} // namespace glint
