#include "harness/gate_report.hpp"

#include "core/error.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>

namespace glint::harness {

using nlohmann::json;

namespace {

std::string format(const char* pattern, double value) {
    if (!std::isfinite(value))
        return "-";
    char text[64];
    std::snprintf(text, sizeof text, pattern, value);
    return text;
}

std::string change(const Comparison& c) {
    if (c.kind == "time")
        return format("%+.1f%%", 100.0 * (c.ratio - 1.0)) + " [" +
               format("%+.1f", 100.0 * (c.low - 1.0)) + ", " +
               format("%+.1f", 100.0 * (c.high - 1.0)) + "]";
    if (c.kind == "count")
        return format("%+.2f%%", 100.0 * (c.ratio - 1.0));
    if (c.kind == "quality")
        return format("%+.5f", c.head - c.base);
    return "";
}

std::string values(const Comparison& c) {
    if (c.kind == "time")
        return format("%.3f", c.base) + " -> " + format("%.3f", c.head) + " ms";
    if (c.kind == "count" || c.kind == "quality")
        return format("%.6g", c.base) + " -> " + format("%.6g", c.head);
    return "";
}

std::string xmlEscape(const std::string& text) {
    std::string out;
    for (char ch : text) {
        switch (ch) {
        case '&':
            out += "&amp;";
            break;
        case '<':
            out += "&lt;";
            break;
        case '>':
            out += "&gt;";
            break;
        case '"':
            out += "&quot;";
            break;
        default:
            out += ch;
        }
    }
    return out;
}

std::string summaryLine(const GateReport& report) {
    return std::string(toString(report.overall())) + ": " +
           std::to_string(report.count(Verdict::Regression)) + " regression(s), " +
           std::to_string(report.count(Verdict::Changed)) + " changed, " +
           std::to_string(report.count(Verdict::Unknown)) + " unknown, " +
           std::to_string(report.count(Verdict::Pass)) + " pass" +
           (report.timingsCompared ? "" : "; timings not compared (another device class)");
}

// "8.2%", or what stands in for a slowdown the run could not detect at any size.
std::string percent(double detectable) {
    return std::isfinite(detectable) ? format("%.1f%%", 100.0 * detectable)
                                     : std::string("none (too few samples)");
}

json detectableJson(double detectable) {
    if (std::isnan(detectable))
        return nullptr;
    return std::isfinite(detectable) ? json(detectable) : json("unreachable");
}

// "this run could detect slowdowns of X or more", per pass.
std::string detectableLines(const GateReport& report, const char* prefix) {
    std::string out;
    for (const auto& [pass, detectable] : report.detectableByPass())
        out += std::string(prefix) + pass + ": this run could detect slowdowns of " +
               percent(detectable) + (std::isfinite(detectable) ? " or more" : "") + "\n";
    return out;
}

} // namespace

std::string gateTable(const GateReport& report, bool onlyInteresting) {
    std::ostringstream out;
    char line[512];
    std::snprintf(line, sizeof line, "%-10s %-44s %-8s %-22s %-28s %-24s %s\n", "verdict",
                  "configuration", "kind", "metric", "change [interval]", "base -> head", "note");
    out << line;
    for (const Comparison& c : report.comparisons) {
        if (onlyInteresting && c.verdict == Verdict::Pass)
            continue;
        std::snprintf(line, sizeof line, "%-10s %-44s %-8s %-22s %-28s %-24s %s\n",
                      toString(c.verdict), c.config.c_str(), c.kind.c_str(), c.metric.c_str(),
                      change(c).c_str(), values(c).c_str(), c.note.c_str());
        out << line;
    }
    if (!report.timingsCompared)
        out << report.timingsNote << "\n";
    out << detectableLines(report, "  ");
    out << summaryLine(report) << "\n";
    return out.str();
}

std::string describe(const Comparison& c) {
    std::string text = c.kind + ":" + c.metric;
    for (const std::string& part : {change(c), values(c)})
        if (!part.empty())
            text += " " + part;
    return c.note.empty() ? text : text + ": " + c.note;
}

json gateJson(const GateReport& report) {
    json comparisons = json::array();
    const auto number = [](double v) { return std::isfinite(v) ? json(v) : json(); };
    for (const Comparison& c : report.comparisons)
        comparisons.push_back({{"config", c.config},
                               {"kind", c.kind},
                               {"metric", c.metric},
                               {"verdict", toString(c.verdict)},
                               {"improved", c.improved},
                               {"base", number(c.base)},
                               {"head", number(c.head)},
                               {"ratio", number(c.ratio)},
                               {"interval", {number(c.low), number(c.high)}},
                               {"p_value", number(c.pValue)},
                               {"paired", c.paired},
                               {"threshold", c.threshold},
                               {"detectable_slowdown", detectableJson(c.detectable)},
                               {"base_samples", c.baseSamples},
                               {"head_samples", c.headSamples},
                               {"note", c.note}});
    json detectable = json::object();
    for (const auto& [pass, value] : report.detectableByPass())
        detectable[pass] = detectableJson(value);
    return {{"format", "glint-gate-1"},
            {"verdict", toString(report.overall())},
            {"base", {{"name", report.baseName}, {"provenance", toJson(report.baseProvenance)}}},
            {"head", {{"name", report.headName}, {"provenance", toJson(report.headProvenance)}}},
            {"counts",
             {{"pass", report.count(Verdict::Pass)},
              {"regression", report.count(Verdict::Regression)},
              {"changed", report.count(Verdict::Changed)},
              {"unknown", report.count(Verdict::Unknown)}}},
            {"detectable_by_pass", detectable},
            {"timings",
             {{"compared", report.timingsCompared},
              {"note", report.timingsCompared ? json() : json(report.timingsNote)}}},
            {"comparisons", comparisons}};
}

GateReport loadGateJson(const std::filesystem::path& file) {
    const json data = readJsonFile(file);
    if (!data.is_object() || data.value("format", "") != "glint-gate-1")
        throw InputError(file.string() + ": format is not glint-gate-1");
    // gateJson writes null for a number that is not finite.
    const auto number = [](const json& v) { return v.is_number() ? v.get<double>() : NAN; };
    const auto verdictNamed = [&](const std::string& name) {
        for (const Verdict v :
             {Verdict::Pass, Verdict::Regression, Verdict::Unknown, Verdict::Changed})
            if (name == toString(v))
                return v;
        throw InputError(file.string() + ": unknown verdict '" + name + "'");
    };
    GateReport report;
    try {
        report.baseName = data.at("base").value("name", "");
        report.headName = data.at("head").value("name", "");
        report.baseProvenance =
            provenanceFromJson(data["base"].value("provenance", json::object()));
        report.headProvenance =
            provenanceFromJson(data["head"].value("provenance", json::object()));
        const json timings = data.value("timings", json::object());
        report.timingsCompared = timings.value("compared", true);
        const json note = timings.value("note", json());
        report.timingsNote = note.is_string() ? note.get<std::string>() : std::string();
        for (const json& row : data.at("comparisons")) {
            Comparison c{.config = row.at("config").get<std::string>(),
                         .kind = row.at("kind").get<std::string>(),
                         .metric = row.at("metric").get<std::string>(),
                         .verdict = verdictNamed(row.at("verdict").get<std::string>())};
            c.improved = row.value("improved", false);
            c.base = number(row.value("base", json()));
            c.head = number(row.value("head", json()));
            c.ratio = number(row.value("ratio", json()));
            const json interval = row.value("interval", json::array({nullptr, nullptr}));
            c.low = number(interval.at(0));
            c.high = number(interval.at(1));
            c.pValue = number(row.value("p_value", json()));
            c.paired = row.value("paired", false);
            c.threshold = number(row.value("threshold", json()));
            const json detectable = row.value("detectable_slowdown", json());
            c.detectable = detectable == "unreachable" ? INFINITY : number(detectable);
            c.baseSamples = row.value("base_samples", 0);
            c.headSamples = row.value("head_samples", 0);
            c.note = row.value("note", "");
            report.comparisons.push_back(std::move(c));
        }
    } catch (const json::exception& e) {
        throw InputError(file.string() + ": malformed gate report: " + e.what());
    }
    return report;
}

std::string gateJUnit(const GateReport& report) {
    std::ostringstream out;
    // Unknown and changed are neither a pass nor a failure: skipped, with the reason.
    const int notDecided = report.count(Verdict::Unknown) + report.count(Verdict::Changed);
    out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
        << "<testsuites name=\"glint gate\" tests=\"" << report.comparisons.size()
        << "\" failures=\"" << report.count(Verdict::Regression) << "\" skipped=\"" << notDecided
        << "\">\n"
        << "  <testsuite name=\"glint gate\" tests=\"" << report.comparisons.size()
        << "\" failures=\"" << report.count(Verdict::Regression) << "\" skipped=\"" << notDecided
        << "\">\n";
    for (const Comparison& c : report.comparisons) {
        out << "    <testcase classname=\"" << xmlEscape(c.config) << "\" name=\""
            << xmlEscape(c.kind + ":" + c.metric) << "\">";
        const std::string detail = xmlEscape(change(c) + " " + values(c) + " " + c.note);
        if (c.verdict == Verdict::Regression)
            out << "<failure message=\"" << detail << "\"/>";
        else if (c.verdict == Verdict::Unknown || c.verdict == Verdict::Changed)
            out << "<skipped message=\"" << toString(c.verdict) << ": " << detail << "\"/>";
        out << "</testcase>\n";
    }
    out << "  </testsuite>\n</testsuites>\n";
    return out.str();
}

std::string gateMarkdown(const GateReport& report) {
    std::ostringstream out;
    const Verdict overall = report.overall();
    const char* icon = overall == Verdict::Pass         ? ":white_check_mark:"
                       : overall == Verdict::Regression ? ":x:"
                       : overall == Verdict::Changed    ? ":eyes:"
                                                        : ":grey_question:";
    out << "### glint perf gate " << icon << " " << summaryLine(report) << "\n\n"
        << "Base `" << report.baseProvenance.commit.substr(0, 12)
        << (report.baseProvenance.dirty ? "+dirty" : "") << "`, head `"
        << report.headProvenance.commit.substr(0, 12)
        << (report.headProvenance.dirty ? "+dirty" : "") << "` on " << report.headProvenance.device
        << " (" << report.headProvenance.deviceClass << ").\n\n";
    if (!report.timingsCompared)
        out << "**" << report.timingsNote << ".**\n\n";
    else
        out << detectableLines(report, "- ") << "\n";
    int shown = 0;
    for (const Comparison& c : report.comparisons) {
        if (c.verdict == Verdict::Pass)
            continue;
        if (shown++ == 0)
            out << "| verdict | configuration | metric | change [interval] | base -> head | note "
                   "|\n|---|---|---|---|---|---|\n";
        out << "| " << toString(c.verdict) << " | `" << c.config << "` | " << c.kind << ":"
            << c.metric << " | " << change(c) << " | " << values(c) << " | " << c.note << " |\n";
    }
    if (shown == 0)
        out << "Every comparison passed.\n";
    out << "\n<details><summary>All " << report.comparisons.size()
        << " comparisons</summary>\n\n```\n"
        << gateTable(report) << "```\n</details>\n";
    return out.str();
}

} // namespace glint::harness
