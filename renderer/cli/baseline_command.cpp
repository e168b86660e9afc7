#include "cli/harness_commands.hpp"
#include "harness/baseline.hpp"

#include <iostream>

namespace glint::cli {

void registerBaselineCommand(CLI::App& app) {
    struct Arguments {
        std::string from, root = "baselines";
    };
    auto args = std::make_shared<Arguments>();
    auto* command = app.add_subcommand("baseline", "Stored baselines per device class");
    command->require_subcommand(1);
    auto* update = command->add_subcommand(
        "update", "Write baselines/<device-class>/<spec>.json (medians, spread, samples, metrics, "
                  "image hashes) from a results folder");
    update->add_option("--from", args->from, "results folder")->required();
    update->add_option("--root", args->root, "baselines folder")->capture_default_str();
    update->callback([args] {
        const auto file = harness::updateBaseline(harness::loadResults(args->from), args->root);
        std::cout << "wrote " << file.string() << "\n";
    });
}

} // namespace glint::cli
