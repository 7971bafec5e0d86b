// The OpenEXR output: read back with OpenEXR itself, its values are the render's light exactly
// (linear, unclamped, untoned), from every algorithm, the scan-line one's streamed rows included.
#include <gtest/gtest.h>

#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfInputFile.h>
#include <filesystem>

#include "image/exr_writer.h"
#include "test_util.h"

namespace illum {
namespace {

namespace fs = std::filesystem;

// The R, G, B channels of an EXR, as 32-bit floats, row 0 the top.
Image readExr(const std::string& path) {
    Imf::InputFile file(path.c_str());
    const Imath::Box2i window = file.header().dataWindow();
    Image image(window.max.x - window.min.x + 1, window.max.y - window.min.y + 1);
    for (const char* name : {"R", "G", "B"}) {
        const Imf::Channel* channel = file.header().channels().findChannel(name);
        EXPECT_TRUE(channel && channel->type == Imf::FLOAT) << name;
    }
    Imf::FrameBuffer frame;
    for (int c = 0; c < 3; ++c)
        frame.insert(std::string(1, "RGB"[c]),
                     Imf::Slice::Make(Imf::FLOAT, &image.pixels[0][c], window, sizeof(Colour)));
    file.setFrameBuffer(frame);
    file.readPixels(window.min.y, window.max.y);
    return image;
}

void expectSamePixels(const Image& actual, const Image& expected) {
    ASSERT_EQ(actual.width, expected.width);
    ASSERT_EQ(actual.height, expected.height);
    for (std::size_t i = 0; i < expected.pixels.size(); ++i)
        ASSERT_EQ(actual.pixels[i], expected.pixels[i]) << "pixel " << i;
}

TEST(ExrWriter, ValuesComeBackExactlyUnclampedAndInPlace) {
    test::TempDir dir;
    Image image(3, 2);
    image.at(0, 0) = Colour(0.1f, 0.2f, 0.3f);
    image.at(2, 0) = Colour(3.5f, 1e6f, 0);
    image.at(1, 1) = Colour(-0.25f, 1.0f / 3, 65505);
    const std::string path = (dir / "out.exr").string();
    writeImage(image, path);
    expectSamePixels(readExr(path), image);
    EXPECT_EQ(std::distance(fs::directory_iterator(dir.path()), fs::directory_iterator()), 1);
}

TEST(ExrWriter, AnUncommittedFileLeavesTheOutputAsItWas) {
    test::TempDir dir;
    const std::string path = dir.write("out.exr", "previous");
    const Colour row[2] = {Colour(1), Colour(2)};
    {
        ExrWriter writer(path, 2, 2);
        writer.writeRow(row);
        EXPECT_THROW(writer.commit(), std::logic_error);
    }
    EXPECT_EQ(test::readFile(path), "previous");
    EXPECT_EQ(std::distance(fs::directory_iterator(dir.path()), fs::directory_iterator()), 1);
}

TEST(ImageWriter, TheNameSaysTheFormat) {
    EXPECT_EQ(formatOf("a.exr"), ImageFormat::Exr);
    EXPECT_EQ(formatOf("dir/A.EXR"), ImageFormat::Exr);
    EXPECT_EQ(formatOf("a.exr.png"), ImageFormat::Png);
    EXPECT_EQ(formatOf("exr"), ImageFormat::Png);
    EXPECT_EQ(formatOf("out"), ImageFormat::Png);
    EXPECT_EQ(formatNamedBy("a.PNG"), ImageFormat::Png);
    EXPECT_EQ(formatNamedBy("a.jpg"), std::nullopt);
    EXPECT_EQ(formatNamedBy("out"), std::nullopt);
}

// A light of intensity 4 on a white quad: its light is far above 1, which the PNG clamps and
// the EXR keeps; both agree where the PNG is not clamped.
const char* kBright = R"({"image": {"width": 24, "height": 16},
 "render": {"samples": 2},
 "camera": {"eye": [0, 0, 3], "target": [0, 0, 0]},
 "eye": {"filter": [1, 0.5, 0.25]},
 "lights": [{"type": "ambient", "color": [0.1, 0.1, 0.1]},
            {"type": "point", "position": [1, 1, 2], "color": [4, 4, 4]}],
 "objects": [{"sphere": {"radius": 0.8, "segments": 12}}]})";

TEST(ExrWriter, HoldsTheRendersLightUntonedFromEveryAlgorithm) {
    test::TempDir dir;
    SceneFile file = test::sceneFileFromJson(kBright);
    for (Hsr hsr : {Hsr::ZBuffer, Hsr::Painter, Hsr::Scanline, Hsr::Raycast}) {
        file.options.hsr = hsr;
        Stats stats;
        const Image light = renderLight(file.scene, file.options, stats);
        const std::string path = (dir / "out.exr").string();
        renderToFile(file.scene, file.options, path, stats);
        expectSamePixels(readExr(path), light);
        // Bright enough that tone matters, and toned exactly as render() tones.
        float largest = 0;
        for (const Colour& c : light.pixels)
            largest = std::max(largest, c.r);
        EXPECT_GT(largest, 1.5f) << nameOf(kHsrNames, hsr);
        Image toned = light;
        applyTone(toned, file.options.tone);
        expectSamePixels(render(file.scene, file.options, stats), toned);
    }
}

TEST(ExrWriter, SameBytesAtAnyThreadCount) {
    test::TempDir dir;
    SceneFile file = test::sceneFileFromJson(kBright);
    std::string first;
    for (int threads : {1, 2, 3}) {
        file.options.threads = threads;
        const std::string path = (dir / "out.exr").string();
        Stats stats;
        renderToFile(file.scene, file.options, path, stats);
        const std::string bytes = test::readFile(path);
        ASSERT_FALSE(bytes.empty());
        if (first.empty())
            first = bytes;
        EXPECT_EQ(bytes, first) << threads << " threads";
    }
}

} // namespace
} // namespace illum
