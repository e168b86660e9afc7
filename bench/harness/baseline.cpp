#include "harness/baseline.hpp"

#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "harness/statistics.hpp"

#include <algorithm>

namespace glint::harness {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

json summary(const std::vector<double>& samples) {
    return {{"median", median(samples)},
            {"mad", medianAbsoluteDeviation(samples)},
            {"min", samples.empty() ? 0.0 : *std::min_element(samples.begin(), samples.end())},
            {"max", samples.empty() ? 0.0 : *std::max_element(samples.begin(), samples.end())},
            {"samples", samples}};
}

std::vector<double> samplesOf(const json& entry) {
    return entry.at("samples").get<std::vector<double>>();
}

} // namespace

json baselineJson(const ResultsFolder& folder) {
    json configs = json::object();
    for (const auto& [id, result] : folder.configs) {
        if (result.status != "ok")
            continue;
        json passes = json::object();
        for (const PassSamples& pass : result.passes)
            passes[pass.name] = summary(pass.ms);
        json counts = json::object();
        for (const auto& [name, samples] : result.counts)
            counts[name] = summary(samples);
        configs[id] = {{"exact", result.exact},
                       {"frame_ms", summary(result.frameMs)},
                       {"passes", passes},
                       {"counts", counts},
                       {"metrics", result.metrics ? *result.metrics : json()},
                       {"values", result.json.value("values", json())},
                       {"image_hash", result.imageHash},
                       {"settings", result.json.value("settings", json::object())}};
    }
    return {{"format", kBaselineFormat},
            {"spec", folder.specName},
            {"device_class", folder.provenance.deviceClass},
            {"provenance", toJson(folder.provenance)},
            {"source", folder.path.string()},
            {"configs", configs}};
}

fs::path updateBaseline(const ResultsFolder& folder, const fs::path& root) {
    if (folder.provenance.deviceClass.empty())
        throw InputError((folder.path / "run.json").string() + ": no device class in provenance");
    if (folder.configs.empty())
        throw InputError(folder.path.string() +
                         ": no finished configuration to take a baseline of");
    const fs::path file = root / folder.provenance.deviceClass / (folder.specName + ".json");
    fs::create_directories(file.parent_path());
    writeTextAtomically(file, baselineJson(folder).dump(2) + "\n");
    return file;
}

SampleSet loadBaseline(const fs::path& file) {
    const json data = readJsonFile(file);
    if (data.value("format", "") != kBaselineFormat)
        throw InputError(file.string() + ": not a baseline (format is not " +
                         std::string(kBaselineFormat) + ")");
    SampleSet set;
    set.name = file.string();
    set.specName = data.value("spec", "");
    try {
        set.provenance = provenanceFromJson(data.at("provenance"));
        for (const auto& [id, entry] : data.at("configs").items()) {
            ConfigSamples s;
            s.id = id;
            s.exact = entry.value("exact", false);
            s.frameMs = samplesOf(entry.at("frame_ms"));
            for (const auto& [pass, value] : entry.at("passes").items())
                s.passMs[pass] = samplesOf(value);
            const json counts = entry.value("counts", json::object());
            for (const auto& [name, value] : counts.items())
                s.counts[name] = samplesOf(value);
            if (entry.contains("metrics") && entry["metrics"].is_object())
                s.metrics = entry["metrics"];
            s.values = entry.value("values", json());
            s.imageHash = entry.value("image_hash", "");
            set.configs.emplace(id, std::move(s));
        }
    } catch (const json::exception& e) {
        throw InputError(file.string() + ": malformed baseline: " + e.what());
    }
    return set;
}

SampleSet loadBase(const fs::path& path, const SampleSet& head) {
    if (isResultsFolder(path))
        return samplesFromResults(loadResults(path));
    if (fs::is_regular_file(path))
        return loadBaseline(path);
    if (fs::is_directory(path)) {
        const fs::path file = path / head.provenance.deviceClass / (head.specName + ".json");
        if (!fs::is_regular_file(file))
            throw InputError(path.string() + ": no baseline for device class " +
                             head.provenance.deviceClass + " and spec " + head.specName +
                             " (expected " + file.string() +
                             "; create it with `glint baseline update --from DIR`)");
        return loadBaseline(file);
    }
    throw InputError(path.string() + ": neither a results folder nor a baseline file");
}

} // namespace glint::harness
