#pragma once
// What the end-to-end tests share: running the glint executable as a user would, and a fresh
// scratch folder per test.

#include <filesystem>
#include <string>

namespace glint::test_support {

struct ProcessResult {
    int exitCode;
    std::string out;
    std::string err;
};

std::string readAll(const std::filesystem::path& path);

// The path of the glint executable under test.
const char* glintExecutable();

// Runs `glint <arguments>` through the shell, with `environment` (e.g. "NAME=value") before it
// and stdin closed; -1 as the exit code when it did not exit normally.
ProcessResult runGlint(const std::string& arguments, const std::string& environment = "");

// <temp>/<prefix>-<pid>-<suite><test>, emptied.
std::filesystem::path scratchDirectory(const std::string& prefix);

} // namespace glint::test_support
