#include "cli/harness_commands.hpp"
#include "harness/history.hpp"

#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>

namespace glint::cli {

void registerHistoryCommand(CLI::App& app) {
    struct Arguments {
        std::string db, config, metric = "frame";
        bool json = false;
    };
    auto args = std::make_shared<Arguments>();
    auto* command = app.add_subcommand(
        "history", "Print the trend of one metric of one configuration over recorded runs");
    command->add_option("--db", args->db, "SQLite history")->required();
    command->add_option("--config", args->config, "configuration id")->required();
    command
        ->add_option("--metric", args->metric,
                     "frame, a pass name (ms), <pass>/<counter>, or flip, relmse, ...")
        ->capture_default_str();
    command->add_flag("--json", args->json, "print JSON");
    command->callback([args] {
        const auto points = harness::history(args->db, args->config, args->metric);
        if (args->json) {
            nlohmann::json list = nlohmann::json::array();
            for (const auto& p : points)
                list.push_back({{"date", p.date},
                                {"commit", p.commit},
                                {"dirty", p.dirty},
                                {"device_class", p.deviceClass},
                                {"value", p.value},
                                {"samples", p.samples}});
            std::cout << nlohmann::json{{"config", args->config},
                                        {"metric", args->metric},
                                        {"points", list}}
                             .dump(2)
                      << "\n";
            return;
        }
        std::printf("%-20s %-14s %-28s %12s %s\n", "date", "commit", "device class",
                    args->metric.c_str(), "n");
        const double first = points.front().value;
        for (const auto& p : points)
            std::printf("%-20s %-14s %-28s %12.6g %d  (%+.1f%%)\n", p.date.c_str(),
                        (p.commit.substr(0, 12) + (p.dirty ? "+" : "")).c_str(),
                        p.deviceClass.c_str(), p.value, p.samples,
                        first != 0.0 ? 100.0 * (p.value / first - 1.0) : 0.0);
    });
}

} // namespace glint::cli
