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

#include <filesystem>
#include <limits>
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
    std::filesystem::path image; // the linear EXR, where it is on disk
};

struct SampleSet {
    std::string name; // the folder or baseline file
    Provenance provenance;
    std::string specName;
    std::map<std::string, ConfigSamples> configs;
};

SampleSet samplesFromResults(const ResultsFolder& folder);
// `dir` is the configuration's folder: its image.exr, when there, is compared with the base's.
ConfigSamples samplesFromResult(const ConfigResult& result, const std::filesystem::path& dir = {});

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
    // A timing passes only if this run could have detected a slowdown of the threshold with
    // this probability; else it is unknown (too noisy to tell).
    double power = 0.95;
    int minSamples = 3; // fewer timing samples: unknown
    double minMs = 0.5; // passes faster than this on both sides are not gated (timer noise)
    std::vector<std::string> metrics = {"flip", "relmse"};
    std::map<std::string, QualityTolerance> tolerances = defaultTolerances();
    bool compareCountsOfProcess = false; // process/instructions includes driver start-up noise
    // Timing samples are pairs (the A/B gate's interleaved repetitions): Wilcoxon signed-rank
    // and a bootstrap of the pairs' median ratio instead of Mann-Whitney U and the ratio of
    // medians.
    bool paired = false;
    // Head's image against base's: a mean HDR-FLIP above this is a changed image (deterministic
    // renders differ by nothing at all when unchanged); where both carry sample statistics the
    // Welch test must also find a block whose mean moved beyond the noise of both.
    double changeFlip = 1e-3;

    static std::map<std::string, QualityTolerance> defaultTolerances();
};

// Changed: the image differs from the base's beyond its noise; news to look at and approve
// with a baseline update, not a regression by itself.
enum class Verdict { Pass, Regression, Unknown, Changed };
const char* toString(Verdict verdict);

struct Comparison {
    std::string config;
    std::string kind;   // "time", "count", "quality", "image", "values", "missing"
    std::string metric; // pass name, "frame", counter, metric name; image: "hash", "change"
    Verdict verdict = Verdict::Pass;
    double base = 0.0; // medians (time, count) or values (quality)
    double head = 0.0;
    double ratio = 1.0;
    double low = 1.0, high = 1.0; // interval of the ratio (time)
    double pValue = 1.0;
    double threshold = 0.0; // relative (time, count) or absolute tolerance (quality)
    // Time: the smallest slowdown this run's noise let it detect at the gate's power (0.08 =
    // 8%; infinity when the samples are too few for the test's level; NaN when not timed).
    double detectable = std::numeric_limits<double>::quiet_NaN();
    int baseSamples = 0, headSamples = 0;
    bool paired = false; // time: compared as pairs
    // Passed and moved the other way beyond the same threshold: faster, a count that fell, a
    // metric better than its tolerance (the report's "improvement").
    bool improved = false;
    std::string note;
};

struct GateReport {
    std::string baseName, headName;
    Provenance baseProvenance, headProvenance;
    // Timings are compared only between runs of one device class; otherwise the note says why
    // not and how to make a baseline that can be.
    bool timingsCompared = true;
    std::string timingsNote;
    std::vector<Comparison> comparisons;
    int count(Verdict verdict) const;
    Verdict overall() const; // regression, else changed, else unknown (if any), else pass
    // overall() of one configuration's comparisons; unknown when it has none.
    Verdict verdictOf(const std::string& config) const;
    // Per pass (and "frame"): the largest slowdown any configuration's comparison of it could
    // not rule out, i.e. "this run could detect slowdowns of X or more".
    std::map<std::string, double> detectableByPass() const;
};

// One timing comparison (exposed for the tests and the A/B loop).
Comparison compareTiming(const std::vector<double>& base, const std::vector<double>& head,
                         double thresholdPct, const GateOptions& options);

// Throws InputError when the driver classes differ: numbers from different devices or drivers
// are never compared. Between device classes of one driver (another CPU model or thread count
// on a CPU device) only the portable numbers are: counts, quality, image hashes.
GateReport runGate(const SampleSet& base, const SampleSet& head, const GateOptions& options);

} // namespace glint::harness
