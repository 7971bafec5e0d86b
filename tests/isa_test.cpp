// The run-time choice of instruction set: whatever is chosen, this CPU runs it.
#include <gtest/gtest.h>

#include <cstdlib>
#include <cstring>

#include "core/isa.h"

namespace illum {
namespace {

TEST(Isa, TheChosenSetRunsHere) {
    EXPECT_TRUE(cpuRuns(Isa::Baseline));
    EXPECT_TRUE(cpuRuns(hostIsa()));
    if (const char* cap = std::getenv("ILLUM_ISA"); cap && std::strcmp(cap, "baseline") == 0) {
        EXPECT_EQ(hostIsa(), Isa::Baseline);
    }
    EXPECT_STREQ(isaName(Isa::Baseline), "baseline");
    EXPECT_STREQ(isaName(Isa::Avx2), "avx2");
}

} // namespace
} // namespace illum
