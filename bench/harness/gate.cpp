#include "harness/gate.hpp"

#include "core/error.hpp"
#include "harness/statistics.hpp"
#include "image/compare.hpp"
#include "image/image_io.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace glint::harness {

using nlohmann::json;

std::map<std::string, QualityTolerance> GateOptions::defaultTolerances() {
    return {{"flip", {0.005, 0.05}},      {"flip_hdr", {0.005, 0.05}}, {"relmse", {1e-4, 0.25}},
            {"psnr", {0.5, 0.0}},         {"ssim", {0.01, 0.0}},       {"mean_bias", {0.01, 0.0}},
            {"welch_reject", {0.02, 0.5}}};
}

const char* toString(Verdict verdict) {
    switch (verdict) {
    case Verdict::Pass:
        return "pass";
    case Verdict::Regression:
        return "regression";
    case Verdict::Unknown:
        return "unknown";
    case Verdict::Changed:
        return "changed";
    }
    return "?";
}

int GateReport::count(Verdict verdict) const {
    return static_cast<int>(
        std::count_if(comparisons.begin(), comparisons.end(),
                      [&](const Comparison& c) { return c.verdict == verdict; }));
}

namespace {

// Regression outranks changed, changed unknown, unknown pass: what to look at first.
Verdict moreSevere(Verdict a, Verdict b) {
    const auto rank = [](Verdict v) {
        return v == Verdict::Regression ? 3
               : v == Verdict::Changed  ? 2
               : v == Verdict::Unknown  ? 1
                                        : 0;
    };
    return rank(b) > rank(a) ? b : a;
}

} // namespace

Verdict GateReport::overall() const {
    Verdict verdict = Verdict::Pass;
    for (const Comparison& c : comparisons)
        verdict = moreSevere(verdict, c.verdict);
    return verdict;
}

Verdict GateReport::verdictOf(const std::string& config) const {
    std::optional<Verdict> verdict;
    for (const Comparison& c : comparisons)
        if (c.config == config)
            verdict = moreSevere(verdict.value_or(Verdict::Pass), c.verdict);
    return verdict.value_or(Verdict::Unknown);
}

std::map<std::string, double> GateReport::detectableByPass() const {
    std::map<std::string, double> worst;
    for (const Comparison& c : comparisons)
        if (c.kind == "time" && !std::isnan(c.detectable))
            worst[c.metric] = std::max(worst[c.metric], c.detectable);
    return worst;
}

ConfigSamples samplesFromResult(const ConfigResult& result, const std::filesystem::path& dir) {
    ConfigSamples s;
    s.id = result.id;
    s.ok = result.status == "ok";
    s.exact = result.exact;
    s.frameMs = result.frameMs;
    for (const PassSamples& pass : result.passes)
        s.passMs[pass.name] = pass.ms;
    s.counts = result.counts;
    s.metrics = result.metrics;
    s.values = result.json.value("values", json());
    s.imageHash = result.imageHash;
    if (!dir.empty() && std::filesystem::is_regular_file(dir / "image.exr"))
        s.image = dir / "image.exr";
    return s;
}

SampleSet samplesFromResults(const ResultsFolder& folder) {
    SampleSet set;
    set.name = folder.path.string();
    set.provenance = folder.provenance;
    set.specName = folder.specName;
    for (const auto& [id, result] : folder.configs)
        set.configs.emplace(id, samplesFromResult(result, configDirectory(folder.path, id)));
    return set;
}

