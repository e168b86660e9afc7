#include "harness/spec.hpp"

#include "core/error.hpp"
#include "scene/loader.hpp"

#include <algorithm>
#include <fstream>
#include <map>
#include <regex>
#include <set>

namespace glint::harness {

namespace {

using nlohmann::json;
namespace fs = std::filesystem;

const std::set<std::string> kTopLevelKeys = {
    "name",    "description", "references", "metrics",     "scenes",          "resolutions", "mode",
    "modes",   "frames",      "warmup",     "repetitions", "settings",        "axes",        "zip",
    "exclude", "exact",       "groups",     "gate",        "reference_render"};
const std::set<std::string> kGroupKeys = {
    "name",   "description", "scenes",   "resolutions", "mode", "modes",   "frames",
    "warmup", "repetitions", "settings", "axes",        "zip",  "exclude", "exact"};
const std::set<std::string> kMatchKeys = {"scene", "mode", "resolution"};

// Reports problems as "<file>: <json path>: <problem>".
class Reader {
public:
    explicit Reader(fs::path file)
        : file_(std::move(file)) {}

    [[noreturn]] void fail(const std::string& path, const std::string& problem) const {
        throw InputError(file_.string() + ": " + (path.empty() ? "(top level)" : path) + ": " +
                         problem);
    }

    void checkKeys(const json& object, const std::string& path,
                   const std::set<std::string>& allowed) const {
        if (!object.is_object())
            fail(path, "must be an object");
        for (const auto& [key, value] : object.items())
            if (!allowed.contains(key))
                fail(join(path, key), "unknown key (allowed: " + list(allowed) + ")");
    }

    int positiveInt(const json& value, const std::string& path, int minimum) const {
        if (!value.is_number_integer() || value.get<long long>() < minimum ||
            value.get<long long>() > 1000000)
            fail(path,
                 "must be an integer >= " + std::to_string(minimum) + ", got " + value.dump());
        return value.get<int>();
    }

    std::string string(const json& value, const std::string& path) const {
        if (!value.is_string() || value.get<std::string>().empty())
            fail(path, "must be a non-empty string, got " + value.dump());
        return value.get<std::string>();
    }

    static std::string join(const std::string& path, const std::string& key) {
        return path.empty() ? key : path + "." + key;
    }
    static std::string index(const std::string& path, std::size_t i) {
        return path + "[" + std::to_string(i) + "]";
    }
    static std::string list(const std::set<std::string>& names) {
        std::string text;
        for (const std::string& name : names)
            text += (text.empty() ? "" : ", ") + name;
        return text;
    }

    const fs::path& file() const { return file_; }

private:
    fs::path file_;
};

// The text of a setting value for `--set`: booleans as 0/1, numbers as JSON writes them,
// choices by name.
std::string valueText(const json& value) {
    if (value.is_boolean())
        return value.get<bool>() ? "1" : "0";
    if (value.is_string())
        return value.get<std::string>();
    return value.dump();
}

// Checks key=value against the registry, turning its message into one naming the spec.
Setting checkedSetting(const Reader& reader, const Settings& registry, const std::string& key,
                       const json& value, const std::string& path) {
    if (!value.is_number() && !value.is_boolean() && !value.is_string())
        reader.fail(path,
                    "setting values are numbers, booleans or choice names, got " + value.dump());
    Setting setting{key, valueText(value), value};
    Settings probe = registry;
    try {
        probe.assign(key + "=" + setting.value);
    } catch (const InputError& e) {
        reader.fail(path, e.what());
    }
    return setting;
}

struct Resolution {
    int width, height;
};

Resolution parseResolution(const Reader& reader, const json& value, const std::string& path) {
    int width = 0, height = 0;
    if (value.is_string()) {
        const std::string text = value.get<std::string>();
        std::smatch match;
        static const std::regex pattern(R"(^([0-9]{1,5})x([0-9]{1,5})$)");
        if (std::regex_match(text, match, pattern)) {
            width = std::stoi(match[1]);
            height = std::stoi(match[2]);
        }
    } else if (value.is_array() && value.size() == 2 && value[0].is_number_integer() &&
               value[1].is_number_integer()) {
        width = value[0].get<int>();
        height = value[1].get<int>();
    }
    if (width < 1 || height < 1 || width > 16384 || height > 16384)
        reader.fail(path, "a resolution is \"WxH\" or [W, H] with sides in [1, 16384], got " +
                              value.dump());
    return {width, height};
}

struct SceneEntry {
    std::string name;
    std::string argument;
    std::optional<fs::path> reference; // explicit reference file
    bool explicitNone = false;         // "reference": null
};

// An axis: one or more keys whose values step together (a plain axis has one key).
struct Axis {
    std::vector<std::string> keys;
    std::vector<std::vector<Setting>> steps;
};

// The fields of one group after inheriting the top level.
struct GroupFields {
    json scenes, resolutions, modes, frames, warmup, repetitions, exact;
    json settings = json::object();
    json axes = json::object();
    json zip = json::array();
    json exclude = json::array();
    std::string prefix; // JSON path of the group ("" or groups[i])
};

class Expander {
public:
    Expander(const Reader& reader, const Settings& registry, fs::path specDirectory,
             fs::path referenceStore, std::optional<ReferenceRender> referenceRender)
        : reader_(reader)
        , registry_(registry)
        , specDirectory_(std::move(specDirectory))
        , referenceStore_(std::move(referenceStore))
        , referenceRender_(referenceRender) {
        loadManifest();
    }

