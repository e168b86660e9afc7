#include "harness/runner.hpp"

#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "core/hash.hpp"
#include "core/host_cpu.hpp"
#include "core/progress.hpp"
#include "core/quantile.hpp"
#include "core/version.hpp"
#include "harness/benchmark_json.hpp"
#include "harness/scoring.hpp"
#include "image/image_io.hpp"
#include "reference/make_reference.hpp"
#include "scene/content_hash.hpp"
#include "scene/loader.hpp"

#include <algorithm>
#include <bit>
#include <chrono>
#include <fstream>
#include <regex>
#include <set>
#include <unistd.h>

namespace glint::harness {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

std::vector<std::string> deviceArguments(const RenderTarget& target) {
    if (target.device < 0)
        return {};
    return {"--device", std::to_string(target.device)};
}

// Runs `<binary> args...` capturing its output in a temporary file; InputError when it fails.
std::string captureOutput(const RenderTarget& target, std::vector<std::string> args) {
    args.insert(args.begin(), target.binary.string());
    const fs::path log =
        fs::temp_directory_path() / ("glint-capture-" + std::to_string(::getpid()) + ".txt");
    const ChildResult result = runChild(args, log, target.environment);
    std::ifstream in(log);
    std::string text((std::istreambuf_iterator<char>(in)), {});
    fs::remove(log);
    if (result.exitCode != 0)
        throw InputError(target.binary.string() + " " + args[1] + " failed (exit " +
                         std::to_string(result.exitCode) + "): " + text.substr(0, 300));
    return text;
}

// Reads the build fields of `glint --version`: "glint V (commit C[, dirty], TYPE, COMPILER)".
void parseVersion(const std::string& text, Provenance& p) {
    static const std::regex pattern(
        R"(glint (\S+) \(commit ([^,]+)(, dirty)?, ([^,]+), ([^)]+)\))");
    std::smatch match;
    if (!std::regex_search(text, match, pattern))
        throw InputError("cannot read the build of a glint binary from its --version: " + text);
    p.version = match[1];
    p.commit = match[2];
    p.dirty = match[3].matched;
    p.buildType = match[4];
    p.compiler = match[5];
}

fs::path timingsPath(const fs::path& dir, int repetition) {
    return dir / ("timings-" + std::to_string(repetition) + ".json");
}

fs::path repetitionPath(const fs::path& dir, int repetition) {
    return dir / ("rep-" + std::to_string(repetition) + ".json");
}

int repetitionsIn(const fs::path& dir) {
    int count = 0;
    while (fs::is_regular_file(repetitionPath(dir, count + 1)))
        ++count;
    return count;
}

json settingsOf(const fs::path& timings) {
    return readJsonFile(timings).value("settings", json::object());
}

} // namespace

Provenance collectProvenance(const RenderTarget& target) {
    Provenance p;
    if (fs::equivalent(target.binary, selfExecutable())) {
        const BuildInfo& info = buildInfo();
        p.version = info.version;
        p.commit = info.gitCommit;
        p.dirty = info.gitDirty;
        p.buildType = info.buildType;
        p.compiler = info.compiler;
    } else {
        parseVersion(captureOutput(target, {"--version"}), p);
    }
    std::vector<std::string> args = {"devices", "--json"};
    const auto device = deviceArguments(target);
    args.insert(args.end(), device.begin(), device.end());
    const std::string text = captureOutput(target, args);
    try {
        const json devices = json::parse(text).at("devices");
        for (const json& d : devices)
            if (d.value("chosen", false)) {
                p.device = d.value("name", "");
                p.driver = d.value("driver_name", "") + " " + d.value("driver_info", "");
                p.driverClass = driverClassOf(p.device, d.value("driver_info", ""));
                p.deviceClass = p.driverClass;
                // The child's view: its environment may set the threads (LP_NUM_THREADS).
                if (d.contains("cpu_threads")) {
                    p.cpuThreads = d.at("cpu_threads").get<int>();
                    p.deviceClass =
                        cpuDeviceClassOf(p.driverClass, d.value("cpu_model", ""), p.cpuThreads);
                }
            }
    } catch (const json::exception& e) {
        throw InputError("cannot read `glint devices --json`: " + std::string(e.what()));
    }
    if (p.device.empty())
        throw InputError("`glint devices --json` chose no device");
    p.cpu = cpuModel();
    p.date = utcNowIso();
    return p;
}

