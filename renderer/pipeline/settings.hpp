#pragma once
// The settings registry: every tunable of the renderer is a named, typed key with a default, a
// range and a description. `glint render --set key=value` and sweep specs use the same keys;
// an unknown key or an out-of-range value is an InputError naming the key.

#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace glint {

// Choice: one of `choices` by name; stored as its index.
enum class SettingType { Bool, Int, Float, Choice };

struct SettingDefinition {
    std::string name;
    SettingType type;
    double defaultValue;
    double minimum;
    double maximum;
    std::string description;
    std::vector<std::string> choices{}; // Choice only; the range is [0, choices.size() - 1]
};

// A Choice setting: `choices[defaultIndex]` by default.
SettingDefinition choiceSetting(std::string name, std::vector<std::string> choices,
                                std::size_t defaultIndex, std::string description);

class Settings {
public:
    explicit Settings(std::vector<SettingDefinition> definitions);

    // Parses "key=value"; throws InputError for unknown keys, bad values or values out of range.
    void assign(const std::string& keyEqualsValue);
    void set(const std::string& key, double value);

    bool getBool(const std::string& key) const { return get(key) != 0.0; }
    int getInt(const std::string& key) const { return static_cast<int>(get(key)); }
    float getFloat(const std::string& key) const { return static_cast<float>(get(key)); }
    double get(const std::string& key) const;
    const std::string& getChoice(const std::string& key) const;

    const std::vector<SettingDefinition>& definitions() const { return definitions_; }
    nlohmann::json toJson() const; // {"key": value} with JSON types matching each setting's type
    std::string describe() const;  // table for --list-settings

private:
    const SettingDefinition& definition(const std::string& key) const;

    std::vector<SettingDefinition> definitions_;
    std::map<std::string, double> values_;
};

} // namespace glint