    void expand(const GroupFields& fields, const std::string& groupName,
                std::vector<SweepConfig>& out) {
        const std::string& p = fields.prefix;
        const auto where = [&](const char* key) { return Reader::join(p, key); };
        if (fields.scenes.is_null())
            reader_.fail(where("scenes"), "missing: list at least one scene");
        if (fields.resolutions.is_null())
            reader_.fail(where("resolutions"), "missing: list at least one resolution");
        const std::vector<SceneEntry> scenes = parseScenes(fields.scenes, where("scenes"));
        std::vector<Resolution> resolutions;
        for (std::size_t i = 0; i < arrayOf(fields.resolutions, where("resolutions")).size(); ++i)
            resolutions.push_back(parseResolution(reader_, fields.resolutions[i],
                                                  Reader::index(where("resolutions"), i)));
        std::vector<std::string> modes;
        const json modeList = fields.modes.is_null() ? json::array({"hybrid"}) : fields.modes;
        for (std::size_t i = 0; i < arrayOf(modeList, where("modes")).size(); ++i) {
            const std::string mode = reader_.string(modeList[i], Reader::index(where("modes"), i));
            if (mode != "hybrid" && mode != "pathtrace")
                reader_.fail(Reader::index(where("modes"), i),
                             "mode must be \"hybrid\" or \"pathtrace\", got \"" + mode + "\"");
            modes.push_back(mode);
        }
        const int frames =
            fields.frames.is_null() ? 8 : reader_.positiveInt(fields.frames, where("frames"), 1);
        const int warmup =
            fields.warmup.is_null() ? 2 : reader_.positiveInt(fields.warmup, where("warmup"), 0);
        const int repetitions =
            fields.repetitions.is_null()
                ? 3
                : reader_.positiveInt(fields.repetitions, where("repetitions"), 1);

        std::vector<Setting> fixed;
        for (const auto& [key, value] : fields.settings.items())
            fixed.push_back(checkedSetting(reader_, registry_, key, value,
                                           Reader::join(where("settings"), key)));
        std::vector<Axis> axes = parseAxes(fields);
        const std::vector<std::vector<Setting>> combinations = cartesian(axes);

        for (const SceneEntry& scene : scenes)
            for (const Resolution& resolution : resolutions)
                for (const std::string& mode : modes)
                    for (const std::vector<Setting>& combination : combinations) {
                        SweepConfig config;
                        config.group = groupName;
                        config.scene = scene.name;
                        config.sceneArgument = scene.argument;
                        config.mode = mode;
                        config.width = resolution.width;
                        config.height = resolution.height;
                        config.overrides = fixed;
                        for (const Setting& s : combination) {
                            std::erase_if(config.overrides,
                                          [&](const Setting& f) { return f.key == s.key; });
                            config.overrides.push_back(s);
                        }
                        config.frames = frames;
                        config.warmup = warmup;
                        config.repetitions = repetitions;
                        if (excluded(fields, config))
                            continue;
                        config.exact = isExact(fields, config);
                        config.reference = referenceFor(scene, resolution);
                        if (!config.reference && !scene.explicitNone)
                            config.referenceRender = referenceRender_;
                        config.id = configId(config);
                        out.push_back(std::move(config));
                    }
    }

private:
    const json& arrayOf(const json& value, const std::string& path) const {
        if (!value.is_array() || value.empty())
            reader_.fail(path, "must be a non-empty array");
        return value;
    }

