#include "core/error.h"

#include <sstream>

namespace illum {

static std::string format(const SourceLocation& where, const std::string& message) {
    std::ostringstream out;
    out << excerpt(where.file, kQuotedPath);
    if (where.line > 0)
        out << ':' << where.line << ':' << where.column;
    if (!where.file.empty())
        out << ": ";
    out << message;
    if (!where.path.empty())
        out << " (" << where.path << ')';
    return printable(out.str());
}

namespace {

// The length of the well-formed UTF-8 character at text[i] (RFC 3629: no overlong form, no
// surrogate, nothing past U+10FFFF) that is no C1 control (U+0080 to U+009F: U+009B is a
// terminal's CSI), or 0 where none starts there.
std::size_t utf8Length(std::string_view text, std::size_t i) {
    const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(text[i + k]); };
    const unsigned char lead = byte(0);
    const std::size_t n = lead < 0x80                    ? 1
                          : lead >= 0xC2 && lead <= 0xDF ? 2
                          : lead >= 0xE0 && lead <= 0xEF ? 3
                          : lead >= 0xF0 && lead <= 0xF4 ? 4
                                                         : 0;
    if (n == 0 || i + n > text.size())
        return 0;
    for (std::size_t k = 1; k < n; ++k)
        if ((byte(k) & 0xC0) != 0x80)
            return 0;
    const unsigned char second = n > 1 ? byte(1) : 0;
    if ((lead == 0xC2 && second < 0xA0) || (lead == 0xE0 && second < 0xA0) ||
        (lead == 0xED && second >= 0xA0) || (lead == 0xF0 && second < 0x90) ||
        (lead == 0xF4 && second >= 0x90))
        return 0;
    return n;
}

} // namespace

std::string printable(std::string_view text) {
    static constexpr char kHex[] = "0123456789abcdef";
    std::string line;
    line.reserve(text.size());
    for (std::size_t i = 0; i < text.size(); ++i) {
        const char c = text[i];
        const auto byte = static_cast<unsigned char>(c);
        if (const std::size_t n = byte >= 0x80 ? utf8Length(text, i) : 0; n > 0) {
            line += text.substr(i, n);
            i += n - 1;
        } else if (byte >= 0x20 && byte != 0x7f && byte < 0x80)
            line += c;
        else if (c == '\n')
            line += "\\n";
        else if (c == '\r')
            line += "\\r";
        else if (c == '\t')
            line += "\\t";
        else
            line += {'\\', 'x', kHex[byte >> 4], kHex[byte & 15]};
    }
    return line;
}

std::string excerpt(std::string_view token, std::size_t limit) {
    // Characters as printable() sees them: a well-formed UTF-8 one, or a byte that is none.
    std::size_t end = 0;
    for (std::size_t characters = 0; end < token.size() && characters < limit; ++characters)
        end += std::max<std::size_t>(1, utf8Length(token, end));
    if (end == token.size())
        return printable(token);
    return printable(token.substr(0, end)) + "...";
}

UsageError::UsageError(const std::string& message) : std::runtime_error(printable(message)) {}

InputError::InputError(const SourceLocation& where, const std::string& message)
    : std::runtime_error(format(where, message)), m_where(where), m_message(message) {}

SourceLocation locate(const std::string& file, const std::string& text, std::size_t offset) {
    SourceLocation where{file, 1, 1, ""};
    for (std::size_t i = 0; i < offset && i < text.size(); ++i) {
        if (text[i] == '\n') {
            ++where.line;
            where.column = 1;
        } else if ((static_cast<unsigned char>(text[i]) & 0xC0) != 0x80) {
            ++where.column; // count UTF-8 code points, not continuation bytes
        }
    }
    return where;
}

void checkFailed(const char* file, int line, const char* condition) {
    std::fprintf(stderr, "illum: internal error: %s:%d: check failed: %s\n", file, line, condition);
    std::abort();
}

} // namespace illum
