// OpenEXR encoding, row by row, into a file that has no name until it is complete.
// In: linear rows of colour, not toned. Out: OUT.exr (32-bit float R, G, B), complete, or no
// change to whatever OUT was before.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "image/image.h"
#include "image/output_file.h"

namespace illum {

/// Writes a scan-line OpenEXR file of 32-bit float channels R, G and B, ZIP-compressed, one row
/// at a time (row 0 the top), into an OutputFile; commit() puts it in place. The values are
/// written as given: linear light, unclamped, as compositing tools expect an EXR.
class ExrWriter {
public:
    /// Opens the file, so that an output that cannot be written fails before any rendering
    /// (see OutputFile).
    ExrWriter(std::string path, int width, int height);
    /// The same with the channels `channels` (a multi-layer file: "R", "G", "B", "diffuse.R",
    /// ...), each a 32-bit float, written from rows of channels.size() floats a pixel.
    ExrWriter(std::string path, int width, int height, std::vector<std::string> channels);
    ~ExrWriter();
    ExrWriter(const ExrWriter&) = delete;
    ExrWriter& operator=(const ExrWriter&) = delete;

    void writeRow(const Colour* row); // R, G, B
    void writeRow(const float* row);  // the channels, interleaved
    void commit();

private:
    struct Exr;
    [[noreturn]] void fail(const char* what);
    OutputFile m_file;
    int m_width, m_height, m_rowsWritten = 0;
    std::vector<std::string> m_channels;
    std::unique_ptr<Exr> m_exr;
};

} // namespace illum