Comparison compareTiming(const std::vector<double>& base, const std::vector<double>& head,
                         double thresholdPct, const GateOptions& options) {
    Comparison c;
    c.kind = "time";
    c.threshold = thresholdPct / 100.0;
    c.baseSamples = static_cast<int>(base.size());
    c.headSamples = static_cast<int>(head.size());
    if (base.empty() || head.empty()) {
        c.verdict = Verdict::Unknown;
        c.note = "no samples on one side";
        return c;
    }
    c.base = median(base);
    c.head = median(head);
    if (std::max(c.base, c.head) < options.minMs) {
        c.note = "below the timing floor (--min-ms)";
        return c;
    }
    // Interleaved runs pair head[i] with base[i]: comparing within pairs cancels what the
    // machine's load does to both, which shifts whole stretches of an A/B run.
    c.paired = options.paired && base.size() == head.size();
    const RatioInterval interval = c.paired
                                       ? bootstrapPairedMedianRatio(base, head, options.confidence)
                                       : bootstrapMedianRatio(base, head, options.confidence);
    c.ratio = interval.ratio;
    c.low = interval.low;
    c.high = interval.high;
    if (c.paired) {
        std::vector<double> logRatios;
        for (std::size_t i = 0; i < base.size(); ++i)
            logRatios.push_back(std::log(head[i] / base[i]));
        c.pValue = wilcoxonSignedRank(logRatios).pValue;
    } else {
        c.pValue = mannWhitneyU(base, head).pValue;
    }
    c.detectable = detectableSlowdown(base, head, c.paired, interval, options.confidence,
                                      options.alpha, options.power);
    const double limit = 1.0 + c.threshold;
    const bool significant = c.pValue < options.alpha && (c.low > 1.0 || c.high < 1.0);
    // A pass needs the power to have seen a slowdown of the threshold, not only no sign of one.
    const bool couldDetect = c.detectable <= c.threshold;
    if (significant && c.ratio > limit && c.low > 1.0) {
        c.verdict = Verdict::Regression;
        c.note = "slower beyond the threshold";
    } else if (significant && c.ratio < 1.0) {
        c.verdict = Verdict::Pass;
        c.improved = c.ratio < 1.0 / limit && c.high < 1.0;
        c.note = c.improved ? "faster beyond the threshold" : "faster";
    } else if ((significant || c.high <= limit) && couldDetect) {
        c.verdict = Verdict::Pass;
        c.note = significant ? "slower, within the threshold" : "no significant change";
    } else if (std::min(c.baseSamples, c.headSamples) < options.minSamples) {
        c.verdict = Verdict::Unknown;
        c.note = "too few samples";
    } else {
        const auto percent = [](double fraction) {
            return std::to_string(static_cast<int>(std::ceil(100.0 * fraction))) + "%";
        };
        c.verdict = Verdict::Unknown;
        c.note = !std::isfinite(c.detectable) ? "too few samples for the test's level"
                 : couldDetect                ? "not significant, but the interval reaches +" +
                                     percent(c.high - 1.0) + ", beyond the threshold"
                               : "too noisy: could detect only slowdowns of " +
                                     percent(c.detectable) + " or more";
    }
    return c;
}

