#include "harness/baseline.hpp"

#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "harness/statistics.hpp"

#include <algorithm>
#include <unistd.h>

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

// Where a configuration's image lives beside its baseline file, relative to the file's folder.
fs::path imagePath(const std::string& specName, const std::string& id) {
    return fs::path(specName) / id / "image.exr";
}

// A configuration's image worth storing: the changed check's base. Exact configurations gate
// their hash instead, so theirs are not kept.
bool storesImage(const ResultsFolder& folder, const ConfigResult& result) {
    return result.status == "ok" && !result.exact &&
           fs::is_regular_file(configDirectory(folder.path, result.id) / "image.exr");
}

// Copies the images worth storing into <class>/<spec>/<id>/, replacing what an earlier update
// left there only once every copy is done.
void storeImages(const ResultsFolder& folder, const fs::path& classDirectory) {
    const fs::path target = classDirectory / folder.specName;
    const fs::path stage =
        classDirectory / ("." + folder.specName + ".tmp-" + std::to_string(::getpid()));
    fs::remove_all(stage);
    try {
        for (const auto& [id, result] : folder.configs) {
            if (!storesImage(folder, result))
                continue;
            fs::create_directories(stage / id);
            fs::copy_file(configDirectory(folder.path, id) / "image.exr", stage / id / "image.exr");
        }
        fs::remove_all(target);
        if (fs::exists(stage))
            fs::rename(stage, target);
    } catch (const fs::filesystem_error& e) {
        fs::remove_all(stage);
        throw InputError(target.string() + ": cannot store the baseline images: " + e.what());
    }
}

} // namespace

json baselineJson(const ResultsFolder& folder) {
    json configs = json::object();
    for (const auto& [id, result] : folder.configs) {
        if (result.status != "ok")
            continue;
        const bool hasImage = storesImage(folder, result);
        json passes = json::object();
        for (const PassSamples& pass : result.passes)
            passes[pass.name] = summary(pass.ms);
        json counts = json::object();
        for (const auto& [name, samples] : result.counts)
            counts[name] = summary(samples);
        configs[id] = {
            {"exact", result.exact},
            {"frame_ms", summary(result.frameMs)},
            {"passes", passes},
            {"counts", counts},
            {"metrics", result.metrics ? *result.metrics : json()},
            {"values", result.json.value("values", json())},
            {"image_hash", result.imageHash},
            {"image", hasImage ? json(imagePath(folder.specName, id).generic_string()) : json()},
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
    storeImages(folder, file.parent_path());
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
            if (entry.contains("image") && entry["image"].is_string()) {
                const fs::path image = file.parent_path() / entry["image"].get<std::string>();
                if (fs::is_regular_file(image))
                    s.image = image;
            }
            set.configs.emplace(id, std::move(s));
        }
    } catch (const json::exception& e) {
        throw InputError(file.string() + ": malformed baseline: " + e.what());
    }
    return set;
}

fs::path findBaselineFile(const fs::path& root, const Provenance& head,
                          const std::string& specName) {
    const fs::path own = root / head.deviceClass / (specName + ".json");
    if (fs::is_regular_file(own))
        return own;
    // Another class of the same driver (another CPU): its portable numbers still apply. Folder
    // names sort, so the choice does not depend on the order the file system lists them in.
    std::vector<fs::path> candidates;
    std::error_code error;
    for (const auto& entry : fs::directory_iterator(root, error))
        if (fs::is_regular_file(entry.path() / (specName + ".json")))
            candidates.push_back(entry.path() / (specName + ".json"));
    std::sort(candidates.begin(), candidates.end());
    for (const fs::path& file : candidates) {
        const json data = readJsonFile(file);
        if (data.value("format", "") == kBaselineFormat && data.contains("provenance") &&
            driverClassOf(provenanceFromJson(data["provenance"])) == driverClassOf(head))
            return file;
    }
    return {};
}

SampleSet loadBase(const fs::path& path, const SampleSet& head) {
    if (isResultsFolder(path))
        return samplesFromResults(loadResults(path));
    if (fs::is_regular_file(path))
        return loadBaseline(path);
    if (fs::is_directory(path)) {
        const fs::path file = findBaselineFile(path, head.provenance, head.specName);
        if (file.empty())
            throw InputError(
                path.string() + ": no baseline of spec " + head.specName + " for driver class " +
                driverClassOf(head.provenance) + " (expected " +
                (path / head.provenance.deviceClass / (head.specName + ".json")).string() +
                "; create it with `glint baseline update --from DIR`)");
        return loadBaseline(file);
    }
    throw InputError(path.string() + ": neither a results folder nor a baseline file");
}

} // namespace glint::harness
