#pragma once
// The gate's outputs: a table for people, JSON for tools, JUnit XML for CI test views and a
// Markdown summary for a pull-request comment.

#include "harness/gate.hpp"

#include <nlohmann/json.hpp>
#include <string>

namespace glint::harness {

std::string gateTable(const GateReport& report, bool onlyInteresting = false);
nlohmann::json gateJson(const GateReport& report);
std::string gateJUnit(const GateReport& report);
std::string gateMarkdown(const GateReport& report);

} // namespace glint::harness
