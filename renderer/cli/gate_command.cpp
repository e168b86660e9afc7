#include "cli/harness_commands.hpp"
#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "harness/ab_gate.hpp"
#include "harness/baseline.hpp"
#include "harness/child_process.hpp"
#include "harness/gate_report.hpp"
#include "pipeline/pass.hpp"

#include <filesystem>
#include <iostream>
#include <unistd.h>

namespace glint::cli {

namespace {

struct GateArguments {
    std::string baseline, results;
    std::string baseBinary, headBinary, spec, out, filter, referenceCache;
    int repetitions = 0, step = 2, maxRepetitions = 12, device = -1;
    double threshold = 5.0, countThreshold = 1.0, alpha = 0.01, confidence = 0.99, minMs = 0.5,
           changeFlip = 1e-3, budget = 0.0;
    std::vector<std::string> passThresholds, metrics, tolerances, headEnvironment;
    std::string json, junit, markdown;
    bool strict = false, all = false, instructions = false, failOnChange = false;
};

// "name=value" -> (name, value); InputError naming the option otherwise.
std::pair<std::string, std::string> splitAssignment(const std::string& text, const char* option) {
    const auto equals = text.find('=');
    if (equals == std::string::npos || equals == 0 || equals + 1 == text.size())
        throw InputError(std::string(option) + " takes name=value, got \"" + text + "\"");
    return {text.substr(0, equals), text.substr(equals + 1)};
}

double number(const std::string& text, const std::string& what) {
    try {
        std::size_t used = 0;
        const double value = std::stod(text, &used);
        if (used == text.size())
            return value;
    } catch (const std::exception&) {
    }
    throw InputError(what + ": \"" + text + "\" is not a number");
}

harness::GateOptions gateOptions(const GateArguments& args,
                                 const std::vector<std::string>& specMetrics) {
    harness::GateOptions options;
    options.thresholdPct = args.threshold;
    options.countThresholdPct = args.countThreshold;
    options.alpha = args.alpha;
    options.confidence = args.confidence;
    options.minMs = args.minMs;
    options.changeFlip = args.changeFlip;
    options.compareCountsOfProcess = args.instructions;
    for (const std::string& text : args.passThresholds) {
        const auto [pass, value] = splitAssignment(text, "--pass-threshold");
        options.passThresholdPct[pass] = number(value, "--pass-threshold " + pass);
    }
    if (!args.metrics.empty())
        options.metrics = args.metrics;
    else if (!specMetrics.empty())
        options.metrics = specMetrics;
    for (const std::string& text : args.tolerances) {
        const auto [metric, value] = splitAssignment(text, "--tolerance");
        const auto colon = value.find(':');
        harness::QualityTolerance tolerance;
        tolerance.absolute = number(value.substr(0, colon), "--tolerance " + metric);
        if (colon != std::string::npos)
            tolerance.relative = number(value.substr(colon + 1), "--tolerance " + metric);
        options.tolerances[metric] = tolerance;
    }
    return options;
}

int report(const harness::GateReport& gate, const GateArguments& args) {
    std::cout << harness::gateTable(gate, !args.all);
    if (!args.json.empty())
        writeTextAtomically(args.json, harness::gateJson(gate).dump(2) + "\n");
    if (!args.junit.empty())
        writeTextAtomically(args.junit, harness::gateJUnit(gate));
    if (!args.markdown.empty())
        writeTextAtomically(args.markdown, harness::gateMarkdown(gate));
    if (const int n = gate.count(harness::Verdict::Regression); n > 0)
        throw CheckFailed(std::to_string(n) + " regression(s)");
    if (const int n = gate.count(harness::Verdict::Changed); n > 0 && args.failOnChange)
        throw CheckFailed(std::to_string(n) + " changed image(s) (--fail-on-change; approve "
                                              "them with `glint baseline update`)");
    if (const int n = gate.count(harness::Verdict::Unknown); n > 0 && args.strict)
        throw CheckFailed(std::to_string(n) + " comparison(s) too noisy to tell (--strict)");
    return 0;
}

void runGateCommand(const GateArguments& args) {
    for (const std::string& path : {args.json, args.junit, args.markdown})
        if (!path.empty())
            checkWritable(path);
    const bool abMode = !args.baseBinary.empty() || !args.headBinary.empty();
    if (abMode) {
        if (args.baseBinary.empty() || args.headBinary.empty() || args.spec.empty() ||
            args.out.empty())
            throw InputError("gate: the A/B mode needs --base-bin, --head-bin, --spec and --out");
        if (!args.baseline.empty() || !args.results.empty())
            throw InputError("gate: use either --baseline/--results or the A/B mode, not both");
        for (const std::string& binary : {args.baseBinary, args.headBinary})
            if (access(binary.c_str(), X_OK) != 0)
                throw InputError("gate: " + binary + " is not an executable");
        const harness::SweepSpec spec = harness::loadSweepSpec(args.spec, defaultSettings());
        harness::AbOptions options;
        options.base = {std::filesystem::absolute(args.baseBinary), args.device};
        options.head = {std::filesystem::absolute(args.headBinary), args.device,
                        args.headEnvironment};
        options.out = args.out;
        options.referenceCache = args.referenceCache;
        options.filter = args.filter;
        options.repetitions = args.repetitions;
        options.step = std::max(1, args.step);
        options.maxRepetitions = args.maxRepetitions;
        options.budgetSeconds = args.budget;
        options.gate = gateOptions(args, spec.metrics);
        report(harness::runAbGate(spec, options), args);
        return;
    }
    if (args.baseline.empty() || args.results.empty())
        throw InputError("gate: give --baseline B --results R, or --base-bin, --head-bin, --spec "
                         "and --out for the A/B mode");
    const harness::ResultsFolder results = harness::loadResults(args.results);
    const harness::SampleSet head = harness::samplesFromResults(results);
    const harness::SampleSet base = harness::loadBase(args.baseline, head);
    std::vector<std::string> specMetrics = results.run.value("metrics", std::vector<std::string>{});
    report(harness::runGate(base, head, gateOptions(args, specMetrics)), args);
}

} // namespace

void registerGateCommand(CLI::App& app) {
    auto args = std::make_shared<GateArguments>();
    auto* command = app.add_subcommand(
        "gate", "Regression gate: head vs a baseline or results folder, or an interleaved A/B "
                "run of two binaries; exit 0 pass, 1 regression, 2 error");
    command->add_option("--baseline", args->baseline,
                        "base: a results folder, a baseline file, or a baselines root");
    command->add_option("--results", args->results, "head: a results folder");
    command->add_option("--base-bin", args->baseBinary, "A/B mode: the base glint binary");
    command->add_option("--head-bin", args->headBinary, "A/B mode: the head glint binary");
    command->add_option("--spec", args->spec, "A/B mode: the sweep spec");
    command->add_option("--out", args->out, "A/B mode: folder for base/ and head/ results");
    command->add_option("--filter", args->filter, "A/B mode: only configurations matching REGEX");
    command->add_option("--reference-cache", args->referenceCache,
                        "A/B mode: folder of references rendered on demand (default: "
                        "<out>/reference-cache)");
    command->add_option("--repetitions", args->repetitions,
                        "A/B mode: first round per side (default: the spec's)");
    command->add_option("--step", args->step, "A/B mode: repetitions added while unknown")
        ->capture_default_str();
    command
        ->add_option("--max-repetitions", args->maxRepetitions,
                     "A/B mode: cap of repetitions per side")
        ->capture_default_str();
    command
        ->add_option("--budget", args->budget,
                     "A/B mode: seconds after which no more repetitions are added (0: none)")
        ->capture_default_str();
    command->add_option("--device", args->device, "A/B mode: Vulkan device index");
    command->add_option("--head-env", args->headEnvironment,
                        "A/B mode: NAME=value set for the head's renders only (e.g. the "
                        "GLINT_INJECT_WORK test hook; repeatable)");
    command->add_option("--threshold", args->threshold, "timing effect threshold, percent")
        ->capture_default_str();
    command->add_option("--pass-threshold", args->passThresholds,
                        "per pass (or frame): name=percent (repeatable)");
    command
        ->add_option("--count-threshold", args->countThreshold,
                     "low-noise count threshold, percent")
        ->capture_default_str();
    command->add_flag("--instructions", args->instructions,
                      "also gate on the instructions the render process retired");
    command
        ->add_option("--min-ms", args->minMs,
                     "passes faster than this (ms) on both sides are not timed by the gate")
        ->capture_default_str();
    command->add_option("--alpha", args->alpha, "Mann-Whitney U significance level")
        ->capture_default_str();
    command->add_option("--confidence", args->confidence, "bootstrap interval confidence")
        ->capture_default_str();
    command->add_option("--metric", args->metrics,
                        "quality metrics to gate (default: the spec's metrics)");
    command->add_option("--tolerance", args->tolerances,
                        "metric=absolute[:relative] quality tolerance (repeatable)");
    command->add_option("--json", args->json, "write the report as JSON");
    command->add_option("--junit", args->junit, "write JUnit XML");
    command->add_option("--markdown", args->markdown, "write a Markdown summary");
    command->add_flag("--strict", args->strict, "exit 1 on unknown comparisons too");
    command
        ->add_option("--change-flip", args->changeFlip,
                     "mean HDR-FLIP of head vs base above which an image is changed")
        ->capture_default_str();
    command->add_flag("--fail-on-change", args->failOnChange,
                      "exit 1 when an image changed (approve with a baseline update)");
    command->add_flag("--all", args->all, "print passing comparisons too");
    command->callback([args] { runGateCommand(*args); });
}

} // namespace glint::cli
