// The scaling study of `illum bench`: each sweep stays within the sides and triangle counts it is
// given, and its progress lines give the figures its table does.
#include <gtest/gtest.h>

#include "report/scaling.h"

namespace illum {
namespace {

TEST(Scaling, BothSweepsStayWithinTheLargestSideAndTriangleCount) {
    ScalingOptions options;
    options.algorithms = {Hsr::ZBuffer};
    options.maxTriangles = 1000;
    options.maxSide = 256; // below the triangle sweep's own 512
    options.threads = 1;
    std::vector<std::string> lines;
    const ScalingStudy study =
        runScalingStudy(options, [&](const std::string& line) { lines.push_back(line); });
    ASSERT_EQ(study.runs.size(), 2u); // 1000 triangles at 256^2; 256^2 at 1000 triangles
    const std::string table = scalingTable(study);
    for (std::size_t i = 0; i < study.runs.size(); ++i) {
        const ScalingRun& run = study.runs[i];
        SCOPED_TRACE(lines[i]);
        ASSERT_TRUE(run.ok) << run.error;
        EXPECT_EQ(run.side, 256);
        EXPECT_LE(run.triangles, 1000u * 11 / 10); // the sphere field's count is about it
        // "... N ms, M MiB" in the line and "| N | M |" in the table.
        const std::size_t ms = lines[i].rfind(": ") + 2, unit = lines[i].find(" ms, ", ms),
                          mib = lines[i].find(" MiB", unit);
        const std::string figures = "| " + lines[i].substr(ms, unit - ms) + " | " +
                                    lines[i].substr(unit + 5, mib - unit - 5) + " |";
        EXPECT_NE(table.find(figures), std::string::npos) << table;
    }
}

} // namespace
} // namespace illum
