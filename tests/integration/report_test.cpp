// `glint report` end to end on synthetic results folders (no GPU needed): the report folder's
// files, its data (the gate's verdicts, Pareto frontier, history), and bad input (exit 2, one
// line naming the file, nothing written). The browser half is tests/browser/report_browser_test.js.

#include "glint_process.hpp"
#include "image/image.hpp"
#include "image/image_io.hpp"
#include "report/pareto.hpp"

#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <sqlite3.h>
#include <sys/wait.h>
#include <unistd.h>

namespace fs = std::filesystem;
namespace image = glint::image;
using nlohmann::json;

namespace {

using Result = glint::test_support::ProcessResult;
using glint::test_support::readAll;
using glint::test_support::runGlint;

void writeText(const fs::path& path, const std::string& text) {
    fs::create_directories(path.parent_path());
    std::ofstream(path, std::ios::binary) << text;
}

fs::path scratch() {
    return glint::test_support::scratchDirectory("glint-report");
}

int lines(const std::string& text) {
    return static_cast<int>(std::count(text.begin(), text.end(), '\n'));
}

image::Image gradient(int w, int h, float scale) {
    image::Image img(w, h, {"R", "G", "B"});
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            for (int c = 0; c < 3; ++c)
                img.at(x, y, c) = scale * (0.2f + 0.6f * x / w + 0.1f * c) * (0.5f + 0.5f * y / h);
    return img;
}

void writeRun(const fs::path& dir, const std::string& commit) {
    writeText(dir / "run.json",
              json{{"format", "glint-results-1"},
                   {"provenance", {{"commit", commit}, {"dirty", false}, {"device", "test"}}},
                   {"spec", json::object()},
                   {"spec_path", "scenes/sweeps/test.json"},
                   {"shard", "1/1"}}
                  .dump());
}

// `count` frame times from `first` in steps of 0.1%: quiet enough that the gate can tell a
// change of a few percent.
std::vector<double> times(double first, int count = 6) {
    std::vector<double> ms;
    for (int i = 0; i < count; ++i)
        ms.push_back(first * (1.0 + 0.001 * i));
    return ms;
}

// One finished configuration: result.json plus image.exr, preview.png, flip.png, trace.json.
void writeConfig(const fs::path& dir, const std::string& id, const std::string& mode,
                 std::vector<double> frameMs, double flip, float imageScale) {
    const fs::path c = dir / "configs" / id;
    fs::create_directories(c);
    const image::Image img = gradient(16, 8, imageScale);
    image::writeExr(img, c / "image.exr");
    image::writePreviewPng(img, c / "preview.png");
    image::writePreviewPng(gradient(16, 8, 1.0f), c / "reference.png");
    image::writeDisplayPng(gradient(16, 8, 0.5f), c / "flip.png");
    writeText(c / "trace.json", R"({"traceEvents":[]})");
    json passes = json::array({{{"name", "main"}, {"ms", frameMs}}});
    writeText(c / "result.json",
              json{{"id", id},
                   {"scene", "cornell"},
                   {"mode", mode},
                   {"width", 16},
                   {"height", 8},
                   {"settings", json::object()},
                   {"overrides", json::object()},
                   {"frames", 2},
                   {"warmup", 1},
                   {"repetitions", frameMs.size()},
                   {"exact", false},
                   {"timing", {{"frame_ms", frameMs}, {"passes", passes}}},
                   {"counts", json::object()},
                   {"metrics",
                    {{"flip", flip},
                     {"relmse", flip / 10},
                     {"psnr", 30.0},
                     {"noise_floor", {{"flip", 0.05}, {"flip_hdr", 0.06}, {"relmse", 0.001}}},
                     {"within_noise_floor", json::array({"relmse"})}}},
                   {"reference", nullptr},
                   {"image_hash", "h" + std::to_string(imageScale)},
                   {"wall_s", 1.0}}
                  .dump());
}

json readData(const fs::path& report) {
    std::string text = readAll(report / "data.js");
    const std::string marker = "window.GLINT_REPORT = ";
    const auto start = text.find(marker);
    EXPECT_NE(start, std::string::npos);
    text = text.substr(start + marker.size());
    text = text.substr(0, text.rfind(';'));
    return json::parse(text);
}

const json& config(const json& data, const std::string& id) {
    for (const json& c : data["configs"])
        if (c["id"] == id)
            return c;
    throw std::runtime_error("no configuration " + id);
}

// The gate's comparison of one configuration's kind and metric, as the report carries it.
json check(const json& data, const std::string& id, const std::string& kind,
           const std::string& metric) {
    for (const json& c : data["gate"]["comparisons"])
        if (c["config"] == id && c["kind"] == kind && c["metric"] == metric)
            return c;
    return nullptr;
}

} // namespace

