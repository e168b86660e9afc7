#include "cli/report_command.hpp"

#include "core/error.hpp"
#include "report/report.hpp"

#include <iostream>
#include <memory>

namespace glint::cli {

void registerReportCommand(CLI::App& app) {
    struct Arguments {
        std::string results;
        std::string baseResults;
        std::string baseline;
        std::string db;
        std::string out;
    };
    auto args = std::make_shared<Arguments>();
    CLI::App* command = app.add_subcommand(
        "report", "Static HTML report of a results folder, against a base (the gate's "
                  "verdicts: its gate.json, else the gate run here), with history");
    command->add_option("--results", args->results, "head results folder (glint sweep --out)")
        ->required();
    auto* base = command->add_option("--base-results", args->baseResults,
                                     "base results folder to compare against");
    command
        ->add_option("--baseline", args->baseline,
                     "base as the gate's --baseline: a baseline file, a baselines root or a "
                     "results folder")
        ->excludes(base);
    command->add_option("--db", args->db, "SQLite history (glint record)");
    command->add_option("--out", args->out, "report folder to write (replaced)")->required();
    command->callback([args] {
        report::ReportOptions options;
        options.results = args->results;
        if (!args->baseResults.empty())
            options.base = args->baseResults;
        if (!args->baseline.empty()) {
            options.base = args->baseline;
            options.baseKind = "baseline";
        }
        if (!args->db.empty())
            options.historyDb = args->db;
        options.out = args->out;
        const std::filesystem::path index = report::writeReport(options);
        std::cout << index.string() << "\n";
    });
}

} // namespace glint::cli
