#include "report/results.hpp"

#include "core/error.hpp"
#include "harness/baseline.hpp"

#include <algorithm>
#include <fstream>
#include <sstream>

namespace fs = std::filesystem;
using nlohmann::json;

namespace glint::report {
namespace {

json readJson(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in)
        throw InputError(path.string() + ": cannot be read");
    std::ostringstream text;
    text << in.rdbuf();
    try {
        return json::parse(text.str());
    } catch (const json::parse_error& e) {
        std::string what = e.what();
        std::replace(what.begin(), what.end(), '\n', ' ');
        throw InputError(path.string() + ": invalid JSON (" + what + ")");
    }
}

[[noreturn]] void bad(const fs::path& path, const std::string& problem) {
    throw InputError(path.string() + ": " + problem);
}

bool isNumberArray(const json& value) {
    if (!value.is_array() || value.empty())
        return false;
    return std::all_of(value.begin(), value.end(), [](const json& v) { return v.is_number(); });
}

void validateResult(const fs::path& file, const json& r, const std::string& folderName) {
    if (!r.is_object())
        bad(file, "not a JSON object");
    if (!r.contains("id") || !r["id"].is_string())
        bad(file, "missing string field 'id'");
    if (r["id"].get<std::string>() != folderName)
        bad(file, "id '" + r["id"].get<std::string>() + "' differs from its folder name '" +
                      folderName + "'");
    for (const char* key : {"scene", "mode"})
        if (r.contains(key) && !r[key].is_string() && !r[key].is_null())
            bad(file, std::string("field '") + key + "' is not a string");
    // A configuration that failed (status other than "ok") keeps whatever it has: the report
    // shows it as failed with its error.
    if (r.contains("status") && r["status"] != "ok")
        return;
    for (const char* key : {"width", "height"})
        if (!r.contains(key) || !r[key].is_number_integer() || r[key].get<long long>() <= 0)
            bad(file, std::string("missing or invalid '") + key + "'");
    if (!r.contains("timing") || !r["timing"].is_object())
        bad(file, "missing object 'timing'");
    const json& timing = r["timing"];
    if (!timing.contains("frame_ms") || !isNumberArray(timing["frame_ms"]))
        bad(file, "'timing.frame_ms' is not a non-empty array of numbers");
    if (timing.contains("passes")) {
        if (!timing["passes"].is_array())
            bad(file, "'timing.passes' is not an array");
        for (const json& pass : timing["passes"])
            if (!pass.is_object() || !pass.contains("name") || !pass["name"].is_string() ||
                !pass.contains("ms") || !isNumberArray(pass["ms"]))
                bad(file, "an entry of 'timing.passes' lacks a string 'name' or numbers 'ms'");
    }
    if (r.contains("metrics") && !r["metrics"].is_null()) {
        if (!r["metrics"].is_object())
            bad(file, "'metrics' is neither an object nor null");
    }
}

} // namespace

json spread(const std::vector<double>& samples) {
    if (samples.empty())
        return {{"median", nullptr}, {"min", nullptr}, {"max", nullptr}, {"n", 0}};
    std::vector<double> sorted = samples;
    std::sort(sorted.begin(), sorted.end());
    const std::size_t n = sorted.size();
    const double median = n % 2 ? sorted[n / 2] : 0.5 * (sorted[n / 2 - 1] + sorted[n / 2]);
    return {{"median", median},
            {"min", sorted.front()},
            {"max", sorted.back()},
            {"n", n},
            {"samples", samples}};
}

