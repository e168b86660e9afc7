#include "report/report.hpp"

#include "core/error.hpp"
#include "image/colormap.hpp"
#include "image/compare.hpp"
#include "image/image_io.hpp"
#include "report/assets.hpp"
#include "report/history.hpp"
#include "report/pareto.hpp"
#include "report/results.hpp"

#include <chrono>
#include <cmath>
#include <ctime>
#include <fstream>
#include <map>
#include <set>
#include <unistd.h>

namespace fs = std::filesystem;
using nlohmann::json;

namespace glint::report {
namespace {

// The report's own head-versus-base comparison (used when no gate.json exists, and shown beside
// it when one does). A time change counts only when the medians differ by the ratio AND the
// repetitions' ranges do not overlap; quality changes count beyond an absolute and relative step.
constexpr double kTimeRatio = 1.10;
constexpr double kFlipAbsolute = 0.005;
constexpr double kFlipRelative = 0.05;
constexpr double kRelMseRelative = 0.10;
// Head's image against base's: a mean HDR-FLIP above this is a changed image (the gate's
// default), news even when the image moved toward the reference.
constexpr double kChangeFlip = 1e-3;
// Fewer repetitions than this on either side give no time verdict: two samples per side
// separate by chance too often on a shared machine.
constexpr int kMinRepetitions = 3;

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

bool failed(const ConfigResult& config) {
    return config.result.contains("status") && config.result["status"] != "ok";
}

// Numbers only: the report shows numeric metrics; anything else (objects, strings) stays out.
json numericMetrics(const json& r) {
    if (!r.contains("metrics") || !r["metrics"].is_object())
        return nullptr;
    json m = json::object();
    for (const auto& [key, value] : r["metrics"].items())
        if (value.is_number())
            m[key] = value;
    return m;
}

json side(const ConfigResult& config, const std::string& name, const fs::path& stage) {
    const json& r = config.result;
    const std::string id = r["id"];
    const fs::path img = fs::path("img") / id;
    json s;
    const json timing =
        r.contains("timing") && r["timing"].is_object() ? r["timing"] : json::object();
    const auto samples = [](const json& v) {
        std::vector<double> out;
        if (v.is_array())
            for (const json& x : v)
                if (x.is_number())
                    out.push_back(x.get<double>());
        return out;
    };
    s["frame_ms"] = spread(samples(timing.value("frame_ms", json::array())));
    s["passes"] = json::array();
    for (const json& pass : timing.value("passes", json::array()))
        if (pass.is_object() && pass.contains("name") && pass.contains("ms"))
            s["passes"].push_back({{"name", pass["name"]}, {"ms", spread(samples(pass["ms"]))}});
    s["metrics"] = numericMetrics(r);
    // The reference's noise floor and the scores within it (harness/scoring.hpp).
    const json metrics = r.value("metrics", json());
    s["noise_floor"] = metrics.is_object() ? metrics.value("noise_floor", json()) : json();
    s["within_noise_floor"] =
        metrics.is_object() ? metrics.value("within_noise_floor", json::array()) : json::array();
    s["status"] = r.value("status", "ok");
    s["error"] = r.contains("error") ? r["error"] : json(nullptr);
    for (const char* key :
         {"image_hash", "wall_s", "counts", "reference", "reference_info", "repetitions"})
        s[key] = r.contains(key) ? r[key] : json(nullptr);
    s["images"] = {
        {"preview", copyIfPresent(config.dir / "preview.png", stage, img / (name + ".png"))},
        {"flip", copyIfPresent(config.dir / "flip.png", stage, img / ("flip-" + name + ".png"))},
        {"reference",
         copyIfPresent(config.dir / "reference.png", stage, img / ("reference-" + name + ".png"))}};
    s["trace"] = copyIfPresent(config.dir / "trace.json", stage,
                               fs::path("traces") / id / (name + "-trace.json"));
    return s;
}

void addImageComparisons(json& entry, const ConfigResult& head, const ConfigResult* base,
                         const fs::path& headDir, const fs::path& stage) {
    const fs::path img = fs::path("img") / entry["id"].get<std::string>();
    const fs::path headExr = head.dir / "image.exr";
    if (!fs::is_regular_file(headExr))
        return;
    std::optional<image::Image> headImage;
    const auto loadHead = [&]() -> const image::Image& {
        if (!headImage)
            headImage = image::readImage(headExr);
        return *headImage;
    };
    image::CompareOptions options;
    options.range = image::DynamicRange::Hdr;
    options.testName = headExr.string();
    // relMSE against the reference, when the reference EXR the result names can be found.
    if (const auto referencePath = findReference(head.result, headDir)) {
        const image::Image reference = image::readImage(*referencePath);
        if (reference.width == loadHead().width && reference.height == loadHead().height) {
            options.referenceName = referencePath->string();
            const image::Comparison c = image::compareImages(reference, loadHead(), options);
            const fs::path map = img / "relmse-head.png";
            image::writeDisplayPng(image::relMseHeatmap(c.relMseMap, c.flip.width, c.flip.height),
                                   stage / map);
            entry["images"]["relmse_head"] = map.generic_string();
        }
    }
    if (base == nullptr || !fs::is_regular_file(base->dir / "image.exr"))
        return;
    const image::Image baseImage = image::readImage(base->dir / "image.exr");
    if (baseImage.width != loadHead().width || baseImage.height != loadHead().height) {
        entry["head_vs_base"] = {{"error", "head and base images differ in size"}};
        return;
    }
    options.referenceName = (base->dir / "image.exr").string();
    const image::Comparison c = image::compareImages(baseImage, loadHead(), options);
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
                             {"identical", baseImage.pixels == loadHead().pixels}};
}

// Head against base: ratios of medians, metric deltas and a verdict with its reasons. Timings
// of runs on different device classes (another CPU) are not compared.
json compare(const json& head, const json& base, bool exact, bool timingsComparable) {
    json c;
    json reasons = json::array();
    bool worse = false;
    bool better = false;
    const auto timeChange = [&](const json& h, const json& b, const std::string& what, json& into) {
        const double hm = h["median"], bm = b["median"];
        const double ratio = bm > 0.0 ? hm / bm : NAN;
        into["ratio"] = std::isfinite(ratio) ? json(ratio) : json(nullptr);
        const bool separated = h["min"].get<double>() > b["max"].get<double>() ||
                               h["max"].get<double>() < b["min"].get<double>();
        std::string change = "unchanged";
        if (!timingsComparable)
            change = "not compared";
        else if (h["n"].get<int>() < kMinRepetitions || b["n"].get<int>() < kMinRepetitions)
            change = "too few repetitions";
        else if (std::isfinite(ratio) && separated && ratio >= kTimeRatio)
            change = "slower";
        else if (std::isfinite(ratio) && separated && ratio <= 1.0 / kTimeRatio)
            change = "faster";
        into["change"] = change;
        if (change == "slower" || change == "faster") {
            char text[160];
            std::snprintf(text, sizeof text, "%s %s: x%.3f (%.3f -> %.3f ms)", what.c_str(),
                          change.c_str(), ratio, bm, hm);
            reasons.push_back(text);
            (change == "slower" ? worse : better) = true;
        }
    };
    json frame;
    timeChange(head["frame_ms"], base["frame_ms"], "frame time", frame);
    c["frame"] = frame;
    c["passes"] = json::array();
    for (const json& hp : head["passes"]) {
        json pass = {{"name", hp["name"]}};
        for (const json& bp : base["passes"])
            if (bp["name"] == hp["name"])
                timeChange(hp["ms"], bp["ms"], "pass " + hp["name"].get<std::string>(), pass);
        c["passes"].push_back(pass);
    }
    json deltas = json::object();
    if (head["metrics"].is_object() && base["metrics"].is_object())
        for (const auto& [key, value] : head["metrics"].items())
            if (value.is_number() && base["metrics"].contains(key) &&
                base["metrics"][key].is_number())
                deltas[key] = value.get<double>() - base["metrics"][key].get<double>();
    c["metric_deltas"] = deltas;
    const auto qualityChange = [&](const char* name, double step) {
        if (!deltas.contains(name))
            return;
        const double delta = deltas[name];
        char text[160];
        if (delta > step || delta < -step) {
            std::snprintf(text, sizeof text, "%s %s by %+.5f", name, delta > 0 ? "worse" : "better",
                          delta);
            reasons.push_back(text);
            (delta > 0 ? worse : better) = true;
        }
    };
    if (deltas.contains("flip"))
        qualityChange(
            "flip", std::max(kFlipAbsolute, kFlipRelative * base["metrics"]["flip"].get<double>()));
    if (deltas.contains("relmse"))
        qualityChange("relmse", kRelMseRelative * base["metrics"]["relmse"].get<double>());
    for (const char* bad : {"nan", "inf"})
        if (deltas.contains(bad) && deltas[bad].get<double>() > 0) {
            reasons.push_back(std::string("more ") + bad + " pixels");
            worse = true;
        }
    if (exact && head["image_hash"].is_string() && base["image_hash"].is_string() &&
        head["image_hash"] != base["image_hash"]) {
        reasons.push_back("image of an exact configuration changed");
        worse = true;
    }
    c["verdict"] = worse ? "regression" : better ? "improvement" : "unchanged";
    c["reasons"] = reasons;
    return c;
}

// An image that differs from the base's beyond kChangeFlip makes an otherwise quiet
// configuration "changed", listed with its head-vs-base heat maps.
void markChangedImage(json& entry) {
    if (!entry.contains("head_vs_base") || !entry["head_vs_base"].contains("flip"))
        return;
    const json& diff = entry["head_vs_base"];
    const double flip = diff["flip"].is_number() ? diff["flip"].get<double>() : 0.0;
    json& comparison = entry["comparison"];
    if (diff.value("identical", false) || flip <= kChangeFlip ||
        comparison["verdict"] == "regression")
        return;
    char text[120];
    std::snprintf(text, sizeof text, "image changed: HDR-FLIP head vs base %.5f", flip);
    comparison["verdict"] = "changed";
    comparison["reasons"].push_back(text);
}

json runSummary(const ResultsFolder& folder) {
    const json& run = folder.run;
    return {{"path", fs::absolute(folder.dir).lexically_normal().string()},
            {"provenance", run.value("provenance", json::object())},
            {"spec_path", run.contains("spec_path") ? run["spec_path"] : json(nullptr)},
            {"shard", run.contains("shard") ? run["shard"] : json(nullptr)},
            {"configs", folder.configs.size()},
            {"unfinished", folder.unfinished}};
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
    const ResultsFolder head = loadResults(options.results);
    std::optional<ResultsFolder> base;
    if (options.base)
        base = options.baseKind == "baseline" ? loadBaseline(*options.base, head)
                                              : loadResults(*options.base);

    json data;
    data["format"] = "glint-report-1";
    data["generated"] = nowUtc();
    data["head"] = runSummary(head);
    data["base"] = base ? runSummary(*base) : json(nullptr);
    data["base_kind"] = base ? json(options.baseKind) : json(nullptr);
    data["gate"] = head.gate ? *head.gate : json(nullptr);
    // Timings compare only within a device class; counts and images across a driver's classes.
    const auto deviceClass = [](const ResultsFolder& folder) {
        return folder.run.value("provenance", json::object()).value("device_class", std::string());
    };
    const bool timingsComparable = !base || deviceClass(*base) == deviceClass(head);
    data["timings"] = {{"compared", timingsComparable},
                       {"note", timingsComparable
                                    ? json(nullptr)
                                    : json("timings not compared: the base ran on " +
                                           deviceClass(*base) + ", this run on " +
                                           deviceClass(head) + " (another CPU or thread count)")}};
    data["thresholds"] = {
        {"time_ratio", kTimeRatio},           {"min_repetitions", kMinRepetitions},
        {"flip_absolute", kFlipAbsolute},     {"flip_relative", kFlipRelative},
        {"relmse_relative", kRelMseRelative}, {"change_flip", kChangeFlip}};

    std::vector<std::string> ids;
    for (const auto& [id, config] : head.configs)
        ids.push_back(id);
    if (base)
        for (const auto& [id, config] : base->configs)
            if (!head.configs.count(id))
                ids.push_back(id);

    json configs = json::array();
    for (const std::string& id : ids) {
        const ConfigResult* h = head.configs.count(id) ? &head.configs.at(id) : nullptr;
        const ConfigResult* b = base && base->configs.count(id) ? &base->configs.at(id) : nullptr;
        const json& r = h ? h->result : b->result;
        json entry;
        entry["id"] = id;
        for (const char* key : {"scene", "mode", "width", "height", "frames", "warmup",
                                "repetitions", "overrides", "settings"})
            entry[key] = r.contains(key) ? r[key] : json(nullptr);
        const bool exact = r.value("exact", false);
        entry["exact"] = exact;
        entry["images"] = json::object();
        if (h)
            entry["head"] = side(*h, "head", stage);
        if (b)
            entry["base"] = side(*b, "base", stage);
        const json& any = h ? entry["head"] : entry["base"];
        entry["images"]["reference"] = any["images"]["reference"];
        if (h && b)
            entry["images"]["reference"] = entry["head"]["images"]["reference"].is_null()
                                               ? entry["base"]["images"]["reference"]
                                               : entry["head"]["images"]["reference"];
        if (h && !failed(*h))
            addImageComparisons(entry, *h, b && !failed(*b) ? b : nullptr, head.dir, stage);
        if ((h && failed(*h)) || (b && failed(*b))) {
            const json& broken = h && failed(*h) ? entry["head"] : entry["base"];
            entry["comparison"] = {
                {"verdict", h && failed(*h) ? "failed" : "base failed"},
                {"reasons",
                 json::array({broken["error"].is_string() ? broken["error"] : json("failed")})}};
        } else if (h && b) {
            entry["comparison"] = compare(entry["head"], entry["base"], exact, timingsComparable);
            markChangedImage(entry);
        } else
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
