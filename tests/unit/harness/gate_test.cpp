#include "core/error.hpp"
#include "harness/gate.hpp"
#include "harness/gate_report.hpp"
#include "harness/statistics.hpp"
#include "harness_test_support.hpp"
#include "image/image_io.hpp"

#include <cmath>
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

TEST(GateTiming, SmallestPValueOfTheRankTests) {
    EXPECT_DOUBLE_EQ(smallestPValue(6, 6, true), 2.0 / 64.0);
    EXPECT_DOUBLE_EQ(smallestPValue(6, 6, false), 2.0 / 924.0); // C(12, 6) = 924
    EXPECT_DOUBLE_EQ(smallestPValue(3, 3, false), 2.0 / 20.0);
    const std::vector<double> six = {10.0, 10.1, 9.9, 10.2, 9.8, 10.0};
    EXPECT_TRUE(std::isinf(detectableSlowdown(six, six, true, {1.0, 0.99, 1.01}, 0.99, 0.01)));
    EXPECT_TRUE(std::isfinite(detectableSlowdown(six, six, false, {1.0, 0.99, 1.01}, 0.99, 0.01)));
}

// The detectable slowdown a run reports is what it could detect: at the median reported value
// the gate's own test (threshold 0, so significance decides) calls about 95% of such slowdowns,
// and clearly fewer at half of it.
TEST(GateTiming, ReportedDetectableSlowdownHasThePromisedPower) {
    for (const bool paired : {false, true}) {
        const int n = 10;
        const double cv = 0.03;
        GateOptions options;
        options.paired = paired;
        std::mt19937_64 random(7);
        std::vector<double> reported;
        for (int t = 0; t < 200; ++t) {
            const auto base = samples(random, 10.0, cv, n);
            const auto head = samples(random, 10.0, cv, n);
            reported.push_back(compareTiming(base, head, 0.0, options).detectable);
        }
        const double detectable = median(reported);
        EXPECT_GT(detectable, 0.01);
        EXPECT_LT(detectable, 0.2);
        const auto power = [&](double effect) {
            int caught = 0;
            for (int t = 0; t < 400; ++t) {
                const auto base = samples(random, 10.0, cv, n);
                const auto head = samples(random, 10.0 * (1.0 + effect), cv, n);
                caught += compareTiming(base, head, 0.0, options).verdict == Verdict::Regression;
            }
            return caught / 400.0;
        };
        const double atDetectable = power(detectable);
        EXPECT_GE(atDetectable, 0.85) << (paired ? "paired" : "unpaired") << " " << detectable;
        EXPECT_LT(power(0.5 * detectable), atDetectable - 0.2);
    }
}

