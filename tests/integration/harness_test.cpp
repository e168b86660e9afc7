// End-to-end tests of the harness subcommands on tiny sweeps (64x36, one frame): the results
// contract, resume after kill -9, sharding and merge, gate exit codes and reports, the Google
// Benchmark export with compare.py, and the injection hooks the gate is validated with.

#include "glint_process.hpp"
#include "image/image_io.hpp"

#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <set>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

using Result = glint::test_support::ProcessResult;
using glint::test_support::readAll;
using glint::test_support::runGlint;

fs::path scratchDirectory() {
    return glint::test_support::scratchDirectory("glint-harness-cli");
}

json readJson(const fs::path& path) {
    return json::parse(readAll(path));
}

void writeJson(const fs::path& path, const json& value) {
    std::ofstream(path) << value.dump(2);
}

// Four path-traced configurations of cornell at 64x36, one frame each; unscored: the store has
// no reference at 64x36 and none is rendered on demand.
fs::path tinySpec(const fs::path& dir, int configs = 4, int repetitions = 1) {
    json spp = json::array();
    for (int i = 1; i <= configs; ++i)
        spp.push_back(i);
    const fs::path spec = dir / "tiny.json";
    writeJson(spec, {{"name", "tiny"},
                     {"references", GLINT_SOURCE_DIR "/baselines/references"},
                     {"reference_render", nullptr},
                     {"scenes", {"cornell"}},
                     {"resolutions", {"64x36"}},
                     {"mode", "pathtrace"},
                     {"frames", 1},
                     {"warmup", 0},
                     {"repetitions", repetitions},
                     {"axes", {{"pathtrace.spp_per_frame", spp}}}});
    return spec;
}

std::set<std::string> finishedConfigs(const fs::path& results) {
    std::set<std::string> ids;
    if (fs::is_directory(results / "configs"))
        for (const auto& entry : fs::directory_iterator(results / "configs"))
            if (fs::is_regular_file(entry.path() / "result.json"))
                ids.insert(entry.path().filename().string());
    return ids;
}

TEST(HarnessSweep, BadSpecExitsTwoNamingFileAndPath) {
    const fs::path dir = scratchDirectory();
    writeJson(dir / "bad.json", {{"name", "bad"},
                                 {"scenes", {"cornell"}},
                                 {"resolutions", {"64x36"}},
                                 {"axes", {{"pathtrace.spp_per_frame", {1, 999}}}}});
    const Result r = runGlint("sweep --spec " + (dir / "bad.json").string() + " --out " +
                              (dir / "out").string());
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("bad.json: axes.pathtrace.spp_per_frame[1]: "), std::string::npos)
        << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_FALSE(fs::exists(dir / "out")) << "nothing is written for a bad spec";
}