namespace {

Comparison compareCount(const std::vector<double>& base, const std::vector<double>& head,
                        double thresholdPct) {
    Comparison c;
    c.kind = "count";
    c.threshold = thresholdPct / 100.0;
    c.baseSamples = static_cast<int>(base.size());
    c.headSamples = static_cast<int>(head.size());
    c.base = median(base);
    c.head = median(head);
    c.ratio = c.base > 0.0 ? c.head / c.base : (c.head > 0.0 ? INFINITY : 1.0);
    c.low = c.high = c.ratio;
    // Counts barely move: their own spread (max/min) must stay well under the threshold.
    const auto spread = [](const std::vector<double>& v) {
        const auto [lo, hi] = std::minmax_element(v.begin(), v.end());
        return *lo > 0.0 ? *hi / *lo - 1.0 : 0.0;
    };
    const double noise = std::max(spread(base), spread(head));
    if (c.ratio > 1.0 + c.threshold && noise < c.threshold / 2.0) {
        c.verdict = Verdict::Regression;
        c.note = "count grew beyond the threshold";
    } else if (noise >= c.threshold / 2.0 && std::abs(c.ratio - 1.0) > c.threshold / 2.0) {
        c.verdict = Verdict::Unknown;
        c.note = "count varies between repetitions";
    } else {
        c.improved = c.ratio < 1.0 - c.threshold && noise < c.threshold / 2.0;
        c.note = c.ratio < 1.0 ? "count fell" : "within the threshold";
    }
    return c;
}

bool lowerIsBetter(const std::string& metric) {
    return metric != "psnr" && metric != "ssim";
}

void compareQuality(const ConfigSamples& base, const ConfigSamples& head,
                    const GateOptions& options, std::vector<Comparison>& out) {
    // NaN and infinity in the head image fail, scored or not.
    if (head.values.is_object()) {
        const double bad = head.values.value("nan", 0.0) + head.values.value("inf", 0.0);
        Comparison c{.config = head.id, .kind = "values", .metric = "nan+inf"};
        c.head = bad;
        c.verdict = bad > 0 ? Verdict::Regression : Verdict::Pass;
        c.note = bad > 0 ? "NaN or infinite pixels" : "all finite";
        out.push_back(c);
    }
    if (head.exact) {
        Comparison c{.config = head.id, .kind = "image", .metric = "hash"};
        const bool same = !base.imageHash.empty() && base.imageHash == head.imageHash;
        c.verdict = base.imageHash.empty() ? Verdict::Unknown
                                           : (same ? Verdict::Pass : Verdict::Regression);
        c.note = base.imageHash.empty() ? "no base image hash"
                 : same                 ? "bit-identical"
                        : "image changed (" + base.imageHash + " -> " + head.imageHash + ")";
        out.push_back(c);
    }
    if (!head.metrics || !base.metrics)
        return; // unscored (no reference at this resolution)
    for (const std::string& metric : options.metrics) {
        const json& b = (*base.metrics)[metric];
        const json& h = (*head.metrics)[metric];
        if (b.is_null() && h.is_null())
            continue; // not computed for this configuration (e.g. Welch without variance)
        Comparison c{.config = head.id, .kind = "quality", .metric = metric};
        if (!b.is_number() || !h.is_number()) {
            c.verdict = h.is_number() ? Verdict::Unknown : Verdict::Regression;
            c.note = h.is_number() ? "no base value" : "no value (NaN in the image?)";
            out.push_back(c);
            continue;
        }
        c.base = b.get<double>();
        c.head = h.get<double>();
        const auto tolerance = options.tolerances.contains(metric) ? options.tolerances.at(metric)
                                                                   : QualityTolerance{0.0, 0.05};
        c.threshold = std::max(tolerance.absolute, tolerance.relative * std::abs(c.base));
        // mean_bias is signed: its size is what matters.
        const double worse = metric == "mean_bias"   ? std::abs(c.head) - std::abs(c.base)
                             : lowerIsBetter(metric) ? c.head - c.base
                                                     : c.base - c.head;
        c.ratio = c.base != 0.0 ? c.head / c.base : 1.0;
        c.low = c.high = c.ratio;
        // A change the reference's own noise could make is no change (scoring.hpp).
        const json floor = head.metrics->value("noise_floor", json::object());
        const double noiseFloor = floor.is_object() && floor.value(metric, json()).is_number()
                                      ? floor[metric].get<double>()
                                      : 0.0;
        const double beyond = std::max(c.threshold, noiseFloor);
        c.verdict = worse > beyond ? Verdict::Regression : Verdict::Pass;
        c.improved = -worse > beyond;
        c.note = c.verdict == Verdict::Regression ? "worse than the tolerance"
                 : c.improved                     ? "better than the tolerance"
                 : std::abs(worse) > c.threshold
                     ? "within the reference's noise floor (" + std::to_string(noiseFloor) + ")"
                     : "within the tolerance";
        out.push_back(c);
    }
}

// Head's image against base's, beside the reference scores: an image that moved is news even
// when it moved toward the reference.
void compareImageChange(const ConfigSamples& base, const ConfigSamples& head,
                        const GateOptions& options, std::vector<Comparison>& out) {
    if (head.exact || head.imageHash.empty() || base.imageHash.empty())
        return; // exact configurations gate their hash as a regression instead
    Comparison c{.config = head.id, .kind = "image", .metric = "change"};
    c.threshold = options.changeFlip;
    if (base.imageHash == head.imageHash) {
        c.note = "bit-identical";
        out.push_back(c);
        return;
    }
    if (base.image.empty() || head.image.empty()) {
        c.verdict = Verdict::Changed;
        c.note = "image hash changed (" + base.imageHash + " -> " + head.imageHash +
                 "); no base image to measure by how much";
        out.push_back(c);
        return;
    }
    try {
        const image::Image baseImage = image::readImage(base.image);
        const image::Image headImage = image::readImage(head.image);
        if (baseImage.width != headImage.width || baseImage.height != headImage.height) {
            c.verdict = Verdict::Changed;
            c.note = "image size changed";
            out.push_back(c);
            return;
        }
        const image::Comparison diff = image::compareImages(baseImage, headImage,
                                                            {.range = image::DynamicRange::Hdr,
                                                             .welchAlpha = options.alpha,
                                                             .referenceName = base.image.string(),
                                                             .testName = head.image.string()});
        c.head = diff.flip.mean;
        c.ratio = c.low = c.high = 1.0;
        const bool flipChanged = diff.flip.mean > options.changeFlip;
        // Monte Carlo images: a block whose mean moved beyond both sides' noise, too.
        const bool meanMoved = !diff.welch || diff.welch->rejectedBlocks > 0;
        char text[160];
        std::snprintf(text, sizeof text, "HDR-FLIP head vs base %.5f", diff.flip.mean);
        c.note = text;
        if (diff.welch)
            c.note += ", Welch: " + std::to_string(diff.welch->rejectedBlocks) + " of " +
                      std::to_string(diff.welch->testedBlocks) + " blocks moved";
        c.verdict = flipChanged && meanMoved ? Verdict::Changed : Verdict::Pass;
        c.note =
            (c.verdict == Verdict::Changed ? "image changed: " : "within the noise: ") + c.note;
    } catch (const InputError& e) {
        c.verdict = Verdict::Unknown;
        c.note = std::string("cannot compare the images: ") + e.what();
    }
    out.push_back(c);
}

double thresholdFor(const GateOptions& options, const std::string& name) {
    const auto it = options.passThresholdPct.find(name);
    return it == options.passThresholdPct.end() ? options.thresholdPct : it->second;
}

void compareTimings(const ConfigSamples& base, const ConfigSamples& head,
                    const GateOptions& options, std::vector<Comparison>& out) {
    Comparison frame =
        compareTiming(base.frameMs, head.frameMs, thresholdFor(options, "frame"), options);
    frame.config = head.id;
    frame.metric = "frame";
    out.push_back(frame);
    for (const auto& [pass, samples] : head.passMs) {
        const auto found = base.passMs.find(pass);
        if (found == base.passMs.end()) {
            out.push_back({.config = head.id,
                           .kind = "time",
                           .metric = pass,
                           .verdict = Verdict::Pass,
                           .note = "new pass (not in the base)"});
            continue;
        }
        Comparison c = compareTiming(found->second, samples, thresholdFor(options, pass), options);
        c.config = head.id;
        c.metric = pass;
        out.push_back(c);
    }
}

void compareCounts(const ConfigSamples& base, const ConfigSamples& head, const GateOptions& options,
                   std::vector<Comparison>& out) {
    for (const auto& [counter, samples] : head.counts) {
        if (counter.rfind("process/", 0) == 0 && !options.compareCountsOfProcess)
            continue;
        const auto found = base.counts.find(counter);
        if (found == base.counts.end() || samples.empty() || found->second.empty())
            continue;
        Comparison c = compareCount(found->second, samples, options.countThresholdPct);
        c.config = head.id;
        c.metric = counter;
        out.push_back(c);
    }
}

} // namespace

