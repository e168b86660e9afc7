#include "gpu_test_fixture.hpp"
#include "pipeline/frame_loop.hpp"
#include "pipeline/timings_report.hpp"

namespace {
// Without a scene the hybrid mode renders the test frame.
std::vector<std::string> testFramePassNames() {
    std::vector<std::string> names;
    for (const auto& pass : glint::passRegistry())
        if (pass.frames & glint::frames::kTest)
            names.push_back(pass.name);
    return names;
}
} // namespace

TEST_F(GpuTest, FrameLoopTimesEveryEnabledPassOverFramesInFlight) {
    const std::vector<std::string> expected = testFramePassNames();
    glint::Settings settings = glint::defaultSettings();
    glint::FrameLoop loop(gpu(), {64, 48}, settings);
    const glint::RunTimings run = loop.run({.frames = 7, .warmupFrames = 2, .framesInFlight = 3});
    ASSERT_EQ(run.frames.size(), 9u);
    double gpuSum = 0.0;
    for (std::size_t i = 0; i < run.frames.size(); ++i) {
        const auto& frame = run.frames[i];
        EXPECT_EQ(frame.index, i) << "frames are collected in submission order";
        ASSERT_EQ(frame.scopes.size(), expected.size());
        double passSum = 0.0;
        for (std::size_t p = 0; p < frame.scopes.size(); ++p) {
            EXPECT_EQ(frame.scopes[p].name, expected[p]);
            EXPECT_GT(frame.scopes[p].gpuMs, 0.0);
            passSum += frame.scopes[p].gpuMs;
        }
        EXPECT_LE(passSum, frame.gpuTotalMs + 1e-9);
        gpuSum += frame.gpuTotalMs;
        if (i > 0) {
            const auto& previous = run.frames[i - 1];
            EXPECT_GE(frame.gpuStartMs, previous.gpuStartMs + previous.gpuTotalMs);
        }
    }
    EXPECT_LE(gpuSum, run.wallMs);

    const auto json = glint::timingsJson(gpu().info(), {64, 48}, settings.toJson(), run);
    EXPECT_EQ(json["summary"]["frames"], 7);
    EXPECT_EQ(json["summary"]["passes"].size(), expected.size());
    // Counts per pass, per frame and as the summary's median; no scene: no rays.
    ASSERT_EQ(run.counts.size(), run.frames.size());
    for (const std::string& pass : expected) {
        EXPECT_EQ(run.counts.back().at(pass).count("rays"), 0u) << pass;
        if (!gpu().pipelineStatistics())
            continue;
        EXPECT_EQ(json["summary"]["counts"][pass]["compute_invocations"].get<double>(),
                  double(run.counts.back().at(pass).at("compute_invocations")))
            << pass;
    }
}

TEST_F(GpuTest, DisabledPassIsAbsentFromTheFrame) {
    glint::Settings settings = glint::defaultSettings();
    settings.assign("test_triangle=0");
    glint::FrameLoop loop(gpu(), {32, 32}, settings);
    const glint::RunTimings run = loop.run({.frames = 2});
    const std::vector<std::string> expected = {"sky", "tonemap"};
    for (const auto& frame : run.frames) {
        ASSERT_EQ(frame.scopes.size(), expected.size());
        for (std::size_t p = 0; p < expected.size(); ++p)
            EXPECT_EQ(frame.scopes[p].name, expected[p]);
    }
    EXPECT_EQ(loop.passNames(), expected);
}

TEST_F(GpuTest, RerenderIsBitIdentical) {
    glint::Settings settings = glint::defaultSettings();
    glint::FrameLoop first(gpu(), {80, 45}, settings);
    first.run({.frames = 2});
    glint::FrameLoop second(gpu(), {80, 45}, settings);
    second.run({.frames = 3});
    EXPECT_EQ(first.readHdrImage().pixels, second.readHdrImage().pixels);
}
