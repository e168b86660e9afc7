#include "scene/json_reader.hpp"

#include "core/error.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace glint::scene {

using Json = nlohmann::json;

namespace {

constexpr int maxJsonDepth = 64;

std::string formatNumber(double value) {
    char text[32];
    std::snprintf(text, sizeof text, "%g", value);
    return text;
}

std::string range(double min, double max) {
    if (max >= noLimit)
        return "(must be at least " + formatNumber(min) + ")";
    return "[" + formatNumber(min) + ", " + formatNumber(max) + "]";
}

// nlohmann's messages start with "[json.exception.parse_error.101] "; the id helps nobody.
std::string withoutExceptionId(const std::string& message) {
    const std::size_t end = message.find("] ");
    return message.starts_with("[json.exception") && end != std::string::npos
               ? message.substr(end + 2)
               : message;
}

} // namespace

Json parseJson(std::string_view text, const std::string& file) {
    const Json::parser_callback_t limitDepth = [&file](int depth, Json::parse_event_t, Json&) {
        if (depth > maxJsonDepth)
            throw InputError(file + ": JSON nested deeper than " + std::to_string(maxJsonDepth) +
                             " levels");
        return true;
    };
    try {
        return Json::parse(text.begin(), text.end(), limitDepth);
    } catch (const Json::exception& e) {
        throw InputError(file + ": invalid JSON: " + withoutExceptionId(e.what()));
    }
}

JsonNode::JsonNode(const Json& value, const std::string& file)
    : JsonNode(value, std::make_shared<const std::string>(file), "") {}

JsonNode::JsonNode(const Json& value, std::shared_ptr<const std::string> file, std::string path)
    : value_(&value)
    , file_(std::move(file))
    , path_(std::move(path)) {}

std::string JsonNode::where() const {
    return *file_ + ": " + (path_.empty() ? std::string("top level") : path_);
}

void JsonNode::fail(const std::string& problem) const {
    throw InputError(where() + ": " + problem);
}

std::string JsonNode::describe(const Json& value) {
    switch (value.type()) {
    case Json::value_t::object:
        return "an object";
    case Json::value_t::array:
        return "an array";
    case Json::value_t::string:
        return "a string";
    case Json::value_t::boolean:
        return "a boolean";
    case Json::value_t::null:
        return "null";
    default:
        return "a number";
    }
}

void JsonNode::expect(bool ok, std::string_view expected) const {
    if (!ok)
        fail("expected " + std::string(expected) + ", got " + describe(*value_));
}

JsonNode JsonNode::member(std::string_view key) const {
    const std::string name(key);
    return JsonNode(value_->at(name), file_, path_.empty() ? name : path_ + "." + name);
}

std::vector<JsonNode> JsonNode::elements(std::size_t minCount) const {
    expect(value_->is_array(), "an array");
    if (value_->size() < minCount)
        fail("expected at least " + std::to_string(minCount) + " elements, got " +
             std::to_string(value_->size()));
    std::vector<JsonNode> result;
    result.reserve(value_->size());
    for (std::size_t i = 0; i < value_->size(); ++i)
        result.push_back(JsonNode((*value_)[i], file_, path_ + "[" + std::to_string(i) + "]"));
    return result;
}

bool JsonNode::boolean() const {
    expect(value_->is_boolean(), "a boolean");
    return value_->get<bool>();
}

std::string JsonNode::string() const {
    expect(value_->is_string(), "a string");
    return value_->get<std::string>();
}

float JsonNode::number() const {
    expect(value_->is_number(), "a number");
    const double value = value_->get<double>();
    if (!std::isfinite(static_cast<float>(value)))
        fail(formatNumber(value) + " does not fit a 32-bit float");
    return static_cast<float>(value);
}

float JsonNode::number(float min, float max) const {
    const float value = number();
    if (!(value >= min && value <= max))
        fail(formatNumber(value) + " is out of range " + range(min, max));
    return value;
}

float JsonNode::positive() const {
    const float value = number();
    if (!(value > 0.0f))
        fail(formatNumber(value) + " is out of range (must be greater than 0)");
    return value;
}

std::uint32_t JsonNode::integer(std::uint32_t min, std::uint32_t max) const {
    expect(value_->is_number_integer(), "an integer");
    const bool isNegative = !value_->is_number_unsigned() && value_->get<std::int64_t>() < 0;
    const auto value = isNegative ? 0 : value_->get<std::uint64_t>();
    if (isNegative || value < min || value > max)
        fail(value_->dump() + " is out of range [" + std::to_string(min) + ", " +
             std::to_string(max) + "]");
    return static_cast<std::uint32_t>(value);
}

std::vector<JsonNode> JsonNode::tuple(std::size_t count, const std::string& what) const {
    const std::string expected = "an array of " + std::to_string(count) + " " + what;
    expect(value_->is_array(), expected);
    if (value_->size() != count)
        fail("expected " + expected + ", got " + std::to_string(value_->size()) + " elements");
    return elements();
}

