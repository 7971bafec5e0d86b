// Reading a JSON scene with errors that point into the file: every value knows its path, every
// key is marked when read, and a key never read is reported (pbrt's unused-parameter check).
// In: the text of a JSON file. Out: typed values, or an InputError with file:line:col and path.
#pragma once

#include <cstdint>
#include <memory>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <variant>
#include <vector>

#include "core/error.h"
#include "core/limits.h"
#include "core/types.h"

namespace illum {

/// A parsed JSON file, kept with its text so that a path can be turned into a line and column.
class JsonDocument {
public:
    using Step = std::variant<std::string, std::size_t>; ///< an object key or an array index

    /// Parses `text` (comments allowed); throws InputError naming `file` on a syntax error or on
    /// nesting deeper than `maxDepth`.
    JsonDocument(std::string file, std::string text, int maxDepth);

    const nlohmann::json& root() const { return m_root; }
    const std::string& file() const { return m_file; }
    /// Where the value at `steps` starts (or its key, if `atKey`), as file:line:col.
    SourceLocation locate(const std::vector<Step>& steps, bool atKey) const;

private:
    std::string m_file, m_text;
    nlohmann::json m_root;
};

/// One value in a JsonDocument, with its path. Reading a member marks its key as used.
class JsonValue {
public:
    JsonValue(const JsonDocument& document, const nlohmann::json& value,
              std::vector<JsonDocument::Step> steps);
    ~JsonValue() = default;
    JsonValue(const JsonValue&) = delete;
    JsonValue(JsonValue&&) = default;

    bool has(const std::string& key) const;
    /// The member `key`; an error if it is absent.
    JsonValue operator[](const std::string& key);
    std::vector<JsonValue> items() const; ///< the elements of an array
    /// The names of an object's members (sorted, as nlohmann keeps them), each marked as used.
    std::vector<std::string> keys();

    bool isString() const { return m_value->is_string(); }
    bool isNumber() const { return m_value->is_number(); }
    /// A number written without a fraction or exponent (12, not 12.0).
    bool isIntegerToken() const { return m_value->is_number_integer(); }
    bool isObject() const { return m_value->is_object(); }
    bool isArray() const { return m_value->is_array(); }

    float number(double min = -kLargestCoordinate, double max = kLargestCoordinate) const;
    /// A number in (0, max]: greater than 0, and as a float too ("value 1e-300 is 0 as a
    /// float").
    float positiveNumber(double max) const;
    /// A number other than 0 that a float holds as 0 (1e-300: below about 1.4e-45).
    bool underflowsAFloat() const;
    std::int64_t integer(std::int64_t min, std::int64_t max) const;
    std::string string() const;
    bool boolean() const;
    /// One of `choices`; an error listing them otherwise.
    std::string choice(const std::vector<std::string>& choices) const;
    glm::vec3 vec3(double min = -kLargestCoordinate, double max = kLargestCoordinate) const;
    /// An RGB triple, or one number for all three channels.
    glm::vec3 vec3OrNumber(double min = -kLargestCoordinate, double max = kLargestCoordinate) const;

    /// Errors for the first member that was never read.
    void rejectUnknownKeys() const;
    [[noreturn]] void fail(const std::string& message) const;
    /// Where the value is: file:line:col and its JSON path, as fail() reports it.
    SourceLocation where() const;
    std::string path() const;

private:
    void expectObject() const;
    const JsonDocument* m_document;
    const nlohmann::json* m_value;
    std::vector<JsonDocument::Step> m_steps;
    std::shared_ptr<std::set<std::string>> m_used = std::make_shared<std::set<std::string>>();
};

} // namespace illum
