#pragma once
// The A/B gate: a base and a head glint binary render every configuration of a spec on the same
// machine, interleaved (A B B A A B ...: each pair alternates the order, so a drift of the
// machine's speed affects both alike). Comparisons the gate calls "unknown" (too noisy, or too
// few samples to have seen a slowdown of the threshold) get more repetitions, a few at a time,
// up to a cap or until the time budget is spent, before the answer is given.

#include "harness/gate.hpp"
#include "harness/runner.hpp"
#include "harness/spec.hpp"

#include <filesystem>
#include <string>

namespace glint::harness {

struct AbOptions {
    RenderTarget base;
    RenderTarget head;
    std::filesystem::path out;            // out/base and out/head become results folders
    std::filesystem::path referenceCache; // empty: <out>/reference-cache
    std::string filter;
    int repetitions = 0;     // first round per side; 0: the spec's repetitions
    int step = 2;            // repetitions added per side while a comparison is unknown
    int maxRepetitions = 12; // cap per side
    // Wall seconds for the whole run after which no configuration gets extra repetitions (its
    // first round still runs); 0: no budget, only the cap.
    double budgetSeconds = 0.0;
    GateOptions gate;
};

GateReport runAbGate(const SweepSpec& spec, const AbOptions& options);

} // namespace glint::harness
