#include "report/report.hpp"

#include "core/error.hpp"
#include "core/quantile.hpp"
#include "harness/baseline.hpp"
#include "harness/gate_report.hpp"
#include "image/colormap.hpp"
#include "image/compare.hpp"
#include "image/image_io.hpp"
#include "report/assets.hpp"
#include "report/history.hpp"
#include "report/pareto.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <fstream>
#include <map>
#include <unistd.h>

namespace fs = std::filesystem;
using nlohmann::json;

namespace glint::report {
namespace {

using harness::Comparison;
using harness::ConfigSamples;
using harness::Verdict;

// One side of the comparison in the harness's model: the gate's samples (of a results folder or
// a baseline) and, when it is one, the results folder with what only it has (errors, previews,
// traces).
struct Side {
    harness::SampleSet samples;
    std::optional<harness::ResultsFolder> results;
};

// A results folder, or with `head` given whatever the gate's --baseline takes: a results
// folder, a baseline file or a baselines root.
Side loadSide(const fs::path& path, const harness::SampleSet* head) {
    Side side;
    if (head && !harness::isResultsFolder(path)) {
        side.samples = harness::loadBase(path, *head);
        return side;
    }
    side.results = harness::loadResults(path);
    side.samples = harness::samplesFromResults(*side.results);
    return side;
}

// Copies `source` into the report when it exists; returns its path relative to the report.
json copyIfPresent(const fs::path& source, const fs::path& stage, const fs::path& relative) {
    if (!fs::is_regular_file(source))
        return nullptr;
    fs::create_directories((stage / relative).parent_path());
    fs::copy_file(source, stage / relative, fs::copy_options::overwrite_existing);
    return relative.generic_string();
}

std::optional<fs::path> findReference(const json& result, const fs::path& resultsDir) {
    if (!result.contains("reference") || !result["reference"].is_string())
        return std::nullopt;
    const fs::path reference = result["reference"].get<std::string>();
    if (reference.is_absolute())
        return fs::is_regular_file(reference) ? std::optional(reference) : std::nullopt;
    if (fs::is_regular_file(reference))
        return reference;
    // Results folders usually live inside the repository whose baselines/ the path names.
    for (fs::path dir = fs::absolute(resultsDir); !dir.empty(); dir = dir.parent_path()) {
        if (fs::is_regular_file(dir / reference))
            return dir / reference;
        if (dir == dir.parent_path())
            break;
    }
    return std::nullopt;
}

// Median, min and max of samples (empty gives nulls), with the samples for the page's tooltips.
json spread(const std::vector<double>& samples) {
    if (samples.empty())
        return {{"median", nullptr}, {"min", nullptr}, {"max", nullptr}, {"n", 0}};
    const auto [low, high] = std::minmax_element(samples.begin(), samples.end());
    return {{"median", median(samples)},
            {"min", *low},
            {"max", *high},
            {"n", samples.size()},
            {"samples", samples}};
}

// Numbers only: the report shows numeric metrics; anything else (objects, strings) stays out.
json numericMetrics(const std::optional<json>& metrics) {
    if (!metrics || !metrics->is_object())
        return nullptr;
    json m = json::object();
    for (const auto& [key, value] : metrics->items())
        if (value.is_number())
            m[key] = value;
    return m;
}

// One configuration of one side: the gate's numbers of it and, where the side is a results
// folder, what only a results folder has, with its files copied into the report.
json side(const ConfigSamples& samples, const harness::ResultsFolder* folder,
          const std::string& name, const fs::path& stage) {
    const harness::ConfigResult* result = folder ? &folder->configs.at(samples.id) : nullptr;
    const json r = result ? result->json : json::object();
    json s;
    s["frame_ms"] = spread(samples.frameMs);
    s["passes"] = json::array();
    const auto addPass = [&](const std::string& pass, const std::vector<double>& ms) {
        s["passes"].push_back({{"name", pass}, {"ms", spread(ms)}});
    };
    // In the frame's order where the results give it; a baseline holds its passes by name.
    if (result)
        for (const harness::PassSamples& pass : result->passes)
            addPass(pass.name, pass.ms);
    else
        for (const auto& [pass, ms] : samples.passMs)
            addPass(pass, ms);
    s["metrics"] = numericMetrics(samples.metrics);
    // The reference's noise floor and the scores within it (harness/scoring.hpp).
    const json metrics = samples.metrics.value_or(json());
    s["noise_floor"] = metrics.is_object() ? metrics.value("noise_floor", json()) : json();
    s["within_noise_floor"] =
        metrics.is_object() ? metrics.value("within_noise_floor", json::array()) : json::array();
    s["status"] = r.value("status", "ok");
    s["image_hash"] = samples.imageHash.empty() ? json() : json(samples.imageHash);
    for (const char* key :
         {"error", "wall_s", "counts", "reference", "reference_info", "repetitions"})
        s[key] = r.value(key, json());
    const auto copy = [&](const char* file, const fs::path& relative) {
        return folder ? copyIfPresent(harness::configDirectory(folder->path, samples.id) / file,
                                      stage, relative)
                      : json();
    };
    const fs::path img = fs::path("img") / samples.id;
    s["images"] = {{"preview", copy("preview.png", img / (name + ".png"))},
                   {"flip", copy("flip.png", img / ("flip-" + name + ".png"))},
                   {"reference", copy("reference.png", img / ("reference-" + name + ".png"))}};
    s["trace"] = copy("trace.json", fs::path("traces") / samples.id / (name + "-trace.json"));
    return s;
}

// Heat maps and numbers of head's image against the reference and against base's image, for
// people to look at; whether the image changed is the gate's call.
void addImageComparisons(json& entry, const harness::ResultsFolder& headFolder,
                         const ConfigSamples& head, const ConfigSamples* base,
                         const fs::path& stage) {
    const fs::path img = fs::path("img") / head.id;
    const fs::path headExr = harness::configDirectory(headFolder.path, head.id) / "image.exr";
    if (!fs::is_regular_file(headExr))
        return;
    const image::Image headImage = image::readImage(headExr);
    image::CompareOptions options;
    options.range = image::DynamicRange::Hdr;
    options.testName = headExr.string();
    // relMSE against the reference, when the reference EXR the result names can be found.
    if (const auto referencePath =
            findReference(headFolder.configs.at(head.id).json, headFolder.path)) {
        const image::Image reference = image::readImage(*referencePath);
        if (reference.width == headImage.width && reference.height == headImage.height) {
            options.referenceName = referencePath->string();
            const image::Comparison c = image::compareImages(reference, headImage, options);
            const fs::path map = img / "relmse-head.png";
            image::writeDisplayPng(image::relMseHeatmap(c.relMseMap, c.flip.width, c.flip.height),
                                   stage / map);
            entry["images"]["relmse_head"] = map.generic_string();
        }
    }
    if (base == nullptr || base->image.empty())
        return;
    const image::Image baseImage = image::readImage(base->image);
    if (baseImage.width != headImage.width || baseImage.height != headImage.height) {
        entry["head_vs_base"] = {{"error", "head and base images differ in size"}};
        return;
    }
    options.referenceName = base->image.string();
    const image::Comparison c = image::compareImages(baseImage, headImage, options);
    const fs::path flipMap = img / "flip-head-vs-base.png";
    const fs::path relMap = img / "relmse-head-vs-base.png";
    fs::create_directories((stage / flipMap).parent_path());
    image::writeDisplayPng(image::magmaHeatmap(c.flip.values, c.flip.width, c.flip.height),
                           stage / flipMap);
    image::writeDisplayPng(image::relMseHeatmap(c.relMseMap, c.flip.width, c.flip.height),
                           stage / relMap);
    entry["images"]["flip_head_vs_base"] = flipMap.generic_string();
    entry["images"]["relmse_head_vs_base"] = relMap.generic_string();
    entry["head_vs_base"] = {{"flip", c.flip.mean},
                             {"relmse", c.relmse},
                             {"psnr", std::isfinite(c.psnr) ? json(c.psnr) : json(nullptr)},
                             {"identical", baseImage.pixels == headImage.pixels}};
}

struct GateVerdicts {
    harness::GateReport report;
    json source; // {"from": "gate.json" | "glint report", "note": why}
};

// The gate's verdicts on head against base: gate.json from the head folder when it compared
// these two runs (with whatever options `glint gate` had), else the gate run here as
// `glint gate --baseline BASE --results HEAD` runs it.
GateVerdicts gateVerdicts(const Side& head, const Side& base) {
    const fs::path file = head.results->path / "gate.json";
    std::string note = "no gate.json in the results folder";
    if (fs::is_regular_file(file)) {
        harness::GateReport stored = harness::loadGateJson(file);
        const std::vector<std::string> differences = [&] {
            std::vector<std::string> all =
                harness::provenanceDifferences(stored.baseProvenance, base.samples.provenance);
            for (const std::string& d :
                 harness::provenanceDifferences(stored.headProvenance, head.samples.provenance))
                all.push_back("head " + d);
            return all;
        }();
        if (differences.empty())
            return {std::move(stored), {{"from", "gate.json"}, {"note", file.string()}}};
        note = file.string() + " compared other runs (" + differences.front() + ")";
    }
    harness::GateOptions options;
    const json metrics = head.results->run.value("metrics", json());
    if (metrics.is_array() && !metrics.empty())
        options.metrics = metrics.get<std::vector<std::string>>();
    return {harness::runGate(base.samples, head.samples, options),
            {{"from", "glint report"}, {"note", note}}};
}

// The gate's verdict on one configuration in the report's words: a pass is an improvement when
// one of its comparisons improved beyond its threshold, else unchanged. The reasons are the
// comparisons that did not simply pass.
json verdictOf(const harness::GateReport& gate, const std::string& id) {
    json reasons = json::array();
    bool improved = false;
    for (const Comparison& c : gate.comparisons) {
        if (c.config != id || (c.verdict == Verdict::Pass && !c.improved))
            continue;
        improved = improved || c.improved;
        reasons.push_back(std::string(c.improved ? "improvement" : toString(c.verdict)) + ": " +
                          harness::describe(c));
    }
    const Verdict verdict = gate.verdictOf(id);
    if (verdict == Verdict::Unknown && reasons.empty())
        reasons.push_back("the gate has no comparison of it");
    return {{"verdict", verdict != Verdict::Pass ? toString(verdict)
                        : improved               ? "improvement"
                                                 : "unchanged"},
            {"reasons", reasons}};
}

const ConfigSamples* findConfig(const Side& side, const std::string& id) {
    const auto found = side.samples.configs.find(id);
    return found == side.samples.configs.end() ? nullptr : &found->second;
}

json runSummary(const Side& side) {
    const json run = side.results ? side.results->run : json::object();
    return {{"path", fs::absolute(side.samples.name).lexically_normal().string()},
            {"provenance", harness::toJson(side.samples.provenance)},
            {"spec_path", run.value("spec_path", json(side.samples.name))},
            {"shard", run.value("shard", json())},
            {"configs", side.samples.configs.size()},
            {"unfinished", side.results ? side.results->unfinished : std::vector<std::string>{}}};
}

json qualityVsCost(const json& configs, const char* metricName) {
    json points = json::array();
    std::vector<CostError> values;
    for (const json& c : configs) {
        if (!c.contains("head") || !c["head"]["metrics"].is_object())
            continue;
        const json& m = c["head"]["metrics"];
        if (!m.contains(metricName) || !m[metricName].is_number() ||
            !c["head"]["frame_ms"]["median"].is_number())
            continue;
        const double cost = c["head"]["frame_ms"]["median"];
        const double error = m[metricName];
        values.push_back({cost, error});
        points.push_back({{"id", c["id"]},
                          {"scene", c["scene"]},
                          {"mode", c["mode"]},
                          {"resolution", std::to_string(c["width"].get<int>()) + "x" +
                                             std::to_string(c["height"].get<int>())},
                          {"cost", cost},
                          {"error", error}});
    }
    // Errors compare only within one scene at one resolution, so each such group has its own
    // frontier.
    std::map<std::string, std::vector<std::size_t>> groups;
    for (std::size_t i = 0; i < points.size(); ++i)
        groups[points[i]["scene"].dump() + " " + points[i]["resolution"].get<std::string>()]
            .push_back(i);
    for (const auto& [group, members] : groups) {
        std::vector<CostError> subset;
        for (std::size_t i : members)
            subset.push_back(values[i]);
        const std::vector<bool> frontier = paretoFrontier(subset);
        for (std::size_t k = 0; k < members.size(); ++k)
            points[members[k]]["frontier"] = static_cast<bool>(frontier[k]);
    }
    return {{"metric", metricName}, {"points", points}};
}

std::string nowUtc() {
    const std::time_t t = std::time(nullptr);
    char text[32];
    std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
    return text;
}

} // namespace

json buildReportData(const ReportOptions& options, const fs::path& stage) {
    const Side head = loadSide(options.results, nullptr);
    std::optional<Side> base;
    if (options.base)
        base = loadSide(*options.base, options.baseKind == "baseline" ? &head.samples : nullptr);
    std::optional<GateVerdicts> gate;
    if (base)
        gate = gateVerdicts(head, *base);

    json data;
    data["format"] = "glint-report-1";
    data["generated"] = nowUtc();
    data["head"] = runSummary(head);
    data["base"] = base ? runSummary(*base) : json(nullptr);
    data["base_kind"] = base ? json(options.baseKind) : json(nullptr);
    data["gate"] = gate ? harness::gateJson(gate->report) : json(nullptr);
    data["gate_source"] = gate ? gate->source : json(nullptr);

    std::vector<std::string> ids;
    for (const auto& [id, config] : head.samples.configs)
        ids.push_back(id);
    if (base)
        for (const auto& [id, config] : base->samples.configs)
            if (!head.samples.configs.count(id))
                ids.push_back(id);

    json configs = json::array();
    for (const std::string& id : ids) {
        const ConfigSamples* h = findConfig(head, id);
        const ConfigSamples* b = base ? findConfig(*base, id) : nullptr;
        // Descriptive fields come from result.json, head's first; a baseline has none.
        const harness::ResultsFolder* described = h               ? &*head.results
                                                  : base->results ? &*base->results
                                                                  : nullptr;
        const json r = described ? described->configs.at(id).json : json::object();
        json entry;
        entry["id"] = id;
        for (const char* key : {"scene", "mode", "width", "height", "frames", "warmup",
                                "repetitions", "overrides", "settings"})
            entry[key] = r.value(key, json());
        entry["exact"] = (h ? h : b)->exact;
        entry["images"] = json::object();
        if (h)
            entry["head"] = side(*h, &*head.results, "head", stage);
        if (b)
            entry["base"] = side(*b, base->results ? &*base->results : nullptr, "base", stage);
        const json headReference = h ? entry["head"]["images"]["reference"] : json();
        entry["images"]["reference"] =
            !headReference.is_null() || !b ? headReference : entry["base"]["images"]["reference"];
        if (h && h->ok)
            addImageComparisons(entry, *head.results, *h, b && b->ok ? b : nullptr, stage);
        // A failed side is what the gate's "missing" comparisons are about (a regression when
        // head failed, unknown when base did); its error is the reason.
        if ((h && !h->ok) || (b && !b->ok)) {
            const json& broken = h && !h->ok ? entry["head"] : entry["base"];
            entry["comparison"] = {
                {"verdict", h && !h->ok ? "failed" : "base failed"},
                {"reasons",
                 json::array({broken["error"].is_string() ? broken["error"] : json("failed")})}};
        } else if (h && b)
            entry["comparison"] = verdictOf(gate->report, id);
        else
            entry["comparison"] = {{"verdict", h ? (base ? "new" : "head only") : "removed"},
                                   {"reasons", json::array()}};
        configs.push_back(entry);
    }
    data["configs"] = configs;
    data["quality"] = {qualityVsCost(configs, "flip"), qualityVsCost(configs, "relmse")};
    if (options.historyDb)
        data["history"] = readHistory(*options.historyDb);
    else
        data["history"] = {{"available", false},
                           {"message", "no history database given (glint report --db FILE)"}};
    return data;
}

fs::path writeReport(const ReportOptions& options) {
    const fs::path out = fs::absolute(options.out).lexically_normal();
    if (fs::exists(out)) {
        if (!fs::is_directory(out))
            throw InputError(out.string() + ": exists and is not a folder");
        if (!fs::is_empty(out) && !fs::is_regular_file(out / "data.js"))
            throw InputError(out.string() +
                             ": exists and is not a glint report; choose an empty or new folder");
    }
    const fs::path parent = out.parent_path();
    std::error_code ignored;
    fs::create_directories(parent, ignored);
    if (!fs::is_directory(parent) || ::access(parent.c_str(), W_OK) != 0)
        throw InputError(parent.string() + ": cannot create the report here (not writable)");
    const fs::path stage =
        parent / ("." + out.filename().string() + ".tmp-" + std::to_string(::getpid()));
    fs::remove_all(stage);
    fs::create_directories(stage);
    try {
        const json data = buildReportData(options, stage);
        {
            std::ofstream js(stage / "data.js", std::ios::binary);
            js << "// glint report data (glint-report-1), read by report.js.\nwindow.GLINT_REPORT "
                  "= "
               << data.dump(-1, ' ', false, json::error_handler_t::replace) << ";\n";
            if (!js)
                throw InputError((stage / "data.js").string() + ": cannot be written");
        }
        for (const Asset& asset : embeddedAssets()) {
            const fs::path path = stage / fs::path(asset.name);
            fs::create_directories(path.parent_path());
            std::ofstream file(path, std::ios::binary);
            file.write(asset.bytes.data(), static_cast<std::streamsize>(asset.bytes.size()));
            if (!file)
                throw InputError(path.string() + ": cannot be written");
        }
        if (fs::exists(out))
            fs::remove_all(out);
        fs::rename(stage, out);
    } catch (...) {
        fs::remove_all(stage, ignored);
        throw;
    }
    return out / "index.html";
}

} // namespace glint::report
