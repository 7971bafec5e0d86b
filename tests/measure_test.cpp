// measureInChild, which `illum compare` and `illum bench` run each render in: the child's result,
// its failure or its timeout come back, and its peak memory is what it touched. The child is a
// fork, so this is also the test that forking works under the sanitizers (it ends with _exit:
// LeakSanitizer does not run in it, and ASan's shadow memory only adds to its peak).
#include <gtest/gtest.h>

#include <csignal>
#include <cstdlib>
#include <fstream>
#include <stdexcept>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

#include "core/error.h"
#include "core/measure.h"

namespace illum {
namespace {

TEST(MeasureInChild, ReturnsWhatTheWorkReturned) {
    Measured m = measureInChild([] { return std::string("rendered\0bytes", 14); }, 30);
    EXPECT_TRUE(m.ok);
    EXPECT_FALSE(m.timedOut);
    EXPECT_EQ(m.result, std::string("rendered\0bytes", 14));
    EXPECT_GE(m.ms, 0);
}

TEST(MeasureInChild, AnExceptionIsAFailedRunWithItsMessage) {
    Measured m = measureInChild([]() -> std::string { throw std::runtime_error("too large"); }, 30);
    EXPECT_FALSE(m.ok);
    EXPECT_EQ(m.result, "too large");
}

// The user's mistake is told apart from a failure, so that a command run in a child (illum
// render --timeout) exits 2 for it as it would without the child.
TEST(MeasureInChild, AnInputOrUsageErrorIsToldApartFromAFailure) {
    Measured input = measureInChild(
        []() -> std::string {
            throw InputError({"scene.json", 3, 7, "camera"}, "bad");
        },
        30);
    EXPECT_FALSE(input.ok);
    EXPECT_TRUE(input.inputError);
    EXPECT_EQ(input.result, "scene.json:3:7: bad (camera)");
    Measured usage = measureInChild([]() -> std::string { throw UsageError("no"); }, 30);
    EXPECT_TRUE(usage.inputError);
    EXPECT_EQ(usage.result, "no");
    Measured memory = measureInChild([]() -> std::string { throw std::bad_alloc(); }, 30);
    EXPECT_FALSE(memory.ok);
    EXPECT_FALSE(memory.inputError);
    EXPECT_EQ(memory.result, "out of memory");
    Measured failed = measureInChild([]() -> std::string { throw std::runtime_error("x"); }, 30);
    EXPECT_FALSE(failed.inputError);
}

// A child does not outlive its parent: a killed illum leaves no render behind it that would go
// on and write the output later.
TEST(MeasureInChild, TheChildDiesWithItsParent) {
    int fds[2];
    ASSERT_EQ(::pipe(fds), 0);
    pid_t parent = ::fork();
    ASSERT_GE(parent, 0);
    if (parent == 0) {
        measureInChild(
            [&] {
                pid_t self = ::getpid();
                (void)!::write(fds[1], &self, sizeof self);
                std::this_thread::sleep_for(std::chrono::seconds(60));
                return std::string();
            },
            120);
        ::_exit(0);
    }
    ::close(fds[1]);
    pid_t child = 0;
    ASSERT_EQ(::read(fds[0], &child, sizeof child), ssize_t(sizeof child));
    ::close(fds[0]);
    ::kill(parent, SIGKILL);
    ASSERT_EQ(::waitpid(parent, nullptr, 0), parent);
    // Gone, or a zombie waiting for whoever adopted it; not asleep for a minute.
    auto running = [child] {
        std::ifstream stat("/proc/" + std::to_string(child) + "/stat");
        std::string pid, name, state;
        return stat >> pid >> name >> state && state != "Z";
    };
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
    while (running() && std::chrono::steady_clock::now() < deadline)
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    EXPECT_FALSE(running()) << "the child " << child << " outlived its parent";
}

TEST(MeasureInChild, PeakMemoryCountsWhatTheChildTouched) {
    constexpr std::size_t kBytes = 64 << 20;
    Measured m = measureInChild(
        [] {
            // Through volatile, so the optimiser cannot drop a block nothing reads back.
            volatile char* block = static_cast<char*>(std::malloc(kBytes));
            for (std::size_t i = 0; i < kBytes; i += 4096)
                block[i] = 1; // every page touched, so resident
            std::string sum(1, block[kBytes / 2]);
            std::free(const_cast<char*>(block));
            return sum;
        },
        30);
    ASSERT_TRUE(m.ok) << m.result;
    EXPECT_GE(m.peakBytes, 0.9 * kBytes);
}

TEST(MeasureInChild, ATimeoutKillsTheChild) {
    Measured m = measureInChild(
        [] {
            std::this_thread::sleep_for(std::chrono::seconds(30));
            return std::string("late");
        },
        0.2);
    EXPECT_FALSE(m.ok);
    EXPECT_TRUE(m.timedOut);
    EXPECT_EQ(m.result, "timed out");
}

TEST(MeasureInChild, AChildKilledBySignalSaysSo) {
    Measured m = measureInChild(
        []() -> std::string {
            std::raise(SIGKILL);
            return "unreachable";
        },
        30);
    EXPECT_FALSE(m.ok);
    EXPECT_EQ(m.result, "killed by signal Killed");
}

} // namespace
} // namespace illum
