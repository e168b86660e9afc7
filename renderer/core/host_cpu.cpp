#include "core/host_cpu.hpp"

#include <algorithm>
#include <charconv>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sched.h>
#include <thread>

namespace glint {

std::string cpuModel() {
    std::ifstream in("/proc/cpuinfo");
    std::string line;
    while (std::getline(in, line))
        if (line.rfind("model name", 0) == 0) {
            const auto colon = line.find(':');
            const auto start = line.find_first_not_of(' ', colon + 1);
            if (colon != std::string::npos && start != std::string::npos)
                return line.substr(start);
        }
    return "unknown";
}

int cpuDeviceThreads() {
    if (const char* text = std::getenv("LP_NUM_THREADS")) {
        int threads = 0;
        const char* end = text + std::strlen(text);
        if (auto [last, error] = std::from_chars(text, end, threads);
            error == std::errc() && last == end && threads >= 0)
            return std::max(threads, 1);
    }
    cpu_set_t allowed;
    if (sched_getaffinity(0, sizeof allowed, &allowed) == 0)
        return std::max(CPU_COUNT(&allowed), 1);
    return std::max(static_cast<int>(std::thread::hardware_concurrency()), 1);
}

} // namespace glint