TEST(Pareto, KeepsOnlyUndominatedPoints) {
    using glint::report::paretoFrontier;
    const std::vector<bool> f = paretoFrontier(
        {{1.0, 0.5}, {2.0, 0.2}, {3.0, 0.3}, {4.0, 0.1}, {2.0, 0.2}, {5.0, NAN}, {0.5, 0.9}});
    EXPECT_EQ(f, (std::vector<bool>{true, true, false, true, true, false, true}));
    EXPECT_TRUE(paretoFrontier({}).empty());
}

TEST(Report, WritesASelfContainedFolderWithVerdicts) {
    const fs::path dir = scratch();
    writeRun(dir / "head", "headcommit");
    writeRun(dir / "base", "basecommit");
    // Twice as slow over six repetitions a side: the gate's regression.
    writeConfig(dir / "head", "cornell-pathtrace-16x8-a", "pathtrace", times(20.0), 0.35, 1.0f);
    writeConfig(dir / "base", "cornell-pathtrace-16x8-a", "pathtrace", times(10.0), 0.35, 1.1f);
    // Two repetitions a side: too few for the gate to tell, unknown; cheapest and best of all:
    // on the frontier (a is dominated).
    writeConfig(dir / "head", "cornell-hybrid-16x8-b", "hybrid", {5.0, 6.0}, 0.3, 1.0f);
    writeConfig(dir / "base", "cornell-hybrid-16x8-b", "hybrid", {5.5, 6.5}, 0.3, 1.0f);
    // Dominated by b (slower and worse), and only in head: new.
    writeConfig(dir / "head", "cornell-hybrid-16x8-c", "hybrid", {7.0}, 0.4, 1.0f);
    // Unfinished: no result.json.
    fs::create_directories(dir / "head" / "configs" / "cornell-hybrid-16x8-d");
    // Failed in head (as `glint sweep` writes it: status, error, no samples).
    writeConfig(dir / "base", "cornell-hybrid-16x8-e", "hybrid", {5.0}, 0.3, 1.0f);
    writeText(dir / "head" / "configs" / "cornell-hybrid-16x8-e" / "result.json",
              R"({"id":"cornell-hybrid-16x8-e","status":"failed","error":"render exited 3",
                  "timing":{"frame_ms":[],"passes":[]},"metrics":null})");

    const fs::path out = dir / "report";
    const Result r = runGlint("report --results " + (dir / "head").string() + " --base-results " +
                              (dir / "base").string() + " --out " + out.string());
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(r.out, (out / "index.html").string() + "\n");
    for (const char* file : {"index.html", "data.js", "report.js", "report.css", "lib/chart.min.js",
                             "lib/LICENSE.chart.js.txt"})
        EXPECT_TRUE(fs::is_regular_file(out / file)) << file;
    EXPECT_NE(readAll(out / "lib/LICENSE.chart.js.txt").find("Chart.js Contributors"),
              std::string::npos);
    const fs::path img = out / "img" / "cornell-pathtrace-16x8-a";
    for (const char* file : {"head.png", "base.png", "reference-head.png", "flip-head.png",
                             "flip-head-vs-base.png", "relmse-head-vs-base.png"})
        EXPECT_TRUE(fs::is_regular_file(img / file)) << file;
    EXPECT_TRUE(
        fs::is_regular_file(out / "traces" / "cornell-pathtrace-16x8-a" / "head-trace.json"));
    // Nothing outside the folder: no absolute or parent paths in the page's references.
    const std::string html = readAll(out / "index.html");
    EXPECT_EQ(html.find("http"), std::string::npos);
    EXPECT_EQ(html.find("src=\"/"), std::string::npos);

    const json data = readData(out);
    EXPECT_EQ(data["head"]["provenance"]["commit"], "headcommit");
    EXPECT_EQ(data["base"]["provenance"]["commit"], "basecommit");
    EXPECT_EQ(data["head"]["unfinished"], json::array({"cornell-hybrid-16x8-d"}));
    // No gate.json in head: the report ran the gate itself.
    EXPECT_EQ(data["gate_source"]["from"], "glint report");
    EXPECT_EQ(data["gate"]["format"], "glint-gate-1");
    const json& a = config(data, "cornell-pathtrace-16x8-a");
    EXPECT_EQ(a["comparison"]["verdict"], "regression");
    EXPECT_NEAR(check(data, a["id"], "time", "frame")["ratio"].get<double>(), 2.0, 1e-9);
    EXPECT_FALSE(a["head_vs_base"]["identical"].get<bool>());
    // The reference's noise floor beside the scores, and which scores lie within it.
    EXPECT_EQ(a["head"]["noise_floor"]["flip"], 0.05);
    EXPECT_EQ(a["head"]["within_noise_floor"], json::array({"relmse"}));
    EXPECT_FALSE(a["head"]["metrics"].contains("noise_floor")) << "metrics stay numbers";
    EXPECT_EQ(config(data, "cornell-hybrid-16x8-b")["comparison"]["verdict"], "unknown");
    EXPECT_EQ(check(data, "cornell-hybrid-16x8-b", "time", "frame")["note"], "too few samples");
    EXPECT_TRUE(config(data, "cornell-hybrid-16x8-b")["head_vs_base"]["identical"].get<bool>());
    EXPECT_EQ(config(data, "cornell-hybrid-16x8-c")["comparison"]["verdict"], "new");
    const json& e = config(data, "cornell-hybrid-16x8-e");
    EXPECT_EQ(e["comparison"]["verdict"], "failed");
    EXPECT_EQ(e["comparison"]["reasons"], json::array({"render exited 3"}));
    EXPECT_EQ(data["history"]["available"], false);
    std::map<std::string, bool> frontier;
    for (const json& p : data["quality"][0]["points"])
        frontier[p["id"]] = p["frontier"];
    EXPECT_EQ(frontier, (std::map<std::string, bool>{{"cornell-pathtrace-16x8-a", false},
                                                     {"cornell-hybrid-16x8-b", true},
                                                     {"cornell-hybrid-16x8-c", false}}));

    // Writing again replaces the report.
    const Result again =
        runGlint("report --results " + (dir / "head").string() + " --out " + out.string());
    ASSERT_EQ(again.exitCode, 0) << again.err;
    EXPECT_TRUE(readData(out)["base"].is_null());
    fs::remove_all(dir);
}

