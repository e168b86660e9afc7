#include "cli/harness_commands.hpp"
#include "core/error.hpp"
#include "harness/child_process.hpp"
#include "harness/history.hpp"
#include "harness/runner.hpp"
#include "harness/spec.hpp"
#include "pipeline/pass.hpp"

#include <iostream>

namespace glint::cli {

namespace {

struct SweepArguments {
    std::string spec, out, shard = "1/1", filter, db, referenceCache;
    bool resume = false;
    int device = -1;
};

void runSweepCommand(const SweepArguments& args) {
    const harness::SweepSpec spec = harness::loadSweepSpec(args.spec, defaultSettings());
    harness::SweepOptions options;
    options.out = args.out;
    options.referenceCache = args.referenceCache;
    options.shard = harness::parseShard(args.shard);
    options.filter = args.filter;
    options.resume = args.resume;
    options.target = {harness::selfExecutable(), args.device};
    const harness::SweepSummary summary = harness::runSweep(spec, options);
    std::cout << "sweep " << spec.name << " shard " << args.shard << ": " << summary.total
              << " configuration(s), " << summary.ran << " ran, " << summary.skipped
              << " already done, " << summary.failed << " failed, " << summary.referencesRendered
              << " reference(s) rendered -> " << args.out << "\n";
    if (!args.db.empty()) {
        const bool added = harness::recordRun(args.db, harness::loadResults(args.out));
        std::cout << (added ? "recorded in " : "already recorded in ") << args.db << "\n";
    }
    if (summary.failed > 0)
        throw CheckFailed(std::to_string(summary.failed) + " configuration(s) failed (see " +
                          args.out + "/configs/<id>/render.log)");
}

} // namespace

void registerSweepCommand(CLI::App& app) {
    auto args = std::make_shared<SweepArguments>();
    auto* command = app.add_subcommand(
        "sweep", "Run every configuration of a sweep spec, each in a fresh renderer process; "
                 "record timings, metrics vs the reference, images and provenance");
    command->add_option("--spec", args->spec, "sweep spec (scenes/sweeps/*.json)")->required();
    command->add_option("--out", args->out, "results folder")->required();
    command->add_option("--shard", args->shard, "i/N: run the i-th of N shares (1-based)")
        ->capture_default_str();
    command->add_flag("--resume", args->resume,
                      "continue a killed sweep: finished configurations are kept, not redone");
    command->add_option("--filter", args->filter, "only configurations whose id matches REGEX");
    command->add_option("--reference-cache", args->referenceCache,
                        "folder of references rendered on demand for resolutions the spec's store "
                        "lacks, shared by runs and shards (default: <out>/reference-cache)");
    command->add_option("--db", args->db, "also record the run in this SQLite history");
    command->add_option("--device", args->device, "Vulkan device index (see `glint devices`)");
    command->callback([args] { runSweepCommand(*args); });
}

} // namespace glint::cli