TEST(HarnessSweep, ResumeAfterKillLosesAndDuplicatesNothing) {
    const fs::path dir = scratchDirectory();
    const fs::path spec = tinySpec(dir);
    const fs::path out = dir / "out";
    const pid_t pid = fork();
    if (pid == 0) {
        setpgid(0, 0); // its own group, so kill -9 reaches the render child too
        const char* glint = glint::test_support::glintExecutable();
        execl(glint, glint, "sweep", "--spec", spec.c_str(), "--out", out.c_str(),
              static_cast<char*>(nullptr));
        _exit(127);
    }
    setpgid(pid, pid);
    // Kill it while the third configuration renders.
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
    while (finishedConfigs(out).size() < 2 && std::chrono::steady_clock::now() < deadline)
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
    kill(-pid, SIGKILL);
    int status = 0;
    waitpid(pid, &status, 0);
    ASSERT_TRUE(WIFSIGNALED(status)) << "the sweep finished before it could be killed";
    const std::set<std::string> before = finishedConfigs(out);
    ASSERT_GE(before.size(), 2u);
    ASSERT_LT(before.size(), 4u);
    std::map<std::string, fs::file_time_type> stamps;
    for (const std::string& id : before)
        stamps[id] = fs::last_write_time(out / "configs" / id / "result.json");

    const Result resumed =
        runGlint("sweep --spec " + spec.string() + " --out " + out.string() + " --resume");
    ASSERT_EQ(resumed.exitCode, 0) << resumed.err;
    EXPECT_NE(resumed.out.find(std::to_string(before.size()) + " already done"), std::string::npos)
        << resumed.out;
    const std::set<std::string> after = finishedConfigs(out);
    EXPECT_EQ(after.size(), 4u);
    for (const std::string& id : before)
        EXPECT_EQ(fs::last_write_time(out / "configs" / id / "result.json"), stamps[id])
            << id << " was redone";
    for (const std::string& id : after) {
        const json result = readJson(out / "configs" / id / "result.json");
        EXPECT_EQ(result["status"], "ok");
        EXPECT_EQ(result["repetitions"], 1) << id << ": repetitions duplicated";
        EXPECT_EQ(result["timing"]["frame_ms"].size(), 1u);
        EXPECT_TRUE(result["metrics"].is_null()) << "64x36 has no reference: unscored";
        EXPECT_FALSE(fs::exists(out / "configs" / id / "rep-2.json"));
        EXPECT_TRUE(fs::is_regular_file(out / "configs" / id / "image.exr"));
        EXPECT_TRUE(fs::is_regular_file(out / "configs" / id / "preview.png"));
    }
    const json run = readJson(out / "run.json");
    EXPECT_EQ(run["format"], "glint-results-1");
    for (const char* key : {"commit", "dirty", "build_type", "compiler", "device", "driver",
                            "device_class", "cpu", "date"})
        EXPECT_TRUE(run["provenance"].contains(key)) << key;
    // Resuming without --resume is refused rather than mixed in.
    EXPECT_EQ(runGlint("sweep --spec " + spec.string() + " --out " + out.string()).exitCode, 2);

    // The Google Benchmark export is read by Google Benchmark's own compare.py.
    const std::string compare = "/usr/share/benchmark/compare.py";
    if (!fs::exists(compare))
        GTEST_SKIP() << "libbenchmark-tools is not installed";
    const fs::path log = dir / "compare.txt";
    const std::string command = "/usr/bin/python3 " + compare + " benchmarks " +
                                (out / "benchmark.json").string() + " " +
                                (out / "benchmark.json").string() + " >" + log.string() + " 2>&1";
    EXPECT_EQ(std::system(command.c_str()), 0) << readAll(log);
    EXPECT_NE(readAll(log).find("cornell-pathtrace-64x36-pathtrace.spp_per_frame=1/pathtrace"),
              std::string::npos)
        << readAll(log);
}

