#include "image/png_writer.h"

#include <png.h>
#include <stdexcept>
#include <utility>

#include "core/error.h"

namespace illum {

struct PngWriter::Png {
    png_structp write = nullptr;
    png_infop info = nullptr;
};

// libpng reports errors by longjmp; each call into it below sits behind one setjmp, and no
// object with a destructor lives between the two, so the jump skips nothing.
[[noreturn]] static void pngError(png_structp png, png_const_charp) {
    png_longjmp(png, 1);
}

static void pngWarning(png_structp, png_const_charp) {}

PngWriter::PngWriter(std::string path, int width, int height, Display display)
    : m_file(std::move(path)), m_width(width), m_height(height), m_display(display),
      m_bytes(std::size_t(width) * 3) {
    m_png = new Png;
    m_png->write = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, pngError, pngWarning);
    m_png->info = m_png->write ? png_create_info_struct(m_png->write) : nullptr;
    if (!m_png->info || setjmp(png_jmpbuf(m_png->write))) {
        freePng();
        throw std::runtime_error("cannot write " + excerpt(m_file.path(), kQuotedPath) +
                                 ": PNG encoding failed");
    }
    png_init_io(m_png->write, m_file.stream());
    png_set_IHDR(m_png->write, m_png->info, png_uint_32(width), png_uint_32(height), 8,
                 PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
                 PNG_FILTER_TYPE_DEFAULT);
    if (display == Display::Srgb)
        png_set_sRGB_gAMA_and_cHRM(m_png->write, m_png->info, PNG_sRGB_INTENT_PERCEPTUAL);
    png_write_info(m_png->write, m_png->info);
}

PngWriter::~PngWriter() {
    freePng();
}

void PngWriter::fail() {
    freePng();
    throw std::runtime_error("cannot write " + excerpt(m_file.path(), kQuotedPath) +
                             ": PNG encoding failed (disk full?)");
}

void PngWriter::freePng() {
    if (m_png) {
        png_destroy_write_struct(&m_png->write, &m_png->info);
        delete std::exchange(m_png, nullptr);
    }
}

void PngWriter::writeRow(const Colour* row) {
    for (int x = 0; x < m_width; ++x)
        for (int c = 0; c < 3; ++c)
            m_bytes[std::size_t(x) * 3 + c] = encode(row[x][c], m_display);
    if (setjmp(png_jmpbuf(m_png->write)))
        fail();
    png_write_row(m_png->write, m_bytes.data());
    ++m_rowsWritten;
}

void PngWriter::writeRows(const Picture& picture) {
    ILLUM_CHECK(picture.width == m_width && picture.height == m_height &&
                picture.display == m_display && m_rowsWritten == 0);
    if (setjmp(png_jmpbuf(m_png->write)))
        fail();
    for (int y = 0; y < m_height; ++y)
        png_write_row(m_png->write, picture.row(y));
    m_rowsWritten = m_height;
}

void PngWriter::commit() {
    if (m_rowsWritten != m_height)
        throw std::logic_error("PngWriter::commit before every row was written");
    if (setjmp(png_jmpbuf(m_png->write)))
        fail();
    png_write_end(m_png->write, nullptr);
    freePng();
    m_file.commit();
}

void writePng(const Image& image, const std::string& path, Display display) {
    PngWriter writer(path, image.width, image.height, display);
    for (int y = 0; y < image.height; ++y)
        writer.writeRow(&image.at(0, y));
    writer.commit();
}

void writePng(const Picture& picture, const std::string& path) {
    PngWriter writer(path, picture.width, picture.height, picture.display);
    writer.writeRows(picture);
    writer.commit();
}

} // namespace illum
