#include "core/comma_list.h"

#include <algorithm>

#include "core/error.h"

namespace illum {

std::vector<std::string> commaList(const std::string& flag, const std::string& text,
                                   const std::string& what) {
    const std::string expected = "expected all, or a comma-separated list of " + what;
    if (text.empty())
        throw UsageError(flag + ": " + expected);
    std::vector<std::string> entries;
    for (std::size_t start = 0, end; start <= text.size(); start = end + 1) {
        end = std::min(text.find(',', start), text.size());
        entries.push_back(text.substr(start, end - start));
        if (entries.back().empty())
            throw UsageError(flag + ": \"" + excerpt(text) + "\" has an empty entry; " + expected);
        if (std::find(entries.begin(), entries.end() - 1, entries.back()) != entries.end() - 1)
            throw UsageError(flag + ": " + excerpt(entries.back()) + " named twice in \"" +
                             excerpt(text) + "\"; " + expected);
    }
    return entries;
}

} // namespace illum
