#include "harness/ab_gate.hpp"

#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "core/progress.hpp"
#include "harness/benchmark_json.hpp"

#include <chrono>

namespace glint::harness {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

bool needsMoreData(const GateReport& report) {
    for (const Comparison& c : report.comparisons)
        if (c.verdict == Verdict::Unknown && (c.kind == "time" || c.kind == "count"))
            return true;
    return false;
}

void prepareFolder(const fs::path& dir, const SweepSpec& spec, const Provenance& provenance,
                   const std::string& role) {
    if (fs::exists(dir / "run.json"))
        throw InputError(dir.string() + " already holds results; choose a new --out");
    fs::create_directories(dir);
    json run = runJson(spec, provenance, Shard{});
    run["run_id"] = role + "-" + provenance.commit + "-" + provenance.date;
    run["ab_role"] = role;
    writeTextAtomically(dir / "run.json", run.dump(2));
}

} // namespace

GateReport runAbGate(const SweepSpec& spec, const AbOptions& options) {
    const std::vector<SweepConfig> selected = selectConfigs(spec.configs, Shard{}, options.filter);
    if (selected.empty())
        throw InputError("--filter \"" + options.filter + "\" selects no configuration of " +
                         spec.path.string());
    const Provenance baseProvenance = collectProvenance(options.base);
    const Provenance headProvenance = collectProvenance(options.head);
    const fs::path baseDir = options.out / "base";
    const fs::path headDir = options.out / "head";
    prepareFolder(baseDir, spec, baseProvenance, "base");
    prepareFolder(headDir, spec, headProvenance, "head");
    ReferenceCache references(options.referenceCache.empty() ? options.out / "reference-cache"
                                                             : options.referenceCache);
    references.prepare(selected);
    // Repetition r of the base and of the head ran next to each other: compare them as pairs.
    GateOptions gate = options.gate;
    gate.paired = true;

    SampleSet base{baseDir.string(), baseProvenance, spec.name, {}};
    SampleSet head{headDir.string(), headProvenance, spec.name, {}};
    ProgressBar progress("gate", selected.size());
    const auto start = std::chrono::steady_clock::now();
    const auto budgetLeft = [&] {
        const double spent =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        return options.budgetSeconds <= 0.0 || spent < options.budgetSeconds;
    };
    for (const SweepConfig& config : selected) {
        progress.setDetail(config.id);
        if (!progress.enabled())
            std::fprintf(stderr, "gate: %s\n", config.id.c_str());
        const fs::path baseConfig = configDirectory(baseDir, config.id);
        const fs::path headConfig = configDirectory(headDir, config.id);
        fs::create_directories(baseConfig);
        fs::create_directories(headConfig);
        const int first = options.repetitions > 0 ? options.repetitions : config.repetitions;
        const int cap = std::max(first, options.maxRepetitions);
        int done = 0;
        double wallBase = 0.0, wallHead = 0.0;
        bool failed = false;
        const auto runPairs = [&](int count) {
            for (int i = 0; i < count && !failed; ++i) {
                const int r = ++done;
                const bool baseFirst = r % 2 == 1; // A B, then B A
                for (int side = 0; side < 2 && !failed; ++side) {
                    const bool isBase = (side == 0) == baseFirst;
                    const ChildResult result =
                        runRepetition(isBase ? options.base : options.head, config,
                                      isBase ? baseConfig : headConfig, r);
                    (isBase ? wallBase : wallHead) += result.wallSeconds;
                    failed = result.exitCode != 0;
                }
            }
        };
        runPairs(first);
        while (true) {
            const ConfigResult b =
                configResultFromJson(finishConfig(config, baseConfig, references, wallBase));
            const ConfigResult h =
                configResultFromJson(finishConfig(config, headConfig, references, wallHead));
            base.configs[config.id] = samplesFromResult(b, baseConfig);
            head.configs[config.id] = samplesFromResult(h, headConfig);
            SampleSet baseOne{base.name, base.provenance, base.specName, {}};
            SampleSet headOne{head.name, head.provenance, head.specName, {}};
            baseOne.configs[config.id] = base.configs[config.id];
            headOne.configs[config.id] = head.configs[config.id];
            if (failed || done >= cap || !budgetLeft() ||
                !needsMoreData(runGate(baseOne, headOne, gate)))
                break;
            runPairs(std::min(options.step, cap - done));
        }
        progress.advance();
    }
    for (const fs::path& dir : {baseDir, headDir})
        writeBenchmarkJson(loadResults(dir), dir / "benchmark.json");
    return runGate(base, head, gate);
}

} // namespace glint::harness
