#include "harness/history.hpp"

#include "core/error.hpp"
#include "harness/statistics.hpp"

#include <map>
#include <sqlite3.h>

namespace glint::harness {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

constexpr const char* kSchema = R"sql(
CREATE TABLE IF NOT EXISTS runs(
  id INTEGER PRIMARY KEY, run_key TEXT UNIQUE NOT NULL, commit_hash TEXT NOT NULL,
  dirty INTEGER NOT NULL, date TEXT NOT NULL, build_type TEXT, compiler TEXT, device TEXT,
  driver TEXT, device_class TEXT, cpu TEXT, spec TEXT, spec_json TEXT, source TEXT);
CREATE INDEX IF NOT EXISTS runs_by_commit ON runs(commit_hash);
CREATE INDEX IF NOT EXISTS runs_by_date ON runs(date);
CREATE TABLE IF NOT EXISTS configs(
  run INTEGER NOT NULL REFERENCES runs(id), config TEXT NOT NULL, scene TEXT, mode TEXT,
  width INTEGER, height INTEGER, settings TEXT, status TEXT, wall_s REAL, image_hash TEXT,
  PRIMARY KEY(run, config));
CREATE INDEX IF NOT EXISTS configs_by_config ON configs(config);
CREATE TABLE IF NOT EXISTS timings(
  run INTEGER NOT NULL REFERENCES runs(id), config TEXT NOT NULL, pass TEXT NOT NULL,
  repetition INTEGER NOT NULL, ms REAL NOT NULL);
CREATE INDEX IF NOT EXISTS timings_by_config ON timings(config, pass);
CREATE TABLE IF NOT EXISTS counts(
  run INTEGER NOT NULL REFERENCES runs(id), config TEXT NOT NULL, name TEXT NOT NULL,
  repetition INTEGER NOT NULL, value REAL NOT NULL);
CREATE INDEX IF NOT EXISTS counts_by_config ON counts(config, name);
CREATE TABLE IF NOT EXISTS metrics(
  run INTEGER NOT NULL REFERENCES runs(id), config TEXT NOT NULL, name TEXT NOT NULL,
  value REAL);
CREATE INDEX IF NOT EXISTS metrics_by_config ON metrics(config, name);
)sql";

class Database {
public:
    Database(const fs::path& path, bool create)
        : path_(path) {
        if (!create && !fs::is_regular_file(path))
            throw InputError(path.string() + ": no such history database");
        const int flags = SQLITE_OPEN_READWRITE | (create ? SQLITE_OPEN_CREATE : 0);
        if (sqlite3_open_v2(path.c_str(), &db_, flags, nullptr) != SQLITE_OK)
            fail("cannot open");
        sqlite3_busy_timeout(db_, 60000);
        exec("PRAGMA journal_mode=WAL");
        exec("PRAGMA synchronous=NORMAL");
        exec("PRAGMA foreign_keys=ON");
    }
    ~Database() { sqlite3_close(db_); }
    Database(const Database&) = delete;
    Database& operator=(const Database&) = delete;

    [[noreturn]] void fail(const std::string& what) const {
        throw InputError(path_.string() + ": " + what + ": " +
                         (db_ ? sqlite3_errmsg(db_) : "out of memory"));
    }

    void exec(const char* sql) {
        char* message = nullptr;
        if (sqlite3_exec(db_, sql, nullptr, nullptr, &message) != SQLITE_OK) {
            const std::string text = message ? message : "unknown error";
            sqlite3_free(message);
            throw InputError(path_.string() + ": " + text);
        }
    }

    sqlite3* handle() const { return db_; }

private:
    fs::path path_;
    sqlite3* db_ = nullptr;
};

// A prepared statement with positional binding.
class Statement {
public:
    Statement(const Database& db, const char* sql)
        : db_(db) {
        if (sqlite3_prepare_v2(db.handle(), sql, -1, &statement_, nullptr) != SQLITE_OK)
            db.fail("cannot prepare a statement");
    }
    ~Statement() { sqlite3_finalize(statement_); }
    Statement(const Statement&) = delete;
    Statement& operator=(const Statement&) = delete;

