#include "scene/json_reader.h"

#include <cmath>
#include <iomanip>
#include <optional>
#include <sstream>
#include <string_view>

namespace illum {

using nlohmann::json;

namespace {

// A scanner over JSON text that nlohmann has already accepted (or, for depth, any text): it
// finds where a path's value starts. nlohmann keeps no positions, so this runs only on errors.
class Scanner {
public:
    explicit Scanner(const std::string& text) : m_text(text) {}

    std::size_t skipSpace(std::size_t i) const {
        while (i < m_text.size()) {
            char c = m_text[i];
            if (c == ' ' || c == '\t' || c == '\n' || c == '\r') {
                ++i;
            } else if (m_text.compare(i, 2, "//") == 0) {
                // Where nlohmann ends a line comment: a NUL or a lone carriage return ends it
                // too, and the scanner must read the text as nlohmann did (the fuzzer found a
                // NUL inside a comment that made the two disagree, and this loop spin).
                i = m_text.find_first_of(std::string_view("\n\r\0", 3), i);
                i = i == std::string::npos ? m_text.size() : i;
            } else if (m_text.compare(i, 2, "/*") == 0) {
                i = m_text.find("*/", i + 2);
                i = i == std::string::npos ? m_text.size() : i + 2;
            } else {
                break;
            }
        }
        return i;
    }

    std::size_t skipString(std::size_t i) const {
        for (++i; i < m_text.size() && m_text[i] != '"'; ++i)
            if (m_text[i] == '\\')
                ++i;
        return std::min(i + 1, m_text.size());
    }

    std::size_t skipValue(std::size_t i) const {
        if (i >= m_text.size())
            return i;
        if (m_text[i] == '"')
            return skipString(i);
        if (m_text[i] == '{' || m_text[i] == '[') {
            int depth = 0;
            while (i < m_text.size()) {
                i = skipSpace(i);
                if (i >= m_text.size())
                    break;
                char c = m_text[i];
                if (c == '"') {
                    i = skipString(i);
                    continue;
                }
                depth += (c == '{' || c == '[') - (c == '}' || c == ']');
                ++i;
                if (depth == 0)
                    break;
            }
            return i;
        }
        while (i < m_text.size() &&
               std::string_view(",]} \t\r\n/").find(m_text[i]) == std::string::npos)
            ++i;
        return i;
    }

    std::string key(std::size_t i) const {
        std::size_t end = skipString(i);
        std::string_view quoted(m_text.data() + i, end - i);
        if (quoted.size() >= 2 && quoted.find('\\') == std::string_view::npos)
            return std::string(quoted.substr(1, quoted.size() - 2)); // nothing to unescape
        try {
            return json::parse(m_text.substr(i, end - i)).get<std::string>();
        } catch (const json::exception&) {
            return {};
        }
    }

    // The offset of the value (or key) at `steps`, or of the nearest enclosing value found.
    std::size_t find(const std::vector<JsonDocument::Step>& steps, bool atKey) const {
        std::size_t at = skipSpace(0);
        for (std::size_t s = 0; s < steps.size(); ++s) {
            std::size_t inside = skipSpace(at + 1);
            bool last = s + 1 == steps.size();
            if (const auto* key = std::get_if<std::string>(&steps[s])) {
                if (m_text[at] != '{')
                    return at;
                std::size_t i = inside;
                for (;;) {
                    if (i >= m_text.size() || m_text[i] != '"')
                        return at;
                    std::size_t keyAt = i;
                    std::string name = this->key(i);
                    i = skipSpace(skipSpace(skipString(i)) + 1); // past the ':'
                    if (name == *key) {
                        if (last && atKey)
                            return keyAt;
                        at = i;
                        break;
                    }
                    i = skipSpace(skipValue(i));
                    if (i >= m_text.size() || m_text[i] != ',')
                        return at;
                    i = skipSpace(i + 1);
                }
            } else {
                std::size_t index = std::get<std::size_t>(steps[s]);
                if (m_text[at] != '[')
                    return at;
                std::size_t i = inside;
                for (std::size_t n = 0; n < index; ++n) {
                    i = skipSpace(skipValue(i));
                    if (i >= m_text.size() || m_text[i] != ',')
                        return at;
                    i = skipSpace(i + 1);
                }
                at = i;
            }
        }
        return at;
    }

    struct Duplicate {
        std::size_t offset;
        std::string name, path;
    };