    std::vector<SceneEntry> parseScenes(const json& list, const std::string& path) const {
        std::vector<SceneEntry> scenes;
        const auto builtins = scene::builtinSceneNames();
        for (std::size_t i = 0; i < arrayOf(list, path).size(); ++i) {
            const std::string where = Reader::index(path, i);
            SceneEntry entry;
            const json& item = list[i];
            if (item.is_object()) {
                reader_.checkKeys(item, where, {"name", "reference"});
                if (!item.contains("name"))
                    reader_.fail(where, "a scene object needs \"name\"");
                entry.name = reader_.string(item["name"], Reader::join(where, "name"));
                if (item.contains("reference")) {
                    if (item["reference"].is_null())
                        entry.explicitNone = true;
                    else {
                        const fs::path file =
                            specDirectory_ /
                            reader_.string(item["reference"], Reader::join(where, "reference"));
                        if (!fs::is_regular_file(file))
                            reader_.fail(Reader::join(where, "reference"),
                                         "reference file " + file.string() + " does not exist");
                        entry.reference = file.lexically_normal();
                    }
                }
            } else {
                entry.name = reader_.string(item, where);
            }
            if (std::find(builtins.begin(), builtins.end(), entry.name) != builtins.end()) {
                entry.argument = entry.name;
            } else {
                const fs::path file = specDirectory_ / entry.name;
                if (!fs::is_regular_file(file))
                    reader_.fail(where, "\"" + entry.name +
                                            "\" is neither a built-in scene nor a scene file "
                                            "(relative paths start at the spec's folder)");
                entry.argument = fs::absolute(file).lexically_normal().string();
            }
            scenes.push_back(std::move(entry));
        }
        return scenes;
    }

    std::vector<Axis> parseAxes(const GroupFields& fields) const {
        std::vector<Axis> axes;
        std::set<std::string> seen;
        const auto claim = [&](const std::string& key, const std::string& path) {
            if (!seen.insert(key).second)
                reader_.fail(path, "key \"" + key + "\" appears in more than one axis");
        };
        const std::string axesPath = Reader::join(fields.prefix, "axes");
        if (!fields.axes.is_object())
            reader_.fail(axesPath, "must be an object {key: [values]}");
        for (const auto& [key, values] : fields.axes.items()) {
            const std::string where = Reader::join(axesPath, key);
            claim(key, where);
            Axis axis{{key}, {}};
            for (std::size_t i = 0; i < arrayOf(values, where).size(); ++i)
                axis.steps.push_back(
                    {checkedSetting(reader_, registry_, key, values[i], Reader::index(where, i))});
            axes.push_back(std::move(axis));
        }
        const std::string zipPath = Reader::join(fields.prefix, "zip");
        if (!fields.zip.is_array())
            reader_.fail(zipPath, "must be an array of {key: [values]} groups");
        for (std::size_t g = 0; g < fields.zip.size(); ++g) {
            const std::string groupPath = Reader::index(zipPath, g);
            const json& group = fields.zip[g];
            if (!group.is_object() || group.empty())
                reader_.fail(groupPath, "a zip group is a non-empty object {key: [values]}");
            Axis axis;
            std::size_t length = 0;
            for (const auto& [key, values] : group.items()) {
                const std::string where = Reader::join(groupPath, key);
                claim(key, where);
                arrayOf(values, where);
                if (axis.keys.empty())
                    length = values.size();
                else if (values.size() != length)
                    reader_.fail(where, "zipped lists must have equal lengths (" +
                                            std::to_string(values.size()) + " vs " +
                                            std::to_string(length) + ")");
                axis.keys.push_back(key);
            }
            axis.steps.resize(length);
            for (const std::string& key : axis.keys)
                for (std::size_t i = 0; i < length; ++i)
                    axis.steps[i].push_back(
                        checkedSetting(reader_, registry_, key, group[key][i],
                                       Reader::index(Reader::join(groupPath, key), i)));
            axes.push_back(std::move(axis));
        }
        return axes;
    }

