// PNG encoding with libpng, row by row, into a file that has no name until it is complete.
// In: toned rows of colour. Out: OUT.png, complete, or no change to whatever OUT was before.
#pragma once

#include <cstdio>
#include <string>
#include <vector>

#include "image/image.h"
#include "image/tone.h"

namespace illum {

/// Writes an 8-bit RGB PNG one row at a time; commit() puts it in place. The rows go to an
/// unnamed file in OUT's folder (O_TMPFILE) that commit() links in, so a render that fails or
/// is killed (even by SIGKILL) leaves no partial file and OUT as it was. Where the file system
/// has no O_TMPFILE, a named "OUT.tmp-PID" beside OUT is used, and removed on failure. An OUT
/// that is a symbolic link keeps it: the file it points to is the one replaced.
class PngWriter {
public:
    /// Opens the file, so that an output that cannot be written fails before any rendering:
    /// throws UsageError for a missing or read-only folder, an OUT that is a folder, or a name
    /// or path longer than the system allows.
    PngWriter(std::string path, int width, int height, Display display);
    ~PngWriter();
    PngWriter(const PngWriter&) = delete;
    PngWriter& operator=(const PngWriter&) = delete;

    void writeRow(const Colour* row);
    void commit();

private:
    struct Png;
    [[noreturn]] void fail();
    void discard();
    std::string m_path;     // as given, for messages
    std::string m_target;   // the file it names, through symbolic links
    std::string m_tempPath; // empty while the file has no name
    long m_nameMax = -1;    // the longest file name OUT's folder allows, -1 if unknown
    int m_width, m_height, m_rowsWritten = 0;
    Display m_display;
    std::FILE* m_file = nullptr;
    Png* m_png = nullptr;
    std::vector<unsigned char> m_bytes;
};

/// Throws UsageError, as PngWriter would, if `path` cannot be written; creates nothing.
void checkOutputPath(const std::string& path);

/// Writes a whole toned image to `path` (as PngWriter does: nothing in place until complete).
void writePng(const Image& image, const std::string& path, Display display = Display::Linear);

} // namespace illum
