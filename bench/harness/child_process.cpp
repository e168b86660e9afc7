#include "harness/child_process.hpp"

#include <cerrno>
#include <chrono>
#include <cstring>
#include <deque>
#include <fcntl.h>
#include <fstream>
#include <linux/perf_event.h>
#include <sys/ioctl.h>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <unistd.h>

namespace glint::harness {

namespace {

// A user-space instruction counter on `pid` and the threads it creates, enabled at its exec.
int openInstructionCounter(pid_t pid) {
    perf_event_attr attr{};
    attr.type = PERF_TYPE_HARDWARE;
    attr.size = sizeof(attr);
    attr.config = PERF_COUNT_HW_INSTRUCTIONS;
    attr.disabled = 1;
    attr.enable_on_exec = 1;
    attr.inherit = 1;
    attr.exclude_kernel = 1;
    attr.exclude_hv = 1;
    return static_cast<int>(syscall(SYS_perf_event_open, &attr, pid, -1, -1, PERF_FLAG_FD_CLOEXEC));
}

} // namespace

ChildResult runChild(const std::vector<std::string>& argv, const std::filesystem::path& log,
                     const std::vector<std::string>& environment) {
    ChildResult result;
    std::vector<char*> args;
    for (const std::string& a : argv)
        args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);

    int go[2];
    if (pipe2(go, O_CLOEXEC) != 0)
        return result;
    const auto start = std::chrono::steady_clock::now();
    const pid_t pid = fork();
    if (pid < 0) {
        close(go[0]);
        close(go[1]);
        return result;
    }
    if (pid == 0) {
        close(go[1]);
        char byte;
        // Wait until the parent has attached the counter, so the count starts at exec.
        while (read(go[0], &byte, 1) < 0 && errno == EINTR) {
        }
        const int fd = open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        if (fd >= 0) {
            dup2(fd, STDOUT_FILENO);
            dup2(fd, STDERR_FILENO);
            close(fd);
        }
        const int null = open("/dev/null", O_RDONLY);
        if (null >= 0) {
            dup2(null, STDIN_FILENO);
            close(null);
        }
        for (const std::string& entry : environment)
            putenv(const_cast<char*>(entry.c_str()));
        execv(args[0], args.data());
        const std::string message =
            std::string("cannot run ") + args[0] + ": " + std::strerror(errno) + "\n";
        [[maybe_unused]] const auto written = write(STDERR_FILENO, message.data(), message.size());
        _exit(127);
    }
    close(go[0]);
    const int counter = openInstructionCounter(pid);
    [[maybe_unused]] const auto written = write(go[1], "x", 1);
    close(go[1]);
    int status = 0;
    while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
    result.wallSeconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    result.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    if (counter >= 0) {
        std::uint64_t count = 0;
        if (read(counter, &count, sizeof count) == sizeof count && count > 0)
            result.instructions = static_cast<double>(count);
        close(counter);
    }
    return result;
}

std::filesystem::path selfExecutable() {
    return std::filesystem::read_symlink("/proc/self/exe");
}

std::string tailOf(const std::filesystem::path& file, int lines) {
    std::ifstream in(file);
    std::deque<std::string> last;
    std::string line;
    while (std::getline(in, line)) {
        if (line.empty())
            continue;
        last.push_back(line);
        if (static_cast<int>(last.size()) > lines)
            last.pop_front();
    }
    std::string text;
    for (const std::string& l : last)
        text += (text.empty() ? "" : " | ") + l;
    return text;
}

} // namespace glint::harness
