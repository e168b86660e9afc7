#include "harness/results.hpp"

#include "core/error.hpp"

#include <algorithm>
#include <cctype>
#include <chrono>
#include <ctime>
#include <fstream>
#include <regex>

namespace glint::harness {

namespace fs = std::filesystem;
using nlohmann::json;

json toJson(const Provenance& p) {
    return {{"commit", p.commit},
            {"dirty", p.dirty},
            {"build_type", p.buildType},
            {"compiler", p.compiler},
            {"glint_version", p.version},
            {"device", p.device},
            {"driver", p.driver},
            {"device_class", p.deviceClass},
            {"driver_class", p.driverClass},
            {"cpu", p.cpu},
            {"cpu_threads", p.cpuThreads},
            {"date", p.date}};
}

Provenance provenanceFromJson(const json& j) {
    Provenance p;
    p.commit = j.value("commit", "");
    p.dirty = j.value("dirty", false);
    p.buildType = j.value("build_type", "");
    p.compiler = j.value("compiler", "");
    p.version = j.value("glint_version", "");
    p.device = j.value("device", "");
    p.driver = j.value("driver", "");
    p.deviceClass = j.value("device_class", "");
    p.driverClass = j.value("driver_class", "");
    p.cpu = j.value("cpu", "");
    p.cpuThreads = j.value("cpu_threads", 0);
    p.date = j.value("date", "");
    return p;
}

std::vector<std::string> provenanceDifferences(const Provenance& a, const Provenance& b) {
    std::vector<std::string> differences;
    const auto check = [&](const char* name, const std::string& x, const std::string& y) {
        if (x != y)
            differences.push_back(std::string(name) + " (" + x + " vs " + y + ")");
    };
    check("commit", a.commit, b.commit);
    check("dirty", a.dirty ? "true" : "false", b.dirty ? "true" : "false");
    check("build_type", a.buildType, b.buildType);
    check("compiler", a.compiler, b.compiler);
    check("device", a.device, b.device);
    check("driver", a.driver, b.driver);
    check("device_class", a.deviceClass, b.deviceClass);
    check("driver_class", a.driverClass, b.driverClass);
    check("cpu", a.cpu, b.cpu);
    check("cpu_threads", std::to_string(a.cpuThreads), std::to_string(b.cpuThreads));
    return differences;
}

namespace {

// Lower-case letters, digits and dots; every other run of characters becomes one '-'.
std::string slug(const std::string& text) {
    std::string out;
    for (char c : text) {
        if (std::isalnum(static_cast<unsigned char>(c)) || c == '.')
            out += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
        else if (!out.empty() && out.back() != '-')
            out += '-';
    }
    while (!out.empty() && out.back() == '-')
        out.pop_back();
    return out.empty() ? std::string("unknown") : out;
}

} // namespace

std::string driverClassOf(const std::string& deviceName, const std::string& driverInfo) {
    std::string device = deviceName.substr(0, deviceName.find('('));
    // Driver: its name and major.minor version ("Mesa 22.3.6 (LLVM 15.0.6)" -> "mesa-22.3").
    std::string driver = driverInfo.substr(0, driverInfo.find('('));
    static const std::regex version(R"(([0-9]+)\.([0-9]+)(\.[0-9.]+)?)");
    std::smatch match;
    if (std::regex_search(driver, match, version))
        driver = match.prefix().str() + match[1].str() + "." + match[2].str();
    return slug(device) + "-" + slug(driver);
}

std::string cpuDeviceClassOf(const std::string& driverClass, const std::string& cpuModel,
                             int threads) {
    // "(R)", "(TM)" and "CPU" say nothing about the model.
    static const std::regex noise(R"(\((R|TM|r|tm)\)|\bCPU\b)");
    const std::string model = std::regex_replace(cpuModel, noise, " ");
    return driverClass + "-" + slug(model) + "-" + std::to_string(std::max(threads, 1)) + "cpu";
}

std::string utcNowIso() {
    const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
    std::tm utc{};
    gmtime_r(&now, &utc);
    char text[32];
    std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", &utc);
    return text;
}

json readJsonFile(const fs::path& path) {
    std::ifstream in(path);
    if (!in)
        throw InputError(path.string() + ": cannot open");
    try {
        return json::parse(in);
    } catch (const json::parse_error& e) {
        // Errors are one line (the CLI's contract); the parser may quote a newline it read.
        std::string what = e.what();
        std::replace(what.begin(), what.end(), '\n', ' ');
        throw InputError(path.string() + ": not valid JSON: " + what);
    }
}

ConfigResult configResultFromJson(const json& j) {
    ConfigResult r;
    r.json = j;
    r.id = j.at("id").get<std::string>();
    r.status = j.value("status", "ok");
    r.exact = j.value("exact", false);
    if (j.contains("timing") && j["timing"].is_object()) {
        const json& timing = j["timing"];
        r.frameMs = timing.value("frame_ms", std::vector<double>{});
        for (const json& pass : timing.value("passes", json::array()))
            r.passes.push_back(
                {pass.at("name").get<std::string>(), pass.at("ms").get<std::vector<double>>()});
    }
    if (j.contains("counts") && j["counts"].is_object())
        for (const auto& [pass, counters] : j["counts"].items())
            for (const auto& [counter, values] : counters.items())
                r.counts[pass + "/" + counter] = values.get<std::vector<double>>();
    if (j.contains("metrics") && j["metrics"].is_object())
        r.metrics = j["metrics"];
    if (j.contains("image_hash") && j["image_hash"].is_string())
        r.imageHash = j["image_hash"].get<std::string>();
    return r;
}

namespace {

[[noreturn]] void bad(const fs::path& file, const std::string& problem) {
    throw InputError(file.string() + ": " + problem);
}

bool isNumberArray(const json& value) {
    return value.is_array() && !value.empty() &&
           std::all_of(value.begin(), value.end(), [](const json& v) { return v.is_number(); });
}

// What every reader relies on, checked once with the file and field named; a failed
// configuration keeps whatever it has (readers show it as failed with its error).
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
    if (r.contains("metrics") && !r["metrics"].is_null() && !r["metrics"].is_object())
        bad(file, "'metrics' is neither an object nor null");
}

} // namespace