TEST(GateTiming, NoChangeWithoutThePowerToSeeTheThresholdIsUnknown) {
    // 8% noise, six repetitions a side: nothing significant, and a 5% slowdown would not have
    // been seen either.
    std::mt19937_64 random(3);
    GateOptions options;
    int unknown = 0;
    for (int t = 0; t < 100; ++t) {
        const Comparison c = compareTiming(samples(random, 10.0, 0.08, 6),
                                           samples(random, 10.0, 0.08, 6), 5.0, options);
        EXPECT_NE(c.verdict, Verdict::Regression);
        unknown += c.verdict == Verdict::Unknown && c.detectable > 0.05;
    }
    EXPECT_GE(unknown, 95);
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
    EXPECT_EQ(report.verdictOf("a"), Verdict::Regression);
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

TEST(Gate, AQualityChangeWithinTheReferencesNoiseFloorIsNoRegression) {
    SampleSet base = sampleSet("base"), head = sampleSet("head");
    base.configs["a"] = config("a");
    head.configs["a"] = config("a");
    (*head.configs["a"].metrics)["flip"] = 0.12; // +20%: beyond the 5% tolerance
    (*head.configs["a"].metrics)["noise_floor"] = {{"flip", 0.03}, {"relmse", 0.0}};
    GateReport report = runGate(base, head, GateOptions{});
    ASSERT_NE(find(report, "quality", "flip"), nullptr);
    EXPECT_EQ(find(report, "quality", "flip")->verdict, Verdict::Pass);
    EXPECT_NE(find(report, "quality", "flip")->note.find("noise floor"), std::string::npos);

    (*head.configs["a"].metrics)["flip"] = 0.14; // the change (0.04) exceeds the floor (0.03)
    report = runGate(base, head, GateOptions{});
    EXPECT_EQ(find(report, "quality", "flip")->verdict, Verdict::Regression);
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

// Base and head runs with one configuration per entry, head's times scaled by its factor.
std::pair<SampleSet, SampleSet> scaledRuns(const std::map<std::string, double>& factors) {
    std::pair<SampleSet, SampleSet> runs{sampleSet("base"), sampleSet("head")};
    for (const auto& [id, factor] : factors) {
        runs.first.configs[id] = config(id);
        runs.second.configs[id] = config(id, factor);
    }
    return runs;
}

TEST(Gate, ImprovementsBeyondTheThresholdAreMarkedAndVerdictsRollUpPerConfiguration) {
    // 1% faster: significant, but within the threshold; 30% faster, with fewer rays and a better
    // FLIP: all beyond their thresholds.
    auto [base, head] = scaledRuns({{"slightly", 0.99}, {"faster", 0.7}});
    head.configs["faster"].counts["pathtrace/rays"] = {900.0, 900.0, 900.0};
    (*head.configs["faster"].metrics)["flip"] = 0.05;
    const GateReport report = runGate(base, head, GateOptions{});
    for (const Comparison& c : report.comparisons) {
        // relMSE, the values and the image did not change.
        const bool moved =
            c.config == "faster" && c.metric != "relmse" && c.kind != "values" && c.kind != "image";
        EXPECT_EQ(c.improved, moved)
            << c.config << " " << c.kind << ":" << c.metric << " " << c.note;
    }
    EXPECT_EQ(report.verdictOf("faster"), Verdict::Pass);
    EXPECT_EQ(report.verdictOf("slightly"), Verdict::Pass);
    EXPECT_EQ(report.verdictOf("absent"), Verdict::Unknown);
}

TEST(Gate, GateJsonReadsBackAsTheSameReport) {
    auto [base, head] = scaledRuns({{"a", 1.3}, {"b", 0.7}});
    head.configs["c"] = config("c"); // not in the base
    const GateReport report = runGate(base, head, GateOptions{});
    const std::filesystem::path file = testing::scratchDirectory() / "gate.json";
    testing::writeJson(file, gateJson(report));
    const GateReport read = loadGateJson(file);
    EXPECT_EQ(gateJson(read), gateJson(report));
    EXPECT_EQ(read.headProvenance.commit, report.headProvenance.commit);
    ASSERT_EQ(read.comparisons.size(), report.comparisons.size());
    for (std::size_t i = 0; i < read.comparisons.size(); ++i)
        EXPECT_EQ(describe(read.comparisons[i]), describe(report.comparisons[i]));
    testing::writeJson(file, {{"format", "glint-gate-1"}, {"comparisons", {{{"config", "a"}}}}});
    EXPECT_THROW(loadGateJson(file), InputError);
    testing::writeJson(file, {{"format", "something-else"}});
    EXPECT_THROW(loadGateJson(file), InputError);
}

TEST(Gate, RefusesToCompareDifferentDrivers) {
    SampleSet base = sampleSet("base"), head = sampleSet("head");
    head.provenance.deviceClass = head.provenance.driverClass =
        "nvidia-geforce-rtx-4090-nvidia-550.54";
    EXPECT_THROW(runGate(base, head, GateOptions{}), InputError);
}

TEST(Gate, AnotherCpuComparesCountsImagesAndQualityButNotTimings) {
    SampleSet base = sampleSet("base"), head = sampleSet("head");
    head.provenance.deviceClass = "llvmpipe-mesa-22.3-intel-xeon-2cpu";
    base.configs["a"] = config("a");
    head.configs["a"] = config("a", 1.5); // 50% slower: another CPU, not a regression
    base.configs["b"] = config("b");
    head.configs["b"] = config("b", 1.5);
    head.configs["b"].counts["pathtrace/rays"] = {1100.0, 1100.0, 1100.0};
    (*head.configs["b"].metrics)["flip"] = 0.2;
    const GateReport report = runGate(base, head, GateOptions{});
    EXPECT_FALSE(report.timingsCompared);
    EXPECT_NE(report.timingsNote.find("glint baseline update --from head"), std::string::npos);
    for (const Comparison& c : report.comparisons)
        EXPECT_NE(c.kind, "time") << c.config << " " << c.metric;
    EXPECT_EQ(find(report, "count", "pathtrace/rays")->verdict, Verdict::Pass); // config a
    int regressions = 0;
    for (const Comparison& c : report.comparisons)
        if (c.verdict == Verdict::Regression) {
            EXPECT_EQ(c.config, "b");
            ++regressions;
        }
    EXPECT_EQ(regressions, 2); // b's count and FLIP
    EXPECT_EQ(gateJson(report)["timings"]["compared"], false);
    EXPECT_NE(gateTable(report).find("timings not compared"), std::string::npos);
    EXPECT_NE(gateMarkdown(report).find("timings not compared"), std::string::npos);
}

// A 32x32 image with a gradient; `scale` brightens the left half. With `spp`, per-pixel variance
// and sample counts of a Monte Carlo estimate whose noise is `noise` times the value.
std::filesystem::path writeTestImage(const std::filesystem::path& file, float scale, int spp = 0,
                                     float noise = 0.0f, std::uint64_t seed = 1) {
    std::vector<std::string> channels = {"R", "G", "B"};
    if (spp > 0)
        channels.insert(channels.end(), {"var.R", "var.G", "var.B", "spp"});
    image::Image img(32, 32, channels);
    std::mt19937_64 random(seed);
    std::normal_distribution<float> gauss(0.0f, 1.0f);
    for (int y = 0; y < 32; ++y)
        for (int x = 0; x < 32; ++x) {
            const float value = (0.2f + 0.02f * float(x + y)) * (x < 16 ? scale : 1.0f);
            for (int c = 0; c < 3; ++c) {
                const float sd = noise * value; // of one sample
                img.at(x, y, c) = value + sd * gauss(random) / std::sqrt(float(std::max(spp, 1)));
                if (spp > 0)
                    img.at(x, y, 3 + c) = sd * sd;
            }
            if (spp > 0)
                img.at(x, y, 6) = float(spp);
        }
    std::filesystem::create_directories(file.parent_path());
    image::writeExr(img, file);
    return file;
}

const Comparison* findChange(const GateReport& report) {
    return find(report, "image", "change");
}

TEST(GateImageChange, IdenticalPassesAnyChangeOfADeterministicImageIsChanged) {
    const auto dir = testing::scratchDirectory();
    SampleSet base = sampleSet("base"), head = sampleSet("head");
    base.configs["a"] = config("a");
    head.configs["a"] = config("a");
    base.configs["a"].image = writeTestImage(dir / "base.exr", 1.0f);
    head.configs["a"].image = writeTestImage(dir / "same.exr", 1.0f);
    EXPECT_EQ(findChange(runGate(base, head, GateOptions{}))->verdict, Verdict::Pass);

    // A darker left half: closer to a reference or not, the image changed.
    head.configs["a"].imageHash = "bbbb";
    head.configs["a"].image = writeTestImage(dir / "darker.exr", 0.9f);
    const GateReport changed = runGate(base, head, GateOptions{});
    ASSERT_NE(findChange(changed), nullptr);
    EXPECT_EQ(findChange(changed)->verdict, Verdict::Changed) << findChange(changed)->note;
    EXPECT_GT(findChange(changed)->head, 1e-3);
    EXPECT_EQ(changed.overall(), Verdict::Changed);
    EXPECT_EQ(gateJson(changed)["counts"]["changed"], 1);

    // No base image: the hash alone says it changed.
    base.configs["a"].image.clear();
    EXPECT_EQ(findChange(runGate(base, head, GateOptions{}))->verdict, Verdict::Changed);
    // Exact configurations gate the hash as a regression instead.
    base.configs["a"].exact = head.configs["a"].exact = true;
    EXPECT_EQ(findChange(runGate(base, head, GateOptions{})), nullptr);
}

TEST(GateImageChange, MonteCarloImagesChangeOnlyWhenTheirMeanMoves) {
    const auto dir = testing::scratchDirectory();
    SampleSet base = sampleSet("base"), head = sampleSet("head");
    base.configs["a"] = config("a");
    head.configs["a"] = config("a");
    head.configs["a"].imageHash = "bbbb";
    base.configs["a"].image = writeTestImage(dir / "base.exr", 1.0f, 64, 0.5f, 1);
    // Another seed: other noise, the same expectation.
    head.configs["a"].image = writeTestImage(dir / "reseeded.exr", 1.0f, 64, 0.5f, 2);
    const GateReport reseeded = runGate(base, head, GateOptions{});
    EXPECT_GT(findChange(reseeded)->head, 1e-3) << "the noise alone moves FLIP";
    EXPECT_EQ(findChange(reseeded)->verdict, Verdict::Pass) << findChange(reseeded)->note;
    head.configs["a"].image = writeTestImage(dir / "brighter.exr", 1.2f, 64, 0.5f, 2);
    EXPECT_EQ(findChange(runGate(base, head, GateOptions{}))->verdict, Verdict::Changed);
}

TEST(DeviceClass, ComesFromDeviceAndDriver) {
    EXPECT_EQ(driverClassOf("llvmpipe (LLVM 15.0.6, 256 bits)", "Mesa 22.3.6 (LLVM 15.0.6)"),
              "llvmpipe-mesa-22.3");
    EXPECT_NE(driverClassOf("llvmpipe (LLVM 15.0.6, 256 bits)", "Mesa 23.1.0"),
              driverClassOf("llvmpipe (LLVM 15.0.6, 256 bits)", "Mesa 22.3.6"));
}

TEST(DeviceClass, OfACpuDeviceNamesTheCpuAndItsThreads) {
    const std::string driver = "llvmpipe-mesa-22.3";
    EXPECT_EQ(cpuDeviceClassOf(driver, "AMD EPYC", 2), "llvmpipe-mesa-22.3-amd-epyc-2cpu");
    EXPECT_EQ(cpuDeviceClassOf(driver, "Intel(R) Xeon(R) CPU @ 2.20GHz", 2),
              "llvmpipe-mesa-22.3-intel-xeon-2.20ghz-2cpu");
    EXPECT_NE(cpuDeviceClassOf(driver, "AMD EPYC", 1), cpuDeviceClassOf(driver, "AMD EPYC", 2));
    EXPECT_NE(cpuDeviceClassOf(driver, "AMD EPYC 7B13", 2),
              cpuDeviceClassOf(driver, "AMD EPYC 9B14", 2));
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
