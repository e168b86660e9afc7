#pragma once
// The results folder (bench/harness/README.md, format glint-results-1): run.json with the
// provenance and the spec, and configs/<id>/result.json per finished configuration, written last
// and atomically so its presence means "done". Readers here are shared by the gate, merge,
// baselines, history and the Google Benchmark export.

#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace glint::harness {

inline constexpr const char* kResultsFormat = "glint-results-1";

struct Provenance {
    std::string commit;
    bool dirty = false;
    std::string buildType;
    std::string compiler;
    std::string version;
    std::string device;
    std::string driver;
    // What a timing is compared within: the driver class, and on a CPU device also the CPU
    // model and the threads that render ("llvmpipe-mesa-22.3-amd-epyc-2cpu").
    std::string deviceClass;
    // The device and driver only ("llvmpipe-mesa-22.3"): counts, image hashes and quality are
    // compared within it, whatever the CPU.
    std::string driverClass;
    std::string cpu;
    int cpuThreads = 0; // threads of a CPU device; 0 for a GPU
    std::string date;   // ISO 8601, UTC
};

nlohmann::json toJson(const Provenance& provenance);
Provenance provenanceFromJson(const nlohmann::json& json);

// The fields two runs must share to be merged or compared as one sweep: everything but the date.
std::vector<std::string> provenanceDifferences(const Provenance& a, const Provenance& b);

// "llvmpipe-mesa-22.3": the device name up to its first parenthesis and the driver's name and
// major.minor version, so numbers from different devices or drivers are never compared.
std::string driverClassOf(const std::string& deviceName, const std::string& driverInfo);

// A CPU device's class: its driver class, the CPU model and the rendering threads
// ("llvmpipe-mesa-22.3" + "AMD EPYC 7B13" + 2 -> "llvmpipe-mesa-22.3-amd-epyc-7b13-2cpu").
std::string cpuDeviceClassOf(const std::string& driverClass, const std::string& cpuModel,
                             int threads);

// The class a provenance's timings may be compared within; older files without a driver class
// named only the driver.
inline const std::string& driverClassOf(const Provenance& provenance) {
    return provenance.driverClass.empty() ? provenance.deviceClass : provenance.driverClass;
}

std::string utcNowIso(); // 2026-01-31T12:34:56Z

struct PassSamples {
    std::string name;
    std::vector<double> ms; // per-repetition median GPU ms
};

struct ConfigResult {
    nlohmann::json json; // the whole result.json
    std::string id;
    std::string status; // "ok" or "failed"
    bool exact = false;
    std::vector<double> frameMs; // per-repetition median frame ms
    std::vector<PassSamples> passes;
    // Low-noise counts per repetition, "<pass>/<counter>" or "process/instructions".
    std::map<std::string, std::vector<double>> counts;
    std::optional<nlohmann::json> metrics; // null: unscored
    std::string imageHash;
};

ConfigResult configResultFromJson(const nlohmann::json& json);

struct ResultsFolder {
    std::filesystem::path path;
    nlohmann::json run; // run.json
    Provenance provenance;
    std::string specName;
    std::map<std::string, ConfigResult> configs; // finished configurations by id
    std::vector<std::string> unfinished;         // configuration folders without result.json
};

// Throws InputError naming the file when run.json or a result.json is missing or malformed: a
// result's id must be its folder's name, and a configuration that did not fail needs its size and
// a non-empty frame_ms.
ResultsFolder loadResults(const std::filesystem::path& directory);
bool isResultsFolder(const std::filesystem::path& directory);

std::filesystem::path configDirectory(const std::filesystem::path& results, const std::string& id);

// Reads a JSON file; InputError naming the file when it is missing or malformed.
nlohmann::json readJsonFile(const std::filesystem::path& path);

} // namespace glint::harness
