#include "harness/benchmark_json.hpp"

#include "core/atomic_file.hpp"

#include <thread>

namespace glint::harness {

using nlohmann::json;

json benchmarkJson(const ResultsFolder& folder) {
    const Provenance& p = folder.provenance;
    json context = {{"date", p.date},
                    {"host_name", p.cpu},
                    {"executable", "glint sweep"},
                    {"num_cpus", std::thread::hardware_concurrency()},
                    {"mhz_per_cpu", 0},
                    {"cpu_scaling_enabled", false},
                    {"caches", json::array()},
                    {"library_build_type", p.buildType == "Debug" ? "debug" : "release"},
                    {"glint_commit", p.commit},
                    {"glint_device", p.device},
                    {"glint_device_class", p.deviceClass}};
    json benchmarks = json::array();
    int family = 0;
    const auto add = [&](const std::string& name, const std::vector<double>& samples) {
        for (std::size_t r = 0; r < samples.size(); ++r)
            benchmarks.push_back({{"name", name},
                                  {"family_index", family},
                                  {"per_family_instance_index", 0},
                                  {"run_name", name},
                                  {"run_type", "iteration"},
                                  {"repetitions", samples.size()},
                                  {"repetition_index", r},
                                  {"threads", 1},
                                  {"iterations", 1},
                                  {"real_time", samples[r]},
                                  {"cpu_time", samples[r]},
                                  {"time_unit", "ms"}});
        ++family;
    };
    for (const auto& [id, result] : folder.configs) {
        if (result.status != "ok")
            continue;
        add(id + "/frame", result.frameMs);
        for (const PassSamples& pass : result.passes)
            add(id + "/" + pass.name, pass.ms);
    }
    return {{"context", context}, {"benchmarks", benchmarks}};
}

void writeBenchmarkJson(const ResultsFolder& folder, const std::filesystem::path& path) {
    writeTextAtomically(path, benchmarkJson(folder).dump(2));
}

} // namespace glint::harness
