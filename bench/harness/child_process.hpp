#pragma once
// Runs a command as a child process with its output in a log file, and counts the instructions
// it retires in user space (perf_event_open, all its threads) where the platform allows: a cost
// figure that barely moves between runs on a noisy machine.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace glint::harness {

struct ChildResult {
    int exitCode = -1; // -1: killed by a signal or could not start
    double wallSeconds = 0.0;
    std::optional<double> instructions; // none where perf events are not allowed
};

// argv[0] is the program path. stdout and stderr go to `log` (truncated first). `environment`
// entries ("NAME=value") are added to the inherited environment.
ChildResult runChild(const std::vector<std::string>& argv, const std::filesystem::path& log,
                     const std::vector<std::string>& environment = {});

// The path of the running executable (/proc/self/exe resolved).
std::filesystem::path selfExecutable();

// The last `lines` lines of a text file (for error messages naming what a child printed).
std::string tailOf(const std::filesystem::path& file, int lines = 3);

} // namespace glint::harness
