#include "glint_process.hpp"
#include "image/image_io.hpp"

#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <set>
#include <sys/wait.h>

namespace fs = std::filesystem;

namespace {

using Result = glint::test_support::ProcessResult;
using glint::test_support::readAll;
using glint::test_support::runGlint;

fs::path scratchDirectory() {
    return glint::test_support::scratchDirectory("glint-cli");
}

int lineCount(const std::string& text) {
    return static_cast<int>(std::count(text.begin(), text.end(), '\n'));
}

} // namespace

TEST(Cli, VersionNamesTheCommit) {
    const Result r = runGlint("--version");
    EXPECT_EQ(r.exitCode, 0);
    EXPECT_NE(r.out.find("glint "), std::string::npos);
    EXPECT_NE(r.out.find("commit "), std::string::npos);
}

TEST(Cli, EverySubcommandHasHelp) {
    for (const char* command : {"devices", "render"}) {
        const Result r = runGlint(std::string(command) + " --help");
        EXPECT_EQ(r.exitCode, 0) << command;
        EXPECT_NE(r.out.find("--"), std::string::npos) << command;
    }
}

TEST(Cli, UsageErrorsExitTwoWithOneLine) {
    for (const char* arguments : {"frobnicate", "", "render --bogus-flag", "render --width"}) {
        const Result r = runGlint(arguments);
        EXPECT_EQ(r.exitCode, 2) << arguments;
        EXPECT_EQ(lineCount(r.err), 1) << arguments << ": " << r.err;
        EXPECT_EQ(r.err.rfind("glint: ", 0), 0u) << r.err;
    }
}

TEST(Cli, UnwritableOutputExitsTwoBeforeRendering) {
    const Result r = runGlint("render --out /nonexistent-dir/x.exr");
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_EQ(lineCount(r.err), 1) << r.err;
    EXPECT_NE(r.err.find("/nonexistent-dir/x.exr"), std::string::npos) << r.err;
}

TEST(Cli, BadSettingsAndResolutionsExitTwoAndWriteNothing) {
    const fs::path dir = scratchDirectory();
    const std::string out = " --out " + (dir / "x.exr").string();
    const std::vector<std::pair<std::string, std::string>> cases = {
        {"--set no.such.key=1", "no.such.key"},
        {"--set sky=7", "sky"},
        {"--width 0", "resolution"},
        {"--width 1000000 --height 10", "resolution"},
    };
    for (const auto& [arguments, named] : cases) {
        const Result r = runGlint("render" + out + " " + arguments);
        EXPECT_EQ(r.exitCode, 2) << arguments;
        EXPECT_EQ(lineCount(r.err), 1) << arguments << ": " << r.err;
        EXPECT_NE(r.err.find(named), std::string::npos) << arguments << ": " << r.err;
    }
    EXPECT_TRUE(fs::is_empty(dir)) << "no output, not even a partial one";
}

TEST(Cli, NoVulkanDeviceExitsTwo) {
    const Result r = runGlint("devices", "VK_ICD_FILENAMES=/nonexistent/icd.json");
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_EQ(lineCount(r.err), 1) << r.err;
    EXPECT_NE(r.err.find("Vulkan"), std::string::npos) << r.err;
}

TEST(Cli, DeviceOutOfRangeExitsTwo) {
    EXPECT_EQ(runGlint("devices", "GLINT_DEVICE=99").exitCode, 2);
    EXPECT_EQ(runGlint("devices --device 99").exitCode, 2);
}

TEST(Cli, DevicesJsonMarksOneChosenDevice) {
    const Result r = runGlint("devices --json");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const auto json = nlohmann::json::parse(r.out);
    int chosen = 0;
    for (const auto& device : json["devices"]) {
        EXPECT_FALSE(device["name"].get<std::string>().empty());
        chosen += device["chosen"].get<bool>();
    }
    EXPECT_EQ(chosen, 1);
}

