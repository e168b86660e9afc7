#include "harness/merge.hpp"

#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "harness/benchmark_json.hpp"
#include "harness/results.hpp"

namespace glint::harness {

namespace fs = std::filesystem;
using nlohmann::json;

MergeSummary mergeResults(const std::vector<fs::path>& shards, const fs::path& out, bool force) {
    if (shards.empty())
        throw InputError("merge: name at least one results folder");
    if (fs::exists(out / "run.json"))
        throw InputError(out.string() + " already holds results; merge into a new folder");
    std::vector<ResultsFolder> folders;
    for (const fs::path& shard : shards)
        folders.push_back(loadResults(shard));
    const ResultsFolder& first = folders.front();
    for (std::size_t i = 1; i < folders.size(); ++i) {
        if (folders[i].run.value("spec", json()) != first.run.value("spec", json()))
            throw InputError("merge: " + shards[i].string() + " ran another spec than " +
                             shards[0].string());
        const auto differences = provenanceDifferences(first.provenance, folders[i].provenance);
        if (!differences.empty() && !force) {
            std::string list;
            for (const std::string& d : differences)
                list += (list.empty() ? "" : ", ") + d;
            throw InputError("merge: mixed provenance between " + shards[0].string() + " and " +
                             shards[i].string() + ": " + list + " (--force merges anyway)");
        }
    }
    std::map<std::string, fs::path> sources;
    for (const ResultsFolder& folder : folders)
        for (const auto& [id, result] : folder.configs) {
            if (sources.contains(id))
                throw InputError("merge: configuration " + id + " is in both " +
                                 sources[id].string() + " and " + folder.path.string());
            sources[id] = folder.path;
        }
    fs::create_directories(out / "configs");
    for (const auto& [id, source] : sources) {
        const fs::path target = configDirectory(out, id);
        const fs::path staging = out / "configs" / ("." + id + ".partial");
        fs::remove_all(staging);
        fs::copy(configDirectory(source, id), staging, fs::copy_options::recursive);
        fs::rename(staging, target);
    }
    json run = first.run;
    json from = json::array();
    for (const ResultsFolder& folder : folders)
        from.push_back({{"path", folder.path.string()},
                        {"shard", folder.run.value("shard", "")},
                        {"provenance", folder.run.value("provenance", json())}});
    run["shard"] = "merged";
    run["merged_from"] = from;
    run["merge_forced"] = force;
    writeTextAtomically(out / "run.json", run.dump(2));
    writeBenchmarkJson(loadResults(out), out / "benchmark.json");
    return {static_cast<int>(sources.size()), first.run.value("configs_total", 0)};
}

} // namespace glint::harness
