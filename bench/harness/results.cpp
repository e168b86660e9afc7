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
        throw InputError(path.string() + ": not valid JSON: " + e.what());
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

bool isResultsFolder(const fs::path& directory) {
    return fs::is_regular_file(directory / "run.json");
}

fs::path configDirectory(const fs::path& results, const std::string& id) {
    return results / "configs" / id;
}

ResultsFolder loadResults(const fs::path& directory) {
    if (!isResultsFolder(directory))
        throw InputError(directory.string() + ": not a results folder (no run.json)");
    ResultsFolder folder;
    folder.path = directory;
    folder.run = readJsonFile(directory / "run.json");
    if (folder.run.value("format", "") != kResultsFormat)
        throw InputError((directory / "run.json").string() + ": format is not " + kResultsFormat);
    folder.provenance = provenanceFromJson(folder.run.value("provenance", json::object()));
    folder.specName = folder.run.contains("spec") ? folder.run["spec"].value("name", "") : "";
    const fs::path configs = directory / "configs";
    if (!fs::is_directory(configs))
        return folder;
    for (const auto& entry : fs::directory_iterator(configs)) {
        const fs::path file = entry.path() / "result.json";
        if (!entry.is_directory() || !fs::is_regular_file(file))
            continue; // unfinished: no result.json yet
        try {
            ConfigResult result = configResultFromJson(readJsonFile(file));
            folder.configs.emplace(result.id, std::move(result));
        } catch (const json::exception& e) {
            throw InputError(file.string() + ": malformed result: " + e.what());
        }
    }
    return folder;
}

} // namespace glint::harness