TEST(Cli, RenderWritesImageTimingsAndTraceWithValidationClean) {
    const fs::path dir = scratchDirectory();
    const Result r = runGlint(
        "render --width 96 --height 54 --frames 4 --warmup 1 --out " + (dir / "x.exr").string() +
            " --timings " + (dir / "t.json").string() + " --trace " + (dir / "tr.json").string() +
            " --preview " + (dir / "p.png").string(),
        "GLINT_VALIDATION=1");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.err.find("validation: 0 error(s), 0 warning(s)"), std::string::npos) << r.err;

    const auto image = glint::image::readImage(dir / "x.exr");
    EXPECT_EQ(image.width, 96);
    EXPECT_EQ(image.height, 54);
    EXPECT_TRUE(image.findChannel("R") && image.findChannel("G") && image.findChannel("B"));
    EXPECT_TRUE(image.attributes.count("glint:commit"));
    EXPECT_EQ(glint::image::readImage(dir / "p.png").width, 96);

    const auto timings = nlohmann::json::parse(readAll(dir / "t.json"));
    for (const char* key : {"device", "width", "height", "settings", "frames", "summary"})
        EXPECT_TRUE(timings.contains(key)) << key;
    ASSERT_EQ(timings["frames"].size(), 5u);
    for (const auto& frame : timings["frames"]) {
        for (const char* key : {"index", "passes", "gpu_total_ms", "cpu_ms"})
            EXPECT_TRUE(frame.contains(key)) << key;
        EXPECT_GE(frame["passes"].size(), 2u) << "at least two timed passes";
        for (const auto& pass : frame["passes"])
            EXPECT_GT(pass["gpu_ms"].get<double>(), 0.0) << pass["name"];
    }
    const auto& summary = timings["summary"];
    EXPECT_GE(summary["passes"].size(), 2u);
    for (const auto& pass : summary["passes"])
        for (const char* key : {"name", "median_ms", "p95_ms", "min_ms"})
            EXPECT_TRUE(pass.contains(key)) << key;
    EXPECT_GT(summary["median_frame_ms"].get<double>(), 0.0);

    const auto trace = nlohmann::json::parse(readAll(dir / "tr.json"));
    std::set<std::string> gpuEvents;
    for (const auto& event : trace["traceEvents"])
        if (event["ph"] == "X" && event["cat"] == "gpu")
            gpuEvents.insert(event["name"].get<std::string>());
    EXPECT_TRUE(gpuEvents.count("sky") && gpuEvents.count("test_triangle"));
}

TEST(Cli, ListSettingsNamesEveryPassKey) {
    const Result r = runGlint("render --list-settings");
    ASSERT_EQ(r.exitCode, 0);
    for (const char* key : {"sky", "test_triangle", "camera.fov", "shadows", "shadows.rpp",
                            "shadows.denoise", "shadows.mode", "ao", "ao.rpp", "ao.radius",
                            "ao.mode", "taa", "tonemap.exposure", "pathtrace.spp_per_frame"})
        EXPECT_NE(r.out.find(key), std::string::npos) << key;
    EXPECT_NE(r.out.find("raytrace|raster"), std::string::npos) << "choices are listed";
}

TEST(Cli, ListTargetsNamesEveryTargetWithFormatAndScale) {
    const Result r = runGlint("render --list-targets");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    for (const char* target :
         {"color", "gbuffer.visibility", "gbuffer.normal_depth", "gbuffer.motion", "shadows.raw",
          "shadows.visibility", "ao.denoise.accumulated", "taa.resolved", "tonemap.display"})
        EXPECT_NE(r.out.find(target), std::string::npos) << target;
    EXPECT_NE(r.out.find("R32G32B32A32Sfloat"), std::string::npos);
    EXPECT_NE(r.out.find("(+ .previous)"), std::string::npos) << "history targets are marked";
}

TEST(Cli, DebugViewWritesTheNamedTargetInsteadOfTheLitImage) {
    const auto dir = scratchDirectory();
    const std::string common = "render --scene cornell --width 40 --height 24 --frames 2";
    ASSERT_EQ(runGlint(common + " --out " + (dir / "lit.exr").string()).exitCode, 0);
    const Result r =
        runGlint(common + " --set debug.view=ao.visibility --out " + (dir / "ao.exr").string() +
                 " --preview " + (dir / "ao.png").string());
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const auto red = [](const fs::path& path) {
        return glint::image::readImage(path).withChannels({"R"});
    };
    const glint::image::Image lit = red(dir / "lit.exr");
    const glint::image::Image ao = red(dir / "ao.exr");
    ASSERT_EQ(ao.width, 40);
    EXPECT_NE(ao.pixels, lit.pixels);
    bool occluded = false;
    for (const float visibility : ao.pixels) {
        ASSERT_GE(visibility, 0.0f);
        ASSERT_LE(visibility, 1.0f);
        occluded = occluded || visibility < 0.9f;
    }
    EXPECT_TRUE(occluded) << "the Cornell box's corners are occluded";
    EXPECT_TRUE(fs::exists(dir / "ao.png"));

    const Result off = runGlint(common + " --set debug.view=ao.visibility --set ao=0 --out " +
                                (dir / "off.exr").string());
    EXPECT_EQ(off.exitCode, 2);
    EXPECT_NE(off.err.find("ao.visibility"), std::string::npos) << off.err;
    EXPECT_FALSE(fs::exists(dir / "off.exr"));
}