TEST(HarnessSweep, MissingReferencesAreRenderedOnceIntoTheCacheAndReused) {
    const fs::path dir = scratchDirectory();
    const auto spec = [&](int spp) {
        const fs::path path = dir / ("ondemand-" + std::to_string(spp) + ".json");
        writeJson(path, {{"name", "ondemand"},
                         {"references", GLINT_SOURCE_DIR "/baselines/references"},
                         {"reference_render", {{"spp", spp}, {"seed", 3}}},
                         {"scenes", {"cornell"}},
                         {"resolutions", {"64x36"}},
                         {"mode", "pathtrace"},
                         {"frames", 1},
                         {"warmup", 0},
                         {"repetitions", 1}});
        return path;
    };
    const auto sweep = [&](const fs::path& specFile, const std::string& out) {
        return runGlint("sweep --spec " + specFile.string() + " --out " + (dir / out).string() +
                        " --reference-cache " + (dir / "cache").string());
    };
    const auto cached = [&] {
        std::set<std::string> files;
        for (const auto& entry : fs::directory_iterator(dir / "cache"))
            files.insert(entry.path().filename().string());
        return files;
    };
    const Result first = sweep(spec(16), "first");
    ASSERT_EQ(first.exitCode, 0) << first.err;
    EXPECT_NE(first.out.find("1 reference(s) rendered"), std::string::npos) << first.out;
    ASSERT_EQ(cached().size(), 1u);
    const std::string id = "cornell-pathtrace-64x36";
    const json scored = readJson(dir / "first/configs" / id / "result.json");
    ASSERT_TRUE(scored["reference_info"].is_object()) << scored.dump();
    EXPECT_EQ(scored["reference_info"]["source"], "cache");
    EXPECT_EQ(scored["reference_info"]["spp"], 16);
    EXPECT_EQ(scored["reference_info"]["seed"], 3);
    ASSERT_TRUE(scored["metrics"]["flip"].is_number()) << "scored at a resolution the store lacks";
    EXPECT_GT(scored["metrics"]["noise_floor"]["relmse"].get<double>(), 0.0);
    EXPECT_TRUE(scored["metrics"]["within_noise_floor"].is_array());
    // The path tracer's components against the reference's: the Cornell box's GI is there, and
    // it has no specular lobe, so both reflection components are zero and agree exactly.
    ASSERT_TRUE(scored["metrics"]["gi_relmse"].is_number()) << scored["metrics"].dump();
    EXPECT_GT(scored["metrics"]["gi_flip_hdr"].get<double>(), 0.0) << "16 spp against 16 spp";
    EXPECT_EQ(scored["metrics"]["reflections_flip_hdr"].get<double>(), 0.0);

    const Result second = sweep(spec(16), "second");
    ASSERT_EQ(second.exitCode, 0) << second.out;
    EXPECT_NE(second.out.find("0 reference(s) rendered"), std::string::npos) << second.out;
    EXPECT_EQ(cached().size(), 1u) << "reused, not rendered again";
    const json again = readJson(dir / "second/configs" / id / "result.json");
    EXPECT_EQ(again["reference"], scored["reference"]);
    EXPECT_EQ(again["metrics"]["relmse"], scored["metrics"]["relmse"]);

    const Result more = sweep(spec(32), "more");
    ASSERT_EQ(more.exitCode, 0) << more.out;
    EXPECT_EQ(cached().size(), 2u) << "another spp is another reference";
}