    Statement& bind(int i, const std::string& value) {
        sqlite3_bind_text(statement_, i, value.c_str(), -1, SQLITE_TRANSIENT);
        return *this;
    }
    Statement& bind(int i, double value) {
        sqlite3_bind_double(statement_, i, value);
        return *this;
    }
    Statement& bind(int i, long long value) {
        sqlite3_bind_int64(statement_, i, value);
        return *this;
    }
    Statement& bindNull(int i) {
        sqlite3_bind_null(statement_, i);
        return *this;
    }
    // Runs to completion (for INSERT); resets for the next use.
    void run() {
        const int rc = sqlite3_step(statement_);
        sqlite3_reset(statement_);
        sqlite3_clear_bindings(statement_);
        if (rc != SQLITE_DONE)
            db_.fail("write failed");
    }
    bool step() {
        const int rc = sqlite3_step(statement_);
        if (rc == SQLITE_ROW)
            return true;
        if (rc != SQLITE_DONE)
            db_.fail("query failed");
        return false;
    }
    std::string text(int column) const {
        const auto* value = sqlite3_column_text(statement_, column);
        return value ? reinterpret_cast<const char*>(value) : "";
    }
    double real(int column) const { return sqlite3_column_double(statement_, column); }
    long long integer(int column) const { return sqlite3_column_int64(statement_, column); }

private:
    const Database& db_;
    sqlite3_stmt* statement_ = nullptr;
};

std::string runKey(const ResultsFolder& folder) {
    return folder.run.value("run_id", folder.provenance.date + "@" + folder.path.string()) + ":" +
           folder.run.value("shard", "1/1");
}

void insertConfig(Database& db, long long run, const ConfigResult& result) {
    Statement config(db, "INSERT INTO configs VALUES(?,?,?,?,?,?,?,?,?,?)");
    const json& j = result.json;
    config.bind(1, run)
        .bind(2, result.id)
        .bind(3, j.value("scene", ""))
        .bind(4, j.value("mode", ""))
        .bind(5, static_cast<long long>(j.value("width", 0)))
        .bind(6, static_cast<long long>(j.value("height", 0)))
        .bind(7, j.value("settings", json::object()).dump())
        .bind(8, result.status)
        .bind(9, j.value("wall_s", 0.0))
        .bind(10, result.imageHash);
    config.run();
    Statement timing(db, "INSERT INTO timings VALUES(?,?,?,?,?)");
    const auto addTimings = [&](const std::string& pass, const std::vector<double>& samples) {
        for (std::size_t r = 0; r < samples.size(); ++r)
            timing.bind(1, run)
                .bind(2, result.id)
                .bind(3, pass)
                .bind(4, static_cast<long long>(r + 1))
                .bind(5, samples[r])
                .run();
    };
    addTimings("frame", result.frameMs);
    for (const PassSamples& pass : result.passes)
        addTimings(pass.name, pass.ms);
    Statement count(db, "INSERT INTO counts VALUES(?,?,?,?,?)");
    for (const auto& [name, samples] : result.counts)
        for (std::size_t r = 0; r < samples.size(); ++r)
            count.bind(1, run)
                .bind(2, result.id)
                .bind(3, name)
                .bind(4, static_cast<long long>(r + 1))
                .bind(5, samples[r])
                .run();
    if (result.metrics) {
        Statement metric(db, "INSERT INTO metrics VALUES(?,?,?,?)");
        for (const auto& [name, value] : result.metrics->items()) {
            metric.bind(1, run).bind(2, result.id).bind(3, name);
            if (value.is_number())
                metric.bind(4, value.get<double>());
            else
                metric.bindNull(4);
            metric.run();
        }
    }
}

} // namespace