TEST(Cli, HybridSettingErrorsNameTheKey) {
    for (const auto& [assignment, key] :
         std::vector<std::pair<std::string, std::string>>{{"shadows.rpp=0.3", "shadows.rpp"},
                                                          {"shadows.mode=magic", "shadows.mode"},
                                                          {"ao.radius=-1", "ao.radius"},
                                                          {"taa=2", "taa"}}) {
        const Result r =
            runGlint("render --scene cornell --width 16 --height 16 --frames 1 --set " +
                     assignment + " --out " + (scratchDirectory() / "x.exr").string());
        EXPECT_EQ(r.exitCode, 2) << assignment;
        EXPECT_NE(r.err.find(key), std::string::npos) << r.err;
        EXPECT_EQ(lineCount(r.err), 1) << r.err;
    }
}

TEST(Cli, HybridRenderOfASceneWritesImageTimingsAndTonemappedPreview) {
    const auto dir = scratchDirectory();
    const Result r = runGlint("render --scene cornell --width 48 --height 32 --frames 2 --warmup 1"
                              " --out " +
                              (dir / "h.exr").string() + " --preview " + (dir / "h.png").string() +
                              " --timings " + (dir / "t.json").string());
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const auto timings = nlohmann::json::parse(readAll(dir / "t.json"));
    std::vector<std::string> names;
    for (const auto& pass : timings["summary"]["passes"])
        names.push_back(pass["name"]);
    for (const char* pass : {"gbuffer", "shadows", "ao", "lighting", "taa", "tonemap"})
        EXPECT_NE(std::find(names.begin(), names.end(), pass), names.end()) << pass;
    EXPECT_TRUE(std::filesystem::exists(dir / "h.png"));
}

// The Blender export of the Cornell box opened directly: its own camera, only its own light, and
// the same image as a scene file that places it with that camera (the glTF issue's acceptance).
TEST(Cli, ABlenderExportRendersWithItsOwnCameraAndLightLikeItsSceneFile) {
    const auto dir = scratchDirectory();
    const std::string scenes = GLINT_SOURCE_DIR "/scenes/";
    for (const char* name : {"cornell_blender.glb", "cornell_blender.json"}) {
        const Result r = runGlint("reference --scene " + scenes + name +
                                  " --width 64 --height 64 --spp 16 --out " +
                                  (dir / (std::string(name) + ".exr")).string());
        ASSERT_EQ(r.exitCode, 0) << name << ": " << r.err;
    }
    const Result compared =
        runGlint("compare --json " + (dir / "cornell_blender.json.exr").string() + " " +
                 (dir / "cornell_blender.glb.exr").string());
    ASSERT_EQ(compared.exitCode, 0) << compared.err;
    EXPECT_LT(nlohmann::json::parse(compared.out)["flip"].get<double>(), 0.01);

    // The scene file has no sun and a black environment: the match above says the .glb has none
    // either, and its camera is the file's. It is not black: its emission lights it.
    const glint::image::Image image =
        glint::image::readImage(dir / "cornell_blender.glb.exr").withChannels({"R", "G", "B"});
    double sum = 0.0;
    for (float v : image.pixels)
        sum += v;
    EXPECT_GT(sum / double(image.pixels.size()), 0.01) << "lit by its emission";
}

// One test per scene, so CTest runs them side by side.
class TraceTest : public ::testing::TestWithParam<std::string> {};