    // The first key that repeats an earlier key of the same object. nlohmann keeps the last one
    // silently, so a pasted duplicate would change the picture without a word; run on text
    // nlohmann has accepted and tooDeep has bounded, so the recursion is at most 64 deep.
    std::optional<Duplicate> duplicateKey() const {
        std::size_t end = 0;
        return duplicateIn(skipSpace(0), "", end);
    }

    // The offset of the first bracket nested deeper than maxDepth, if any.
    std::optional<std::size_t> tooDeep(int maxDepth) const {
        int depth = 0;
        for (std::size_t i = skipSpace(0); i < m_text.size(); i = skipSpace(i)) {
            char c = m_text[i];
            if (c == '"') {
                i = skipString(i);
                continue;
            }
            if (c == '{' || c == '[') {
                if (++depth > maxDepth)
                    return i;
            } else if (c == '}' || c == ']') {
                --depth;
            }
            ++i;
        }
        return std::nullopt;
    }

private:
    std::optional<Duplicate> duplicateIn(std::size_t at, const std::string& path,
                                         std::size_t& end) const {
        char open = at < m_text.size() ? m_text[at] : '\0';
        if (open != '{' && open != '[') {
            end = skipValue(at);
            return std::nullopt;
        }
        std::set<std::string> names;
        std::size_t i = skipSpace(at + 1);
        for (std::size_t index = 0; i < m_text.size() && m_text[i] != '}' && m_text[i] != ']';
             ++index) {
            const std::size_t start = i;
            std::string inner;
            if (open == '{') {
                std::string name = key(i);
                inner = path.empty() ? excerpt(name) : path + "." + excerpt(name);
                if (!names.insert(name).second)
                    return Duplicate{i, name, inner};
                i = skipSpace(skipSpace(skipString(i)) + 1); // past the ':'
            } else {
                inner = path + "[" + std::to_string(index) + "]";
            }
            if (auto found = duplicateIn(i, inner, i))
                return found;
            i = skipSpace(i);
            if (i < m_text.size() && m_text[i] == ',')
                i = skipSpace(i + 1);
            // On text nlohmann accepted every element moves on; should the two ever read it
            // differently, stop (and miss a duplicate) rather than spin.
            if (i <= start)
                break;
        }
        end = i + 1;
        return std::nullopt;
    }

    const std::string& m_text;
};

std::string describe(const json& value) {
    switch (value.type()) {
    case json::value_t::null: return "null";
    case json::value_t::boolean: return "a boolean";
    case json::value_t::string: return "a string";
    case json::value_t::array: return "an array";
    case json::value_t::object: return "an object";
    default: return "a number";
    }
}

// A bound as a person writes it: 0 and 1000000, not nlohmann's 0.0 and 1000000.0.
std::string formatBound(double x) {
    std::ostringstream out;
    out << std::setprecision(7) << x;
    return out.str();
}

// nlohmann's syntax error quotes the token it read last, "last read: '...'", which is as long
// as the input makes it (an unterminated string of 10 MB): only its excerpt is kept.
std::string shortenLastRead(const std::string& message) {
    static const std::string kOpen = "last read: '";
    const std::size_t start = message.find(kOpen);
    if (start == std::string::npos)
        return message;
    const std::size_t from = start + kOpen.size();
    std::size_t end = message.rfind("'; expected ");
    if (end == std::string::npos || end < from)
        end = message.size() > from && message.back() == '\'' ? message.size() - 1 : message.size();
    return message.substr(0, from) + excerpt(std::string_view(message).substr(from, end - from)) +
           message.substr(end);
}

// Steps as a JSON path: objects[2].material, lights[0].color[1].
std::string pathOf(const std::vector<JsonDocument::Step>& steps) {
    std::ostringstream out;
    for (std::size_t i = 0; i < steps.size(); ++i) {
        if (const auto* key = std::get_if<std::string>(&steps[i]))
            out << (i > 0 ? "." : "") << excerpt(*key);
        else
            out << '[' << std::get<std::size_t>(steps[i]) << ']';
    }
    return out.str();
}

// nlohmann reports a number too large for a double (1e400) as out_of_range, with no position;
// a SAX pass over the same text is told where the parser stood when it gave up, and follows
// the keys and indices down to it for the JSON path.
class OverflowLocator : public nlohmann::json_sax<json> {
public:
    bool null() override { return next(); }
    bool boolean(bool) override { return next(); }
    bool number_integer(number_integer_t) override { return next(); }
    bool number_unsigned(number_unsigned_t) override { return next(); }
    bool number_float(number_float_t, const string_t&) override { return next(); }
    bool string(string_t&) override { return next(); }
    bool binary(binary_t&) override { return next(); }
    bool start_object(std::size_t) override { return enter(false); }
    bool key(string_t& name) override {
        m_levels.back().key = name;
        return true;
    }
    bool end_object() override { return leave(); }
    bool start_array(std::size_t) override { return enter(true); }
    bool end_array() override { return leave(); }
    bool parse_error(std::size_t position, const std::string& token,
                     const nlohmann::detail::exception&) override {
        // The position is just past the number; its token is the number as written.
        offset = position >= token.size() ? position - token.size() : 0;
        number = token;
        std::vector<JsonDocument::Step> steps;
        for (const Level& level : m_levels)
            steps.push_back(level.array ? JsonDocument::Step(level.index)
                                        : JsonDocument::Step(level.key));
        path = pathOf(steps);
        return false;
    }

