#include "cli/harness_commands.hpp"
#include "harness/history.hpp"

#include <iostream>

namespace glint::cli {

void registerRecordCommand(CLI::App& app) {
    struct Arguments {
        std::string results, db = "history.sqlite";
    };
    auto args = std::make_shared<Arguments>();
    auto* command =
        app.add_subcommand("record", "Add a results folder to the SQLite history (one run)");
    command->add_option("DIR", args->results, "results folder of `glint sweep`")->required();
    command->add_option("--db", args->db, "SQLite database (created if missing)")
        ->capture_default_str();
    command->callback([args] {
        const harness::ResultsFolder folder = harness::loadResults(args->results);
        const bool added = harness::recordRun(args->db, folder);
        std::cout << (added ? "recorded " : "already recorded: ") << folder.configs.size()
                  << " configuration(s) of " << args->results << " in " << args->db << " ("
                  << harness::runCount(args->db) << " run(s))\n";
    });
}

} // namespace glint::cli