bool recordRun(const fs::path& database, const ResultsFolder& folder,
               const RecordOptions& options) {
    Database db(database, true);
    db.exec(kSchema);
    db.exec("BEGIN IMMEDIATE");
    try {
        const std::string key = runKey(folder);
        Statement existing(db, "SELECT id FROM runs WHERE run_key = ?");
        existing.bind(1, key);
        if (existing.step()) {
            db.exec("ROLLBACK");
            return false;
        }
        const Provenance& p = folder.provenance;
        Statement run(db, "INSERT INTO runs(run_key, commit_hash, dirty, date, build_type, "
                          "compiler, device, driver, device_class, cpu, spec, spec_json, source) "
                          "VALUES(?,?,?,?,?,?,?,?,?,?,?,?,?)");
        run.bind(1, key)
            .bind(2, p.commit)
            .bind(3, static_cast<long long>(p.dirty))
            .bind(4, p.date)
            .bind(5, p.buildType)
            .bind(6, p.compiler)
            .bind(7, p.device)
            .bind(8, p.driver)
            .bind(9, p.deviceClass)
            .bind(10, p.cpu)
            .bind(11, folder.specName)
            .bind(12, folder.run.value("spec", json()).dump())
            .bind(13, fs::absolute(folder.path).string());
        run.run();
        const long long runId = sqlite3_last_insert_rowid(db.handle());
        bool first = true;
        for (const auto& [id, result] : folder.configs) {
            insertConfig(db, runId, result);
            if (first && options.midTransaction)
                options.midTransaction();
            first = false;
        }
        db.exec("COMMIT");
        return true;
    } catch (...) {
        sqlite3_exec(db.handle(), "ROLLBACK", nullptr, nullptr, nullptr);
        throw;
    }
}

std::vector<HistoryPoint> history(const fs::path& database, const std::string& config,
                                  const std::string& metric) {
    Database db(database, false);
    const bool isTiming = [&] {
        Statement probe(db, "SELECT 1 FROM timings WHERE config = ? AND pass = ? LIMIT 1");
        probe.bind(1, config).bind(2, metric);
        return probe.step();
    }();
    const bool isCount = [&] {
        Statement probe(db, "SELECT 1 FROM counts WHERE config = ? AND name = ? LIMIT 1");
        probe.bind(1, config).bind(2, metric);
        return probe.step();
    }();
    const char* sql =
        isTiming  ? "SELECT r.id, r.date, r.commit_hash, r.dirty, r.device_class, t.ms FROM runs r "
                    "JOIN timings t ON t.run = r.id WHERE t.config = ? AND t.pass = ? "
                    "ORDER BY r.date, r.id"
        : isCount ? "SELECT r.id, r.date, r.commit_hash, r.dirty, r.device_class, c.value FROM "
                    "runs r JOIN counts c ON c.run = r.id WHERE c.config = ? AND c.name = ? "
                    "ORDER BY r.date, r.id"
                  : "SELECT r.id, r.date, r.commit_hash, r.dirty, r.device_class, m.value FROM "
                    "runs r JOIN metrics m ON m.run = r.id WHERE m.config = ? AND m.name = ? AND "
                    "m.value IS NOT NULL "
                    "ORDER BY r.date, r.id";
    Statement query(db, sql);
    query.bind(1, config).bind(2, metric);
    std::vector<HistoryPoint> points;
    std::vector<double> samples;
    long long current = -1;
    const auto flush = [&] {
        if (!points.empty() && !samples.empty()) {
            points.back().value = median(samples);
            points.back().samples = static_cast<int>(samples.size());
        }
        samples.clear();
    };
    while (query.step()) {
        const long long run = query.integer(0);
        if (run != current) {
            flush();
            points.push_back({query.text(1), query.text(2), query.integer(3) != 0, query.text(4)});
            current = run;
        }
        samples.push_back(query.real(5));
    }
    flush();
    if (points.empty())
        throw InputError(database.string() + ": no history for configuration \"" + config +
                         "\" and metric \"" + metric + "\"");
    return points;
}

int runCount(const fs::path& database) {
    Database db(database, false);
    db.exec(kSchema);
    Statement query(db, "SELECT COUNT(*) FROM runs");
    return query.step() ? static_cast<int>(query.integer(0)) : 0;
}

std::string integrityCheck(const fs::path& database) {
    Database db(database, false);
    Statement query(db, "PRAGMA integrity_check");
    return query.step() ? query.text(0) : "no answer";
}

} // namespace glint::harness