fs::path referenceCacheFile(const fs::path& cacheDirectory, const SweepConfig& config,
                            const std::string& sceneContentHash) {
    const ReferenceRender& render = *config.referenceRender;
    ContentHasher key;
    key.add(std::string_view(sceneContentHash))
        .add(static_cast<std::int32_t>(config.width))
        .add(static_cast<std::int32_t>(config.height))
        .add(render.spp)
        .add(std::bit_cast<std::uint64_t>(render.seconds))
        .add(render.seed)
        .add(std::string_view(reference::kReferenceRendererVersion));
    const std::string budget = render.seconds > 0.0 ? std::to_string(render.seconds) + "s"
                                                    : std::to_string(render.spp) + "spp";
    return cacheDirectory /
           safeName(fs::path(config.scene).stem().string() + "_" + std::to_string(config.width) +
                    "x" + std::to_string(config.height) + "_" + budget + "_seed" +
                    std::to_string(render.seed) + "_" + hashHex(key.value()) + ".exr");
}

void ReferenceCache::prepare(const std::vector<SweepConfig>& configs) {
    std::map<std::string, scene::Scene> scenes; // scene argument -> loaded scene
    std::map<std::string, std::string> hashes;  // scene argument -> content hash
    const auto hashOf = [&](const SweepConfig& config) -> const std::string& {
        auto hash = hashes.find(config.sceneArgument);
        if (hash == hashes.end()) {
            scene::Scene& scene =
                scenes.emplace(config.sceneArgument, scene::loadScene(config.sceneArgument))
                    .first->second;
            hash = hashes.emplace(config.sceneArgument, scene::contentHashHex(scene)).first;
        }
        return hash->second;
    };
    for (const SweepConfig& config : configs) {
        if (!config.reference && !config.referenceRender)
            continue;
        fs::path path;
        if (config.reference) {
            path = *config.reference;
        } else {
            path = referenceCacheFile(cacheDirectory_, config, hashOf(config));
            cached_[config.id] = path;
            if (!fs::exists(path)) {
                const ReferenceRender& render = *config.referenceRender;
                reference::ReferenceOptions options{.width = config.width,
                                                    .height = config.height,
                                                    .spp = render.spp,
                                                    .timeSeconds = render.seconds,
                                                    .seed = render.seed};
                const reference::MadeReference made = reference::makeReference(
                    scenes.at(config.sceneArgument),
                    {.scene = config.scene, .contentHash = hashOf(config)}, options);
                fs::create_directories(cacheDirectory_);
                image::writeExr(made.image, path);
                ++rendered_;
            }
        }
        if (!images_.contains(path))
            images_.emplace(path, reference::loadReference(path, hashOf(config)));
    }
}

fs::path ReferenceCache::pathFor(const SweepConfig& config) const {
    if (config.reference)
        return *config.reference;
    const auto it = cached_.find(config.id);
    return it == cached_.end() ? fs::path() : it->second;
}

const image::Image* ReferenceCache::find(const SweepConfig& config) const {
    const auto it = images_.find(pathFor(config));
    return it == images_.end() ? nullptr : &it->second;
}

json ReferenceCache::describe(const SweepConfig& config) const {
    const image::Image* image = find(config);
    if (!image)
        return nullptr;
    const fs::path path = pathFor(config);
    const reference::ReferenceInfo info = reference::readReferenceInfo(*image, path);
    return {{"file", path.string()},
            {"source", config.reference ? "store" : "cache"},
            {"spp", info.spp},
            {"seed", info.seed},
            {"content_hash", info.contentHash},
            {"noise_floor", reference::toJson(info.noiseFloor)}};
}