TEST(Report, ComparesAgainstABaselineFile) {
    const fs::path dir = scratch();
    writeRun(dir / "head", "c2");
    writeConfig(dir / "head", "cornell-hybrid-16x8-b", "hybrid", times(5.0), 0.3, 1.0f);
    const json summary = {{"median", 2.005}, {"min", 2.0}, {"max", 2.01}, {"samples", times(2.0)}};
    const json baseline = {{"format", "glint-baseline-1"},
                           {"spec", "test"},
                           {"device_class", "cpu"},
                           {"provenance", {{"commit", "c1"}}},
                           {"configs",
                            {{"cornell-hybrid-16x8-b",
                              {{"exact", false},
                               {"frame_ms", summary},
                               {"passes", {{"main", summary}}},
                               {"metrics", {{"flip", 0.3}}},
                               {"image_hash", "x"}}}}}};
    writeText(dir / "baselines" / "cpu" / "test.json", baseline.dump());
    const fs::path out = dir / "report";
    const Result r =
        runGlint("report --results " + (dir / "head").string() + " --baseline " +
                 (dir / "baselines" / "cpu" / "test.json").string() + " --out " + out.string());
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const json data = readData(out);
    EXPECT_EQ(data["base_kind"], "baseline");
    EXPECT_EQ(data["base"]["provenance"]["commit"], "c1");
    const json& b = config(data, "cornell-hybrid-16x8-b");
    EXPECT_EQ(b["comparison"]["verdict"], "regression"); // 5 ms against 2 ms
    EXPECT_TRUE(b["base"]["images"]["preview"].is_null());
    writeText(dir / "bad.json", R"({"format":"glint-baseline-1","configs":{"x":{"frame_ms":{}}}})");
    const Result bad = runGlint("report --results " + (dir / "head").string() + " --baseline " +
                                (dir / "bad.json").string() + " --out " + (dir / "o").string());
    EXPECT_EQ(bad.exitCode, 2);
    EXPECT_NE(bad.err.find("bad.json"), std::string::npos) << bad.err;
    EXPECT_FALSE(fs::exists(dir / "o"));
    fs::remove_all(dir);
}

