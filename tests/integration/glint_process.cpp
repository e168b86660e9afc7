#include "glint_process.hpp"

#include <fstream>
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

namespace glint::test_support {

namespace fs = std::filesystem;

std::string readAll(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), {}};
}

const char* glintExecutable() {
    return GLINT_EXECUTABLE;
}

ProcessResult runGlint(const std::string& arguments, const std::string& environment) {
    // Per process: test executables run in parallel.
    const std::string id = std::to_string(::getpid());
    const fs::path out = fs::temp_directory_path() / ("glint-test-stdout-" + id);
    const fs::path err = fs::temp_directory_path() / ("glint-test-stderr-" + id);
    const std::string command = environment + " " GLINT_EXECUTABLE " " + arguments + " >" +
                                out.string() + " 2>" + err.string() + " </dev/null";
    const int status = std::system(command.c_str());
    return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, readAll(out), readAll(err)};
}

fs::path scratchDirectory(const std::string& prefix) {
    const auto* test = ::testing::UnitTest::GetInstance()->current_test_info();
    const fs::path dir = fs::temp_directory_path() / (prefix + "-" + std::to_string(::getpid()) +
                                                      "-" + test->test_suite_name() + test->name());
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

} // namespace glint::test_support