TEST(HarnessSweep, ShardsMergeAndGate) {
    const fs::path dir = scratchDirectory();
    const fs::path spec = tinySpec(dir, 2, 2);
    for (const char* shard : {"1/2", "2/2"}) {
        const std::string name = std::string("shard") + shard[0];
        const Result r = runGlint("sweep --spec " + spec.string() + " --out " +
                                  (dir / name).string() + " --shard " + shard);
        ASSERT_EQ(r.exitCode, 0) << r.err;
        EXPECT_EQ(finishedConfigs(dir / name).size(), 1u);
    }
    const Result merged = runGlint("merge --out " + (dir / "all").string() + " " +
                                   (dir / "shard1").string() + " " + (dir / "shard2").string());
    ASSERT_EQ(merged.exitCode, 0) << merged.err;
    EXPECT_EQ(finishedConfigs(dir / "all").size(), 2u);

    // Mixed provenance is refused unless forced.
    json run = readJson(dir / "shard2" / "run.json");
    run["provenance"]["commit"] = "0000000000000000000000000000000000000000";
    writeJson(dir / "shard2" / "run.json", run);
    const Result mixed = runGlint("merge --out " + (dir / "mixed").string() + " " +
                                  (dir / "shard1").string() + " " + (dir / "shard2").string());
    EXPECT_EQ(mixed.exitCode, 2);
    EXPECT_NE(mixed.err.find("mixed provenance"), std::string::npos) << mixed.err;
    EXPECT_FALSE(fs::exists(dir / "mixed" / "run.json"));
    EXPECT_EQ(runGlint("merge --force --out " + (dir / "forced").string() + " " +
                       (dir / "shard1").string() + " " + (dir / "shard2").string())
                  .exitCode,
              0);

    // A folder against itself passes (exit 0) and writes every report.
    const Result same =
        runGlint("gate --baseline " + (dir / "all").string() + " --results " +
                 (dir / "all").string() + " --json " + (dir / "g.json").string() + " --junit " +
                 (dir / "g.xml").string() + " --markdown " + (dir / "g.md").string());
    EXPECT_EQ(same.exitCode, 0) << same.out << same.err;
    EXPECT_EQ(readJson(dir / "g.json")["counts"]["regression"], 0);
    EXPECT_NE(readAll(dir / "g.xml").find("<testsuites"), std::string::npos);
    EXPECT_NE(readAll(dir / "g.md").find("glint perf gate"), std::string::npos);

    // A head 50% slower on every sample is a regression (exit 1), named in every report.
    fs::copy(dir / "all", dir / "slow", fs::copy_options::recursive);
    for (const auto& entry : fs::directory_iterator(dir / "slow" / "configs")) {
        json result = readJson(entry.path() / "result.json");
        std::vector<double> base = {10, 10.1, 9.9, 10.05, 9.95, 10.02};
        result["timing"]["frame_ms"] = base;
        for (json& pass : result["timing"]["passes"])
            pass["ms"] = base;
        writeJson(entry.path() / "result.json", result);
        for (double& v : base)
            v *= 1.5;
        result["timing"]["frame_ms"] = base;
        for (json& pass : result["timing"]["passes"])
            pass["ms"] = base;
        const fs::path head = dir / "slower" / "configs" / entry.path().filename();
        fs::create_directories(head);
        writeJson(head / "result.json", result);
    }
    fs::copy_file(dir / "slow" / "run.json", dir / "slower" / "run.json");
    const Result slower =
        runGlint("gate --baseline " + (dir / "slow").string() + " --results " +
                 (dir / "slower").string() + " --junit " + (dir / "slow.xml").string());
    EXPECT_EQ(slower.exitCode, 1) << slower.out << slower.err;
    EXPECT_NE(slower.out.find("regression"), std::string::npos);
    EXPECT_NE(readAll(dir / "slow.xml").find("<failure"), std::string::npos);

    // Baselines: written per device class, then usable as --baseline.
    const Result baseline = runGlint("baseline update --from " + (dir / "slow").string() +
                                     " --root " + (dir / "baselines").string());
    ASSERT_EQ(baseline.exitCode, 0) << baseline.err;
    EXPECT_EQ(runGlint("gate --baseline " + (dir / "baselines").string() + " --results " +
                       (dir / "slower").string())
                  .exitCode,
              1);
    // Errors exit 2.
    EXPECT_EQ(runGlint("gate --baseline " + (dir / "nothing").string() + " --results " +
                       (dir / "all").string())
                  .exitCode,
              2);
    EXPECT_EQ(runGlint("gate --results " + (dir / "all").string()).exitCode, 2);

    // History: record, refuse a duplicate silently, print the trend.
    const std::string db = (dir / "history.sqlite").string();
    EXPECT_EQ(runGlint("record " + (dir / "all").string() + " --db " + db).exitCode, 0);
    EXPECT_EQ(runGlint("record " + (dir / "slow").string() + " --db " + db).exitCode, 0);
    const Result trend = runGlint("history --db " + db +
                                  " --config cornell-pathtrace-64x36-pathtrace.spp_per_frame=1 "
                                  "--metric pathtrace --json");
    ASSERT_EQ(trend.exitCode, 0) << trend.err;
    EXPECT_EQ(json::parse(trend.out)["points"].size(), 1u)
        << "a copy of a recorded run is not recorded again";
}