ChildResult runRepetition(const RenderTarget& target, const SweepConfig& config,
                          const fs::path& dir, int repetition) {
    std::vector<std::string> args = {target.binary.string(),
                                     "render",
                                     "--scene",
                                     config.sceneArgument,
                                     "--mode",
                                     config.mode,
                                     "--width",
                                     std::to_string(config.width),
                                     "--height",
                                     std::to_string(config.height),
                                     "--frames",
                                     std::to_string(config.frames),
                                     "--warmup",
                                     std::to_string(config.warmup),
                                     "--out",
                                     (dir / "image.exr").string(),
                                     "--preview",
                                     (dir / "preview.png").string(),
                                     "--trace",
                                     (dir / "trace.json").string(),
                                     "--timings",
                                     timingsPath(dir, repetition).string()};
    for (const Setting& s : config.overrides) {
        args.push_back("--set");
        args.push_back(s.key + "=" + s.value);
    }
    const auto device = deviceArguments(target);
    args.insert(args.end(), device.begin(), device.end());
    const ChildResult result = runChild(args, dir / "render.log", target.environment);
    json record = {{"exit_code", result.exitCode}, {"wall_s", result.wallSeconds}};
    record["instructions"] = result.instructions ? json(*result.instructions) : json();
    if (result.exitCode != 0)
        record["error"] = tailOf(dir / "render.log");
    writeTextAtomically(repetitionPath(dir, repetition), record.dump(2));
    return result;
}

json finishConfig(const SweepConfig& config, const fs::path& dir, const ReferenceCache& references,
                  double wallSeconds) {
    json result = {{"id", config.id},         {"group", config.group},   {"scene", config.scene},
                   {"mode", config.mode},     {"width", config.width},   {"height", config.height},
                   {"frames", config.frames}, {"warmup", config.warmup}, {"exact", config.exact},
                   {"wall_s", wallSeconds}};
    json overrides = json::object();
    for (const Setting& s : config.overrides)
        overrides[s.key] = s.json;
    result["overrides"] = overrides;

    const int repetitions = repetitionsIn(dir);
    result["repetitions"] = repetitions;
    std::string error;
    std::vector<double> frameMs;
    std::vector<std::string> passOrder;
    std::map<std::string, std::vector<double>> passMs;
    std::map<std::string, std::map<std::string, std::vector<double>>> counts;
    for (int r = 1; r <= repetitions; ++r) {
        const json record = readJsonFile(repetitionPath(dir, r));
        if (record.value("exit_code", -1) != 0) {
            error = "repetition " + std::to_string(r) + " exited with " +
                    std::to_string(record.value("exit_code", -1)) + ": " +
                    record.value("error", std::string());
            break;
        }
        if (record.contains("instructions") && record["instructions"].is_number())
            counts["process"]["instructions"].push_back(record["instructions"].get<double>());
        const json timings = readJsonFile(timingsPath(dir, r));
        const json& summary = timings.at("summary");
        frameMs.push_back(summary.at("median_frame_ms").get<double>());
        for (const char* list : {"passes", "scopes"})
            for (const json& pass : summary.value(list, json::array())) {
                const std::string name = pass.at("name").get<std::string>();
                if (!passMs.contains(name))
                    passOrder.push_back(name);
                passMs[name].push_back(pass.at("median_ms").get<double>());
            }
        // Low-noise counters the renderer reports ({pass: {counter: value}}), if any.
        if (summary.contains("counts") && summary["counts"].is_object())
            for (const auto& [pass, counters] : summary["counts"].items())
                for (const auto& [counter, value] : counters.items())
                    if (value.is_number())
                        counts[pass][counter].push_back(value.get<double>());
    }
    if (repetitions == 0)
        error = "no repetition ran";

    json passes = json::array();
    for (const std::string& name : passOrder)
        passes.push_back({{"name", name}, {"ms", passMs[name]}});
    result["timing"] = {{"frame_ms", frameMs}, {"passes", passes}};
    result["counts"] = counts;
    result["settings"] = error.empty() ? settingsOf(timingsPath(dir, 1)) : json::object();
    result["reference_info"] = references.describe(config);
    result["reference"] =
        result["reference_info"].is_null() ? json() : result["reference_info"]["file"];
    result["metrics"] = nullptr;
    result["values"] = nullptr;
    result["image_hash"] = nullptr;

    if (error.empty()) {
        try {
            const image::Image image = image::readImage(dir / "image.exr");
            result["image_hash"] = imageHash(image);
            result["values"] = valueCounts(image);
            if (const image::Image* reference = references.find(config))
                result["metrics"] = scoreAgainstReference(image, *reference, dir);
        } catch (const InputError& e) {
            error = std::string("scoring failed: ") + e.what();
        }
    }
    result["status"] = error.empty() ? "ok" : "failed";
    if (!error.empty())
        result["error"] = error;
    // A failed configuration without a repetition keeps the 0 earlier readers expect.
    result["median_frame_ms"] = frameMs.empty() ? 0.0 : median(frameMs);
    writeTextAtomically(dir / "result.json", result.dump(2));
    return result;
}

