#pragma once
// Validating access to JSON documents. A JsonNode is a value together with the file and the
// JSON path it came from, so that every problem is reported on one line as
// "<file>: <path>: <problem>", e.g. "scenes/a.json: materials[2].layers[0].roughness: 1.5 is out
// of range [0, 1]". All failures throw glint::InputError.

#include <cstdint>
#include <functional>
#include <glm/glm.hpp>
#include <limits>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace glint::scene {

inline constexpr float noLimit = std::numeric_limits<float>::max();

// Parses `text`, rejecting syntax errors and nesting deeper than 64 levels (deep documents would
// exhaust the stack of recursive consumers).
nlohmann::json parseJson(std::string_view text, const std::string& file);

class JsonNode {
public:
    JsonNode(const nlohmann::json& value, const std::string& file);

    const nlohmann::json& json() const { return *value_; }
    [[noreturn]] void fail(const std::string& problem) const;

    JsonNode member(std::string_view key) const; // the caller has checked that it exists
    std::vector<JsonNode> elements(std::size_t minCount = 0) const;
    // The elements of an array that must have exactly `count`, e.g. tuple(2, "numbers").
    std::vector<JsonNode> tuple(std::size_t count, const std::string& what) const;

    bool boolean() const;
    std::string string() const;
    float number() const;                     // finite
    float number(float min, float max) const; // max = noLimit: no upper bound
    float positive() const;                   // finite and > 0
    std::uint32_t integer(std::uint32_t min, std::uint32_t max) const;
    glm::vec3 vec3() const;
    glm::vec3 vec3(float min, float max) const; // each component in [min, max]
    glm::vec3 positiveVec3() const;
    glm::vec3 direction() const; // a vector of non-zero length, normalised
    std::vector<float> numbers(std::size_t count) const;

    // Dense arrays of tuples (mesh data), read without one JsonNode per element.
    std::vector<glm::vec2> vec2Array() const;
    std::vector<glm::vec3> vec3Array() const;
    std::vector<glm::uvec3> uvec3Array() const;

    // A string naming the type of a JSON value, for messages: "a number", "an object", ...
    static std::string describe(const nlohmann::json& value);

private:
    JsonNode(const nlohmann::json& value, std::shared_ptr<const std::string> file,
             std::string path);
    void expect(bool ok, std::string_view expected) const;
    std::vector<float> tuples(std::size_t width) const;
    glm::vec3 vec3Of(const std::function<float(const JsonNode&)>& component) const;
    std::string where() const; // "<file>: <path>"

    const nlohmann::json* value_;
    std::shared_ptr<const std::string> file_;
    std::string path_;
};

// Reads the members of a JSON object. Every key the reader asks for is a known key; finish()
// rejects the rest, so the allowed keys can depend on what was read (a layer's kind).
class JsonObject {
public:
    explicit JsonObject(const JsonNode& node);

    const JsonNode& node() const { return node_; }
    bool has(std::string_view key) const { return node_.json().contains(key); }
    JsonNode required(std::string_view key);
    std::optional<JsonNode> optional(std::string_view key);
    void finish() const; // throws on the first key that was never asked for

    // Optional members with their defaults.
    float number(std::string_view key, float min, float max, float fallback);
    glm::vec3 vec3(std::string_view key, float min, float max, const glm::vec3& fallback);
    bool boolean(std::string_view key, bool fallback);

private:
    JsonNode node_;
    std::vector<std::string> known_;
};

} // namespace glint::scene
