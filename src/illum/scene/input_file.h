// Reading an input file whole, with the checks a parser of files from anywhere needs first.
// In: a path and a size limit. Out: its bytes, or an InputError: missing, unreadable, a
// directory, a device, too large, UTF-16.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>

namespace illum {

/// `path` with links and dot-dots resolved as far as it exists (the rest normalised), absolute.
std::filesystem::path resolvedPath(const std::filesystem::path& path);

/// Whether the resolved `path` lies in the resolved `folder` or below it.
bool isInside(const std::filesystem::path& path, const std::filesystem::path& folder);

/// The contents of a regular file of at most `maxBytes`, UTF-8 byte-order mark removed.
std::string readInputFile(const std::string& path, std::uint64_t maxBytes);

} // namespace illum
