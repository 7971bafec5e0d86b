// PNG encoding with libpng, row by row, into a file that has no name until it is complete.
// In: toned rows of colour, or a picture's codes. Out: OUT.png, complete, or no change to
// whatever OUT was before.
#pragma once

#include <string>
#include <vector>

#include "image/image.h"
#include "image/output_file.h"
#include "image/picture.h"
#include "image/tone.h"

namespace illum {

/// Writes an 8-bit RGB PNG one row at a time into an OutputFile; commit() puts it in place.
class PngWriter {
public:
    /// Opens the file, so that an output that cannot be written fails before any rendering
    /// (see OutputFile).
    PngWriter(std::string path, int width, int height, Display display);
    ~PngWriter();
    PngWriter(const PngWriter&) = delete;
    PngWriter& operator=(const PngWriter&) = delete;

    /// The next row, toned colours, encoded for the writer's display.
    void writeRow(const Colour* row);
    /// Every row of `picture`, whose codes are for the writer's size and display.
    void writeRows(const Picture& picture);
    void commit();

private:
    struct Png;
    [[noreturn]] void fail();
    void freePng();
    OutputFile m_file;
    int m_width, m_height, m_rowsWritten = 0;
    Display m_display;
    Png* m_png = nullptr;
    std::vector<unsigned char> m_bytes;
};

/// Writes a whole toned image to `path` (as PngWriter does: nothing in place until complete).
void writePng(const Image& image, const std::string& path, Display display = Display::Linear);
/// Writes a picture to `path`, for its display (as PngWriter does).
void writePng(const Picture& picture, const std::string& path);

} // namespace illum
