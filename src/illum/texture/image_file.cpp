#include "texture/image_file.h"

#include <cmath>
#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <vector>

#include <jerror.h>
#include <jpeglib.h>
#include <png.h>

#include "core/error.h"
#include "core/limits.h"

namespace illum {

namespace {

// Decoded samples before they become texels: `channels` a texel, 8 or 16 bits each.
struct Decoded {
    int width = 0, height = 0, channels = 0, bits = 8;
    std::vector<unsigned char> bytes; // rows top first; 16-bit samples big-endian
    std::string error;                // empty when it decoded
};

// Refused before the texels are allocated: a side beyond the limit, or a pyramid beyond the
// bytes the scene may still take.
std::string sizeProblem(std::uint64_t width, std::uint64_t height, std::uint64_t maxBytes) {
    if (width == 0 || height == 0)
        return "the image has no texels";
    if (width > std::uint64_t(kMaxTextureSide) || height > std::uint64_t(kMaxTextureSide))
        return "the image is " + std::to_string(width) + " x " + std::to_string(height) +
               " texels, more than " + std::to_string(kMaxTextureSide) + " a side";
    if (Texture::bytes(width, height) > maxBytes)
        return "the image of " + std::to_string(width) + " x " + std::to_string(height) +
               " texels would take " + std::to_string(Texture::bytes(width, height) / kMiB + 1) +
               " MiB as a texture, more than the memory left under the limit of --max-memory";
    return "";
}

// libpng: errors longjmp back to png_decode's setjmp, which no object's lifetime spans but the
// ones declared before it.
struct PngInput {
    const std::string* bytes;
    std::size_t at = 0;
    char message[200] = "";
};

void pngRead(png_structp png, png_bytep out, png_size_t count) {
    auto* in = static_cast<PngInput*>(png_get_io_ptr(png));
    if (in->bytes->size() - in->at < count)
        png_error(png, "the file ends early");
    std::memcpy(out, in->bytes->data() + in->at, count);
    in->at += count;
}

void pngError(png_structp png, png_const_charp message) {
    auto* in = static_cast<PngInput*>(png_get_error_ptr(png));
    std::snprintf(in->message, sizeof in->message, "%s", message);
    png_longjmp(png, 1);
}

void pngWarning(png_structp, png_const_charp) {}

void decodePng(const std::string& bytes, std::uint64_t maxBytes, Decoded& out) {
    PngInput in{&bytes};
    std::vector<png_bytep> rows;
    png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &in, pngError, pngWarning);
    png_infop info = png ? png_create_info_struct(png) : nullptr;
    if (!info) {
        png_destroy_read_struct(&png, nullptr, nullptr);
        out.error = "out of memory";
        return;
    }
    if (setjmp(png_jmpbuf(png))) {
        png_destroy_read_struct(&png, &info, nullptr);
        if (out.error.empty())
            out.error = std::string("not a readable PNG: ") + in.message;
        out.bytes.clear();
        return;
    }
    png_set_read_fn(png, &in, pngRead);
    png_set_user_limits(png, 0x7fffffff, 0x7fffffff); // PNG's own bound: sizeProblem says more
    png_set_chunk_malloc_max(png, 8 * kMiB);          // text and profile chunks illum does not read
    png_read_info(png, info);
    const png_uint_32 width = png_get_image_width(png, info),
                      height = png_get_image_height(png, info);
    out.error = sizeProblem(width, height, maxBytes); // no object may live across the longjmp below
    if (!out.error.empty()) {
        png_error(png, "too large");
    }
    png_set_expand(png); // palette to RGB, grey below 8 bits to 8, tRNS to an alpha channel
    png_set_interlace_handling(png);
    png_read_update_info(png, info);
    out.width = int(width);
    out.height = int(height);
    out.channels = png_get_channels(png, info);
    out.bits = png_get_bit_depth(png, info);
    const std::size_t rowBytes = png_get_rowbytes(png, info);
    out.bytes.resize(rowBytes * height);
    rows.resize(height);
    for (png_uint_32 y = 0; y < height; ++y)
        rows[y] = out.bytes.data() + y * rowBytes;
    png_read_image(png, rows.data());
    png_read_end(png, nullptr);
    png_destroy_read_struct(&png, &info, nullptr);
}

// libjpeg: its default error manager calls exit(); this one longjmps back to decodeJpeg.
struct JpegError {
    jpeg_error_mgr manager;
    std::jmp_buf jump;
    char message[JMSG_LENGTH_MAX] = "";
};

[[noreturn]] void jpegError(j_common_ptr info) {
    auto* error = reinterpret_cast<JpegError*>(info->err);
    info->err->format_message(info, error->message);
    std::longjmp(error->jump, 1);
}

// Warnings and traces: none printed; but a warning of missing or corrupt data is an error, for
// libjpeg would go on and fill the rest of the image with grey.
void jpegMessage(j_common_ptr info, int level) {
    if (level != -1)
        return;
    auto* error = reinterpret_cast<JpegError*>(info->err);
    switch (error->manager.msg_code) {
    case JWRN_JPEG_EOF:
        std::snprintf(error->message, sizeof error->message, "the file ends early");
        std::longjmp(error->jump, 1);
    case JWRN_HIT_MARKER:
    case JWRN_HUFF_BAD_CODE:
    case JWRN_MUST_RESYNC:
    case JWRN_BOGUS_PROGRESSION:
    case JWRN_NOT_SEQUENTIAL: jpegError(info);
    default: return; // an unknown JFIF revision, extraneous bytes: the image is whole
    }
}

void decodeJpeg(const std::string& bytes, std::uint64_t maxBytes, Decoded& out) {
    jpeg_decompress_struct info;
    JpegError error;
    info.err = jpeg_std_error(&error.manager);
    error.manager.error_exit = jpegError;
    error.manager.emit_message = jpegMessage;
    if (setjmp(error.jump)) {
        jpeg_destroy_decompress(&info);
        if (out.error.empty())
            out.error = std::string("not a readable JPEG: ") + error.message;
        out.bytes.clear();
        return;
    }
    jpeg_create_decompress(&info);
    jpeg_mem_src(&info, reinterpret_cast<const unsigned char*>(bytes.data()),
                 static_cast<unsigned long>(bytes.size()));
    jpeg_read_header(&info, TRUE);
    out.error = sizeProblem(info.image_width, info.image_height,
                            maxBytes); // no object may live across the longjmp below
    if (!out.error.empty()) {
        std::longjmp(error.jump, 1);
    }
    if (info.jpeg_color_space == JCS_CMYK || info.jpeg_color_space == JCS_YCCK) {
        out.error = "a CMYK JPEG is not supported; save it as RGB";
        std::longjmp(error.jump, 1);
    }
    info.out_color_space = info.num_components == 1 ? JCS_GRAYSCALE : JCS_RGB;
    jpeg_start_decompress(&info);
    out.width = int(info.output_width);
    out.height = int(info.output_height);
    out.channels = info.output_components;
    out.bits = 8;
    const std::size_t rowBytes = std::size_t(out.width) * std::size_t(out.channels);
    out.bytes.resize(rowBytes * std::size_t(out.height));
    while (info.output_scanline < info.output_height) {
        JSAMPROW row = out.bytes.data() + info.output_scanline * rowBytes;
        jpeg_read_scanlines(&info, &row, 1);
    }
    jpeg_finish_decompress(&info);
    jpeg_destroy_decompress(&info);
}

bool startsWith(const std::string& bytes, const char* signature, std::size_t length) {
    return bytes.size() >= length && std::memcmp(bytes.data(), signature, length) == 0;
}

} // namespace