json runJson(const SweepSpec& spec, const Provenance& provenance, const Shard& shard) {
    return {{"format", kResultsFormat}, {"provenance", toJson(provenance)},
            {"spec", spec.json},        {"spec_path", spec.path.string()},
            {"shard", toString(shard)}, {"configs_total", spec.configs.size()},
            {"metrics", spec.metrics}};
}

SweepSummary runSweep(const SweepSpec& spec, const SweepOptions& options) {
    const std::vector<SweepConfig> selected =
        selectConfigs(spec.configs, options.shard, options.filter);
    SweepSummary summary;
    summary.total = static_cast<int>(selected.size());
    if (selected.empty())
        throw InputError("--filter \"" + options.filter + "\" selects no configuration of " +
                         spec.path.string() + " (shard " + toString(options.shard) + ")");

    const Provenance provenance = collectProvenance(options.target);
    const fs::path runFile = options.out / "run.json";
    if (fs::exists(runFile)) {
        if (!options.resume)
            throw InputError(options.out.string() +
                             " already holds results; pass --resume to continue them or choose "
                             "another --out");
        const ResultsFolder existing = loadResults(options.out);
        if (existing.run.value("spec", json()) != spec.json)
            throw InputError(runFile.string() + ": recorded with another spec; cannot resume");
        if (existing.run.value("shard", "") != toString(options.shard))
            throw InputError(runFile.string() + ": recorded as shard " +
                             existing.run.value("shard", "") + ", not " + toString(options.shard));
        const auto differences = provenanceDifferences(existing.provenance, provenance);
        if (!differences.empty())
            throw InputError(runFile.string() + ": recorded by another build or device (" +
                             differences.front() + "); cannot resume");
    } else {
        fs::create_directories(options.out);
        json run = runJson(spec, provenance, options.shard);
        run["run_id"] = hashHex(
            std::hash<std::string>{}(provenance.date + spec.name + std::to_string(::getpid())));
        writeTextAtomically(runFile, run.dump(2));
    }

    ReferenceCache references(options.referenceCache.empty() ? options.out / "reference-cache"
                                                             : options.referenceCache);
    references.prepare(selected);
    summary.referencesRendered = references.rendered();

    ProgressBar progress("sweep", selected.size());
    for (const SweepConfig& config : selected) {
        const fs::path dir = configDirectory(options.out, config.id);
        if (fs::is_regular_file(dir / "result.json")) {
            const json done = readJsonFile(dir / "result.json");
            if (done.value("status", "") == "ok") {
                ++summary.skipped;
                progress.advance();
                continue;
            }
        }
        progress.setDetail(config.id);
        if (!progress.enabled())
            std::fprintf(stderr, "sweep: [%d/%d] %s\n", summary.skipped + summary.ran + 1,
                         summary.total, config.id.c_str());
        fs::remove_all(dir); // an unfinished or failed attempt starts again from nothing
        fs::create_directories(dir);
        const auto start = std::chrono::steady_clock::now();
        for (int r = 1; r <= config.repetitions; ++r)
            if (runRepetition(options.target, config, dir, r).exitCode != 0)
                break;
        const double wall =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        const json result = finishConfig(config, dir, references, wall);
        ++summary.ran;
        if (result["status"] != "ok") {
            ++summary.failed;
            std::fprintf(stderr, "\nsweep: %s failed: %s\n", config.id.c_str(),
                         result.value("error", std::string()).c_str());
        }
        progress.advance();
    }
    writeBenchmarkJson(loadResults(options.out), options.out / "benchmark.json");
    return summary;
}

} // namespace glint::harness