    static std::vector<std::vector<Setting>> cartesian(const std::vector<Axis>& axes) {
        std::vector<std::vector<Setting>> result = {{}};
        for (const Axis& axis : axes) {
            std::vector<std::vector<Setting>> next;
            for (const auto& prefix : result)
                for (const auto& step : axis.steps) {
                    auto combined = prefix;
                    combined.insert(combined.end(), step.begin(), step.end());
                    next.push_back(std::move(combined));
                }
            result = std::move(next);
        }
        return result;
    }

    // A pattern matches when each of its keys matches: scene, mode, resolution ("WxH") or a
    // setting key compared by value.
    bool matches(const json& pattern, const std::string& path, const SweepConfig& config) const {
        if (!pattern.is_object() || pattern.empty())
            reader_.fail(path, "a match pattern is a non-empty object {key: value}");
        for (const auto& [key, value] : pattern.items()) {
            const std::string where = Reader::join(path, key);
            if (kMatchKeys.contains(key)) {
                const std::string text = reader_.string(value, where);
                const std::string actual = key == "scene"  ? config.scene
                                           : key == "mode" ? config.mode
                                                           : std::to_string(config.width) + "x" +
                                                                 std::to_string(config.height);
                if (text != actual)
                    return false;
                continue;
            }
            const Setting wanted = checkedSetting(reader_, registry_, key, value, where);
            const auto it = std::find_if(config.overrides.begin(), config.overrides.end(),
                                         [&](const Setting& s) { return s.key == key; });
            Settings actual = registry_;
            if (it != config.overrides.end())
                actual.assign(it->key + "=" + it->value);
            Settings target = registry_;
            target.assign(wanted.key + "=" + wanted.value);
            if (actual.get(key) != target.get(key))
                return false;
        }
        return true;
    }

    bool excluded(const GroupFields& fields, const SweepConfig& config) const {
        const std::string path = Reader::join(fields.prefix, "exclude");
        if (!fields.exclude.is_array())
            reader_.fail(path, "must be an array of match patterns");
        for (std::size_t i = 0; i < fields.exclude.size(); ++i)
            if (matches(fields.exclude[i], Reader::index(path, i), config))
                return true;
        return false;
    }

    bool isExact(const GroupFields& fields, const SweepConfig& config) const {
        const std::string path = Reader::join(fields.prefix, "exact");
        if (fields.exact.is_null())
            return false;
        if (fields.exact.is_boolean())
            return fields.exact.get<bool>();
        if (!fields.exact.is_array())
            reader_.fail(path, "must be true, false or an array of match patterns");
        for (std::size_t i = 0; i < fields.exact.size(); ++i)
            if (matches(fields.exact[i], Reader::index(path, i), config))
                return true;
        return false;
    }

    void loadManifest() {
        if (referenceStore_.empty())
            return;
        const fs::path manifest = referenceStore_ / "manifest.json";
        std::ifstream in(manifest);
        if (!in)
            reader_.fail("references", "no reference store at " + referenceStore_.string() +
                                           " (missing " + manifest.string() + ")");
        try {
            const json data = json::parse(in);
            for (const json& entry : data.at("references"))
                manifest_[{entry.at("scene").get<std::string>(), entry.at("width").get<int>(),
                           entry.at("height").get<int>()}] =
                    referenceStore_ / entry.at("file").get<std::string>();
        } catch (const json::exception& e) {
            throw InputError(manifest.string() + ": malformed reference manifest: " + e.what());
        }
    }

    std::optional<fs::path> referenceFor(const SceneEntry& scene, const Resolution& r) const {
        if (scene.explicitNone)
            return std::nullopt;
        if (scene.reference)
            return scene.reference;
        const auto it = manifest_.find({scene.name, r.width, r.height});
        if (it == manifest_.end())
            return std::nullopt;
        return it->second.lexically_normal();
    }

    static std::string configId(const SweepConfig& config) {
        std::string id = fs::path(config.scene).stem().string() + "-" + config.mode + "-" +
                         std::to_string(config.width) + "x" + std::to_string(config.height);
        for (const Setting& s : config.overrides)
            id += "-" + s.key + "=" + s.value;
        return safeName(id);
    }

