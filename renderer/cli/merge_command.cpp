#include "cli/harness_commands.hpp"
#include "harness/merge.hpp"

#include <iostream>

namespace glint::cli {

void registerMergeCommand(CLI::App& app) {
    struct Arguments {
        std::vector<std::string> shards;
        std::string out;
        bool force = false;
    };
    auto args = std::make_shared<Arguments>();
    auto* command = app.add_subcommand(
        "merge", "Join the results folders of a sharded sweep (refuses mixed provenance)");
    command->add_option("SHARDS", args->shards, "results folders of the shards")->required();
    command->add_option("--out", args->out, "merged results folder (must not exist)")->required();
    command->add_flag("--force", args->force, "merge even when provenance differs");
    command->callback([args] {
        std::vector<std::filesystem::path> shards(args->shards.begin(), args->shards.end());
        const harness::MergeSummary summary = harness::mergeResults(shards, args->out, args->force);
        std::cout << "merged " << summary.configs << " of " << summary.expected
                  << " configuration(s) into " << args->out << "\n";
        if (summary.configs < summary.expected)
            std::cerr << "merge: " << summary.expected - summary.configs
                      << " configuration(s) missing (a shard not run or not finished?)\n";
    });
}

} // namespace glint::cli
