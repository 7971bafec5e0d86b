#include "core/error.h"

#include <sstream>

namespace illum {

static std::string format(const SourceLocation& where, const std::string& message) {
    std::ostringstream out;
    out << where.file;
    if (where.line > 0)
        out << ':' << where.line << ':' << where.column;
    if (!where.file.empty())
        out << ": ";
    out << message;
    if (!where.path.empty())
        out << " (" << where.path << ')';
    return printable(out.str());
}

std::string printable(const std::string& text) {
    static constexpr char kHex[] = "0123456789abcdef";
    std::string line;
    line.reserve(text.size());
    for (char c : text) {
        const auto byte = static_cast<unsigned char>(c);
        if (byte >= 0x20 && byte != 0x7f)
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
