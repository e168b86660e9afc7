#pragma once
// Sweep specs: a JSON file (scenes/sweeps/*.json) naming scenes, resolutions, modes and settings
// axes, expanded into the configurations a sweep runs. Axes combine as a cartesian product; a
// `zip` group steps several keys together; `exclude` removes matching configurations; `groups`
// hold sub-sweeps that inherit the top level (so hybrid and path-traced configurations can sit
// in one spec with their own keys). Setting keys and values are checked against the renderer's
// settings registry, so new passes and keys need no change here. Every error is an InputError
// naming the file, the JSON path and the problem.

#include "pipeline/settings.hpp"

#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace glint::harness {

struct Setting {
    std::string key;
    std::string value;   // as passed to `glint render --set key=value`
    nlohmann::json json; // as the spec wrote it (number, boolean or choice name)
};

// How a reference missing from the spec's store is rendered on demand (spec key
// "reference_render"): the Embree reference at `spp` samples per pixel, or for `seconds`.
struct ReferenceRender {
    std::uint32_t spp = 256;
    double seconds = 0.0; // > 0: a time budget instead of spp
    std::uint32_t seed = 1;
};

struct SweepConfig {
    std::string id;            // stable, filesystem-safe: scene-mode-WxH[-key=value...]
    std::string group;         // the group's name ("" at top level)
    std::string scene;         // built-in name or the scene file's path as written in the spec
    std::string sceneArgument; // what `glint render --scene` gets (a path made absolute)
    std::string mode;          // "hybrid" or "pathtrace"
    int width = 0;
    int height = 0;
    std::vector<Setting> overrides; // fixed settings and axis values, in spec order
    int frames = 8;
    int warmup = 2;
    int repetitions = 3;
    bool exact = false;
    std::optional<std::filesystem::path> reference; // a committed reference
    // Without a committed reference: rendered into the reference cache (runner.hpp). Neither:
    // unscored (timed only).
    std::optional<ReferenceRender> referenceRender;
};

struct SweepSpec {
    std::filesystem::path path;
    std::string name;
    nlohmann::json json; // the spec as loaded, recorded in run.json
    std::vector<std::string> metrics;
    std::vector<SweepConfig> configs; // in expansion order (sharding depends on it)
};

// Metrics a spec may list (what the gate's quality verdict looks at).
const std::vector<std::string>& knownMetrics();

// Reads and expands a spec; `settings` is the registry that keys and values are checked against.
SweepSpec loadSweepSpec(const std::filesystem::path& path, const Settings& settings);
SweepSpec parseSweepSpec(const nlohmann::json& json, const std::filesystem::path& path,
                         const Settings& settings);

// "i/N" with 1 <= i <= N; throws InputError otherwise.
struct Shard {
    int index = 1;
    int count = 1;
};
Shard parseShard(const std::string& text);
std::string toString(const Shard& shard);

// The configurations of one shard: round-robin over expansion order, so shards are balanced and
// every configuration belongs to exactly one shard. `filter` is an ECMAScript regex searched in
// the id (empty: all); the filter applies after sharding so shards stay the same with or without.
std::vector<SweepConfig> selectConfigs(const std::vector<SweepConfig>& configs, const Shard& shard,
                                       const std::string& filter);

// A filesystem-safe form of `text`: letters, digits and ".=_+-" kept, anything else becomes '_'.
std::string safeName(const std::string& text);

} // namespace glint::harness
