#pragma once
// Stored baselines: baselines/<device-class>/<spec>.json, reviewable JSON with, per
// configuration, the median and spread of each timing, the raw samples (so the gate can test
// them), the counts, the metrics and the image hash; beside it <spec>/<config>/image.exr, the
// approved image that the gate's "changed" check compares a run's image with. The device class
// comes from the device and driver (and on a CPU device the CPU and its threads), so a lavapipe
// baseline is never compared with a GPU's numbers, nor its timings with another CPU's.

#include "harness/gate.hpp"
#include "harness/results.hpp"

#include <filesystem>
#include <nlohmann/json.hpp>

namespace glint::harness {

inline constexpr const char* kBaselineFormat = "glint-baseline-1";

nlohmann::json baselineJson(const ResultsFolder& folder);

// Writes <root>/<device class>/<spec name>.json; returns its path.
std::filesystem::path updateBaseline(const ResultsFolder& folder,
                                     const std::filesystem::path& root);

SampleSet loadBaseline(const std::filesystem::path& file);

// The baseline of `specName` under a baselines root for a run of `head`'s provenance: the one of
// its own device class, else one of another class with the same driver class (timings are then
// not compared); empty when there is neither.
std::filesystem::path findBaselineFile(const std::filesystem::path& root, const Provenance& head,
                                       const std::string& specName);

// Resolves the gate's --baseline: a results folder, a baseline file, or a baselines root (then
// <root>/<class>/<spec>.json for `head`).
SampleSet loadBase(const std::filesystem::path& path, const SampleSet& head);

} // namespace glint::harness
