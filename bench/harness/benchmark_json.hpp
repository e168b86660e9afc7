#pragma once
// Timings in Google Benchmark's JSON format (one entry per configuration, pass and repetition,
// named "<config>/<pass>" and "<config>/frame", times in ms), so Google Benchmark's compare.py
// (libbenchmark-tools) compares two sweeps with its Mann-Whitney U test.

#include "harness/results.hpp"

#include <filesystem>
#include <nlohmann/json.hpp>

namespace glint::harness {

nlohmann::json benchmarkJson(const ResultsFolder& folder);
void writeBenchmarkJson(const ResultsFolder& folder, const std::filesystem::path& path);

} // namespace glint::harness
