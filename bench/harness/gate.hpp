#pragma once
// The regression gate: compares a head run with a base (a stored baseline or another results
// folder) configuration by configuration. Timing per pass and per frame: a regression only when
// the Mann-Whitney U test and the bootstrap interval of the median ratio (for the A/B gate's
// paired runs: the Wilcoxon signed-rank test and the interval of the pairs' median ratio) both
// exclude "no change" and the effect is above the pass's threshold; "unknown" when the data cannot
// rule out a regression over the threshold (too noisy to tell). Low-noise counts: their ratio
// against a tight threshold. Quality: metrics vs the reference worse than a tolerance, any NaN/Inf,
// or a changed image where a configuration is marked exact.

#include "harness/results.hpp"

#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace glint::harness {

// What the gate compares of one configuration, from a results folder or a baseline file.
struct ConfigSamples {
    std::string id;
    bool ok = true;
    bool exact = false;
    std::vector<double> frameMs;
    std::map<std::string, std::vector<double>> passMs;
    std::map<std::string, std::vector<double>> counts;
    std::optional<nlohmann::json> metrics;
    nlohmann::json values; // {"nan","inf","negative"} or null
    std::string imageHash;
};

struct SampleSet {
    std::string name; // the folder or baseline file
    Provenance provenance;
    std::string specName;
    std::map<std::string, ConfigSamples> configs;
};

SampleSet samplesFromResults(const ResultsFolder& folder);
ConfigSamples samplesFromResult(const ConfigResult& result);

struct QualityTolerance {
    double absolute = 0.0;
    double relative = 0.0; // of the base value
};

struct GateOptions {
    double thresholdPct = 5.0;                      // timing effect threshold
    std::map<std::string, double> passThresholdPct; // per pass (or "frame")
    double countThresholdPct = 1.0;                 // low-noise counts
    double alpha = 0.01;                            // Mann-Whitney U significance
    double confidence = 0.99;                       // bootstrap interval
    int minSamples = 3;                             // fewer timing samples: unknown
    double minMs = 0.5; // passes faster than this on both sides are not gated (timer noise)
    std::vector<std::string> metrics = {"flip", "relmse"};
    std::map<std::string, QualityTolerance> tolerances = defaultTolerances();
    bool compareCountsOfProcess = false; // process/instructions includes driver start-up noise
    // Timing samples are pairs (the A/B gate's interleaved repetitions): Wilcoxon signed-rank
    // and a bootstrap of the pairs' median ratio instead of Mann-Whitney U and the ratio of
    // medians.
    bool paired = false;

    static std::map<std::string, QualityTolerance> defaultTolerances();
};

enum class Verdict { Pass, Regression, Unknown };
const char* toString(Verdict verdict);

struct Comparison {
    std::string config;
    std::string kind;   // "time", "count", "quality", "image", "values", "missing"
    std::string metric; // pass name, "frame", counter, metric name
    Verdict verdict = Verdict::Pass;
    double base = 0.0; // medians (time, count) or values (quality)
    double head = 0.0;
    double ratio = 1.0;
    double low = 1.0, high = 1.0; // interval of the ratio (time)
    double pValue = 1.0;
    double threshold = 0.0; // relative (time, count) or absolute tolerance (quality)
    int baseSamples = 0, headSamples = 0;
    bool paired = false; // time: compared as pairs
    std::string note;
};

struct GateReport {
    std::string baseName, headName;
    Provenance baseProvenance, headProvenance;
    std::vector<Comparison> comparisons;
    int count(Verdict verdict) const;
    Verdict overall() const; // regression if any; else unknown if any; else pass
};

// One timing comparison (exposed for the tests and the A/B loop).
Comparison compareTiming(const std::vector<double>& base, const std::vector<double>& head,
                         double thresholdPct, const GateOptions& options);

// Throws InputError when the device classes differ: numbers from different devices or drivers
// are never compared.
GateReport runGate(const SampleSet& base, const SampleSet& head, const GateOptions& options);

} // namespace glint::harness
