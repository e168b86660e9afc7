#include "report/history.hpp"

#include "core/error.hpp"
#include "core/quantile.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <sqlite3.h>

namespace fs = std::filesystem;
using nlohmann::json;

namespace glint::report {
namespace {

// The history's schema belongs to `glint record`; the report reads it by shape rather than by a
// fixed list of names, so it keeps working as columns are added:
// - the runs table is the one with a `commit` (`git_commit`, `commit_hash`) column; its key is `id`
// or
//   `run_id` (else rowid); its date is the first column whose name holds "date" or "time";
// - every other table with a run reference (`run_id` or `run`) and a configuration column (name
//   holding "config") gives series: in long form when it has a text column `metric`, `name` or
//   `pass` and a numeric column `value`, `median_ms` or `ms`; otherwise one series per numeric
//   REAL column. Several rows of one run (repetitions) give their median. `glint record` writes
//   runs(id, commit_hash, date, ...), timings(run, config, pass, repetition, ms) with pass
//   "frame" for the frame time, counts(run, config, name, repetition, value) and
//   metrics(run, config, name, value).
struct Db {
    sqlite3* handle = nullptr;
    ~Db() { sqlite3_close(handle); }
};

struct Statement {
    sqlite3_stmt* handle = nullptr;
    Statement(sqlite3* db, const std::string& sql, const fs::path& path) {
        if (sqlite3_prepare_v2(db, sql.c_str(), -1, &handle, nullptr) != SQLITE_OK)
            throw InputError(path.string() + ": cannot read history (" + sqlite3_errmsg(db) + ")");
    }
    ~Statement() { sqlite3_finalize(handle); }
    bool step() { return sqlite3_step(handle) == SQLITE_ROW; }
    std::string text(int i) {
        const unsigned char* t = sqlite3_column_text(handle, i);
        return t ? reinterpret_cast<const char*>(t) : "";
    }
};

std::string sqlName(const std::string& name) {
    std::string q = "\"";
    for (char c : name)
        q += c == '"' ? std::string("\"\"") : std::string(1, c);
    return q + "\"";
}

struct Column {
    std::string name;
    std::string type;
};

std::vector<Column> columnsOf(sqlite3* db, const std::string& table, const fs::path& path) {
    Statement s(db, "PRAGMA table_info(" + sqlName(table) + ")", path);
    std::vector<Column> columns;
    while (s.step()) {
        std::string type = s.text(2);
        std::transform(type.begin(), type.end(), type.begin(), ::toupper);
        columns.push_back({s.text(1), type});
    }
    return columns;
}

const Column* find(const std::vector<Column>& columns, std::initializer_list<const char*> names) {
    for (const char* name : names)
        for (const Column& c : columns)
            if (c.name == name)
                return &c;
    return nullptr;
}

const Column* findContaining(const std::vector<Column>& columns, const char* part) {
    for (const Column& c : columns)
        if (c.name.find(part) != std::string::npos)
            return &c;
    return nullptr;
}

bool numeric(const Column& c) {
    return c.type.find("REAL") != std::string::npos || c.type.find("INT") != std::string::npos ||
           c.type.find("FLOA") != std::string::npos || c.type.find("DOUB") != std::string::npos ||
           c.type.find("NUM") != std::string::npos;
}

// Lower is better for times and error metrics; higher for PSNR and SSIM.
bool higherIsBetter(const std::string& metric) {
    return metric.find("psnr") != std::string::npos || metric.find("ssim") != std::string::npos;
}

// A point is marked a regression when it is worse than the median of up to five earlier points
// by more than 10% (and, for FLIP-like metrics in [0,1], by more than 0.005).
void markRegressions(json& points, const std::string& metric) {
    for (std::size_t i = 0; i < points.size(); ++i) {
        std::vector<double> previous;
        for (std::size_t j = i >= 5 ? i - 5 : 0; j < i; ++j)
            previous.push_back(points[j]["value"]);
        bool regression = false;
        if (!previous.empty()) {
            const double before = median(previous);
            const double value = points[i]["value"];
            const double change = higherIsBetter(metric) ? before - value : value - before;
            regression = change > 0.10 * std::abs(before) &&
                         (metric.find("flip") == std::string::npos || change > 0.005);
        }
        points[i]["regression"] = regression;
    }
}

} // namespace

json readHistory(const fs::path& path) {
    if (!fs::is_regular_file(path))
        throw InputError(path.string() + ": history database does not exist");
    Db db;
    if (sqlite3_open_v2(path.c_str(), &db.handle, SQLITE_OPEN_READONLY, nullptr) != SQLITE_OK)
        throw InputError(path.string() + ": cannot open history (" + sqlite3_errmsg(db.handle) +
                         ")");
    std::vector<std::string> tables;
    {
        Statement s(db.handle,
                    "SELECT name FROM sqlite_master WHERE type IN ('table','view') "
                    "AND name NOT LIKE 'sqlite_%' ORDER BY name",
                    path);
        while (s.step())
            tables.push_back(s.text(0));
    }
    const auto unavailable = [](const std::string& message) {
        return json{{"available", false}, {"message", message}, {"series", json::array()}};
    };
    std::string runsTable;
    std::vector<Column> runColumns;
    for (const std::string& table : tables) {
        std::vector<Column> columns = columnsOf(db.handle, table, path);
        if (find(columns, {"commit", "git_commit", "commit_hash"})) {
            runsTable = table;
            runColumns = std::move(columns);
            break;
        }
    }
    if (runsTable.empty())
        return unavailable(path.string() + ": no table of runs (one with a 'commit' column)");
    const Column* key = find(runColumns, {"id", "run_id"});
    const Column* commit = find(runColumns, {"commit", "git_commit", "commit_hash"});
    const Column* date = findContaining(runColumns, "date");
    if (!date)
        date = findContaining(runColumns, "time");
    const std::string keySql = key ? sqlName(key->name) : "rowid";
    const std::string dateSql = date ? sqlName(date->name) : "''";

    // Runs in order: by date when there is one, else by key.
    std::map<std::string, json> runs;
    json commits = json::array();
    {
        Statement s(db.handle,
                    "SELECT " + keySql + ", " + sqlName(commit->name) + ", " + dateSql + " FROM " +
                        sqlName(runsTable) + " ORDER BY " + (date ? dateSql + ", " : "") + keySql,
                    path);
        int order = 0;
        while (s.step()) {
            json run = {
                {"key", s.text(0)}, {"commit", s.text(1)}, {"date", s.text(2)}, {"order", order++}};
            runs[s.text(0)] = run;
            commits.push_back(run);
        }
    }
    // (config, metric) -> run order -> values of that run.
    std::map<std::pair<std::string, std::string>, std::map<int, std::vector<double>>> values;
    for (const std::string& table : tables) {
        if (table == runsTable)
            continue;
        const std::vector<Column> columns = columnsOf(db.handle, table, path);
        const Column* run = find(columns, {"run_id", "run"});
        const Column* config = findContaining(columns, "config");
        if (!run || !config)
            continue;
        const Column* name = find(columns, {"metric", "name", "pass"});
        const Column* value = find(columns, {"value", "median_ms", "ms"});
        const bool passes = name && name->name == "pass";
        std::vector<std::string> selects; // "<name expression>, <value expression>"
        if (name && value && !numeric(*name)) {
            selects.push_back(sqlName(name->name) + ", " + sqlName(value->name));
        } else {
            for (const Column& c : columns)
                if (c.type.find("REAL") != std::string::npos && &c != run)
                    selects.push_back("'" + c.name + "', " + sqlName(c.name));
        }
        for (const std::string& sql : selects) {
            Statement s(db.handle,
                        "SELECT " + sqlName(run->name) + ", " + sqlName(config->name) + ", " + sql +
                            " FROM " + sqlName(table),
                        path);
            while (s.step()) {
                if (sqlite3_column_type(s.handle, 3) == SQLITE_NULL)
                    continue;
                const auto found = runs.find(s.text(0));
                if (found == runs.end())
                    continue;
                std::string metric = s.text(2);
                if (passes)
                    metric = metric == "frame" ? "frame ms" : "pass " + metric + " ms";
                else if (table == "counts")
                    metric = "count " + metric;
                values[{s.text(1), metric}][found->second["order"].get<int>()].push_back(
                    sqlite3_column_double(s.handle, 3));
            }
        }
    }
    std::map<std::pair<std::string, std::string>, json> series;
    for (auto& [keyPair, byRun] : values) {
        json points = json::array();
        for (const auto& [order, samples] : byRun) {
            const json& runInfo = commits[order];
            points.push_back({{"commit", runInfo["commit"]},
                              {"date", runInfo["date"]},
                              {"order", order},
                              {"value", median(samples)},
                              {"samples", samples.size()}});
        }
        series[keyPair] = {
            {"config", keyPair.first}, {"metric", keyPair.second}, {"points", points}};
    }
    json out = json::array();
    for (auto& [keyPair, entry] : series) {
        markRegressions(entry["points"], entry["metric"]);
        out.push_back(entry);
    }
    if (out.empty())
        return unavailable(path.string() + ": the history holds no results yet");
    return {{"available", true},
            {"message", std::to_string(commits.size()) + " runs from " + path.string()},
            {"commits", commits},
            {"series", out}};
}

} // namespace glint::report
