// An output file that has no name until it is complete: what every image writer writes into.
// In: a path, then bytes. Out: the file at that path, whole, or no change to what was there.
#pragma once

#include <cstdio>
#include <string>
#include <vector>

namespace illum {

/// A file for `path` that commit() puts in place. The bytes go to an unnamed file in the
/// path's folder (O_TMPFILE) that commit() links in, so work that fails or is killed (even by
/// SIGKILL) leaves no partial file and the path as it was. Where the file system has no
/// O_TMPFILE, a named "OUT.tmp-PID" beside OUT is used, and removed on failure. A path that is a
/// symbolic link keeps it: the file it points to is the one replaced. A file replaced keeps its
/// permissions (0600 stays 0600); a new one has the umask's.
class OutputFile {
public:
    /// Opens the file, so that an output that cannot be written fails before any work: throws
    /// UsageError for a missing or read-only folder, a path that is a folder or a device, or a
    /// name or path longer than the system allows.
    explicit OutputFile(std::string path);
    ~OutputFile(); // uncommitted: discards what was written
    OutputFile(const OutputFile&) = delete;
    OutputFile& operator=(const OutputFile&) = delete;

    std::FILE* stream() const { return m_file; }
    const std::string& path() const { return m_path; } // as given, for messages
    /// Flushes to disk and gives the file its name; throws std::runtime_error if it cannot.
    void commit();

private:
    void discard();
    std::string m_path;
    std::string m_target;   // the file it names, through symbolic links
    std::string m_tempPath; // empty while the file has no name
    long m_nameMax = -1;    // the longest file name the folder allows, -1 if unknown
    std::FILE* m_file = nullptr;
};

/// Throws UsageError, as OutputFile would, if `path` cannot be written; creates nothing.
void checkOutputPath(const std::string& path);

/// Throws UsageError if `path`, an output (`what`: "the output", "the pass image"), is one of
/// `inputs`, the files a scene was read from, however named (links, "./"); `advice` follows.
void checkNotAnInput(const std::vector<std::string>& inputs, const std::string& path,
                     const std::string& what, const std::string& advice = "");

} // namespace illum