GateReport runGate(const SampleSet& base, const SampleSet& head, const GateOptions& options) {
    const std::string& baseDriver = driverClassOf(base.provenance);
    const std::string& headDriver = driverClassOf(head.provenance);
    if (!baseDriver.empty() && !headDriver.empty() && baseDriver != headDriver)
        throw InputError("driver classes differ: " + base.name + " is " + baseDriver + ", " +
                         head.name + " is " + headDriver +
                         "; numbers of different devices or drivers are never compared");
    GateReport report;
    report.baseName = base.name;
    report.headName = head.name;
    report.baseProvenance = base.provenance;
    report.headProvenance = head.provenance;
    const std::string& baseClass = base.provenance.deviceClass;
    const std::string& headClass = head.provenance.deviceClass;
    if (!baseClass.empty() && !headClass.empty() && baseClass != headClass) {
        report.timingsCompared = false;
        report.timingsNote = "timings not compared: the base ran on " + baseClass +
                             ", this run on " + headClass +
                             " (another CPU or thread count); counts, images and quality were "
                             "compared; to compare timings, make a baseline of this class: "
                             "`glint baseline update --from " +
                             head.name + "`";
    }
    for (const auto& [id, h] : head.configs) {
        const auto found = base.configs.find(id);
        if (found == base.configs.end()) {
            report.comparisons.push_back({.config = id,
                                          .kind = "missing",
                                          .metric = "base",
                                          .verdict = Verdict::Unknown,
                                          .note = "not in the base: nothing to compare"});
            continue;
        }
        const ConfigSamples& b = found->second;
        if (!h.ok || !b.ok) {
            report.comparisons.push_back({.config = id,
                                          .kind = "missing",
                                          .metric = h.ok ? "base" : "head",
                                          .verdict = h.ok ? Verdict::Unknown : Verdict::Regression,
                                          .note = "configuration failed"});
            continue;
        }
        if (report.timingsCompared)
            compareTimings(b, h, options, report.comparisons);
        compareCounts(b, h, options, report.comparisons);
        compareQuality(b, h, options, report.comparisons);
        compareImageChange(b, h, options, report.comparisons);
    }
    return report;
}

} // namespace glint::harness