ResultsFolder loadResults(const fs::path& dir) {
    ResultsFolder folder;
    folder.dir = dir;
    if (!fs::is_directory(dir))
        bad(dir, "results folder does not exist");
    const fs::path runFile = dir / "run.json";
    if (!fs::is_regular_file(runFile))
        bad(runFile, "missing: not a glint results folder");
    folder.run = readJson(runFile);
    if (!folder.run.is_object())
        bad(runFile, "not a JSON object");
    if (folder.run.value("format", std::string()) != "glint-results-1")
        bad(runFile, "format is not \"glint-results-1\"");
    if (folder.run.contains("provenance") && !folder.run["provenance"].is_object())
        bad(runFile, "'provenance' is not an object");
    const fs::path configs = dir / "configs";
    if (fs::is_directory(configs)) {
        std::vector<fs::path> entries;
        for (const fs::directory_entry& entry : fs::directory_iterator(configs))
            if (entry.is_directory())
                entries.push_back(entry.path());
        std::sort(entries.begin(), entries.end());
        for (const fs::path& config : entries) {
            const std::string name = config.filename().string();
            const fs::path resultFile = config / "result.json";
            if (!fs::is_regular_file(resultFile)) {
                folder.unfinished.push_back(name);
                continue;
            }
            json result = readJson(resultFile);
            validateResult(resultFile, result, name);
            folder.configs.emplace(name, ConfigResult{config, std::move(result)});
        }
    }
    const fs::path gateFile = dir / "gate.json";
    if (fs::is_regular_file(gateFile))
        folder.gate = readJson(gateFile);
    return folder;
}

namespace {

// A baseline entry's timing summary holds its raw samples.
json samplesOf(const fs::path& file, const json& summary, const std::string& what) {
    if (!summary.is_object() || !summary.contains("samples") || !isNumberArray(summary["samples"]))
        bad(file, what + " has no samples");
    return summary["samples"];
}

ResultsFolder fromBaselineFile(const fs::path& file) {
    const json data = readJson(file);
    if (!data.is_object() || data.value("format", std::string()) != "glint-baseline-1")
        bad(file, "format is not \"glint-baseline-1\"");
    if (!data.contains("configs") || !data["configs"].is_object())
        bad(file, "missing object 'configs'");
    ResultsFolder folder;
    folder.dir = file;
    folder.run = {{"format", "glint-results-1"},
                  {"provenance", data.value("provenance", json::object())},
                  {"spec_path", file.string()}};
    for (const auto& [id, entry] : data["configs"].items()) {
        json passes = json::array();
        if (entry.contains("passes") && entry["passes"].is_object())
            for (const auto& [name, summary] : entry["passes"].items())
                passes.push_back(
                    {{"name", name}, {"ms", samplesOf(file, summary, id + " pass " + name)}});
        json settings = entry.value("settings", json::object());
        json result = {
            {"id", id},
            {"exact", entry.value("exact", false)},
            {"settings", settings},
            {"timing",
             {{"frame_ms", samplesOf(file, entry.value("frame_ms", json()), id + " frame_ms")},
              {"passes", passes}}},
            {"metrics", entry.contains("metrics") ? entry["metrics"] : json(nullptr)},
            {"image_hash", entry.value("image_hash", json(nullptr))}};
        // The approved image, when the baseline has one (<spec>/<id>/image.exr beside the file);
        // a folder that does not exist otherwise, so nothing is copied from it.
        fs::path dir = file.parent_path() / ".no-images" / id;
        if (entry.contains("image") && entry["image"].is_string())
            dir = (file.parent_path() / entry["image"].get<std::string>()).parent_path();
        folder.configs.emplace(id, ConfigResult{dir, result});
    }
    return folder;
}

} // namespace

ResultsFolder loadBaseline(const fs::path& path, const ResultsFolder& head) {
    if (fs::is_regular_file(path / "run.json"))
        return loadResults(path);
    if (fs::is_regular_file(path))
        return fromBaselineFile(path);
    if (!fs::is_directory(path))
        bad(path, "neither a results folder, a baseline file nor a baselines folder");
    const harness::Provenance provenance =
        harness::provenanceFromJson(head.run.value("provenance", json::object()));
    const std::string spec = head.run.contains("spec") && head.run["spec"].is_object()
                                 ? head.run["spec"].value("name", std::string())
                                 : std::string();
    const fs::path file =
        spec.empty() ? fs::path() : harness::findBaselineFile(path, provenance, spec);
    if (file.empty())
        bad(path, "no baseline for device class '" + provenance.deviceClass +
                      "' (or its driver "
                      "class) and spec '" +
                      spec + "' (expected " +
                      (path / provenance.deviceClass / (spec + ".json")).string() + ")");
    return fromBaselineFile(file);
}

} // namespace glint::report
