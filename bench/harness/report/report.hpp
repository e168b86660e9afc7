#pragma once
// `glint report`: a static, self-contained HTML report over a glint-results-1 folder (head),
// optionally compared with a second one (base results or a baseline) with the gate's verdicts
// (bench/harness/README.md), and with the SQLite history. The report folder opens from the file
// system: index.html, data.js (the report's data as `window.GLINT_REPORT = {...}`, since browsers
// block fetch() of local files), report.js, report.css, lib/ (Chart.js and its licence), img/ and
// traces/ copied from the results.

#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

namespace glint::report {

struct ReportOptions {
    std::filesystem::path results;                  // head results folder
    std::optional<std::filesystem::path> base;      // base: results folder, or a --baseline
    std::string baseKind = "base-results";          // "base-results" or "baseline"
    std::optional<std::filesystem::path> historyDb; // SQLite history
    std::filesystem::path out;                      // report folder (replaced as a whole)
};

// Builds the report's data (what data.js holds) and copies images into `stage`.
nlohmann::json buildReportData(const ReportOptions& options, const std::filesystem::path& stage);

// Writes the report into a temporary folder beside `out` and renames it into place, so bad
// input (InputError naming the file) leaves no partial report. Returns the path of index.html.
std::filesystem::path writeReport(const ReportOptions& options);

} // namespace glint::report
