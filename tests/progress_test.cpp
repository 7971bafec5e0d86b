// The progress line (core/progress): what it says and when, and that every visibility algorithm
// reports all of its main pass without changing a byte of the image.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cstring>
#include <thread>

#include "test_util.h"

namespace illum {
namespace {

TEST(ProgressLine, SaysThePercentageAndTheTimeLeft) {
    // A quarter done after 3 s: 12 s in all, 9 left.
    EXPECT_EQ(ProgressLine::text(25, 100, 3), "illum: rendering 25% (3 s, about 9 s left)");
    EXPECT_EQ(ProgressLine::text(1, 2, 1), "illum: rendering 50% (1 s, about 1 s left)");
}

TEST(ProgressLine, SaysNothingOfAShortRender) {
    EXPECT_EQ(ProgressLine::text(90, 100, 1), "");  // 1.1 s in all
    EXPECT_EQ(ProgressLine::text(1, 100, 0.3), ""); // too soon to tell
    EXPECT_EQ(ProgressLine::text(0, 100, 1), "");   // nothing done yet, and only 1 s gone
    EXPECT_EQ(ProgressLine::text(0, 0, 1), "");     // no pass has begun, and only 1 s gone
    EXPECT_EQ(ProgressLine::text(0, 100, 3), "illum: rendering 0% (3 s)");
}

// The work before the main pass counts no item (a 4096-segment sphere's binning took 11 s in
// silence): the line's own thread draws it at 0%, as docs/scene-format.md says.
TEST(ProgressLine, ShowsTheWorkBeforeTheMainPassAtZero) {
    EXPECT_EQ(ProgressLine::text(0, 0, 5), "illum: rendering 0% (5 s)");
    std::FILE* out = std::tmpfile();
    ASSERT_NE(out, nullptr);
    std::atomic<double> now = 100;
    {
        ProgressLine line(
            out, [&] { return now.load(); }, 1e-3);
        now = 109; // nothing expected, nothing done, 9 s gone
        for (int i = 0; i < 1000 && std::ftell(out) == 0; ++i)
            std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    std::rewind(out);
    char buffer[64] = {};
    const std::size_t n = std::fread(buffer, 1, sizeof buffer - 1, out);
    std::fclose(out);
    EXPECT_EQ(std::string(buffer, n), "\rillum: rendering 0% (9 s)\x1b[K\r\x1b[K");
}

// Drawn in place, at most every 0.2 s, and erased at the end.
TEST(ProgressLine, DrawsInPlaceAndErasesItself) {
    std::FILE* out = std::tmpfile();
    ASSERT_NE(out, nullptr);
    double now = 100;
    {
        ProgressLine line(
            out, [&] { return now; }, 1e9); // drawn by done() alone
        line.expect(10);
        now = 100.1;
        line.done(); // too soon
        now = 101;
        line.done(); // 2 of 10 after 1 s: 5 s in all
        now = 101.1;
        line.done(); // drawn 0.1 s ago
        now = 101.5;
        line.done(); // 4 of 10 after 1.5 s
    }                // the destructor erases the line
    std::rewind(out);
    char buffer[256] = {};
    const std::size_t n = std::fread(buffer, 1, sizeof buffer - 1, out);
    std::fclose(out);
    EXPECT_EQ(std::string(buffer, n), "\rillum: rendering 20% (1 s, about 4 s left)\x1b[K"
                                      "\rillum: rendering 40% (2 s, about 2 s left)\x1b[K"
                                      "\r\x1b[K");
}

struct Counting final : Progress {
    std::atomic<std::int64_t> expected{0}, finished{0};
    void expect(std::int64_t items) override { expected += items; }
    void done(std::int64_t items) override { finished += items; }
};

const char* kScene = R"({"image": {"width": 150, "height": 90},
 "camera": {"eye": [0, 1, 4], "target": [0, 0, 0]},
 "lights": [{"type": "point", "position": [2, 3, 2]}],
 "objects": [{"sphere": {"segments": 12}}, {"plane": {"size": 6}, "translate": [0, -1, 0]}]})";

TEST(Progress, EveryAlgorithmReportsAllItsWorkAndNoByteChanges) {
    for (const auto& [name, hsr] : kHsrNames) {
        SceneFile file = test::sceneFileFromJson(kScene);
        file.options.hsr = hsr;
        file.options.samples = 4;
        const Image quiet = test::renderScene(file);
        Counting counting;
        file.options.progress = &counting;
        const Image watched = test::renderScene(file);
        EXPECT_GT(counting.expected, 0) << name;
        EXPECT_EQ(counting.finished, counting.expected) << name;
        EXPECT_EQ(0, std::memcmp(quiet.pixels.data(), watched.pixels.data(),
                                 quiet.pixels.size() * sizeof(Colour)))
            << name;
    }
}

// Scan-line streaming a normalized image renders twice: both passes are counted.
TEST(Progress, StreamedNormalizeCountsBothPasses) {
    test::TempDir dir;
    SceneFile file = test::sceneFileFromJson(kScene);
    file.options.hsr = Hsr::Scanline;
    file.options.tone = Tone::Normalize;
    Counting counting;
    file.options.progress = &counting;
    Stats stats;
    renderToFile(file.scene, file.options, (dir / "out.png").string(), stats);
    EXPECT_EQ(counting.expected, 2 * 90);
    EXPECT_EQ(counting.finished, 2 * 90);
}

} // namespace
} // namespace illum
