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
    run.fromZBuffer.differingPixels = 1;
    EXPECT_EQ(algorithmCaption(run, true),
              (std::vector<std::string>{"12 ms, 3.0 MiB peak", "1 pixel differs from zbuffer"}));
    run.fromZBuffer.differingPixels = 23041;
    EXPECT_EQ(algorithmCaption(run, true).at(1), "23041 pixels differ from zbuffer");
    EXPECT_EQ(algorithmCaption(run, false).at(1), "no zbuffer render to compare");
    AlgorithmRun failed;
    failed.error = "scenes/a b.json:3:14: radiosity: too many patches";
    EXPECT_EQ(algorithmCaption(failed, true),
              (std::vector<std::string>{"radiosity: too many patches"}));
}

} // namespace
} // namespace illum
