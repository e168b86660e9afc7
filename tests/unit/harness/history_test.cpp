#include "core/error.hpp"
#include "harness/history.hpp"
#include "harness_test_support.hpp"

#include <csignal>
#include <sys/wait.h>

namespace glint::harness {
namespace {

namespace fs = std::filesystem;
using testing::scratchDirectory;
using testing::testProvenance;
using testing::writeResults;

TEST(History, RecordsRunsAndPrintsTheTrend) {
    const fs::path dir = scratchDirectory();
    Provenance first = testProvenance("c1");
    Provenance second = testProvenance("c2");
    second.date = "2026-01-02T00:00:00Z";
    writeResults(dir / "r1", first, {{"a", {10, 11, 12}}}, "1/1", "run-1");
    writeResults(dir / "r2", second, {{"a", {20, 21, 22}}}, "1/1", "run-2");
    const fs::path db = dir / "history.sqlite";
    EXPECT_TRUE(recordRun(db, loadResults(dir / "r2")));
    EXPECT_TRUE(recordRun(db, loadResults(dir / "r1")));
    EXPECT_FALSE(recordRun(db, loadResults(dir / "r1"))) << "a run is recorded once";
    EXPECT_EQ(runCount(db), 2);
    const auto trend = history(db, "a", "frame");
    ASSERT_EQ(trend.size(), 2u);
    EXPECT_EQ(trend[0].commit, "c1"); // by date, not by insertion
    EXPECT_DOUBLE_EQ(trend[0].value, 11.0);
    EXPECT_EQ(trend[0].samples, 3);
    EXPECT_DOUBLE_EQ(trend[1].value, 21.0);
    EXPECT_DOUBLE_EQ(history(db, "a", "flip")[1].value, 0.1);
    EXPECT_THROW(history(db, "a", "nosuchmetric"), InputError);
    EXPECT_THROW(history(dir / "missing.sqlite", "a", "frame"), InputError);
}

TEST(History, ConcurrentWritersAllLand) {
    const fs::path dir = scratchDirectory();
    const fs::path db = dir / "history.sqlite";
    constexpr int kWriters = 4;
    for (int i = 0; i < kWriters; ++i) {
        std::map<std::string, std::vector<double>> configs;
        for (int c = 0; c < 20; ++c)
            configs["config" + std::to_string(c)] = {1, 2, 3, 4, 5};
        writeResults(dir / ("r" + std::to_string(i)), testProvenance(), configs, "1/1",
                     "run-" + std::to_string(i));
    }
    std::vector<pid_t> children;
    for (int i = 0; i < kWriters; ++i) {
        const pid_t pid = fork();
        if (pid == 0) {
            bool ok = false;
            try {
                ok = recordRun(db, loadResults(dir / ("r" + std::to_string(i))));
            } catch (...) {
            }
            _exit(ok ? 0 : 1);
        }
        children.push_back(pid);
    }
    for (pid_t pid : children) {
        int status = 0;
        waitpid(pid, &status, 0);
        EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
    }
    EXPECT_EQ(runCount(db), kWriters);
    EXPECT_EQ(integrityCheck(db), "ok");
    EXPECT_EQ(history(db, "config7", "frame").size(), static_cast<std::size_t>(kWriters));
}

TEST(History, AWriterKilledMidTransactionLeavesNothingBehind) {
    const fs::path dir = scratchDirectory();
    const fs::path db = dir / "history.sqlite";
    writeResults(dir / "r0", testProvenance(), {{"a", {1, 2}}}, "1/1", "run-0");
    writeResults(dir / "r1", testProvenance(), {{"a", {3, 4}}, {"b", {5, 6}}}, "1/1", "run-1");
    ASSERT_TRUE(recordRun(db, loadResults(dir / "r0")));
    const pid_t pid = fork();
    if (pid == 0) {
        RecordOptions options;
        options.midTransaction = [] { raise(SIGKILL); };
        recordRun(db, loadResults(dir / "r1"), options);
        _exit(0); // not reached
    }
    int status = 0;
    waitpid(pid, &status, 0);
    ASSERT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL);
    EXPECT_EQ(integrityCheck(db), "ok");
    EXPECT_EQ(runCount(db), 1) << "the killed run must not be half there";
    EXPECT_EQ(history(db, "a", "frame").size(), 1u);
    EXPECT_THROW(history(db, "b", "frame"), InputError);
    EXPECT_TRUE(recordRun(db, loadResults(dir / "r1"))) << "recording again works";
    EXPECT_EQ(runCount(db), 2);
}

} // namespace
} // namespace glint::harness
