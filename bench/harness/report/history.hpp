#pragma once
// History from the harness's SQLite database, as series per configuration and metric/pass.

#include <filesystem>
#include <nlohmann/json.hpp>

namespace glint::report {

// {"available": bool, "message": "...", "commits": [...], "series": [{"config", "metric",
// "points": [{"commit", "date", "value", "regression"}]}]}. A missing database is an InputError;
// one without recognised tables or rows gives available=false with a message saying why.
nlohmann::json readHistory(const std::filesystem::path& db);

} // namespace glint::report