TEST_P(TraceTest, AgreesWithEmbree) {
    const std::string& scene = GetParam();
    const Result r =
        runGlint("trace-test --scene " + scene + " --rays 200000 --repetitions 1 --json");
    ASSERT_EQ(r.exitCode, 0) << scene << ": " << r.err;
    const auto json = nlohmann::json::parse(r.out);
    EXPECT_EQ(json["rays"], 200000) << scene;
    EXPECT_GE(json["agree_fraction"].get<double>(), 0.9999) << scene;
    EXPECT_GE(json["coherent"]["agree_fraction"].get<double>(), 0.9999) << scene;
    EXPECT_GE(json["incoherent"]["agree_fraction"].get<double>(), 0.9999) << scene;
    EXPECT_GE(json["incoherent_binned"]["agree_fraction"].get<double>(), 0.9999) << scene;
    EXPECT_GE(json["any_hit"]["agree_fraction"].get<double>(), 0.9999) << scene;
    // Embree's packets must find rtcIntersect1's hits, else their rate compares unlike work.
    EXPECT_GE(json["coherent"]["packet8_agree_fraction"].get<double>(), 0.9999) << scene;
    EXPECT_GT(json["coherent"]["embree_packet8_mrays_per_s"].get<double>(), 0.0) << scene;
    for (const char* key : {"gpu_mrays_per_s", "embree_mrays_per_s", "ratio"})
        EXPECT_GT(json[key].get<double>(), 0.0) << scene << " " << key;
    // The share of lanes stepping: positive wherever a ray enters the tree, at most all of them.
    for (const char* subset : {"coherent", "incoherent", "incoherent_binned", "any_hit"}) {
        const double utilization = json[subset]["gpu_lane_utilization"].get<double>();
        EXPECT_GT(utilization, 0.0) << scene << " " << subset;
        EXPECT_LE(utilization, 1.0) << scene << " " << subset;
    }
}

// Every built-in scene and both glTF assets.
INSTANTIATE_TEST_SUITE_P(EveryScene, TraceTest,
                         ::testing::Values("cornell", "picapica", "shiny", "glass",
                                           GLINT_SOURCE_DIR "/scenes/engine.json",
                                           GLINT_SOURCE_DIR "/scenes/milktruck.json"),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                             const std::string& path = info.param;
                             const auto slash = path.find_last_of('/');
                             std::string name =
                                 path.substr(slash == std::string::npos ? 0 : slash + 1);
                             return name.substr(0, name.find('.'));
                         });

TEST(Cli, TraceTestRefitsTheTreeToAPoseAndAgreesWithEmbreeThere) {
    // showcase.json's ball and glTF box move: the tree built at rest is refitted to their pose
    // at 1.3 s, Embree builds that pose afresh.
    const Result r =
        runGlint("trace-test --scene " GLINT_SOURCE_DIR
                 "/scenes/showcase.json --rays 20000 --repetitions 1 --time 1.3 --json");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const auto json = nlohmann::json::parse(r.out);
    EXPECT_GE(json["agree_fraction"].get<double>(), 0.9999);
    EXPECT_GE(json["any_hit"]["agree_fraction"].get<double>(), 0.9999);
    EXPECT_EQ(json["refit"]["time"].get<double>(), 1.3f);
    EXPECT_GT(json["refit"]["refitted_nodes"].get<int>(), 0);
    EXPECT_GT(json["refit"]["moving_references"].get<int>(), 0);
    EXPECT_GT(json["refit"]["refit_gpu_ms"].get<double>(), 0.0);
    EXPECT_GT(json["refit"]["rebuild_ms"].get<double>(), 0.0);
}

TEST(Cli, MalformedScenesAndUnknownNamesExitTwoNamingTheProblem) {
    const fs::path dir = scratchDirectory();
    std::ofstream(dir / "bad.json") << R"({"camera": {"fov_degrees": "wide"}})";
    const std::vector<std::pair<std::string, std::string>> cases = {
        {"render --mode pathtrace --scene no-such-scene --out " + (dir / "x.exr").string(),
         "cornell"},
        {"render --mode pathtrace --scene " + (dir / "bad.json").string() + " --out " +
             (dir / "x.exr").string(),
         "bad.json"},
        {"trace-test --scene " + (dir / "missing.glb").string(), "missing.glb"},
        {"reference --scene no-such-scene --width 8 --height 8 --spp 1 --out " +
             (dir / "r.exr").string(),
         "picapica"},
        {"reference --scene cornell --width 0 --height 8 --spp 1 --out " + (dir / "r.exr").string(),
         "resolution"},
        {"trace-test --scene /usr/share/assimp/models/glTF2/IndexOutOfRange/IndexOutOfRange.gltf",
         "IndexOutOfRange"},
    };
    for (const auto& [arguments, named] : cases) {
        const Result r = runGlint(arguments);
        EXPECT_EQ(r.exitCode, 2) << arguments << ": " << r.err;
        EXPECT_EQ(lineCount(r.err), 1) << arguments << ": " << r.err;
        EXPECT_NE(r.err.find(named), std::string::npos) << arguments << ": " << r.err;
    }
    EXPECT_FALSE(fs::exists(dir / "x.exr"));
    EXPECT_FALSE(fs::exists(dir / "r.exr"));
}