bool isResultsFolder(const fs::path& directory) {
    return fs::is_regular_file(directory / "run.json");
}

fs::path configDirectory(const fs::path& results, const std::string& id) {
    return results / "configs" / id;
}

ResultsFolder loadResults(const fs::path& directory) {
    if (!fs::is_directory(directory))
        bad(directory, "results folder does not exist");
    const fs::path runFile = directory / "run.json";
    if (!isResultsFolder(directory))
        bad(runFile, "missing: not a results folder");
    ResultsFolder folder;
    folder.path = directory;
    folder.run = readJsonFile(runFile);
    if (!folder.run.is_object() || folder.run.value("format", "") != kResultsFormat)
        bad(runFile, std::string("format is not ") + kResultsFormat);
    if (folder.run.contains("provenance") && !folder.run["provenance"].is_object())
        bad(runFile, "'provenance' is not an object");
    if (folder.run.contains("spec") && !folder.run["spec"].is_object())
        bad(runFile, "'spec' is not an object");
    folder.provenance = provenanceFromJson(folder.run.value("provenance", json::object()));
    folder.specName = folder.run.contains("spec") ? folder.run["spec"].value("name", "") : "";
    const fs::path configs = directory / "configs";
    if (!fs::is_directory(configs))
        return folder;
    for (const auto& entry : fs::directory_iterator(configs)) {
        if (!entry.is_directory())
            continue;
        const std::string name = entry.path().filename().string();
        const fs::path file = entry.path() / "result.json";
        if (!fs::is_regular_file(file)) {
            folder.unfinished.push_back(name); // started, no result.json yet
            continue;
        }
        const json data = readJsonFile(file);
        validateResult(file, data, name);
        try {
            ConfigResult result = configResultFromJson(data);
            folder.configs.emplace(result.id, std::move(result));
        } catch (const json::exception& e) {
            throw InputError(file.string() + ": malformed result: " + e.what());
        }
    }
    // The file system lists folders in no particular order.
    std::sort(folder.unfinished.begin(), folder.unfinished.end());
    return folder;
}

} // namespace glint::harness
