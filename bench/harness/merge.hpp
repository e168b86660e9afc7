#pragma once
// Joins the results folders of a sharded sweep into one. Shards must share provenance (commit,
// dirty flag, build, device, driver, CPU) and spec; mixed provenance is refused unless forced.

#include <filesystem>
#include <vector>

namespace glint::harness {

struct MergeSummary {
    int configs = 0;
    int expected = 0; // configurations the spec defines
};

MergeSummary mergeResults(const std::vector<std::filesystem::path>& shards,
                          const std::filesystem::path& out, bool force);

} // namespace glint::harness