// The gate's verdict on one configuration of gate.json in the report's words: its most severe
// comparison; a pass with an improved comparison is an improvement.
std::string gateVerdict(const json& gate, const std::string& id) {
    std::string verdict = "unchanged";
    const auto rank = [](const std::string& v) {
        return v == "regression" ? 3 : v == "changed" ? 2 : v == "unknown" ? 1 : 0;
    };
    for (const json& c : gate["comparisons"]) {
        if (c["config"] != id)
            continue;
        const std::string v = c["verdict"] == "pass"
                                  ? (c["improved"].get<bool>() ? "improvement" : "unchanged")
                                  : c["verdict"].get<std::string>();
        if (rank(v) > rank(verdict) || (v == "improvement" && verdict == "unchanged"))
            verdict = v;
    }
    return verdict;
}

// The report's verdicts are the gate's: what `glint gate` calls a regression (a slowdown, a
// bias) is one in the report, and a change within the gate's thresholds is none, whether the
// report reads the gate's gate.json or runs the gate itself.
TEST(Report, VerdictsAreTheGates) {
    const fs::path dir = scratch();
    writeRun(dir / "head", "headcommit");
    writeRun(dir / "base", "basecommit");
    const std::map<std::string, std::pair<double, double>> changes = {
        // id: {head time factor, head FLIP} against 10 ms and FLIP 0.35 in base
        {"slower", {1.3, 0.35}},       // 30% slower: a regression
        {"slightly", {1.02, 0.35}},    // 2% slower: under the gate's 5%
        {"faster", {0.7, 0.35}},       // 30% faster: an improvement
        {"biased", {1.0, 0.45}},       // FLIP +0.1: beyond the tolerance and the noise floor
        {"slightbias", {1.0, 0.352}}}; // FLIP +0.002: within the tolerance
    for (const auto& [id, change] : changes) {
        writeConfig(dir / "base", id, "hybrid", times(10.0), 0.35, 1.0f);
        std::vector<double> head = times(10.0);
        for (double& ms : head)
            ms *= change.first;
        writeConfig(dir / "head", id, "hybrid", head, change.second, 1.0f);
    }
    const Result gated =
        runGlint("gate --baseline " + (dir / "base").string() + " --results " +
                 (dir / "head").string() + " --json " + (dir / "gate.json").string());
    ASSERT_EQ(gated.exitCode, 1) << gated.out << gated.err; // the regressions
    const json gate = json::parse(readAll(dir / "gate.json"));
    const auto report = [&] {
        const fs::path out = dir / "report";
        const Result r =
            runGlint("report --results " + (dir / "head").string() + " --base-results " +
                     (dir / "base").string() + " --out " + out.string());
        EXPECT_EQ(r.exitCode, 0) << r.err;
        return readData(out);
    };
    const std::map<std::string, std::string> expected = {{"slower", "regression"},
                                                         {"slightly", "unchanged"},
                                                         {"faster", "improvement"},
                                                         {"biased", "regression"},
                                                         {"slightbias", "unchanged"}};
    const auto expectTheGates = [&](const json& data, const json& from) {
        for (const auto& [id, verdict] : expected) {
            EXPECT_EQ(gateVerdict(from, id), verdict) << id;
            EXPECT_EQ(config(data, id)["comparison"]["verdict"], gateVerdict(from, id)) << id;
        }
    };
    // Without gate.json the report runs the gate as `glint gate` does.
    const json ran = report();
    EXPECT_EQ(ran["gate_source"]["from"], "glint report");
    expectTheGates(ran, gate);
    EXPECT_EQ(ran["gate"]["comparisons"], gate["comparisons"]);
    const json reasons = config(ran, "slower")["comparison"]["reasons"];
    ASSERT_FALSE(reasons.empty());
    EXPECT_NE(reasons[0].get<std::string>().find("slower beyond the threshold"), std::string::npos)
        << reasons;

    // With the gate's gate.json in head, its verdicts are the report's, as the gate wrote them
    // (a stricter gate's regression stays one).
    json stricter = gate;
    for (json& c : stricter["comparisons"])
        if (c["config"] == "slightly" && c["metric"] == "frame")
            c["verdict"] = "regression";
    writeText(dir / "head" / "gate.json", stricter.dump());
    const json read = report();
    EXPECT_EQ(read["gate_source"]["from"], "gate.json");
    EXPECT_EQ(config(read, "slightly")["comparison"]["verdict"], "regression");
    EXPECT_EQ(config(read, "faster")["comparison"]["verdict"], "improvement");

    // A gate.json of other runs is not this comparison's: the report runs the gate again.
    stricter["base"]["provenance"]["commit"] = "othercommit";
    writeText(dir / "head" / "gate.json", stricter.dump());
    const json other = report();
    EXPECT_EQ(other["gate_source"]["from"], "glint report");
    EXPECT_NE(other["gate_source"]["note"].get<std::string>().find("othercommit"),
              std::string::npos);
    expectTheGates(other, gate);

    // A broken gate.json is bad input like any other.
    writeText(dir / "head" / "gate.json", "{");
    const Result bad = runGlint("report --results " + (dir / "head").string() + " --base-results " +
                                (dir / "base").string() + " --out " + (dir / "o").string());
    EXPECT_EQ(bad.exitCode, 2);
    EXPECT_EQ(lines(bad.err), 1) << bad.err;
    EXPECT_NE(bad.err.find("gate.json"), std::string::npos) << bad.err;
    fs::remove_all(dir);
}

