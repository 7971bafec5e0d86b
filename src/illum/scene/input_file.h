// Reading an input file whole, with the checks a parser of files from anywhere needs first.
// In: a path and a size limit. Out: its bytes, or an InputError: missing, unreadable, a
// directory, a device, too large, UTF-16.
#pragma once

#include <cstdint>
#include <string>

namespace illum {

/// The contents of a regular file of at most `maxBytes`, UTF-8 byte-order mark removed.
std::string readInputFile(const std::string& path, std::uint64_t maxBytes);

} // namespace illum
