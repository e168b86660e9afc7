#pragma once
// Reading a glint-results-1 folder (bench/harness/README.md): run.json and every finished
// configuration (one whose result.json exists). Malformed input throws InputError naming the file.

#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace glint::report {

struct ConfigResult {
    std::filesystem::path dir; // configs/<id>/
    nlohmann::json result;     // result.json as read, validated
};

struct ResultsFolder {
    std::filesystem::path dir;
    nlohmann::json run;                          // run.json
    std::map<std::string, ConfigResult> configs; // finished configurations by id
    std::vector<std::string> unfinished;         // config folders without result.json
    std::optional<nlohmann::json> gate;          // gate.json when present
};

ResultsFolder loadResults(const std::filesystem::path& dir);

// The base of --baseline: a results folder, a glint-baseline-1 file (`glint baseline update`),
// or a baselines root, where <root>/<device class>/<spec name>.json is chosen by head's
// provenance and spec, or else one of another class of the same driver. A baseline carries its
// numbers and, where stored, each configuration's approved image.exr (no previews).
ResultsFolder loadBaseline(const std::filesystem::path& path, const ResultsFolder& head);

// Median, min and max of samples (throws nothing; empty gives nulls).
nlohmann::json spread(const std::vector<double>& samples);

} // namespace glint::report