TEST(Report, ReadsTheHistoryDatabase) {
    const fs::path dir = scratch();
    writeRun(dir / "head", "c3");
    writeConfig(dir / "head", "cornell-hybrid-16x8-b", "hybrid", {5.0}, 0.3, 1.0f);
    const fs::path dbPath = dir / "history.sqlite";
    sqlite3* db = nullptr;
    ASSERT_EQ(sqlite3_open(dbPath.c_str(), &db), SQLITE_OK);
    // The schema `glint record` writes (bench/harness/history.cpp), reduced to what is read.
    const char* sql = R"(
        CREATE TABLE runs(id INTEGER PRIMARY KEY, commit_hash TEXT, date TEXT);
        CREATE TABLE timings(run INTEGER, config TEXT, pass TEXT, repetition INTEGER, ms REAL);
        CREATE TABLE metrics(run INTEGER, config TEXT, name TEXT, value REAL);
        INSERT INTO runs VALUES(1,'c1','2026-01-01'),(2,'c2','2026-01-02'),(3,'c3','2026-01-03');
        INSERT INTO timings VALUES(1,'b','frame',1,5.0),(1,'b','frame',2,5.2),(2,'b','frame',1,5.1),
                                  (3,'b','frame',1,8.0),(3,'b','main',1,7.0);
        INSERT INTO metrics VALUES(1,'b','flip',0.3),(2,'b','flip',0.3),(3,'b','flip',0.3);)";
    ASSERT_EQ(sqlite3_exec(db, sql, nullptr, nullptr, nullptr), SQLITE_OK);
    sqlite3_close(db);
    const fs::path out = dir / "report";
    const Result r = runGlint("report --results " + (dir / "head").string() + " --db " +
                              dbPath.string() + " --out " + out.string());
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const json history = readData(out)["history"];
    ASSERT_TRUE(history["available"].get<bool>()) << history.dump();
    EXPECT_EQ(history["commits"].size(), 3u);
    bool sawFrame = false;
    for (const json& s : history["series"]) {
        if (s["metric"] == "frame ms") {
            sawFrame = true;
            ASSERT_EQ(s["points"].size(), 3u);
            EXPECT_NEAR(s["points"][0]["value"].get<double>(), 5.1, 1e-9); // median of two
            EXPECT_FALSE(s["points"][1]["regression"].get<bool>());
            EXPECT_TRUE(s["points"][2]["regression"].get<bool>()); // 8.0 against ~5.1
        }
        if (s["metric"] == "flip") {
            for (const json& p : s["points"])
                EXPECT_FALSE(p["regression"].get<bool>());
        }
    }
    EXPECT_TRUE(sawFrame) << history.dump();
    fs::remove_all(dir);
}

