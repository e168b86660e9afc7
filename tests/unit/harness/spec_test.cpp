#include "core/error.hpp"
#include "harness/spec.hpp"
#include "harness_test_support.hpp"

#include <map>
#include <set>

namespace glint::harness {
namespace {

using nlohmann::json;
using testing::scratchDirectory;
using testing::testRegistry;

SweepSpec parse(const json& spec, const std::filesystem::path& path = "spec.json") {
    return parseSweepSpec(spec, path, testRegistry());
}

// The InputError message of parsing `spec`, or "" when it parsed.
std::string errorOf(const json& spec) {
    try {
        parse(spec, "scenes/sweeps/bad.json");
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

json base() {
    return {{"name", "t"}, {"scenes", {"cornell"}}, {"resolutions", {"64x36"}}};
}

TEST(SweepSpec, CartesianProductZipAndExclude) {
    json spec = base();
    spec["scenes"] = {"cornell", "glass"};
    spec["resolutions"] = {"64x36", {32, 18}};
    spec["axes"] = {{"shadows.rpp", {0.25, 1.0}}, {"shadows", {true, false}}};
    spec["zip"] = json::array({{{"ao.rpp", {1, 2, 4}}, {"ao.radius", {0.5, 1.0, 2.0}}}});
    spec["exclude"] = json::array({{{"scene", "glass"}, {"resolution", "32x18"}}});
    const SweepSpec s = parse(spec);
    // 2 scenes x 2 resolutions x (2 x 2 x 3) settings, minus glass at 32x18 (12).
    EXPECT_EQ(s.configs.size(), 2u * 2u * 12u - 12u);
    std::set<std::string> ids;
    for (const SweepConfig& c : s.configs) {
        ids.insert(c.id);
        EXPECT_FALSE(c.scene == "glass" && c.width == 32);
        ASSERT_EQ(c.overrides.size(), 4u);
        // Keys sort by name. Zipped keys step together: ao.rpp 1 <-> radius 0.5, 2 <-> 1.0, ...
        const std::map<std::string, std::string> pairs = {{"1", "0.5"}, {"2", "1.0"}, {"4", "2.0"}};
        EXPECT_EQ(pairs.at(c.overrides[3].value), c.overrides[2].value) << c.id;
    }
    EXPECT_EQ(ids.size(), s.configs.size()) << "ids must be unique";
    EXPECT_EQ(s.configs.front().id,
              "cornell-hybrid-64x36-shadows=1-shadows.rpp=0.25-ao.radius=0.5-ao.rpp=1");
}

TEST(SweepSpec, GroupsInheritAndOverride) {
    json spec = base();
    spec["frames"] = 4;
    spec["settings"] = {{"seed", 3}};
    spec["groups"] = json::array(
        {{{"name", "hybrid"}, {"axes", {{"ao.rpp", {1, 2}}}}},
         {{"name", "pt"}, {"mode", "pathtrace"}, {"frames", 2}, {"settings", {{"ao", false}}}}});
    const SweepSpec s = parse(spec);
    ASSERT_EQ(s.configs.size(), 3u);
    EXPECT_EQ(s.configs[0].group, "hybrid");
    EXPECT_EQ(s.configs[0].frames, 4);
    EXPECT_EQ(s.configs[2].mode, "pathtrace");
    EXPECT_EQ(s.configs[2].frames, 2);
    // seed from the top level, ao from the group; keys sort by name.
    ASSERT_EQ(s.configs[2].overrides.size(), 2u);
    EXPECT_EQ(s.configs[2].overrides[0].key, "ao");
    EXPECT_EQ(s.configs[2].overrides[0].value, "0");
    EXPECT_EQ(s.configs[2].overrides[1].key, "seed");
    EXPECT_EQ(s.configs[2].overrides[1].value, "3");
}

TEST(SweepSpec, ExactPatternsMarkConfigurations) {
    json spec = base();
    spec["axes"] = {{"ao", {0, 1}}};
    spec["exact"] = json::array({{{"ao", 0}}});
    const SweepSpec s = parse(spec);
    ASSERT_EQ(s.configs.size(), 2u);
    EXPECT_TRUE(s.configs[0].exact);
    EXPECT_FALSE(s.configs[1].exact);
}

// cornell at 64x36 and 32x18, with a store (dir/refs) that has 64x36 only.
json specWithStore(const std::filesystem::path& dir) {
    testing::writeJson(
        dir / "refs" / "manifest.json",
        {{"references",
          {{{"scene", "cornell"}, {"width", 64}, {"height", 36}, {"file", "cornell_64x36.exr"}}}}});
    json spec = base();
    spec["resolutions"] = {"64x36", "32x18"};
    spec["references"] = "refs";
    return spec;
}

TEST(SweepSpec, ReferencesComeFromTheStoreAtTheirResolutionOnly) {
    const auto dir = scratchDirectory();
    json spec = specWithStore(dir);
    const SweepSpec s = parse(spec, dir / "spec.json");
    ASSERT_EQ(s.configs.size(), 2u);
    ASSERT_TRUE(s.configs[0].reference.has_value());
    EXPECT_EQ(s.configs[0].reference->filename(), "cornell_64x36.exr");
    EXPECT_FALSE(s.configs[1].reference.has_value()) << "none committed at 32x18";
}

TEST(SweepSpec, ReferencesMissingFromTheStoreAreRenderedOnDemand) {
    const auto dir = scratchDirectory();
    json spec = specWithStore(dir);
    SweepSpec s = parse(spec, dir / "spec.json");
    ASSERT_EQ(s.configs.size(), 2u);
    EXPECT_FALSE(s.configs[0].referenceRender) << "the store has 64x36";
    ASSERT_TRUE(s.configs[1].referenceRender) << "a scored spec renders what its store lacks";
    EXPECT_EQ(s.configs[1].referenceRender->spp, 256u);
    EXPECT_EQ(s.configs[1].referenceRender->seed, 1u);

    spec["reference_render"] = {{"seconds", 2.5}, {"seed", 4}};
    s = parse(spec, dir / "spec.json");
    ASSERT_TRUE(s.configs[1].referenceRender);
    EXPECT_EQ(s.configs[1].referenceRender->seconds, 2.5);
    EXPECT_EQ(s.configs[1].referenceRender->seed, 4u);

    spec["reference_render"] = nullptr;
    EXPECT_FALSE(parse(spec, dir / "spec.json").configs[1].referenceRender) << "null: off";
    EXPECT_FALSE(parse(base()).configs[0].referenceRender) << "an unscored spec stays unscored";
    json none = base();
    none["scenes"] = json::array({{{"name", "cornell"}, {"reference", nullptr}}});
    none["reference_render"] = {{"spp", 64}};
    EXPECT_FALSE(parse(none).configs[0].referenceRender) << "a scene's \"reference\": null wins";
}

TEST(SweepSpec, ErrorsNameTheFilePathAndProblem) {
    const auto expectError = [](json spec, const std::string& path, const std::string& problem) {
        const std::string message = errorOf(spec);
        EXPECT_NE(message.find("scenes/sweeps/bad.json: "), std::string::npos) << message;
        EXPECT_NE(message.find(path), std::string::npos) << message;
        EXPECT_NE(message.find(problem), std::string::npos) << message;
    };
    json spec = base();
    spec["axes"] = {{"shadows.rpp", {1, 9}}};
    expectError(spec, "axes.shadows.rpp[1]", "shadows.rpp");
    spec = base();
    spec["axes"] = {{"no.such.key", {1}}};
    expectError(spec, "axes.no.such.key[0]", "no.such.key");
    spec = base();
    spec["resolutions"] = {"64by36"};
    expectError(spec, "resolutions[0]", "WxH");
    spec = base();
    spec["zip"] = json::array({{{"ao.rpp", {1, 2}}, {"ao.radius", {1.0}}}});
    expectError(spec, "zip[0].ao.rpp", "equal lengths");
    spec = base();
    spec["framez"] = 3;
    expectError(spec, "framez", "unknown key");
    spec = base();
    spec["groups"] = json::array({{{"mode", "raytrace"}}});
    expectError(spec, "groups[0].modes[0]", "hybrid");
    spec = base();
    spec["scenes"] = {"nonexistent_scene"};
    expectError(spec, "scenes[0]", "neither a built-in scene");
    spec = base();
    spec["repetitions"] = 0;
    expectError(spec, "repetitions", "integer >= 1");
    spec = base();
    spec["reference_render"] = {{"spp", 64}, {"seconds", 3}};
    expectError(spec, "reference_render", "exactly one of");
    spec = base();
    spec["reference_render"] = {{"spp", 64}, {"sed", 3}};
    expectError(spec, "reference_render.sed", "unknown key");
    spec = base();
    spec["reference_render"] = {{"spp", 2}};
    expectError(spec, "reference_render.spp", "integer >= 4");
    spec = base();
    spec["axes"] = {{"ao", {0}}};
    spec["zip"] = json::array({{{"ao", {1}}}});
    expectError(spec, "zip[0].ao", "more than one axis");
    spec = base();
    spec["exclude"] = json::array({{{"scene", "cornell"}}});
    expectError(spec, "(top level)", "no configuration");
    spec = base();
    spec.erase("scenes");
    expectError(spec, "scenes", "missing");
}

TEST(SweepSpec, MalformedFileIsAnInputErrorNamingIt) {
    const auto dir = scratchDirectory();
    std::ofstream(dir / "broken.json") << "{\"name\": ";
    try {
        loadSweepSpec(dir / "broken.json", testRegistry());
        FAIL() << "no error";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("broken.json: not valid JSON"), std::string::npos);
    }
    EXPECT_THROW(loadSweepSpec(dir / "missing.json", testRegistry()), InputError);
}

TEST(Sharding, EveryConfigurationInExactlyOneShard) {
    json spec = base();
    spec["scenes"] = {"cornell", "glass", "shiny"};
    spec["axes"] = {{"ao.rpp", {1, 2, 3, 4, 5, 6, 7}}};
    const SweepSpec s = parse(spec);
    ASSERT_EQ(s.configs.size(), 21u);
    for (int n = 1; n <= 6; ++n) {
        std::map<std::string, int> seen;
        std::size_t largest = 0, smallest = s.configs.size();
        for (int i = 1; i <= n; ++i) {
            const auto shard = selectConfigs(s.configs, {i, n}, "");
            largest = std::max(largest, shard.size());
            smallest = std::min(smallest, shard.size());
            for (const SweepConfig& c : shard)
                ++seen[c.id];
            // Deterministic: the same call gives the same shard.
            EXPECT_EQ(selectConfigs(s.configs, {i, n}, "").size(), shard.size());
        }
        EXPECT_EQ(seen.size(), s.configs.size()) << n << " shards";
        for (const auto& [id, count] : seen)
            EXPECT_EQ(count, 1) << id << " with " << n << " shards";
        EXPECT_LE(largest - smallest, 1u) << "balanced";
    }
    const auto filtered = selectConfigs(s.configs, {1, 1}, "glass.*ao.rpp=[12]$");
    EXPECT_EQ(filtered.size(), 2u);
    EXPECT_THROW(selectConfigs(s.configs, {1, 1}, "("), InputError);
}

TEST(Sharding, ParsesIOverN) {
    EXPECT_EQ(parseShard("2/3").index, 2);
    EXPECT_EQ(parseShard("2/3").count, 3);
    for (const char* bad : {"0/3", "4/3", "3", "a/b", "1/0", ""})
        EXPECT_THROW(parseShard(bad), InputError) << bad;
}

} // namespace
} // namespace glint::harness