float srgbToLinear(float encoded) {
    return encoded <= 0.04045f ? encoded / 12.92f : std::pow((encoded + 0.055f) / 1.055f, 2.4f);
}

Texture decodeTexture(const std::string& bytes, const std::string& name, TextureValues values,
                      std::uint64_t maxBytes) {
    Decoded d;
    if (startsWith(bytes, "\x89PNG\r\n\x1a\n", 8))
        decodePng(bytes, maxBytes, d);
    else if (startsWith(bytes, "\xff\xd8\xff", 3))
        decodeJpeg(bytes, maxBytes, d);
    else
        d.error = "not a PNG or JPEG file";
    if (!d.error.empty())
        throw InputError({name, 0, 0, ""}, d.error);
    // 8-bit samples through a table; 16-bit ones computed (65536 entries would be as slow to fill).
    float table[256];
    for (int i = 0; i < 256; ++i)
        table[i] = values == TextureValues::Srgb ? srgbToLinear(float(i) / 255) : float(i) / 255;
    // A colour sample, sRGB-decoded where the values are colours; alpha never is.
    auto sample = [&](std::size_t index, bool colour) {
        if (d.bits == 8)
            return colour ? table[d.bytes[index]] : float(d.bytes[index]) / 255;
        const float v = float((d.bytes[2 * index] << 8) | d.bytes[2 * index + 1]) / 65535;
        return colour && values == TextureValues::Srgb ? srgbToLinear(v) : v;
    };
    const std::size_t count = std::size_t(d.width) * std::size_t(d.height);
    std::vector<glm::vec4> texels(count);
    const auto c = std::size_t(d.channels);
    const bool alpha = c == 2 || c == 4;
    for (std::size_t i = 0; i < count; ++i) {
        const std::size_t at = i * c;
        glm::vec4& t = texels[i];
        if (c <= 2)
            t = glm::vec4(sample(at, true));
        else
            for (std::size_t k = 0; k < 3; ++k)
                t[int(k)] = sample(at + k, true);
        t.a = alpha ? sample(at + c - 1, false) : 1.0f;
    }
    d.bytes = {};
    return Texture(d.width, d.height, std::move(texels), c, name);
}

} // namespace illum