// On a CPU device the class names the threads that render; what the gate compares across
// classes (counts, image hashes) must not depend on them. Hybrid picapica (shadow and AO rays,
// TAA) and the path tracer, rendered with 1 and with 4 lavapipe threads.
TEST(HarnessPortability, CountsAndImagesDoNotDependOnTheThreads) {
    const fs::path dir = scratchDirectory();
    const fs::path spec = dir / "portable.json";
    writeJson(spec, {{"name", "portable"},
                     {"references", GLINT_SOURCE_DIR "/baselines/references"},
                     {"frames", 3},
                     {"warmup", 1},
                     {"repetitions", 1},
                     {"groups",
                      {{{"name", "hybrid"},
                        {"scenes", {"picapica"}},
                        {"resolutions", {"64x36"}},
                        {"mode", "hybrid"}},
                       {{"name", "pathtrace"},
                        {"scenes", {"cornell"}},
                        {"resolutions", {"64x36"}},
                        {"mode", "pathtrace"}}}}});
    for (const char* threads : {"1", "4"}) {
        const Result r = runGlint("sweep --spec " + spec.string() + " --out " +
                                      (dir / (std::string("t") + threads)).string(),
                                  std::string("LP_NUM_THREADS=") + threads);
        ASSERT_EQ(r.exitCode, 0) << r.err;
    }
    const json one = readJson(dir / "t1" / "run.json")["provenance"];
    const json four = readJson(dir / "t4" / "run.json")["provenance"];
    EXPECT_EQ(one["cpu_threads"], 1);
    EXPECT_EQ(four["cpu_threads"], 4);
    EXPECT_NE(one["device_class"], four["device_class"]);
    EXPECT_EQ(one["driver_class"], four["driver_class"]);
    const std::set<std::string> configs = finishedConfigs(dir / "t1");
    ASSERT_EQ(configs.size(), 2u);
    for (const std::string& id : configs) {
        const json a = readJson(dir / "t1" / "configs" / id / "result.json");
        const json b = readJson(dir / "t4" / "configs" / id / "result.json");
        EXPECT_EQ(a["image_hash"], b["image_hash"]) << id;
        EXPECT_FALSE(a["counts"].empty()) << id;
        EXPECT_EQ(a["counts"], b["counts"]) << id;
    }

    // Gated against a baseline of the other class: counts and images compared, timings not.
    ASSERT_EQ(runGlint("baseline update --from " + (dir / "t1").string() + " --root " +
                       (dir / "baselines").string())
                  .exitCode,
              0);
    const Result gate = runGlint("gate --baseline " + (dir / "baselines").string() + " --results " +
                                 (dir / "t4").string() + " --json " + (dir / "gate.json").string());
    EXPECT_EQ(gate.exitCode, 0) << gate.out << gate.err;
    EXPECT_NE(gate.out.find("timings not compared"), std::string::npos) << gate.out;
    const json verdicts = readJson(dir / "gate.json");
    EXPECT_EQ(verdicts["timings"]["compared"], false);
    int counts = 0;
    for (const json& c : verdicts["comparisons"]) {
        EXPECT_NE(c["kind"], "time") << c.dump();
        counts += c["kind"] == "count";
    }
    EXPECT_GT(counts, 0);
}