TEST(Cli, ReferenceWritesMeanVarianceAndProvenance) {
    const fs::path dir = scratchDirectory();
    const Result r = runGlint("reference --scene cornell --width 16 --height 9 --spp 8 --out " +
                              (dir / "r.exr").string());
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const auto image = glint::image::readImage(dir / "r.exr");
    for (const char* channel : {"R", "G", "B", "var.R", "var.G", "var.B", "spp"})
        EXPECT_TRUE(image.findChannel(channel)) << channel;
    for (const char* attribute :
         {"glint:sceneHash", "glint:referenceVersion", "glint:spp", "glint:seed"})
        EXPECT_TRUE(image.attributes.count(attribute)) << attribute;
}

TEST(Cli, ReferenceAtATimeRendersThatPoseUnderItsOwnHash) {
    const fs::path dir = scratchDirectory();
    const std::string scene = GLINT_SOURCE_DIR "/scenes/showcase.json";
    const auto render = [&](const std::string& time, const std::string& name) {
        const Result r =
            runGlint("reference --scene " + scene + " --width 32 --height 18 --spp 4 " + time +
                     " --out " + (dir / name).string());
        EXPECT_EQ(r.exitCode, 0) << r.err;
        return glint::image::readImage(dir / name);
    };
    const auto still = render("", "still.exr");
    const auto start = render("--time 0", "start.exr");
    const auto later = render("--time 1.5", "later.exr");
    const auto hash = [](const glint::image::Image& image) {
        return std::get<std::string>(image.attributes.at("glint:sceneHash"));
    };
    // At 1.5 s the camera is along its path and the ball up: another image, another hash.
    EXPECT_NE(hash(later), hash(start));
    EXPECT_NE(later.pixels, start.pixels);
    // A posed scene is still, with no camera path left: even at time 0 it is another scene than
    // the one whose still references the sweeps score.
    EXPECT_NE(hash(start), hash(still));
    const Result stored =
        runGlint("reference --scene " + scene + " --width 8 --height 8 --spp 1 --time 1 --store " +
                 (dir / "store").string());
    EXPECT_EQ(stored.exitCode, 2);
    EXPECT_NE(stored.err.find("--time"), std::string::npos) << stored.err;
    EXPECT_FALSE(fs::exists(dir / "store"));
}

TEST(Cli, PathTraceRenderCarriesSampleStatisticsAndComparesWithTheReference) {
    const fs::path dir = scratchDirectory();
    const std::string out = (dir / "pt.exr").string();
    Result r = runGlint("render --scene cornell --mode pathtrace --width 32 --height 18 --frames 2 "
                        "--warmup 0 --set pathtrace.spp_per_frame=4 --out " +
                            out,
                        "GLINT_VALIDATION=1");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const auto image = glint::image::readImage(out);
    EXPECT_EQ(image.at(0, 0, *image.findChannel("spp")), 8.0f);
    r = runGlint("reference --scene cornell --width 32 --height 18 --spp 16 --out " +
                 (dir / "ref.exr").string());
    ASSERT_EQ(r.exitCode, 0) << r.err;
    r = runGlint("compare " + (dir / "ref.exr").string() + " " + out + " --json");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const auto json = nlohmann::json::parse(r.out);
    EXPECT_EQ(json["flip_kind"], "hdr");
    EXPECT_TRUE(json.contains("welch"));
    EXPECT_EQ(json["nan_pixels"], 0);
}

TEST(Cli, MaterialBakeWritesARenderableSceneAndAReport) {
    const fs::path dir = scratchDirectory();
    const fs::path baked = dir / "baked.json";
    const fs::path report = dir / "report.json";
    const Result bake = runGlint("material bake --scene picapica --out " + baked.string() +
                                 " --report " + report.string());
    ASSERT_EQ(bake.exitCode, 0) << bake.err;
    EXPECT_NE(bake.out.find("red car paint"), std::string::npos) << bake.out;
    const nlohmann::json parsed = nlohmann::json::parse(readAll(report));
    EXPECT_EQ(parsed["max_layers"], 2);
    ASSERT_FALSE(parsed["materials"].empty());
    for (const nlohmann::json& material : parsed["materials"]) {
        EXPECT_LE(material["layers_after"].get<int>(), 2) << material["name"];
        EXPECT_GE(material["relative_l2_error"].get<double>(), 0.0);
    }
    const Result render =
        runGlint("reference --scene " + baked.string() + " --width 8 --height 8 --spp 1 --out " +
                 (dir / "r.exr").string());
    EXPECT_EQ(render.exitCode, 0) << render.err;
    EXPECT_EQ(runGlint("material bake --scene no-such-scene --out " + baked.string()).exitCode, 2);
}
