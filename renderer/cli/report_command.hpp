#pragma once
// `glint report`: the static HTML report over results folders (bench/harness/report/).

#include <CLI/CLI.hpp>

namespace glint::cli {

void registerReportCommand(CLI::App& app);

} // namespace glint::cli
