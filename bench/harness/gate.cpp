#include "harness/gate.hpp"

#include "core/error.hpp"
#include "harness/statistics.hpp"

#include <algorithm>
#include <cmath>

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
    }
    return "?";
}

int GateReport::count(Verdict verdict) const {
    return static_cast<int>(
        std::count_if(comparisons.begin(), comparisons.end(),
                      [&](const Comparison& c) { return c.verdict == verdict; }));
}

Verdict GateReport::overall() const {
    if (count(Verdict::Regression) > 0)
        return Verdict::Regression;
    return count(Verdict::Unknown) > 0 ? Verdict::Unknown : Verdict::Pass;
}

ConfigSamples samplesFromResult(const ConfigResult& result) {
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
    return s;
}

SampleSet samplesFromResults(const ResultsFolder& folder) {
    SampleSet set;
    set.name = folder.path.string();
    set.provenance = folder.provenance;
    set.specName = folder.specName;
    for (const auto& [id, result] : folder.configs)
        set.configs.emplace(id, samplesFromResult(result));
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
    const double limit = 1.0 + c.threshold;
    const bool significant = c.pValue < options.alpha && (c.low > 1.0 || c.high < 1.0);
    if (significant && c.ratio > limit && c.low > 1.0) {
        c.verdict = Verdict::Regression;
        c.note = "slower beyond the threshold";
    } else if (significant) {
        c.verdict = Verdict::Pass;
        c.note = c.ratio < 1.0 ? "faster" : "slower, within the threshold";
    } else if (c.high <= limit) {
        c.verdict = Verdict::Pass;
        c.note = "no significant change";
    } else if (std::min(c.baseSamples, c.headSamples) < options.minSamples) {
        c.verdict = Verdict::Unknown;
        c.note = "too few samples";
    } else {
        c.verdict = Verdict::Unknown;
        c.note = "too noisy to rule out a change over the threshold";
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
        c.verdict = worse > c.threshold ? Verdict::Regression : Verdict::Pass;
        c.note = worse > c.threshold ? "worse than the tolerance" : "within the tolerance";
        out.push_back(c);
    }
}

} // namespace

GateReport runGate(const SampleSet& base, const SampleSet& head, const GateOptions& options) {
    if (!base.provenance.deviceClass.empty() && !head.provenance.deviceClass.empty() &&
        base.provenance.deviceClass != head.provenance.deviceClass)
        throw InputError("device classes differ: " + base.name + " is " +
                         base.provenance.deviceClass + ", " + head.name + " is " +
                         head.provenance.deviceClass +
                         "; timings of different devices or "
                         "drivers are never compared");
    GateReport report;
    report.baseName = base.name;
    report.headName = head.name;
    report.baseProvenance = base.provenance;
    report.headProvenance = head.provenance;
    const auto thresholdFor = [&](const std::string& name) {
        const auto it = options.passThresholdPct.find(name);
        return it == options.passThresholdPct.end() ? options.thresholdPct : it->second;
    };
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
        Comparison frame = compareTiming(b.frameMs, h.frameMs, thresholdFor("frame"), options);
        frame.config = id;
        frame.metric = "frame";
        report.comparisons.push_back(frame);
        for (const auto& [pass, samples] : h.passMs) {
            const auto bp = b.passMs.find(pass);
            if (bp == b.passMs.end()) {
                report.comparisons.push_back({.config = id,
                                              .kind = "time",
                                              .metric = pass,
                                              .verdict = Verdict::Pass,
                                              .note = "new pass (not in the base)"});
                continue;
            }
            Comparison c = compareTiming(bp->second, samples, thresholdFor(pass), options);
            c.config = id;
            c.metric = pass;
            report.comparisons.push_back(c);
        }
        for (const auto& [counter, samples] : h.counts) {
            if (counter.rfind("process/", 0) == 0 && !options.compareCountsOfProcess)
                continue;
            const auto bc = b.counts.find(counter);
            if (bc == b.counts.end() || samples.empty() || bc->second.empty())
                continue;
            Comparison c = compareCount(bc->second, samples, options.countThresholdPct);
            c.config = id;
            c.metric = counter;
            report.comparisons.push_back(c);
        }
        compareQuality(b, h, options, report.comparisons);
    }
    return report;
}

} // namespace glint::harness