    std::size_t offset = 0;
    std::string number, path;

private:
    struct Level {
        bool array;
        std::string key;       // in an object: the member being read
        std::size_t index = 0; // in an array: the element being read
    };
    bool next() {
        if (!m_levels.empty() && m_levels.back().array)
            ++m_levels.back().index;
        return true;
    }
    bool enter(bool array) {
        m_levels.push_back({array, "", 0});
        return true;
    }
    bool leave() {
        m_levels.pop_back();
        return next();
    }
    std::vector<Level> m_levels;
};

} // namespace

JsonDocument::JsonDocument(std::string file, std::string text, int maxDepth)
    : m_file(std::move(file)), m_text(std::move(text)) {
    if (auto deep = Scanner(m_text).tooDeep(maxDepth))
        throw InputError(illum::locate(m_file, m_text, *deep),
                         "nesting deeper than " + std::to_string(maxDepth) +
                             " levels; raise the limit with --max-json-depth");
    try {
        m_root = json::parse(m_text, nullptr, true, true);
    } catch (const json::parse_error& e) {
        std::string message = e.what();
        // nlohmann's message repeats its own position; keep the part after "parse error ...: ".
        if (auto colon = message.find(": ", message.find("parse error"));
            colon != std::string::npos)
            message = message.substr(colon + 2);
        message = shortenLastRead(message);
        std::size_t offset = e.byte > 0 ? e.byte - 1 : 0;
        throw InputError(illum::locate(m_file, m_text, offset), "invalid JSON: " + message);
    } catch (const json::out_of_range&) {
        OverflowLocator locator;
        json::sax_parse(m_text, &locator, json::input_format_t::json, true, true);
        SourceLocation where = illum::locate(m_file, m_text, locator.offset);
        where.path = locator.path;
        throw InputError(where, "number " + excerpt(locator.number) + " is out of range");
    }
    if (auto duplicate = Scanner(m_text).duplicateKey()) {
        SourceLocation where = illum::locate(m_file, m_text, duplicate->offset);
        where.path = duplicate->path;
        throw InputError(where, "duplicate key \"" + excerpt(duplicate->name) + "\"");
    }
}

SourceLocation JsonDocument::locate(const std::vector<Step>& steps, bool atKey) const {
    return illum::locate(m_file, m_text, Scanner(m_text).find(steps, atKey));
}

JsonValue::JsonValue(const JsonDocument& document, const json& value,
                     std::vector<JsonDocument::Step> steps)
    : m_document(&document), m_value(&value), m_steps(std::move(steps)) {}

std::string JsonValue::path() const {
    return m_steps.empty() ? "top level" : pathOf(m_steps);
}

SourceLocation JsonValue::where() const {
    SourceLocation where = m_document->locate(m_steps, false);
    where.path = path();
    return where;
}

void JsonValue::fail(const std::string& message) const {
    throw InputError(where(), message);
}

void JsonValue::expectObject() const {
    if (!m_value->is_object())
        fail("expected an object, found " + describe(*m_value));
}

bool JsonValue::has(const std::string& key) const {
    expectObject();
    return m_value->contains(key);
}

JsonValue JsonValue::operator[](const std::string& key) {
    expectObject();
    auto found = m_value->find(key);
    if (found == m_value->end())
        fail("missing required key \"" + key + "\"");
    m_used->insert(key);
    auto steps = m_steps;
    steps.emplace_back(key);
    return JsonValue(*m_document, *found, std::move(steps));
}

std::vector<std::string> JsonValue::keys() {
    expectObject();
    std::vector<std::string> names;
    for (const auto& [name, value] : m_value->items()) {
        names.push_back(name);
        m_used->insert(name);
    }
    return names;
}

std::vector<JsonValue> JsonValue::items() const {
    if (!m_value->is_array())
        fail("expected an array, found " + describe(*m_value));
    std::vector<JsonValue> out;
    for (std::size_t i = 0; i < m_value->size(); ++i) {
        auto steps = m_steps;
        steps.emplace_back(i);
        out.emplace_back(*m_document, (*m_value)[i], std::move(steps));
    }
    return out;
}

float JsonValue::number(double min, double max) const {
    if (!m_value->is_number())
        fail("expected a number, found " + describe(*m_value));
    double x = m_value->get<double>();
    if (!std::isfinite(x))
        fail("number is not finite");
    if (x < min || x > max)
        fail("value " + excerpt(m_value->dump()) + " is out of range [" + formatBound(min) + ", " +
             formatBound(max) + "]");
    return static_cast<float>(x);
}

float JsonValue::positiveNumber(double max) const {
    const float x = number(-kLargestCoordinate, kLargestCoordinate);
    if (!(m_value->get<double>() > 0) || m_value->get<double>() > max)
        fail("value " + excerpt(m_value->dump()) + " is out of range (0, " + formatBound(max) +
             "]");
    if (underflowsAFloat())
        fail("value " + excerpt(m_value->dump()) +
             " is 0 as a float, whose smallest is about 1.4e-45; it must be greater than 0");
    return x;
}

bool JsonValue::underflowsAFloat() const {
    return m_value->is_number() && m_value->get<double>() != 0 &&
           static_cast<float>(m_value->get<double>()) == 0;
}

std::int64_t JsonValue::integer(std::int64_t min, std::int64_t max) const {
    if (!m_value->is_number())
        fail("expected an integer, found " + describe(*m_value));
    double x = m_value->get<double>();
    if (!m_value->is_number_integer() && !(std::isfinite(x) && x == std::floor(x)))
        fail("expected an integer, found " + excerpt(m_value->dump()));
    if (x < double(min) || x > double(max))
        fail("value " + excerpt(m_value->dump()) + " is out of range [" + std::to_string(min) +
             ", " + std::to_string(max) + "]");
    return static_cast<std::int64_t>(x);
}

std::string JsonValue::string() const {
    if (!m_value->is_string())
        fail("expected a string, found " + describe(*m_value));
    return m_value->get<std::string>();
}

bool JsonValue::boolean() const {
    if (!m_value->is_boolean())
        fail("expected true or false, found " + describe(*m_value));
    return m_value->get<bool>();
}

std::string JsonValue::choice(const std::vector<std::string>& choices) const {
    std::string value = string();
    std::string list;
    for (const auto& c : choices) {
        if (c == value)
            return value;
        list += (list.empty() ? "" : ", ") + c;
    }
    fail("unknown value \"" + excerpt(value) + "\"; expected one of " + list);
}

glm::vec3 JsonValue::vec3(double min, double max) const {
    if (!m_value->is_array())
        fail("expected an array of 3 numbers, found " + describe(*m_value));
    if (m_value->size() != 3)
        fail("expected an array of 3 numbers, found an array of " +
             std::to_string(m_value->size()));
    auto elements = items();
    return {elements[0].number(min, max), elements[1].number(min, max),
            elements[2].number(min, max)};
}

glm::vec3 JsonValue::vec3OrNumber(double min, double max) const {
    if (m_value->is_number())
        return glm::vec3(number(min, max));
    if (!m_value->is_array())
        fail("expected a number or an array of 3 numbers, found " + describe(*m_value));
    return vec3(min, max);
}

void JsonValue::rejectUnknownKeys() const {
    for (const auto& [name, value] : m_value->items()) {
        if (!m_used->count(name)) {
            auto steps = m_steps;
            steps.emplace_back(name);
            SourceLocation where = m_document->locate(steps, true);
            where.path = JsonValue(*m_document, value, steps).path();
            throw InputError(where, "unknown key \"" + excerpt(name) + "\"");
        }
    }
}

} // namespace illum
