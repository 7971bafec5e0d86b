// A flag's comma-separated list ("diffuse:1,specular", "zbuffer,raycast", "normal,protanopia"),
// split one way for every flag that takes one.
// In: the flag's name, its text, what its entries are. Out: the entries, or a UsageError.
#pragma once

#include <string>
#include <vector>

namespace illum {

/// The entries of `text` between its commas, in order. An empty text, an empty entry (",a",
/// "a,,b", "a,") or one given twice ("a,b,a") is refused: "FLAG: "TEXT" has an empty entry;
/// expected all, or a comma-separated list of WHAT" (`what`: "passes", or the names themselves),
/// "FLAG: a named twice in "a,b,a"; expected ...".
std::vector<std::string> commaList(const std::string& flag, const std::string& text,
                                   const std::string& what);

} // namespace illum
