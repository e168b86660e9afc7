#pragma once
// Helpers for the harness tests: a scratch folder per test, a small settings registry and
// synthetic results folders.

#include "harness/results.hpp"
#include "pipeline/settings.hpp"

#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <unistd.h>

namespace glint::harness::testing {

inline std::filesystem::path scratchDirectory() {
    const auto* test = ::testing::UnitTest::GetInstance()->current_test_info();
    const auto dir = std::filesystem::temp_directory_path() /
                     ("glint-harness-" + std::to_string(::getpid()) + "-" +
                      test->test_suite_name() + "-" + test->name());
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    return dir;
}

inline Settings testRegistry() {
    return Settings({{"seed", SettingType::Int, 1.0, 0.0, 1000.0, "seed"},
                     {"shadows", SettingType::Bool, 1.0, 0.0, 1.0, "pass"},
                     {"shadows.rpp", SettingType::Float, 1.0, 0.25, 4.0, "rays per pixel"},
                     {"ao", SettingType::Bool, 1.0, 0.0, 1.0, "pass"},
                     {"ao.rpp", SettingType::Int, 1.0, 1.0, 16.0, "rays per pixel"},
                     {"ao.radius", SettingType::Float, 1.0, 0.1, 10.0, "radius"}});
}

inline void writeJson(const std::filesystem::path& path, const nlohmann::json& json) {
    std::filesystem::create_directories(path.parent_path());
    std::ofstream(path) << json.dump(2);
}

inline Provenance testProvenance(const std::string& commit = "abc123") {
    Provenance p;
    p.commit = commit;
    p.buildType = "Release";
    p.compiler = "GNU 12.2.0";
    p.version = "0.1.0";
    p.device = "llvmpipe (LLVM 15.0.6, 256 bits)";
    p.driver = "llvmpipe Mesa 22.3.6 (LLVM 15.0.6)";
    p.deviceClass = "llvmpipe-mesa-22.3-test-2cpu";
    p.driverClass = "llvmpipe-mesa-22.3";
    p.cpu = "Test CPU";
    p.cpuThreads = 2;
    p.date = "2026-01-01T00:00:00Z";
    return p;
}

// A results folder with one config per entry of `frameMs` (id -> per-repetition frame ms).
inline void writeResults(const std::filesystem::path& dir, const Provenance& provenance,
                         const std::map<std::string, std::vector<double>>& frameMs,
                         const std::string& shard = "1/1", const std::string& runId = "run-1") {
    writeJson(dir / "run.json", {{"format", kResultsFormat},
                                 {"provenance", toJson(provenance)},
                                 {"spec", {{"name", "test"}}},
                                 {"shard", shard},
                                 {"run_id", runId},
                                 {"configs_total", frameMs.size()},
                                 {"metrics", {"flip", "relmse"}}});
    for (const auto& [id, samples] : frameMs)
        writeJson(
            dir / "configs" / id / "result.json",
            {{"id", id},
             {"status", "ok"},
             {"scene", "cornell"},
             {"mode", "pathtrace"},
             {"width", 64},
             {"height", 36},
             {"exact", false},
             {"timing",
              {{"frame_ms", samples}, {"passes", {{{"name", "pathtrace"}, {"ms", samples}}}}}},
             {"counts", nlohmann::json::object()},
             {"metrics", {{"flip", 0.1}, {"relmse", 0.02}}},
             {"values", {{"nan", 0}, {"inf", 0}, {"negative", 0}}},
             {"image_hash", "00000000000000aa"}});
}

} // namespace glint::harness::testing
