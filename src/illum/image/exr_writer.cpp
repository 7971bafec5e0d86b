#include "image/exr_writer.h"

#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfIO.h>
#include <ImfOutputFile.h>
#include <cerrno>
#include <cstring>
#include <stdexcept>

#include "core/error.h"

namespace illum {

namespace {

// OpenEXR's output stream over the OutputFile's stdio stream. OpenEXR writes the header first
// and seeks back at the end to fill in the table of row offsets.
class FileStream : public Imf::OStream {
public:
    FileStream(std::FILE* file, const std::string& name)
        : Imf::OStream(name.c_str()), m_file(file) {}
    void write(const char bytes[], int n) override {
        if (std::fwrite(bytes, 1, std::size_t(n), m_file) != std::size_t(n))
            throw std::runtime_error(std::strerror(errno));
    }
    std::uint64_t tellp() override { return std::uint64_t(::ftello(m_file)); }
    void seekp(std::uint64_t at) override {
        if (::fseeko(m_file, off_t(at), SEEK_SET) != 0)
            throw std::runtime_error(std::strerror(errno));
    }

private:
    std::FILE* m_file;
};

Imf::Header headerFor(int width, int height, const std::vector<std::string>& channels) {
    Imf::Header header(width, height, 1.0f, Imath::V2f(0, 0), 1.0f, Imf::INCREASING_Y,
                       Imf::ZIP_COMPRESSION);
    for (const std::string& channel : channels)
        header.channels().insert(channel, Imf::Channel(Imf::FLOAT));
    return header;
}

} // namespace

struct ExrWriter::Exr {
    FileStream stream;
    Imf::OutputFile file;
    Exr(std::FILE* out, const std::string& name, int width, int height,
        const std::vector<std::string>& channels)
        : stream(out, name), file(stream, headerFor(width, height, channels)) {}
};

ExrWriter::ExrWriter(std::string path, int width, int height)
    : ExrWriter(std::move(path), width, height, {"R", "G", "B"}) {}

ExrWriter::ExrWriter(std::string path, int width, int height, std::vector<std::string> channels)
    : m_file(std::move(path)), m_width(width), m_height(height), m_channels(std::move(channels)) {
    try {
        m_exr = std::make_unique<Exr>(m_file.stream(), m_file.path(), width, height, m_channels);
    } catch (const std::exception& e) {
        fail(e.what());
    }
}

ExrWriter::~ExrWriter() = default;

void ExrWriter::fail(const char* what) {
    const std::string message =
        "cannot write " + excerpt(m_file.path(), kQuotedPath) + ": OpenEXR: " + what;
    m_exr.reset();
    throw std::runtime_error(message);
}

void ExrWriter::writeRow(const Colour* row) {
    if (m_channels.size() != 3)
        throw std::logic_error("ExrWriter::writeRow of colours into a file of other channels");
    writeRow(&row[0][0]); // R, G and B interleaved, as a Colour holds them
}

void ExrWriter::writeRow(const float* row) {
    // The row's pixels as OpenEXR's frame buffer: row m_rowsWritten of the image, the channels
    // interleaved.
    const Imath::V2i origin(0, m_rowsWritten);
    const std::size_t stride = m_channels.size() * sizeof(float);
    Imf::FrameBuffer frame;
    for (std::size_t c = 0; c < m_channels.size(); ++c)
        frame.insert(m_channels[c],
                     Imf::Slice::Make(Imf::FLOAT, &row[c], origin, m_width, 1, stride));
    try {
        m_exr->file.setFrameBuffer(frame);
        m_exr->file.writePixels(1);
    } catch (const std::exception& e) {
        fail(e.what());
    }
    ++m_rowsWritten;
}

void ExrWriter::commit() {
    if (m_rowsWritten != m_height)
        throw std::logic_error("ExrWriter::commit before every row was written");
    // OpenEXR writes the table of row offsets as its file closes.
    try {
        m_exr.reset();
    } catch (const std::exception& e) {
        fail(e.what());
    }
    if (std::ferror(m_file.stream()))
        fail("writing failed (disk full?)");
    m_file.commit();
}

} // namespace illum
