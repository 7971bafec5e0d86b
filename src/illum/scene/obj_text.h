// The text of OBJ and MTL files, as both are read: lines, statements, tokens, numbers.
// In: a file's text. Out: its statements one by one; a token's value, or why it is not a number.
#pragma once

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <string>
#include <string_view>
#include <system_error>

namespace illum {

inline bool isObjSpace(char c) {
    return c == ' ' || c == '\t' || c == '\r';
}

/// Makes each lone CR an LF, in place: old Mac files end their lines so, and every check and
/// every reported line then sees the same lines. No byte moves.
inline void endLinesWithLf(std::string& text) {
    for (std::size_t i = 0; i < text.size(); ++i)
        if (text[i] == '\r' && (i + 1 == text.size() || text[i + 1] != '\n'))
            text[i] = '\n';
}

/// One line of a file: its keyword (the first word, empty on a blank line), where the keyword
/// starts and ends, where the line ends, and its number from 1.
struct ObjStatement {
    std::string_view keyword;
    std::size_t start = 0, rest = 0, end = 0;
    int line = 0;
};

/// Calls f(ObjStatement) for every line of `text` (lines end at LF).
template <class F> void forEachStatement(const std::string& text, F&& f) {
    int line = 1;
    for (std::size_t start = 0; start < text.size(); ++line) {
        std::size_t end = text.find('\n', start);
        end = end == std::string::npos ? text.size() : end;
        std::size_t k = start;
        while (k < end && isObjSpace(text[k]))
            ++k;
        std::size_t keywordEnd = k;
        while (keywordEnd < end && !isObjSpace(text[keywordEnd]))
            ++keywordEnd;
        f(ObjStatement{std::string_view(text).substr(k, keywordEnd - k), k, keywordEnd, end, line});
        start = end + 1;
    }
}

/// Calls f(offset, token) for each word of text[at, end) before a '#' comment.
template <class F>
void forEachToken(const std::string& text, std::size_t at, std::size_t end, F&& f) {
    for (;;) {
        while (at < end && isObjSpace(text[at]))
            ++at;
        if (at >= end || text[at] == '#')
            return;
        std::size_t stop = at;
        while (stop < end && !isObjSpace(text[stop]) && text[stop] != '#')
            ++stop;
        f(at, std::string_view(text).substr(at, stop - at));
        at = stop;
    }
}

/// text[at, end) without the white space around it: a name, which may hold spaces and '#'.
inline std::string_view restOfLine(const std::string& text, std::size_t at, std::size_t end) {
    while (at < end && isObjSpace(text[at]))
        ++at;
    while (end > at && isObjSpace(text[end - 1]))
        --end;
    return std::string_view(text).substr(at, end - at);
}

struct NumberToken {
    enum class Problem { None, NotANumber, NotFinite, Overflows };
    double value = 0;
    Problem problem = Problem::None;
};

/// The whole token as a decimal number: "1,5", "abc", "0.5x" are not numbers; "nan" and "inf"
/// are not finite; 1e400 overflows; 1e-400 is 0 (what a float would make of it anyway).
inline NumberToken readNumberToken(std::string_view token) {
    NumberToken number;
    const char* first = token.data() + (!token.empty() && token[0] == '+' ? 1 : 0);
    const char* last = token.data() + token.size();
    auto [stop, error] = std::from_chars(first, last, number.value);
    const bool twoSigns = first != token.data() && first != last && *first == '-'; // "+-1"
    if (error == std::errc::invalid_argument || stop != last || first == last || twoSigns) {
        number.problem = NumberToken::Problem::NotANumber;
    } else if (error == std::errc::result_out_of_range) {
        // from_chars says so for underflow too: strtod tells 1e400 from 1e-400.
        number.value = std::strtod(std::string(token).c_str(), nullptr);
        number.problem =
            std::isinf(number.value) ? NumberToken::Problem::Overflows : NumberToken::Problem::None;
    } else if (!std::isfinite(number.value)) {
        number.problem = NumberToken::Problem::NotFinite;
    }
    return number;
}

} // namespace illum
