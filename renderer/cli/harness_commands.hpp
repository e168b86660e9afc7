#pragma once
// The benchmark harness's subcommands (bench/harness): sweep, merge, record, history, baseline
// and gate. Each lives in its own <name>_command.cpp.

#include <CLI/CLI.hpp>

namespace glint::cli {

void registerSweepCommand(CLI::App& app);
void registerMergeCommand(CLI::App& app);
void registerRecordCommand(CLI::App& app);
void registerHistoryCommand(CLI::App& app);
void registerBaselineCommand(CLI::App& app);
void registerGateCommand(CLI::App& app);

} // namespace glint::cli
