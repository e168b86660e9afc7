#pragma once
// The gate's outputs: a table for people, JSON for tools, JUnit XML for CI test views and a
// Markdown summary for a pull-request comment.

#include "harness/gate.hpp"

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

namespace glint::harness {

std::string gateTable(const GateReport& report, bool onlyInteresting = false);
nlohmann::json gateJson(const GateReport& report);
// Reads gateJson's output back (gate.json, for the report); InputError naming the file when it
// is not a glint-gate-1 report.
GateReport loadGateJson(const std::filesystem::path& file);
// One comparison in a line: "time:frame +9.8% [+6.1, +13.2] 10.000 -> 10.980 ms: <note>".
std::string describe(const Comparison& comparison);
std::string gateJUnit(const GateReport& report);
std::string gateMarkdown(const GateReport& report);

} // namespace glint::harness