// An image that changed is news even when it moved toward the reference: an A/B run whose head
// renders with the AO radius default at 0.8 instead of 1.0 is "changed" (and fails the job with
// --fail-on-change); the same binary against itself is not.
TEST(HarnessGate, AChangedDefaultIsAChangedImageAndAnAARunIsNot) {
    const fs::path dir = scratchDirectory();
    const fs::path spec = dir / "ao.json";
    writeJson(spec, {{"name", "ao"},
                     {"references", GLINT_SOURCE_DIR "/baselines/references"},
                     {"scenes", {"picapica"}},
                     {"resolutions", {"64x36"}},
                     {"mode", "hybrid"},
                     {"frames", 2},
                     {"warmup", 0},
                     {"repetitions", 2}});
    const std::string ab =
        std::string("gate --base-bin ") + glint::test_support::glintExecutable() + " --head-bin " +
        glint::test_support::glintExecutable() + " --spec " + spec.string() + " --fail-on-change";
    // The A/A run may add repetitions up to 6 while its timings are unknown, but its budget of
    // one second is spent by the first round.
    const Result same = runGlint(ab + " --max-repetitions 6 --budget 1 --out " +
                                 (dir / "aa").string() + " --json " + (dir / "aa.json").string());
    EXPECT_EQ(same.exitCode, 0) << same.out << same.err;
    for (const json& c : readJson(dir / "aa.json")["comparisons"])
        if (c["kind"] == "time" && c["head_samples"] != 0) {
            EXPECT_EQ(c["head_samples"], 2) << c.dump();
        }
    const Result changed = runGlint(ab + " --max-repetitions 2 --out " + (dir / "radius").string() +
                                    " --json " + (dir / "radius.json").string() +
                                    " --head-env GLINT_INJECT_DEFAULTS=ao.radius=0.8");
    EXPECT_EQ(changed.exitCode, 1) << changed.out << changed.err;
    EXPECT_NE(changed.err.find("changed image"), std::string::npos) << changed.err;
    const auto changeOf = [](const json& gate) {
        for (const json& c : gate["comparisons"])
            if (c["kind"] == "image" && c["metric"] == "change")
                return c;
        return json();
    };
    const json aa = changeOf(readJson(dir / "aa.json"));
    const json radius = changeOf(readJson(dir / "radius.json"));
    EXPECT_EQ(aa["verdict"], "pass") << aa.dump();
    EXPECT_EQ(radius["verdict"], "changed") << radius.dump();
    EXPECT_GT(radius["head"].get<double>(), 1e-3);
    EXPECT_EQ(readJson(dir / "radius.json")["counts"]["changed"], 1);
}

double meanOfRed(const fs::path& exr) {
    const glint::image::Image image = glint::image::readImage(exr);
    double sum = 0.0;
    for (std::size_t p = 0; p < image.pixelCount(); ++p)
        sum += image.pixels[p * image.channels.size()];
    return sum / double(image.pixelCount());
}

TEST(HarnessInjection, WorkAndBiasHooksChangeWhatTheyClaim) {
    const fs::path dir = scratchDirectory();
    const auto render = [&](const std::string& name, const std::string& environment) {
        const Result r = runGlint("render --scene cornell --mode pathtrace --width 64 --height 36 "
                                  "--frames 3 --warmup 0 --out " +
                                      (dir / (name + ".exr")).string() + " --timings " +
                                      (dir / (name + ".json")).string(),
                                  environment);
        EXPECT_EQ(r.exitCode, 0) << r.err;
        const json timings = readJson(dir / (name + ".json"));
        for (const json& pass : timings["summary"]["passes"])
            if (pass["name"] == "pathtrace")
                return pass["min_ms"].get<double>();
        return -1.0;
    };
    const double plain = render("plain", "");
    const double slowed = render("slowed", "GLINT_INJECT_WORK=pathtrace:40000");
    EXPECT_GT(slowed - plain, 20.0) << "40 ms of injected work";
    EXPECT_LT(slowed - plain, 100.0) << "40 ms of injected work";
    // A fixed number of workgroups: exactly their invocations (8 each) join the pass's count.
    render("fixed", "GLINT_INJECT_WORK=pathtrace:100wg");
    const auto invocations = [&](const std::string& name) {
        return readJson(dir /
                        (name + ".json"))["summary"]["counts"]["pathtrace"]["compute_invocations"]
            .get<double>();
    };
    EXPECT_EQ(invocations("fixed") - invocations("plain"), 800.0);
    render("bright", "GLINT_INJECT_BIAS=1.5");
    EXPECT_NEAR(meanOfRed(dir / "bright.exr") / meanOfRed(dir / "plain.exr"), 1.5, 1e-3);
    EXPECT_EQ(runGlint("render --scene cornell --mode pathtrace --width 8 --height 8 --frames 1 "
                       "--out " +
                           (dir / "x.exr").string(),
                       "GLINT_INJECT_WORK=pathtrace")
                  .exitCode,
              2);
}

} // namespace
