// Errors: what the user did wrong (InputError, exit 2) and what we did wrong (ILLUM_CHECK, abort).
// In: a location in an input file and a message. Out: one line the CLI prints as it is.
#pragma once

#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <string_view>

namespace illum {

/// Where in an input file something is; line and column count from 1, 0 means unknown.
struct SourceLocation {
    std::string file;
    int line = 0;
    int column = 0;
    std::string path; // JSON path such as objects[2].material, or empty
};

/// A bad input file or value: the user's mistake. The CLI prints what() and exits with status 2.
class InputError : public std::runtime_error {
public:
    InputError(const SourceLocation& where, const std::string& message);
    const SourceLocation& where() const { return m_where; }
    const std::string& message() const { return m_message; } ///< what(), without the location

private:
    SourceLocation m_where;
    std::string m_message;
};

/// A bad command line or an unsupported option value; also exit status 2.
class UsageError : public std::runtime_error {
public:
    explicit UsageError(const std::string& message);
};

/// `text` as one printable line: control characters (a NUL or a newline in a JSON key, an escape
/// sequence in an OBJ token) are written as \n, \r, \t or \xHH, and so is each byte that is not
/// part of a well-formed UTF-8 character (Latin-1 text, a binary file read as a scene); UTF-8
/// characters stay as they are.
std::string printable(std::string_view text);

/// The most characters of a token (a key, a number, a word, a name) that a message quotes.
inline constexpr std::size_t kQuotedToken = 60;
/// The most bytes of a path that a message quotes: PATH_MAX, so that the path of any file that
/// can be opened is given whole (a path is bytes, and the user may need to match it).
inline constexpr std::size_t kQuotedPath = 4096;

/// What every message quotes of its input, so that no input can make a message long: the
/// first `limit` characters (UTF-8 code points; a byte that is not part of one counts as one) of
/// `token`, printable(), and "..." where it was cut.
std::string excerpt(std::string_view token, std::size_t limit = kQuotedToken);

/// 1-based line and column of a byte offset in a text.
SourceLocation locate(const std::string& file, const std::string& text, std::size_t offset);

[[noreturn]] void checkFailed(const char* file, int line, const char* condition);

} // namespace illum

/// A broken invariant is a bug in illum: print it and abort.
#define ILLUM_CHECK(condition)                                                                     \
    ((condition) ? void(0) : ::illum::checkFailed(__FILE__, __LINE__, #condition))
