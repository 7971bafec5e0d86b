// `illum compare`'s report (report/compare): the lines under each algorithm's render.
#include <gtest/gtest.h>

#include "report/compare.h"

namespace illum {
namespace {

// The compare sheet's lines under a render: its figures, or why it failed without the file
// position (which would fill the cell).
TEST(Compare, AnAlgorithmsCaptionCountsItsPixelsAndGivesAFailuresReason) {
    AlgorithmRun run;
    run.hsr = Hsr::Painter;
    run.ok = true;
    run.ms = 12.4;
    run.peakBytes = 3 << 20;
    run.fromZBuffer = {1, 3};
    EXPECT_EQ(algorithmCaption(run, true),
              (std::vector<std::string>{"12 ms, 3.0 MiB peak", "1 pixel differs from zbuffer"}));
    run.fromZBuffer = {23041, 1};
    EXPECT_EQ(algorithmCaption(run, true).at(1), "23041 pixels differ from zbuffer");
    EXPECT_EQ(algorithmCaption(run, false).at(1), "no zbuffer render to compare");
    AlgorithmRun failed;
    failed.error = "scenes/a b.json:3:14: radiosity: too many patches";
    EXPECT_EQ(algorithmCaption(failed, true),
              (std::vector<std::string>{"radiosity: too many patches"}));
}

// Where the z-buffer's render failed (wider than it draws, say), the table says the others have
// none to be compared with, as their cells do; it said "0 pixels differ from zbuffer".
TEST(Compare, TheTableSaysWhereThereIsNoZBufferRenderToCompare) {
    std::vector<AlgorithmRun> runs(2);
    runs[0].hsr = Hsr::ZBuffer;
    runs[0].error = "the image is 20000 x 2; too wide";
    runs[1].hsr = Hsr::Scanline;
    runs[1].ok = true;
    runs[1].ms = 1.5;
    runs[1].peakBytes = 1 << 20;
    EXPECT_EQ(
        compareTable(runs),
        (std::vector<std::string>{
            "zbuffer        failed: the image is 20000 x 2; too wide",
            "scanline              1.5 ms        1.0 MiB peak  no zbuffer render to compare"}));
    runs[0].ok = true;
    runs[1].fromZBuffer = {3, 2};
    EXPECT_EQ(compareTable(runs).at(1), "scanline              1.5 ms        1.0 MiB peak  3 "
                                        "pixels differ from zbuffer, by up to 2 codes");
    runs[1].fromZBuffer = {0, 0};
    EXPECT_EQ(compareTable(runs).at(1),
              "scanline              1.5 ms        1.0 MiB peak  0 pixels differ from zbuffer");
}

// What compare counts: every pixel whose 8-bit codes differ, as the PNGs would hold them (the
// stop-26 user's D-b: 76 pixels of scene 10 differed by a code while the sheet said "0 pixels
// differ", under an unstated threshold of 1.5/255), each display's codes its own.
TEST(Compare, CountsEveryPixelWhoseCodesDiffer) {
    const Image a(2, 1, Colour(0));
    Image b = a;
    b.at(0, 0).g = 1.0f / 255; // one code more, within 1.5/255; sRGB: 12.92 codes
    b.at(1, 0).b = 0.1f / 255; // the same code; sRGB: 1.29, one code
    EXPECT_EQ(compareImages(a, b, 1.5f / 255).differingPixels, 0);
    const CodeDifference linear = compareCodes(a, b, Display::Linear);
    EXPECT_EQ(linear.differingPixels, 1);
    EXPECT_EQ(linear.largestCodes, 1);
    const CodeDifference srgb = compareCodes(a, b, Display::Srgb);
    EXPECT_EQ(srgb.differingPixels, 2);
    EXPECT_EQ(srgb.largestCodes, 13);
}

} // namespace
} // namespace illum
