#include "pipeline/settings.hpp"

#include "core/error.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <iomanip>
#include <sstream>

namespace glint {

namespace {

const char* typeName(SettingType type) {
    switch (type) {
    case SettingType::Bool:
        return "bool";
    case SettingType::Int:
        return "int";
    case SettingType::Float:
        return "float";
    case SettingType::Choice:
        return "choice";
    }
    return "?";
}

std::string formatValue(const SettingDefinition& d, double value) {
    if (d.type == SettingType::Choice)
        return d.choices.at(static_cast<std::size_t>(value));
    std::ostringstream out;
    if (d.type == SettingType::Float)
        out << value;
    else
        out << static_cast<long long>(value);
    return out.str();
}

std::string choiceList(const SettingDefinition& d) {
    std::string list;
    for (const std::string& choice : d.choices)
        list += (list.empty() ? "" : "|") + choice;
    return list;
}

// A long list (debug.view's targets) would widen the whole table: its first entries and the count.
std::string choiceColumn(const SettingDefinition& d) {
    const std::string list = choiceList(d);
    constexpr std::size_t kWidest = 40;
    if (list.size() <= kWidest || d.choices.size() < 3)
        return list;
    return d.choices[0] + "|" + d.choices[1] + "|... (" + std::to_string(d.choices.size()) +
           " choices)";
}

} // namespace

SettingDefinition choiceSetting(std::string name, std::vector<std::string> choices,
                                std::size_t defaultIndex, std::string description) {
    const double last = static_cast<double>(choices.size()) - 1.0;
    return {
        std::move(name),        SettingType::Choice, static_cast<double>(defaultIndex), 0.0, last,
        std::move(description), std::move(choices)};
}

Settings::Settings(std::vector<SettingDefinition> definitions)
    : definitions_(std::move(definitions)) {
    for (const SettingDefinition& d : definitions_)
        values_[d.name] = d.defaultValue;
}

const SettingDefinition& Settings::definition(const std::string& key) const {
    for (const SettingDefinition& d : definitions_)
        if (d.name == key)
            return d;
    throw InputError("unknown setting '" + key + "' (see glint render --list-settings)");
}

void Settings::assign(const std::string& keyEqualsValue) {
    const auto equals = keyEqualsValue.find('=');
    if (equals == std::string::npos || equals == 0)
        throw InputError("setting '" + keyEqualsValue + "': expected key=value");
    const std::string key = keyEqualsValue.substr(0, equals);
    const std::string text = keyEqualsValue.substr(equals + 1);
    const SettingDefinition& d = definition(key);
    double value = 0.0;
    const char* begin = text.data();
    const char* end = text.data() + text.size();
    if (d.type == SettingType::Choice) {
        const auto found = std::find(d.choices.begin(), d.choices.end(), text);
        if (found == d.choices.end())
            throw InputError("setting '" + key + "': '" + text + "' is not one of " +
                             choiceList(d));
        value = static_cast<double>(found - d.choices.begin());
    } else if (d.type == SettingType::Bool && (text == "true" || text == "on")) {
        value = 1.0;
    } else if (d.type == SettingType::Bool && (text == "false" || text == "off")) {
        value = 0.0;
    } else {
        const auto [last, error] = std::from_chars(begin, end, value);
        if (text.empty() || error != std::errc() || last != end)
            throw InputError("setting '" + key + "': '" + text + "' is not a " + typeName(d.type));
    }
    set(key, value);
}

void Settings::set(const std::string& key, double value) {
    const SettingDefinition& d = definition(key);
    if (d.type != SettingType::Float && std::floor(value) != value)
        throw InputError("setting '" + key + "': " + typeName(d.type) + " expected, got " +
                         std::to_string(value));
    if (!(value >= d.minimum && value <= d.maximum))
        throw InputError(
            "setting '" + key + "': " +
            (d.type == SettingType::Choice ? std::to_string(value) : formatValue(d, value)) +
            " is out of range [" + formatValue(d, d.minimum) + ", " + formatValue(d, d.maximum) +
            "]");
    values_[key] = value;
}

double Settings::get(const std::string& key) const {
    definition(key);
    return values_.at(key);
}

const std::string& Settings::getChoice(const std::string& key) const {
    const SettingDefinition& d = definition(key);
    return d.choices.at(static_cast<std::size_t>(values_.at(key)));
}

nlohmann::json Settings::toJson() const {
    nlohmann::json json = nlohmann::json::object();
    for (const SettingDefinition& d : definitions_) {
        const double v = values_.at(d.name);
        if (d.type == SettingType::Bool)
            json[d.name] = v != 0.0;
        else if (d.type == SettingType::Int)
            json[d.name] = static_cast<long long>(v);
        else if (d.type == SettingType::Choice)
            json[d.name] = formatValue(d, v);
        else
            json[d.name] = v;
    }
    return json;
}

std::string Settings::describe() const {
    // Columns as wide as their widest entry plus two spaces, so long keys never run together.
    struct Row {
        std::string name, type, value, range, description;
    };
    std::vector<Row> rows = {{"name", "type", "default", "range", "description"}};
    for (const SettingDefinition& d : definitions_)
        rows.push_back({d.name, typeName(d.type), formatValue(d, d.defaultValue),
                        d.type == SettingType::Choice ? choiceColumn(d)
                                                      : "[" + formatValue(d, d.minimum) + ", " +
                                                            formatValue(d, d.maximum) + "]",
                        d.description});
    std::size_t widths[4] = {0, 0, 0, 0};
    for (const Row& row : rows) {
        const std::string* cells[4] = {&row.name, &row.type, &row.value, &row.range};
        for (int c = 0; c < 4; ++c)
            widths[c] = std::max(widths[c], cells[c]->size() + 2);
    }
    std::ostringstream out;
    for (const Row& row : rows) {
        const std::string* cells[4] = {&row.name, &row.type, &row.value, &row.range};
        for (int c = 0; c < 4; ++c)
            out << std::left << std::setw(static_cast<int>(widths[c])) << *cells[c];
        out << row.description << "\n";
    }
    return out.str();
}

} // namespace glint