TEST(Report, BadInputExitsTwoNamingTheFileAndWritesNothing) {
    const fs::path dir = scratch();
    writeRun(dir / "good", "c");
    writeConfig(dir / "good", "cornell-hybrid-16x8-b", "hybrid", {5.0}, 0.3, 1.0f);
    fs::create_directories(dir / "norun");
    writeRun(dir / "badjson", "c");
    writeText(dir / "badjson" / "configs" / "x" / "result.json", "{\"id\": ");
    writeText(dir / "badformat" / "run.json", R"({"format":"something-else"})");
    writeRun(dir / "badtiming", "c");
    writeText(dir / "badtiming" / "configs" / "x" / "result.json",
              R"({"id":"x","width":4,"height":4,"timing":{"frame_ms":"fast"}})");
    writeRun(dir / "wrongid", "c");
    writeText(dir / "wrongid" / "configs" / "x" / "result.json",
              R"({"id":"y","width":4,"height":4,"timing":{"frame_ms":[1]}})");
    writeText(dir / "notreport" / "keep.txt", "precious");

    const fs::path out = dir / "out";
    const std::vector<std::pair<std::string, std::string>> cases = {
        {"--results " + (dir / "missing").string(), (dir / "missing").string()},
        {"--results " + (dir / "norun").string(), (dir / "norun" / "run.json").string()},
        {"--results " + (dir / "badjson").string(), "result.json"},
        {"--results " + (dir / "badformat").string(), (dir / "badformat" / "run.json").string()},
        {"--results " + (dir / "badtiming").string(), "frame_ms"},
        {"--results " + (dir / "wrongid").string(), "folder name"},
        {"--results " + (dir / "good").string() + " --base-results " + (dir / "norun").string(),
         (dir / "norun" / "run.json").string()},
        {"--results " + (dir / "good").string() + " --db " + (dir / "nodb.sqlite").string(),
         "nodb.sqlite"},
    };
    for (const auto& [arguments, named] : cases) {
        const Result r = runGlint("report " + arguments + " --out " + out.string());
        EXPECT_EQ(r.exitCode, 2) << arguments << ": " << r.err;
        EXPECT_EQ(lines(r.err), 1) << arguments << ": " << r.err;
        EXPECT_NE(r.err.find(named), std::string::npos) << arguments << ": " << r.err;
        EXPECT_FALSE(fs::exists(out)) << arguments;
    }
    // An existing folder that is not a report is never replaced.
    const Result r = runGlint("report --results " + (dir / "good").string() + " --out " +
                              (dir / "notreport").string());
    EXPECT_EQ(r.exitCode, 2) << r.err;
    EXPECT_EQ(readAll(dir / "notreport" / "keep.txt"), "precious");
    // --base-results and --baseline exclude each other.
    EXPECT_EQ(runGlint("report --results a --base-results b --baseline c --out o").exitCode, 2);
    // No temporary folder is left behind.
    for (const fs::directory_entry& e : fs::directory_iterator(dir))
        EXPECT_EQ(e.path().filename().string().rfind(".out.tmp", 0), std::string::npos) << e.path();
    fs::remove_all(dir);
}
