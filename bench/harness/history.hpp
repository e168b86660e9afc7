#pragma once
// The results history in SQLite (WAL journal): one row per run with its provenance, and its
// configurations, per-repetition pass timings, counts and metrics, indexed by commit, date and
// configuration. A run is recorded in one IMMEDIATE transaction: concurrent writers wait for
// each other (busy timeout) and a writer killed mid-way leaves nothing of its run behind.

#include "harness/results.hpp"

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace glint::harness {

struct RecordOptions {
    // Called inside the transaction after the first configuration is written (tests kill the
    // process here to show that a killed writer leaves the database consistent).
    std::function<void()> midTransaction;
};

// Returns false (and changes nothing) when the run is already in the database.
bool recordRun(const std::filesystem::path& database, const ResultsFolder& folder,
               const RecordOptions& options = {});

struct HistoryPoint {
    std::string date;
    std::string commit;
    bool dirty = false;
    std::string deviceClass;
    double value = 0.0; // the median over repetitions for timings and counts
    int samples = 0;
};

// `metric`: "frame", a pass name (timings, ms), a count "<pass>/<counter>", or a quality
// metric (flip, relmse, ...). Oldest first. Throws InputError for a missing database.
std::vector<HistoryPoint> history(const std::filesystem::path& database, const std::string& config,
                                  const std::string& metric);

// Number of runs recorded (for tests and messages).
int runCount(const std::filesystem::path& database);

// "ok" when SQLite's integrity check passes, else its first message.
std::string integrityCheck(const std::filesystem::path& database);

} // namespace glint::harness
