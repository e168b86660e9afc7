#include "core/error.hpp"
#include "harness/baseline.hpp"
#include "harness/benchmark_json.hpp"
#include "harness/merge.hpp"
#include "harness_test_support.hpp"

namespace glint::harness {
namespace {

namespace fs = std::filesystem;
using testing::scratchDirectory;
using testing::testProvenance;
using testing::writeResults;

TEST(ResultsFolder, UnfinishedConfigurationsAreNotResults) {
    const fs::path dir = scratchDirectory() / "r";
    writeResults(dir, testProvenance(), {{"a", {1, 2, 3}}});
    fs::create_directories(dir / "configs" / "b"); // started, killed before result.json
    std::ofstream(dir / "configs" / "b" / "timings-1.json") << "{}";
    const ResultsFolder folder = loadResults(dir);
    EXPECT_EQ(folder.configs.size(), 1u);
    EXPECT_TRUE(folder.configs.contains("a"));
    EXPECT_EQ(folder.unfinished, std::vector<std::string>{"b"});
    EXPECT_THROW(loadResults(dir / "configs"), InputError);
}

// Every reader (gate, report, baselines, history) gets one message naming the file and field.
TEST(ResultsFolder, MalformedResultsNameTheFileAndTheField) {
    const fs::path dir = scratchDirectory() / "r";
    const auto message = [&](const nlohmann::json& result) {
        writeResults(dir, testProvenance(), {});
        testing::writeJson(dir / "configs" / "x" / "result.json", result);
        try {
            loadResults(dir);
        } catch (const InputError& e) {
            return std::string(e.what());
        }
        return std::string("loaded");
    };
    const std::string file = (dir / "configs" / "x" / "result.json").string();
    const nlohmann::json timing = {{"frame_ms", {1.0}}};
    EXPECT_EQ(message({{"id", "y"}, {"width", 4}, {"height", 4}, {"timing", timing}}),
              file + ": id 'y' differs from its folder name 'x'");
    EXPECT_EQ(message({{"id", "x"}, {"width", 4}, {"height", 4}, {"timing", {{"frame_ms", "1"}}}}),
              file + ": 'timing.frame_ms' is not a non-empty array of numbers");
    EXPECT_EQ(message({{"id", "x"}, {"height", 4}, {"timing", timing}}),
              file + ": missing or invalid 'width'");
    EXPECT_EQ(message({{"id", "x"}, {"status", "failed"}, {"error", "exit 3"}}), "loaded");
    fs::remove_all(dir / "configs");
    fs::remove(dir / "run.json");
    EXPECT_THROW(loadResults(dir), InputError);
}

TEST(Merge, JoinsShardsWithOneProvenance) {
    const fs::path dir = scratchDirectory();
    writeResults(dir / "s1", testProvenance(), {{"a", {1, 2, 3}}, {"c", {1, 2, 3}}}, "1/2");
    writeResults(dir / "s2", testProvenance(), {{"b", {1, 2, 3}}}, "2/2");
    const MergeSummary summary = mergeResults({dir / "s1", dir / "s2"}, dir / "all", false);
    EXPECT_EQ(summary.configs, 3);
    const ResultsFolder merged = loadResults(dir / "all");
    EXPECT_EQ(merged.configs.size(), 3u);
    EXPECT_EQ(merged.run["shard"], "merged");
    EXPECT_TRUE(fs::is_regular_file(dir / "all" / "benchmark.json"));
    // A second merge into the same folder is refused rather than mixed in.
    EXPECT_THROW(mergeResults({dir / "s1"}, dir / "all", false), InputError);
}

TEST(Merge, RefusesMixedProvenanceUnlessForced) {
    const fs::path dir = scratchDirectory();
    writeResults(dir / "s1", testProvenance("aaaa"), {{"a", {1, 2, 3}}}, "1/2");
    writeResults(dir / "s2", testProvenance("bbbb"), {{"b", {1, 2, 3}}}, "2/2");
    try {
        mergeResults({dir / "s1", dir / "s2"}, dir / "all", false);
        FAIL() << "merged mixed provenance";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("commit (aaaa vs bbbb)"), std::string::npos)
            << e.what();
    }
    EXPECT_FALSE(fs::exists(dir / "all" / "run.json"));
    EXPECT_EQ(mergeResults({dir / "s1", dir / "s2"}, dir / "all", true).configs, 2);
    EXPECT_TRUE(loadResults(dir / "all").run["merge_forced"].get<bool>());
}

TEST(Merge, RefusesAConfigurationInTwoShards) {
    const fs::path dir = scratchDirectory();
    writeResults(dir / "s1", testProvenance(), {{"a", {1, 2, 3}}}, "1/2");
    writeResults(dir / "s2", testProvenance(), {{"a", {1, 2, 3}}}, "2/2");
    EXPECT_THROW(mergeResults({dir / "s1", dir / "s2"}, dir / "all", false), InputError);
}

TEST(Baseline, UpdateWritesPerDeviceClassAndLoadsBack) {
    const fs::path dir = scratchDirectory();
    writeResults(dir / "r", testProvenance(), {{"a", {3, 1, 2}}});
    const fs::path file = updateBaseline(loadResults(dir / "r"), dir / "baselines");
    EXPECT_EQ(file, dir / "baselines" / "llvmpipe-mesa-22.3-test-2cpu" / "test.json");
    const nlohmann::json json = readJsonFile(file);
    EXPECT_DOUBLE_EQ(json["configs"]["a"]["frame_ms"]["median"].get<double>(), 2.0);
    EXPECT_EQ(json["configs"]["a"]["image_hash"], "00000000000000aa");
    const SampleSet head = samplesFromResults(loadResults(dir / "r"));
    // The baselines root resolves to <class>/<spec>.json of the head.
    const SampleSet base = loadBase(dir / "baselines", head);
    ASSERT_TRUE(base.configs.contains("a"));
    EXPECT_EQ(base.configs.at("a").frameMs, (std::vector<double>{3, 1, 2}));
    Provenance gpu = testProvenance();
    gpu.deviceClass = gpu.driverClass = "some-gpu-driver-1.0";
    writeResults(dir / "gpu", gpu, {{"a", {1, 2, 3}}});
    EXPECT_THROW(loadBase(dir / "baselines", samplesFromResults(loadResults(dir / "gpu"))),
                 InputError);
}

TEST(Baseline, AnotherCpuFallsBackToABaselineOfTheSameDriver) {
    const fs::path dir = scratchDirectory();
    writeResults(dir / "r", testProvenance(), {{"a", {3, 1, 2}}});
    const fs::path own = updateBaseline(loadResults(dir / "r"), dir / "baselines");
    Provenance xeon = testProvenance();
    xeon.deviceClass = "llvmpipe-mesa-22.3-intel-xeon-2cpu";
    writeResults(dir / "xeon", xeon, {{"a", {1, 2, 3}}});
    // No baseline of the Xeon's class: the one of the same driver is found, timings aside.
    EXPECT_EQ(findBaselineFile(dir / "baselines", xeon, "test"), own);
    // Its own class wins once it has one.
    const fs::path xeonFile = updateBaseline(loadResults(dir / "xeon"), dir / "baselines");
    EXPECT_EQ(findBaselineFile(dir / "baselines", xeon, "test"), xeonFile);
    EXPECT_EQ(findBaselineFile(dir / "baselines", testProvenance(), "test"), own);
    // Older baselines name only the driver in their device class.
    Provenance old = testProvenance();
    old.deviceClass = "llvmpipe-mesa-22.3";
    old.driverClass.clear();
    EXPECT_EQ(driverClassOf(old), "llvmpipe-mesa-22.3");
    Provenance other = testProvenance();
    other.deviceClass = other.driverClass = "llvmpipe-mesa-23.1";
    EXPECT_TRUE(findBaselineFile(dir / "baselines", other, "test").empty());
}

TEST(BenchmarkJson, OneEntryPerConfigurationPassAndRepetition) {
    const fs::path dir = scratchDirectory();
    writeResults(dir / "r", testProvenance(), {{"a", {1, 2, 3}}});
    const nlohmann::json json = benchmarkJson(loadResults(dir / "r"));
    ASSERT_EQ(json["benchmarks"].size(), 6u); // frame + pathtrace, 3 repetitions each
    EXPECT_EQ(json["benchmarks"][0]["name"], "a/frame");
    EXPECT_EQ(json["benchmarks"][3]["name"], "a/pathtrace");
    EXPECT_EQ(json["benchmarks"][2]["real_time"], 3.0);
    EXPECT_EQ(json["benchmarks"][2]["time_unit"], "ms");
    EXPECT_EQ(json["benchmarks"][2]["repetition_index"], 2);
}

} // namespace
} // namespace glint::harness
