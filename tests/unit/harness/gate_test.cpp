#include "core/error.hpp"
#include "harness/gate.hpp"
#include "harness/gate_report.hpp"
#include "harness_test_support.hpp"

#include <random>

namespace glint::harness {
namespace {

using nlohmann::json;

std::vector<double> samples(std::mt19937_64& random, double median, double cv, int n) {
    std::lognormal_distribution<double> d(std::log(median), cv);
    std::vector<double> v(n);
    for (double& x : v)
        x = d(random);
    return v;
}

// The share of `trials` comparisons of base ~ 10 ms and head ~ 10 ms * factor with the verdict.
double rate(double factor, double cv, int n, Verdict verdict, int trials = 400) {
    std::mt19937_64 random(1234);
    const GateOptions options;
    int count = 0;
    for (int t = 0; t < trials; ++t) {
        const auto base = samples(random, 10.0, cv, n);
        const auto head = samples(random, 10.0 * factor, cv, n);
        count += compareTiming(base, head, options.thresholdPct, options).verdict == verdict;
    }
    return double(count) / trials;
}

TEST(GateTiming, FalseAlarmsOnIdenticalDistributionsStayUnderOnePercent) {
    EXPECT_LE(rate(1.0, 0.03, 5, Verdict::Regression), 0.01);
    EXPECT_LE(rate(1.0, 0.03, 10, Verdict::Regression), 0.01);
}

TEST(GateTiming, CatchesTwentyPercentAtFivePercentNoise) {
    EXPECT_GE(rate(1.2, 0.05, 6, Verdict::Regression), 0.95);
}

TEST(GateTiming, CatchesTenPercentWithEnoughSamples) {
    EXPECT_GE(rate(1.1, 0.02, 8, Verdict::Regression), 0.95);
}

TEST(GateTiming, SmallRealChangeUnderTheThresholdPasses) {
    EXPECT_GE(rate(1.02, 0.002, 8, Verdict::Pass), 0.95);
}

TEST(GateTiming, TooNoisyToTellIsUnknown) {
    EXPECT_GE(rate(1.1, 0.3, 3, Verdict::Unknown), 0.9);
}

// Interleaved A/B samples under a load that drifts: each pair shares a load level (a random walk
// of 5% steps, as a shared machine's); the head is `factor` slower. The share with `verdict`.
double pairedRate(double factor, int n, Verdict verdict, bool paired, int trials = 400) {
    std::mt19937_64 random(99);
    std::normal_distribution<double> step(0.0, 0.05);
    GateOptions options;
    options.paired = paired;
    int count = 0;
    for (int t = 0; t < trials; ++t) {
        double load = 1.0;
        std::vector<double> base, head;
        for (int i = 0; i < n; ++i) {
            load *= std::exp(step(random));
            base.push_back(samples(random, 10.0 * load, 0.02, 1)[0]);
            head.push_back(samples(random, 10.0 * factor * load, 0.02, 1)[0]);
        }
        count += compareTiming(base, head, options.thresholdPct, options).verdict == verdict;
    }
    return double(count) / trials;
}

TEST(GateTiming, PairedComparisonCancelsADriftingLoad) {
    EXPECT_LE(pairedRate(1.0, 8, Verdict::Regression, true), 0.01);
    EXPECT_LE(pairedRate(1.0, 12, Verdict::Regression, true), 0.01);
    const double pairedPower = pairedRate(1.1, 8, Verdict::Regression, true);
    EXPECT_GE(pairedPower, 0.95);
    // The same samples unpaired: the drift hides the slowdown in many trials (measured: about
    // half of them).
    EXPECT_LT(pairedRate(1.1, 8, Verdict::Regression, false), pairedPower - 0.3);
}

TEST(GateTiming, SixPairsCannotCallARegressionAtOnePercent) {
    // The smallest two-sided signed-rank p of six pairs is 2/64: the A/B gate adds repetitions.
    const std::vector<double> base = {10.0, 10.1, 9.9, 10.2, 9.8, 10.0};
    std::vector<double> head;
    for (double v : base)
        head.push_back(v * 1.3);
    GateOptions options;
    options.paired = true;
    const Comparison six = compareTiming(base, head, 5.0, options);
    EXPECT_TRUE(six.paired);
    EXPECT_EQ(six.verdict, Verdict::Unknown);
    std::vector<double> moreBase = base, moreHead = head;
    for (double v : {10.1, 9.9}) {
        moreBase.push_back(v);
        moreHead.push_back(v * 1.3);
    }
    EXPECT_EQ(compareTiming(moreBase, moreHead, 5.0, options).verdict, Verdict::Regression);
}

TEST(GateTiming, PerPassThresholdApplies) {
    const std::vector<double> base = {10.0, 10.01, 9.99, 10.02, 9.98, 10.0};
    std::vector<double> head;
    for (double v : base)
        head.push_back(v * 1.07);
    GateOptions options;
    EXPECT_EQ(compareTiming(base, head, 5.0, options).verdict, Verdict::Regression);
    EXPECT_EQ(compareTiming(base, head, 10.0, options).verdict, Verdict::Pass);
}

SampleSet sampleSet(const std::string& name) {
    SampleSet set;
    set.name = name;
    set.provenance = testing::testProvenance();
    return set;
}

ConfigSamples config(const std::string& id, double scale = 1.0) {
    ConfigSamples c;
    c.id = id;
    for (double v : {10.0, 10.05, 9.95, 10.02, 9.98})
        c.frameMs.push_back(v * scale);
    c.passMs["pathtrace"] = c.frameMs;
    c.counts["pathtrace/rays"] = {1000.0, 1000.0, 1000.0};
    c.metrics = json{{"flip", 0.1}, {"relmse", 0.02}};
    c.values = {{"nan", 0}, {"inf", 0}, {"negative", 0}};
    c.imageHash = "aaaa";
    return c;
}

const Comparison* find(const GateReport& report, const std::string& kind,
                       const std::string& metric) {
    for (const Comparison& c : report.comparisons)
        if (c.kind == kind && c.metric == metric)
            return &c;
    return nullptr;
}

TEST(Gate, VerdictsPerPassFrameCountAndQuality) {
    SampleSet base = sampleSet("base"), head = sampleSet("head");
    base.configs["a"] = config("a");
    head.configs["a"] = config("a", 1.3);
    head.configs["a"].counts["pathtrace/rays"] = {1100.0, 1100.0, 1100.0};
    (*head.configs["a"].metrics)["flip"] = 0.2;
    const GateReport report = runGate(base, head, GateOptions{});
    EXPECT_EQ(report.overall(), Verdict::Regression);
    ASSERT_NE(find(report, "time", "frame"), nullptr);
    EXPECT_EQ(find(report, "time", "frame")->verdict, Verdict::Regression);
    EXPECT_EQ(find(report, "time", "pathtrace")->verdict, Verdict::Regression);
    EXPECT_EQ(find(report, "count", "pathtrace/rays")->verdict, Verdict::Regression);
    EXPECT_EQ(find(report, "quality", "flip")->verdict, Verdict::Regression);
    EXPECT_EQ(find(report, "quality", "relmse")->verdict, Verdict::Pass);

    const std::string junit = gateJUnit(report);
    EXPECT_NE(junit.find("<failure"), std::string::npos);
    EXPECT_EQ(gateJson(report)["verdict"], "regression");
    EXPECT_NE(gateMarkdown(report).find("| regression |"), std::string::npos);
}

TEST(Gate, IdenticalRunsPass) {
    SampleSet base = sampleSet("base"), head = sampleSet("head");
    base.configs["a"] = config("a");
    head.configs["a"] = config("a");
    const GateReport report = runGate(base, head, GateOptions{});
    EXPECT_EQ(report.overall(), Verdict::Pass) << gateTable(report);
    EXPECT_EQ(gateJUnit(report).find("<failure"), std::string::npos);
}

TEST(Gate, NanExactImagesAndMissingConfigurations) {
    SampleSet base = sampleSet("base"), head = sampleSet("head");
    base.configs["a"] = config("a");
    head.configs["a"] = config("a");
    head.configs["a"].values["nan"] = 3;
    base.configs["b"] = config("b");
    base.configs["b"].exact = true;
    head.configs["b"] = config("b");
    head.configs["b"].exact = true;
    head.configs["b"].imageHash = "bbbb";
    head.configs["c"] = config("c"); // not in the base
    head.configs["d"] = config("d"); // unscored on both sides: no quality comparison
    head.configs["d"].metrics.reset();
    base.configs["d"] = config("d");
    base.configs["d"].metrics.reset();
    const GateReport report = runGate(base, head, GateOptions{});
    bool nan = false, image = false, missing = false, quality = false;
    for (const Comparison& c : report.comparisons) {
        nan |= c.config == "a" && c.kind == "values" && c.verdict == Verdict::Regression;
        image |= c.config == "b" && c.kind == "image" && c.verdict == Verdict::Regression;
        missing |= c.config == "c" && c.kind == "missing" && c.verdict == Verdict::Unknown;
        quality |= c.config == "d" && c.kind == "quality";
    }
    EXPECT_TRUE(nan);
    EXPECT_TRUE(image);
    EXPECT_TRUE(missing);
    EXPECT_FALSE(quality);
}

TEST(Gate, RefusesToCompareDifferentDeviceClasses) {
    SampleSet base = sampleSet("base"), head = sampleSet("head");
    head.provenance.deviceClass = "nvidia-geforce-rtx-4090-nvidia-550.54";
    EXPECT_THROW(runGate(base, head, GateOptions{}), InputError);
}

TEST(DeviceClass, ComesFromDeviceAndDriver) {
    EXPECT_EQ(deviceClassOf("llvmpipe (LLVM 15.0.6, 256 bits)", "Mesa 22.3.6 (LLVM 15.0.6)"),
              "llvmpipe-mesa-22.3");
    EXPECT_NE(deviceClassOf("llvmpipe (LLVM 15.0.6, 256 bits)", "Mesa 23.1.0"),
              deviceClassOf("llvmpipe (LLVM 15.0.6, 256 bits)", "Mesa 22.3.6"));
}

} // namespace
} // namespace glint::harness

namespace glint::harness {
namespace {

TEST(GateTiming, PassesBelowTheTimingFloorAreNotGated) {
    const GateOptions options; // floor 0.5 ms
    const Comparison tiny = compareTiming({0.10, 0.11, 0.10}, {0.30, 0.31, 0.30}, 5.0, options);
    EXPECT_EQ(tiny.verdict, Verdict::Pass);
    EXPECT_NE(tiny.note.find("floor"), std::string::npos);
}

} // namespace
} // namespace glint::harness
