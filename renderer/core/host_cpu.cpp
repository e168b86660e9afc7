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
    std::string line, name = "unknown", family, model;
    const auto value = [&line]() {
        const auto colon = line.find(':');
        const auto start =
            colon == std::string::npos ? colon : line.find_first_not_of(' ', colon + 1);
        return start == std::string::npos ? std::string() : line.substr(start);
    };
    // The first processor's entry; a blank line ends it.
    while (std::getline(in, line) && !line.empty()) {
        if (line.rfind("model name", 0) == 0 && !value().empty())
            name = value();
        else if (line.rfind("cpu family", 0) == 0)
            family = value();
        else if (line.rfind("model", 0) == 0 && line.find_first_not_of(" \t", 5) == line.find(':'))
            model = value();
    }
    // Virtual machines often show a bare "AMD EPYC": family and model tell the generations apart.
    if (!family.empty() && !model.empty())
        name += " (family " + family + ", model " + model + ")";
    return name;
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
