#pragma once
// Runs sweep configurations. Each repetition is a child process (`<binary> render ...`), so every
// configuration starts from a clean renderer state and new passes or settings need no change
// here; the harness then scores the image in-process against the scene's reference. A
// configuration's folder is its state: timings-<r>.json and rep-<r>.json per repetition, then
// result.json written last and atomically.

#include "harness/child_process.hpp"
#include "harness/results.hpp"
#include "harness/spec.hpp"
#include "image/image.hpp"

#include <filesystem>
#include <map>
#include <string>

namespace glint::harness {

// The binary that renders and the device it renders on.
struct RenderTarget {
    std::filesystem::path binary;         // a glint executable
    int device = -1;                      // -1: the binary's default choice
    std::vector<std::string> environment; // "NAME=value" for its renders (test hooks)
};

// Provenance of `target`: its build (from `--version`) and device (from `devices --json`).
Provenance collectProvenance(const RenderTarget& target);

// Loads each reference a set of configurations needs, once, checked against the scene's current
// content hash (a stale reference is an InputError naming the file and how to regenerate it).
// A configuration without a committed reference but with a ReferenceRender gets one from the
// cache directory: content-addressed by scene content hash, resolution, spp (or seconds), seed
// and reference renderer version, rendered with the Embree reference when missing (written
// atomically, so shards and runs that share the directory reuse it).
class ReferenceCache {
public:
    explicit ReferenceCache(std::filesystem::path cacheDirectory = {})
        : cacheDirectory_(std::move(cacheDirectory)) {}

    void prepare(const std::vector<SweepConfig>& configs);
    const image::Image* find(const SweepConfig& config) const;
    // result.json's "reference_info": {"file", "source": "store" | "cache", "spp", "seed",
    // "content_hash", "noise_floor"}, or null for an unscored configuration.
    nlohmann::json describe(const SweepConfig& config) const;

    int rendered() const { return rendered_; } // references this cache rendered

private:
    std::filesystem::path pathFor(const SweepConfig& config) const;

    std::filesystem::path cacheDirectory_;
    std::map<std::string, std::filesystem::path> cached_; // configuration id -> cache file
    std::map<std::filesystem::path, image::Image> images_;
    int rendered_ = 0;
};

// The cache file of a rendered reference: <scene>_<W>x<H>_<spp>spp_seed<K>_<key>.exr (or
// <seconds>s instead of <spp>spp).
std::filesystem::path referenceCacheFile(const std::filesystem::path& cacheDirectory,
                                         const SweepConfig& config,
                                         const std::string& sceneContentHash);

// Runs repetition `repetition` (1-based) of `config` into `dir`.
ChildResult runRepetition(const RenderTarget& target, const SweepConfig& config,
                          const std::filesystem::path& dir, int repetition);

// Scores the last image, gathers the repetitions' timings and writes result.json atomically.
nlohmann::json finishConfig(const SweepConfig& config, const std::filesystem::path& dir,
                            const ReferenceCache& references, double wallSeconds);

// run.json's content for a sweep of `spec`.
nlohmann::json runJson(const SweepSpec& spec, const Provenance& provenance, const Shard& shard);

struct SweepOptions {
    std::filesystem::path out;
    std::filesystem::path referenceCache; // empty: <out>/reference-cache
    Shard shard;
    std::string filter;
    bool resume = false;
    RenderTarget target;
};

struct SweepSummary {
    int total = 0;   // configurations of this shard after the filter
    int skipped = 0; // already finished (--resume)
    int ran = 0;
    int failed = 0;
    int referencesRendered = 0; // on demand, into the reference cache
};

SweepSummary runSweep(const SweepSpec& spec, const SweepOptions& options);

} // namespace glint::harness
