// Image textures: PNG of 8 and 16 bits, grey to RGBA, sRGB-decoded as colour and taken as stored
// as data; a truncated or oversized file is an InputError before its texels are allocated, and a
// broken JPEG is one too (libjpeg's own error handler would exit the process).
#include <gtest/gtest.h>

#include <cstdio>
#include <cstring>
#include <jpeglib.h>
#include <png.h>

#include "core/error.h"
#include "core/limits.h"
#include "test_util.h"
#include "texture/image_file.h"

namespace illum {
namespace {

using test::pngOf;

// CRC-32 as PNG chunks carry it (ISO 3309), bit by bit.
std::uint32_t crc32(const std::string& bytes) {
    std::uint32_t c = 0xffffffffu;
    for (unsigned char byte : bytes) {
        c ^= byte;
        for (int k = 0; k < 8; ++k)
            c = c & 1 ? 0xedb88320u ^ (c >> 1) : c >> 1;
    }
    return c ^ 0xffffffffu;
}

// A baseline JPEG of `width` x `height` RGB pixels, by libjpeg, at quality 90.
std::string jpegOf(int width, int height, const std::vector<unsigned char>& rgb) {
    jpeg_compress_struct info;
    jpeg_error_mgr error;
    info.err = jpeg_std_error(&error);
    jpeg_create_compress(&info);
    unsigned char* bytes = nullptr;
    unsigned long size = 0;
    jpeg_mem_dest(&info, &bytes, &size);
    info.image_width = JDIMENSION(width);
    info.image_height = JDIMENSION(height);
    info.input_components = 3;
    info.in_color_space = JCS_RGB;
    jpeg_set_defaults(&info);
    jpeg_set_quality(&info, 90, TRUE);
    jpeg_start_compress(&info, TRUE);
    for (int y = 0; y < height; ++y) {
        JSAMPROW row = const_cast<unsigned char*>(rgb.data()) + std::size_t(y) * width * 3;
        jpeg_write_scanlines(&info, &row, 1);
    }
    jpeg_finish_compress(&info);
    jpeg_destroy_compress(&info);
    std::string out(reinterpret_cast<const char*>(bytes), size);
    std::free(bytes);
    return out;
}

std::string errorOf(const std::string& bytes, std::uint64_t maxBytes = 64 * kMiB) {
    try {
        decodeTexture(bytes, "t.png", TextureValues::Srgb, maxBytes);
    } catch (const InputError& e) {
        return e.message();
    }
    return "(decoded)";
}

TEST(ImageFile, EightBitRgbaIsSrgbDecodedAsColourAndKeptAsData) {
    // 2 x 1: (188, 0, 255, 128) and (0, 10, 255, 255); row 0 the top.
    const std::string png =
        pngOf(2, 1, PNG_COLOR_TYPE_RGBA, 8, {188, 0, 255, 128, 0, 10, 255, 255});
    const Texture colour = decodeTexture(png, "t.png", TextureValues::Srgb, 64 * kMiB);
    ASSERT_EQ(colour.width(), 2);
    EXPECT_EQ(colour.channels(), 4);
    EXPECT_TRUE(colour.hasAlpha());
    const glm::vec4 a = colour.level(0).at(0, 0);
    EXPECT_NEAR(a.r, std::pow((188 / 255.0f + 0.055f) / 1.055f, 2.4f), 1e-6f);
    EXPECT_NEAR(a.r, 0.5029f, 1e-3f); // sRGB 188 is about half the light
    EXPECT_EQ(a.g, 0);
    EXPECT_EQ(a.b, 1);
    EXPECT_NEAR(a.a, 128 / 255.0f, 1e-6f); // alpha is never decoded
    EXPECT_NEAR(colour.level(0).at(1, 0).g, (10 / 255.0f) / 12.92f, 1e-6f); // the linear toe
    const Texture data = decodeTexture(png, "t.png", TextureValues::AsStored, 64 * kMiB);
    EXPECT_NEAR(data.level(0).at(0, 0).r, 188 / 255.0f, 1e-6f);
}

TEST(ImageFile, SixteenBitGreyAndAlphaKeepsItsPrecision) {
    // One texel: grey 0x1234, alpha 0xffff.
    const std::string png = pngOf(1, 1, PNG_COLOR_TYPE_GRAY_ALPHA, 16, {0x12, 0x34, 0xff, 0xff});
    const Texture t = decodeTexture(png, "t.png", TextureValues::AsStored, 64 * kMiB);
    EXPECT_EQ(t.channels(), 2);
    const glm::vec4 texel = t.level(0).at(0, 0);
    EXPECT_NEAR(texel.r, 0x1234 / 65535.0f, 1e-7f);
    EXPECT_EQ(texel.r, texel.g);
    EXPECT_EQ(texel.r, texel.b);
    EXPECT_EQ(texel.a, 1);
}

TEST(ImageFile, BadFilesAreInputErrors) {
    const std::string png = pngOf(4, 4, PNG_COLOR_TYPE_GRAY, 8, std::vector<unsigned char>(16, 7));
    EXPECT_EQ(errorOf("hello"), "not a PNG or JPEG file");
    EXPECT_EQ(errorOf(png.substr(0, png.size() / 2)).rfind("not a readable PNG: ", 0), 0u);
    // The header claims 20000 x 10: refused before any texel is allocated.
    std::string wide = png;
    const unsigned char width[4] = {0, 0, 0x4e, 0x20};
    std::memcpy(wide.data() + 16, width, 4);
    const std::uint32_t crc = crc32(wide.substr(12, 17)); // IHDR's type and data
    for (int i = 0; i < 4; ++i)
        wide[std::size_t(29 + i)] = char(crc >> (24 - 8 * i));
    EXPECT_NE(errorOf(wide).find("20000 x 4 texels, more than 16384 a side"), std::string::npos)
        << errorOf(wide);
    // Within the sides but beyond the memory left.
    EXPECT_NE(errorOf(png, 100).find("more than the memory left"), std::string::npos);
    // A JPEG that breaks off after its signature: an error, not libjpeg's exit().
    EXPECT_EQ(errorOf("\xff\xd8\xff\xe0 broken").rfind("not a readable JPEG: ", 0), 0u);
}

// A JPEG whose data breaks off or is corrupt is an error, not an image libjpeg fills with grey
// (it only warns of it); a whole one decodes.
TEST(ImageFile, TruncatedOrCorruptJpegIsAnError) {
    std::vector<unsigned char> rgb(64 * 64 * 3);
    for (std::size_t i = 0; i < rgb.size(); ++i)
        rgb[i] = (unsigned char)(i * 7 % 251);
    const std::string jpeg = jpegOf(64, 64, rgb);
    EXPECT_EQ(errorOf(jpeg), "(decoded)");
    EXPECT_EQ(errorOf(jpeg.substr(0, jpeg.size() / 2)), "not a readable JPEG: the file ends early");
    std::string corrupt = jpeg;
    for (std::size_t i = corrupt.size() / 2; i < corrupt.size() / 2 + 16; ++i)
        corrupt[i] = '\xff'; // markers where entropy-coded data should be
    EXPECT_EQ(errorOf(corrupt).rfind("not a readable JPEG: Corrupt JPEG data", 0), 0u)
        << errorOf(corrupt);
}

} // namespace
} // namespace illum