std::vector<float> JsonNode::numbers(std::size_t count) const {
    std::vector<float> result;
    for (const JsonNode& element : tuple(count, "numbers"))
        result.push_back(element.number());
    return result;
}

glm::vec3 JsonNode::vec3Of(const std::function<float(const JsonNode&)>& component) const {
    const std::vector<JsonNode> xyz = tuple(3, "numbers");
    return {component(xyz[0]), component(xyz[1]), component(xyz[2])};
}

glm::vec3 JsonNode::vec3() const {
    return vec3(-noLimit, noLimit);
}

glm::vec3 JsonNode::vec3(float min, float max) const {
    return vec3Of([min, max](const JsonNode& component) { return component.number(min, max); });
}

glm::vec3 JsonNode::positiveVec3() const {
    return vec3Of([](const JsonNode& component) { return component.positive(); });
}

glm::vec3 JsonNode::direction() const {
    const glm::vec3 v = vec3();
    if (!(glm::length(v) > 0.0f))
        fail("the direction has zero length");
    return std::abs(glm::length(v) - 1.0f) <= 1e-6f ? v : glm::normalize(v);
}

std::vector<float> JsonNode::tuples(std::size_t width) const {
    expect(value_->is_array(), "an array");
    std::vector<float> flat;
    flat.reserve(value_->size() * width);
    for (std::size_t i = 0; i < value_->size(); ++i) {
        const Json& tuple = (*value_)[i];
        const auto fitsFloat = [](const Json& v) {
            return v.is_number() && std::isfinite(v.get<float>());
        };
        if (tuple.is_array() && tuple.size() == width &&
            std::all_of(tuple.begin(), tuple.end(), fitsFloat)) {
            for (const Json& v : tuple)
                flat.push_back(v.get<float>());
            continue;
        }
        // The slow path names the offending element.
        elements()[i].numbers(width);
    }
    return flat;
}

std::vector<glm::vec2> JsonNode::vec2Array() const {
    const std::vector<float> flat = tuples(2);
    std::vector<glm::vec2> result(flat.size() / 2);
    for (std::size_t i = 0; i < result.size(); ++i)
        result[i] = {flat[2 * i], flat[2 * i + 1]};
    return result;
}

std::vector<glm::vec3> JsonNode::vec3Array() const {
    const std::vector<float> flat = tuples(3);
    std::vector<glm::vec3> result(flat.size() / 3);
    for (std::size_t i = 0; i < result.size(); ++i)
        result[i] = {flat[3 * i], flat[3 * i + 1], flat[3 * i + 2]};
    return result;
}

std::vector<glm::uvec3> JsonNode::uvec3Array() const {
    expect(value_->is_array(), "an array");
    std::vector<glm::uvec3> result(value_->size());
    for (std::size_t i = 0; i < result.size(); ++i) {
        const Json& tuple = (*value_)[i];
        const bool fast = tuple.is_array() && tuple.size() == 3 &&
                          std::all_of(tuple.begin(), tuple.end(), [](const Json& v) {
                              return v.is_number_unsigned() && v.get<std::uint64_t>() <= UINT32_MAX;
                          });
        if (!fast) // the slow path names the offending element
            for (const JsonNode& corner : elements()[i].tuple(3, "vertex indices"))
                corner.integer(0, UINT32_MAX);
        result[i] = {tuple[0].get<std::uint32_t>(), tuple[1].get<std::uint32_t>(),
                     tuple[2].get<std::uint32_t>()};
    }
    return result;
}

JsonObject::JsonObject(const JsonNode& node)
    : node_(node) {
    if (!node.json().is_object())
        node.fail("expected an object, got " + JsonNode::describe(node.json()));
}

JsonNode JsonObject::required(std::string_view key) {
    if (!has(key))
        node_.fail("missing required key '" + std::string(key) + "'");
    return *optional(key);
}

std::optional<JsonNode> JsonObject::optional(std::string_view key) {
    if (std::find(known_.begin(), known_.end(), key) == known_.end())
        known_.emplace_back(key);
    if (!has(key))
        return std::nullopt;
    return node_.member(key);
}

float JsonObject::number(std::string_view key, float min, float max, float fallback) {
    const auto value = optional(key);
    return value ? value->number(min, max) : fallback;
}

glm::vec3 JsonObject::vec3(std::string_view key, float min, float max, const glm::vec3& fallback) {
    const auto value = optional(key);
    return value ? value->vec3(min, max) : fallback;
}

bool JsonObject::boolean(std::string_view key, bool fallback) {
    const auto value = optional(key);
    return value ? value->boolean() : fallback;
}

void JsonObject::finish() const {
    for (const auto& [key, value] : node_.json().items()) {
        if (std::find(known_.begin(), known_.end(), key) != known_.end())
            continue;
        std::string allowed;
        for (const std::string& name : known_)
            allowed += (allowed.empty() ? "" : ", ") + name;
        node_.fail("unknown key '" + key + "'" +
                   (allowed.empty() ? std::string() : " (allowed: " + allowed + ")"));
    }
}

} // namespace glint::scene