    const Reader& reader_;
    const Settings& registry_;
    fs::path specDirectory_;
    fs::path referenceStore_;
    std::optional<ReferenceRender> referenceRender_;
    std::map<std::tuple<std::string, int, int>, fs::path> manifest_;
};

// "reference_render": {"spp": N | "seconds": S, "seed": K}. Absent: on with the defaults when
// the spec has a reference store (it is scored), off otherwise; null: off.
std::optional<ReferenceRender> parseReferenceRender(const Reader& reader, const json& spec,
                                                    bool scored) {
    if (!spec.contains("reference_render"))
        return scored ? std::optional(ReferenceRender{}) : std::nullopt;
    const json& value = spec["reference_render"];
    if (value.is_null())
        return std::nullopt;
    reader.checkKeys(value, "reference_render", {"spp", "seconds", "seed"});
    if (value.contains("spp") == value.contains("seconds"))
        reader.fail("reference_render", "give exactly one of \"spp\" and \"seconds\"");
    ReferenceRender render;
    if (value.contains("spp"))
        render.spp =
            static_cast<std::uint32_t>(reader.positiveInt(value["spp"], "reference_render.spp", 4));
    if (value.contains("seconds")) {
        if (!value["seconds"].is_number() || !(value["seconds"].get<double>() > 0.0) ||
            value["seconds"].get<double>() > 86400.0)
            reader.fail("reference_render.seconds",
                        "must be a number of seconds in (0, 86400], got " +
                            value["seconds"].dump());
        render.seconds = value["seconds"].get<double>();
    }
    if (value.contains("seed"))
        render.seed = static_cast<std::uint32_t>(
            reader.positiveInt(value["seed"], "reference_render.seed", 0));
    return render;
}

GroupFields inherit(const json& top, const json& group, const std::string& prefix) {
    GroupFields fields;
    fields.prefix = prefix;
    const auto pick = [&](const char* key) {
        if (group.contains(key))
            return group[key];
        return top.contains(key) ? top[key] : json();
    };
    fields.scenes = pick("scenes");
    fields.resolutions = pick("resolutions");
    fields.modes = group.contains("mode")    ? json::array({group["mode"]})
                   : group.contains("modes") ? group["modes"]
                   : top.contains("mode")    ? json::array({top["mode"]})
                                             : pick("modes");
    fields.frames = pick("frames");
    fields.warmup = pick("warmup");
    fields.repetitions = pick("repetitions");
    fields.exact = pick("exact");
    if (top.contains("settings"))
        fields.settings = top["settings"];
    if (group.contains("settings")) {
        if (!group["settings"].is_object() || !fields.settings.is_object())
            return fields; // reported by the expander with its path
        for (const auto& [key, value] : group["settings"].items())
            fields.settings[key] = value;
    }
    fields.axes = pick("axes");
    if (fields.axes.is_null())
        fields.axes = json::object();
    fields.zip = pick("zip");
    if (fields.zip.is_null())
        fields.zip = json::array();
    for (const json* source : {&top, &group})
        if (source->contains("exclude") && (*source)["exclude"].is_array())
            for (const json& pattern : (*source)["exclude"])
                fields.exclude.push_back(pattern);
    return fields;
}

} // namespace

const std::vector<std::string>& knownMetrics() {
    static const std::vector<std::string> metrics = {"flip", "flip_hdr",     "relmse",   "psnr",
                                                     "ssim", "welch_reject", "mean_bias"};
    return metrics;
}

SweepSpec parseSweepSpec(const json& spec, const fs::path& path, const Settings& settings) {
    const Reader reader(path);
    reader.checkKeys(spec, "", kTopLevelKeys);
    SweepSpec result;
    result.path = path;
    result.json = spec;
    if (!spec.contains("name"))
        reader.fail("name", "missing: a spec needs a name");
    result.name = reader.string(spec["name"], "name");
    if (safeName(result.name) != result.name)
        reader.fail("name", "use letters, digits and . _ - only");
    for (const char* key : {"settings", "axes"})
        if (spec.contains(key) && !spec[key].is_object())
            reader.fail(key, "must be an object");
    for (const char* key : {"exclude", "zip"})
        if (spec.contains(key) && !spec[key].is_array())
            reader.fail(key, "must be an array");

    const json metrics = spec.value("metrics", json::array({"flip", "relmse"}));
    if (!metrics.is_array())
        reader.fail("metrics", "must be an array of metric names");
    for (std::size_t i = 0; i < metrics.size(); ++i) {
        const std::string name = reader.string(metrics[i], Reader::index("metrics", i));
        const auto& known = knownMetrics();
        if (std::find(known.begin(), known.end(), name) == known.end())
            reader.fail(Reader::index("metrics", i), "unknown metric \"" + name + "\"");
        result.metrics.push_back(name);
    }

    const fs::path directory = path.parent_path().empty() ? fs::path(".") : path.parent_path();
    fs::path store;
    if (spec.contains("references") && !spec["references"].is_null())
        store = directory / reader.string(spec["references"], "references");
    Expander expander(reader, settings, directory, store,
                      parseReferenceRender(reader, spec, !store.empty()));

    if (spec.contains("groups")) {
        const json& groups = spec["groups"];
        if (!groups.is_array() || groups.empty())
            reader.fail("groups", "must be a non-empty array of groups");
        std::set<std::string> names;
        for (std::size_t i = 0; i < groups.size(); ++i) {
            const std::string prefix = Reader::index("groups", i);
            reader.checkKeys(groups[i], prefix, kGroupKeys);
            const std::string name =
                groups[i].contains("name")
                    ? reader.string(groups[i]["name"], Reader::join(prefix, "name"))
                    : "group" + std::to_string(i + 1);
            if (!names.insert(name).second)
                reader.fail(Reader::join(prefix, "name"), "duplicate group name \"" + name + "\"");
            if (groups[i].contains("settings") && !groups[i]["settings"].is_object())
                reader.fail(Reader::join(prefix, "settings"), "must be an object");
            expander.expand(inherit(spec, groups[i], prefix), name, result.configs);
        }
    } else {
        expander.expand(inherit(spec, json::object(), ""), "", result.configs);
    }

    if (result.configs.empty())
        reader.fail("", "the spec expands to no configuration (everything excluded?)");
    std::map<std::string, std::size_t> seen;
    for (std::size_t i = 0; i < result.configs.size(); ++i)
        if (!seen.emplace(result.configs[i].id, i).second)
            reader.fail(result.configs[i].group.empty() ? "" : "groups",
                        "configuration " + result.configs[i].id +
                            " appears twice (overlapping groups or repeated axis values)");
    return result;
}

SweepSpec loadSweepSpec(const fs::path& path, const Settings& settings) {
    std::ifstream in(path);
    if (!in)
        throw InputError(path.string() + ": cannot open the sweep spec");
    json spec;
    try {
        spec = json::parse(in);
    } catch (const json::parse_error& e) {
        throw InputError(path.string() + ": not valid JSON: " + e.what());
    }
    return parseSweepSpec(spec, path, settings);
}

Shard parseShard(const std::string& text) {
    static const std::regex pattern(R"(^([0-9]{1,4})/([0-9]{1,4})$)");
    std::smatch match;
    if (std::regex_match(text, match, pattern)) {
        const Shard shard{std::stoi(match[1]), std::stoi(match[2])};
        if (shard.count >= 1 && shard.index >= 1 && shard.index <= shard.count)
            return shard;
    }
    throw InputError("--shard must be i/N with 1 <= i <= N, got \"" + text + "\"");
}

std::string toString(const Shard& shard) {
    return std::to_string(shard.index) + "/" + std::to_string(shard.count);
}

std::vector<SweepConfig> selectConfigs(const std::vector<SweepConfig>& configs, const Shard& shard,
                                       const std::string& filter) {
    std::optional<std::regex> pattern;
    if (!filter.empty()) {
        try {
            pattern.emplace(filter);
        } catch (const std::regex_error& e) {
            throw InputError("--filter \"" + filter + "\" is not a valid regex: " + e.what());
        }
    }
    std::vector<SweepConfig> selected;
    for (std::size_t i = 0; i < configs.size(); ++i) {
        if (static_cast<int>(i % static_cast<std::size_t>(shard.count)) != shard.index - 1)
            continue;
        if (pattern && !std::regex_search(configs[i].id, *pattern))
            continue;
        selected.push_back(configs[i]);
    }
    return selected;
}

std::string safeName(const std::string& text) {
    std::string out = text;
    for (char& c : out) {
        const bool keep = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') ||
                          (c >= '0' && c <= '9') || c == '.' || c == '=' || c == '_' || c == '+' ||
                          c == '-';
        if (!keep)
            c = '_';
    }
    return out;
}

} // namespace glint::harness
