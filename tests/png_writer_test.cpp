// PNG output read back with libpng: the 8-bit codes (round(255 x), clamped, sRGB curve where
// asked) and the write-aside-then-rename promise.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <png.h>
#include <sstream>
#include <string>
#include <vector>

#include "image/png_writer.h"
#include "test_util.h"

namespace illum {
namespace {

namespace fs = std::filesystem;

struct Decoded {
    int width = 0, height = 0;
    std::vector<unsigned char> rgb;
};

// Reads a PNG as 8-bit RGB through libpng's simplified API.
Decoded readPng(const std::string& path) {
    png_image image{};
    image.version = PNG_IMAGE_VERSION;
    Decoded decoded;
    if (!png_image_begin_read_from_file(&image, path.c_str())) {
        ADD_FAILURE() << "cannot read " << path << ": " << image.message;
        return decoded;
    }
    EXPECT_EQ(image.format, PNG_FORMAT_RGB) << "an 8-bit RGB file, no alpha";
    image.format = PNG_FORMAT_RGB;
    decoded.width = int(image.width);
    decoded.height = int(image.height);
    decoded.rgb.resize(PNG_IMAGE_SIZE(image));
    if (!png_image_finish_read(&image, nullptr, decoded.rgb.data(), 0, nullptr))
        ADD_FAILURE() << "cannot decode " << path << ": " << image.message;
    png_image_free(&image);
    return decoded;
}

using test::readFile;

// The files in `folder` whose names hold ".tmp-", the writer's files aside.
std::vector<fs::path> tempFiles(const fs::path& folder) {
    std::vector<fs::path> found;
    for (const auto& entry : fs::directory_iterator(folder))
        if (entry.path().filename().string().find(".tmp-") != std::string::npos)
            found.push_back(entry.path());
    return found;
}

// An image whose channels, in row order, are `values` (a multiple of 3 per row of `width`).
Image imageOf(int width, const std::vector<float>& values) {
    int height = int(values.size() / 3) / width;
    Image image(width, height);
    for (std::size_t i = 0; i < values.size(); ++i)
        image.pixels[i / 3][int(i % 3)] = values[i];
    return image;
}

struct Code {
    float value;
    int byte;
};

void expectCodes(const std::vector<Code>& codes, Display display) {
    ASSERT_EQ(codes.size() % 6, 0u);
    std::vector<float> values;
    for (const Code& c : codes)
        values.push_back(c.value);
    test::TempDir dir;
    std::string path = (dir / "codes.png").string();
    writePng(imageOf(2, values), path, display);
    Decoded decoded = readPng(path);
    EXPECT_EQ(decoded.width, 2);
    EXPECT_EQ(decoded.height, int(codes.size() / 6));
    ASSERT_EQ(decoded.rgb.size(), codes.size());
    for (std::size_t i = 0; i < codes.size(); ++i)
        EXPECT_EQ(int(decoded.rgb[i]), codes[i].byte) << "value " << codes[i].value;
}

TEST(PngWriter, LinearWritesRound255TimesTheValueClamped) {
    expectCodes({{0.0f, 0},
                 {1.0f, 255},
                 {0.5f, 128}, // 127.5 rounds half away from zero
                 {0.2f, 51},
                 {1.0f / 255, 1},
                 {0.498f, 127}, // 126.99
                 {0.502f, 128}, // 128.01
                 {0.25f, 64},   // 63.75
                 {-0.5f, 0},    // clamped
                 {2.0f, 255},   // clamped
                 {1e30f, 255},
                 {-1e30f, 0}},
                Display::Linear);
}

TEST(PngWriter, SrgbAppliesTheTransferCurveBeforeRounding) {
    // 1.055 x^(1/2.4) - 0.055 above 0.0031308, 12.92 x below; then round(255 y), by hand:
    // 0.5 -> 0.73536 -> 187.52 -> 188; 0.2 -> 0.48453 -> 123.55 -> 124;
    // 0.8 -> 0.90633 -> 231.11 -> 231; 0.002 -> 0.02584 -> 6.59 -> 7.
    expectCodes({{0.5f, 188},
                 {0.2f, 124},
                 {0.8f, 231},
                 {0.002f, 7},
                 {0.0f, 0},
                 {1.0f, 255},
                 {2.0f, 255},
                 {-1.0f, 0},
                 {0.5f, 188},
                 {0.5f, 188},
                 {0.5f, 188},
                 {0.5f, 188}},
                Display::Srgb);
}

TEST(PngWriter, OnlySrgbOutputIsTaggedWithAColourSpace) {
    test::TempDir dir;
    Image image(1, 1, Colour(0.5f));
    writePng(image, (dir / "linear.png").string(), Display::Linear);
    writePng(image, (dir / "srgb.png").string(), Display::Srgb);
    std::string linear = readFile(dir / "linear.png"), srgb = readFile(dir / "srgb.png");
    // "Written directly (no gamma)": no chunk that would make a viewer convert the values.
    EXPECT_EQ(linear.find("gAMA"), std::string::npos);
    EXPECT_EQ(linear.find("sRGB"), std::string::npos);
    EXPECT_NE(srgb.find("sRGB"), std::string::npos);
}

// The files this process has open that have no name (O_TMPFILE): Linux shows each as
// "FOLDER/#INODE (deleted)" in /proc/self/fd.
std::vector<fs::path> unnamedOpenFiles() {
    std::vector<fs::path> found;
    for (const auto& entry : fs::directory_iterator("/proc/self/fd")) {
        std::error_code error;
        fs::path target = fs::read_symlink(entry.path(), error);
        const std::string name = target.filename().string();
        if (!error && name.rfind("#", 0) == 0 && name.find(" (deleted)") != std::string::npos)
            found.push_back(target);
    }
    return found;
}

TEST(PngWriter, WritesAnUnnamedFileInTheTargetsFolderUntilCommitted) {
    test::TempDir dir;
    std::string path = dir.write("out.png", "previous");
    const Colour row[2] = {Colour(1, 0, 0), Colour(0, 0, 1)};
    {
        PngWriter writer(path, 2, 2, Display::Linear);
        writer.writeRow(row);
        writer.writeRow(row);
        EXPECT_EQ(readFile(path), "previous") << "the target is untouched until commit";
        EXPECT_TRUE(tempFiles(dir.path()).empty()) << "nothing a kill could leave behind";
        std::vector<fs::path> unnamed = unnamedOpenFiles();
        ASSERT_EQ(unnamed.size(), 1u);
        // In the target's folder, so that linking it in is one file system's rename.
        EXPECT_EQ(unnamed[0].parent_path(), fs::canonical(dir.path()));
        writer.commit();
        EXPECT_TRUE(tempFiles(dir.path()).empty());
        EXPECT_TRUE(unnamedOpenFiles().empty());
    }
    Decoded decoded = readPng(path);
    const std::vector<unsigned char> twoRows = {255, 0, 0, 0, 0, 255, 255, 0, 0, 0, 0, 255};
    EXPECT_EQ(decoded.rgb, twoRows);
}

TEST(PngWriter, CommitWithoutAPreviousFileCreatesTheTarget) {
    test::TempDir dir;
    std::string path = (dir / "new.png").string();
    const Colour row[1] = {Colour(0, 1, 0)};
    PngWriter writer(path, 1, 1, Display::Linear);
    writer.writeRow(row);
    EXPECT_TRUE(fs::is_empty(dir.path()));
    writer.commit();
    EXPECT_EQ(readPng(path).rgb, (std::vector<unsigned char>{0, 255, 0}));
    EXPECT_EQ(std::distance(fs::directory_iterator(dir.path()), fs::directory_iterator()), 1);
}

// The file replaced keeps its mode: the new one was the umask's, so a render kept private (0600)
// or read-only (0444) became 0644 when written again (the stop-26 user's D-g).
TEST(PngWriter, AReplacedFileKeepsItsPermissions) {
    test::TempDir dir;
    const std::string path = dir.write("out.png", "previous");
    const Colour row[1] = {Colour(1)};
    for (const fs::perms mode : {fs::perms::owner_read | fs::perms::owner_write,
                                 fs::perms::owner_read | fs::perms::group_read}) {
        fs::permissions(path, mode);
        PngWriter writer(path, 1, 1, Display::Linear);
        writer.writeRow(row);
        writer.commit();
        EXPECT_EQ(fs::status(path).permissions(), mode);
        EXPECT_EQ(readPng(path).rgb, (std::vector<unsigned char>{255, 255, 255}));
    }
}

TEST(PngWriter, DestroyedUncommittedWriterLeavesNoFile) {
    test::TempDir dir;
    std::string path = (dir / "out.png").string();
    const Colour row[3] = {Colour(0.1f), Colour(0.2f), Colour(0.3f)};
    {
        PngWriter writer(path, 3, 2, Display::Linear);
        writer.writeRow(row); // one row of two, as when a render fails half-way
    }
    EXPECT_FALSE(fs::exists(path));
    EXPECT_TRUE(fs::is_empty(dir.path()));
    {
        PngWriter never(path, 3, 2, Display::Srgb); // nothing written at all
    }
    EXPECT_TRUE(fs::is_empty(dir.path()));
}

TEST(PngWriter, DestroyedUncommittedWriterLeavesAnExistingFileAlone) {
    test::TempDir dir;
    const std::string previous("old bytes\x00\x01", 11);
    std::string path = dir.write("out.png", previous);
    const Colour row[1] = {Colour(1)};
    {
        PngWriter writer(path, 1, 3, Display::Linear);
        writer.writeRow(row);
    }
    EXPECT_EQ(readFile(path), previous);
    EXPECT_TRUE(tempFiles(dir.path()).empty());
}

TEST(PngWriter, CommitBeforeEveryRowIsRefusedAndWritesNothing) {
    test::TempDir dir;
    std::string path = (dir / "out.png").string();
    const Colour row[1] = {Colour(1)};
    {
        PngWriter writer(path, 1, 2, Display::Linear);
        writer.writeRow(row);
        EXPECT_THROW(writer.commit(), std::logic_error);
    }
    EXPECT_TRUE(fs::is_empty(dir.path()));
}

TEST(PngWriter, MissingFolderIsAnErrorThatNamesThePath) {
    test::TempDir dir;
    std::string path = (dir / "missing" / "out.png").string();
    try {
        writePng(Image(1, 1), path);
        FAIL() << "expected an error";
    } catch (const std::runtime_error& e) {
        EXPECT_EQ(std::string(e.what()), "cannot write " + path + ": No such file or directory");
    }
    EXPECT_TRUE(fs::is_empty(dir.path()));
}

// A path beyond PATH_MAX whose folder exists ("./" repeated): refused when the writer opens,
// before any row, with the length; the message quotes kQuotedPath bytes of it and "...".
TEST(PngWriter, PathLongerThanTheSystemAllowsIsRefusedAtOnce) {
    test::TempDir dir;
    std::string folder = dir.path().string();
    while (folder.size() < 5000)
        folder += "/.";
    const std::string path = folder + "/out.png";
    try {
        PngWriter writer(path, 1, 1, Display::Linear);
        FAIL() << "expected an error";
    } catch (const UsageError& e) {
        const std::string message = e.what();
        EXPECT_EQ(message, "cannot write " + path.substr(0, kQuotedPath) + "...: the path is " +
                               std::to_string(path.size()) +
                               " bytes, more than the 4095 the system allows");
    }
    EXPECT_TRUE(fs::is_empty(dir.path()));
}

// An output whose name is as long as its folder allows can still replace an earlier one: the
// temporary name beside it ("NAME.tmp-PID") is cut short to fit.
TEST(PngWriter, ReplacesAnOutputWithTheLongestNameAllowed) {
    test::TempDir dir;
    const std::string path = dir.write(std::string(255, 'n'), "previous");
    writePng(Image(1, 1, Colour(1)), path);
    EXPECT_EQ(readPng(path).rgb, (std::vector<unsigned char>{255, 255, 255}));
    EXPECT_EQ(std::distance(fs::directory_iterator(dir.path()), fs::directory_iterator()), 1);
}

} // namespace
} // namespace illum
