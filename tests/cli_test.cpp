// The illum command line, run as a user runs it: exit codes, messages on stderr, and the
// promise that OUT is either a whole new PNG or left exactly as it was.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <sys/stat.h>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

#include "illum.h"
#include "test_util.h"

namespace illum {
namespace {

namespace fs = std::filesystem;

struct CliResult {
    int status = -1; // the exit status, or -1 if the process did not exit normally
    std::string out, err;
};

using test::quote;
using test::readFile;

bool startsWith(const std::string& text, const std::string& prefix) {
    return text.compare(0, prefix.size(), prefix) == 0;
}

bool contains(const std::string& text, const std::string& part) {
    return text.find(part) != std::string::npos;
}

const std::string kPngSignature("\x89PNG\r\n\x1a\n", 8);

// A big-endian 32-bit number at `offset`, as PNG stores the IHDR width and height.
std::uint32_t bigEndian(const std::string& bytes, std::size_t offset) {
    std::uint32_t value = 0;
    for (std::size_t i = 0; i < 4; ++i)
        value = value << 8 | static_cast<unsigned char>(bytes.at(offset + i));
    return value;
}

class Cli : public testing::Test {
protected:
    void SetUp() override {
        m_scene = m_dir.write("scene.json", R"({"image": {"width": 8, "height": 6},
 "camera": {"eye": [0, 0, 3], "target": [0, 0, 0]},
 "lights": [{"type": "directional", "direction": [0, 0, -1]}],
 "objects": [{"cube": {}}]})");
        m_output = (m_dir / "out.png").string();
    }

    // Nothing a run writes aside may stay behind, whatever the outcome.
    void TearDown() override {
        for (const auto& entry : fs::recursive_directory_iterator(m_dir.path()))
            EXPECT_FALSE(contains(entry.path().filename().string(), ".tmp-")) << entry.path();
    }

    // Runs the built illum with `args` (already quoted where needed).
    CliResult run(const std::string& args) const {
        fs::path out = m_capture / "stdout", err = m_capture / "stderr";
        std::string command = quote(ILLUM_CLI) + " " + args + " >" + quote(out.string()) + " 2>" +
                              quote(err.string()) + " </dev/null";
        int status = std::system(command.c_str());
        CliResult result;
        result.status = status != -1 && WIFEXITED(status) ? WEXITSTATUS(status) : -1;
        result.out = readFile(out);
        result.err = readFile(err);
        return result;
    }

    CliResult render(const std::string& scene, const std::string& extra = "") const {
        return run("render " + quote(scene) + " -o " + quote(m_output) + " " + extra);
    }

    test::TempDir m_dir, m_capture;
    std::string m_scene, m_output;
};

TEST_F(Cli, VersionPrintsTheVersion) {
    CliResult r = run("--version");
    EXPECT_EQ(r.status, 0);
    EXPECT_EQ(r.out, std::string("illum ") + kVersion + "\n");
    EXPECT_EQ(r.err, "");
}

TEST_F(Cli, HelpExitsZero) {
    CliResult r = run("--help");
    EXPECT_EQ(r.status, 0);
    EXPECT_TRUE(contains(r.out, "render")) << r.out;
    EXPECT_EQ(r.err, "");
    CliResult sub = run("render --help");
    EXPECT_EQ(sub.status, 0);
    EXPECT_TRUE(contains(sub.out, "--samples")) << sub.out;
}

// compare has no --hsr: its help says which of its renders goes beyond 16384 pixels a side.
TEST_F(Cli, CompareHelpNamesNoFlagItLacks) {
    const CliResult r = run("compare --help");
    EXPECT_EQ(r.status, 0);
    EXPECT_TRUE(contains(r.out, "65536 by the scanline algorithm")) << r.out;
    EXPECT_FALSE(contains(r.out, "--hsr")) << r.out;
}

// --gi path with --time-limit: the image is written, and standard error says how many samples
// per pixel were reached (here the first, past a limit of a nanosecond), nothing else (the scene
// has no ambient light to warn of).
TEST_F(Cli, TimeLimitSaysHowManySamplesWereReached) {
    CliResult r = render(m_scene, "--gi path --samples 8 --time-limit 1e-9");
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.err, "illum: --time-limit 1e-09 s: 1 of 8 samples per pixel path traced\n");
    EXPECT_TRUE(fs::exists(m_output));
}

// What the path tracer does not use is said, not silently dropped: --shadows (it casts its own
// rays to the lights) and a blinn or fast specular model (its lobe is Phong's).
TEST_F(Cli, PathTracingSaysWhatItDoesNotUse) {
    const std::string scene = m_dir.write("blinn.json", R"({"image": {"width": 2, "height": 2},
        "camera": {"eye": [0, 0, 5], "target": [0, 0, 0]},
        "materials": {"m": {"ks": 0.3, "specular": "blinn"}},
        "objects": [{"sphere": {}, "material": "m"}]})");
    CliResult r = render(scene, "--gi path --samples 1 --shadows map");
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_TRUE(contains(r.err, "--shadows is the local model's")) << r.err;
    EXPECT_TRUE(contains(r.err, "material \"m\": the specular models blinn and fast")) << r.err;
}

// The file's samples are checked against the gi that --gi leaves, not the file's own: 300 under
// the file's local model is path tracing's to take once --gi path says so.
TEST_F(Cli, FileSamplesAreCheckedAfterTheGiFlag) {
    const std::string scene = m_dir.write("many.json", R"({"image": {"width": 2, "height": 2},
        "camera": {"eye": [0, 0, 5], "target": [0, 0, 0]},
        "render": {"samples": 300, "max_depth": 0},
        "objects": [{"sphere": {}}]})");
    CliResult r = render(scene, "--gi path");
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_TRUE(fs::exists(m_output));
}

// compare --gi: the local model, radiosity and the path tracer side by side (the gallery's
// Cornell sheet, docs/images/37-cornell-box-compare.png, is this at 256 x 256): each method
// renders, and the sheet is written. The scene's 300 samples are the path tracer's: the other
// cells take the 256 they can, and say so.
TEST_F(Cli, CompareGiRendersEachMethod) {
    const std::string scene = m_dir.write("gi.json", R"({"image": {"width": 4, "height": 3},
        "camera": {"eye": [0, 0, 3], "target": [0, 0, 0]},
        "render": {"samples": 300, "max_depth": 1, "patch_size": 10},
        "lights": [{"type": "directional", "direction": [0, 0, -1]}],
        "objects": [{"cube": {}}]})");
    CliResult r = run("compare " + quote(scene) + " --gi -o " + quote(m_output));
    EXPECT_EQ(r.status, 0) << r.err;
    // compare's table: a line per method, its name, its time and its peak memory.
    const std::regex line("(none|radiosity|path) +[0-9.]+ ms +[0-9.]+ MiB peak");
    std::set<std::string> timed;
    std::istringstream lines(r.out);
    for (std::string text; std::getline(lines, text);)
        if (std::smatch m; std::regex_match(text, m, line))
            timed.insert(m[1]);
    EXPECT_EQ(timed, (std::set<std::string>{"none", "path", "radiosity"})) << r.out;
    EXPECT_FALSE(contains(r.out, "failed")) << r.out;
    EXPECT_TRUE(contains(r.err, "none takes 256 samples a pixel, the most it can; the scene's "
                                "300 are the path tracer's"))
        << r.err;
    EXPECT_TRUE(fs::exists(m_output));
}

// The library ignores an ILLUM_ISA naming no instruction set; the CLI says so, and renders.
TEST_F(Cli, AnIllumIsaThatNamesNoSetIsAWarning) {
    const char* was = std::getenv("ILLUM_ISA");
    const std::string kept = was ? was : "";
    setenv("ILLUM_ISA", "avx512", 1);
    CliResult r = render(m_scene);
    if (was)
        setenv("ILLUM_ISA", kept.c_str(), 1);
    else
        unsetenv("ILLUM_ISA");
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_TRUE(contains(r.err, "illum: warning: ILLUM_ISA=avx512 names no instruction set "
                                "(baseline, avx2): ignored\n"))
        << r.err;
    EXPECT_TRUE(fs::exists(m_output));
}

TEST_F(Cli, NoSubcommandIsAUsageError) {
    CliResult r = run("");
    EXPECT_EQ(r.status, 2);
    EXPECT_TRUE(startsWith(r.err, "illum: error: ")) << r.err;
}

TEST_F(Cli, UnknownSubcommandIsNamed) {
    CliResult r = run("draw " + quote(m_scene));
    EXPECT_EQ(r.status, 2);
    EXPECT_EQ(r.err, "illum: error: unknown subcommand \"draw\"; expected render, compare, "
                     "explain or bench; run 'illum --help' for usage\n");
}

// The bad-input contract: one line, however the command line is wrong, and a long argument
// quoted as any token is (at most kQuotedToken characters).
TEST_F(Cli, UsageErrorsTakeOneShortLine) {
    const std::string longNumber(100'000, '7');
    for (const std::string& args :
         {std::string(""), std::string("render"), "render " + quote(m_scene),
          "render " + quote(m_scene) + " -o out.png --colour red",
          "render " + quote(m_scene) + " -o out.png --width 0",
          "render " + quote(m_scene) + " -o out.png --width " + longNumber,
          "render " + quote(m_scene) + " -o out.png --hsr " + longNumber}) {
        SCOPED_TRACE(args.substr(0, 80));
        CliResult r = run(args);
        EXPECT_EQ(r.status, 2);
        EXPECT_TRUE(startsWith(r.err, "illum: error: ")) << r.err;
        EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
        EXPECT_EQ(r.err.back(), '\n');
        EXPECT_LT(r.err.size(), 400u) << r.err.substr(0, 400);
        const std::string help = args.empty() ? "illum --help" : "illum render --help";
        EXPECT_TRUE(contains(r.err, "run '" + help + "' for usage\n")) << r.err;
    }
}

TEST_F(Cli, UnknownOptionIsAUsageError) {
    CliResult r = render(m_scene, "--colour red");
    EXPECT_EQ(r.status, 2);
    EXPECT_TRUE(startsWith(r.err, "illum: error: ")) << r.err;
    EXPECT_FALSE(fs::exists(m_output));
}

TEST_F(Cli, RendersAGoodSceneToAPng) {
    CliResult r = render(m_scene);
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.err, "");
    ASSERT_TRUE(fs::is_regular_file(m_output));
    std::string png = readFile(m_output);
    ASSERT_GE(png.size(), 24u);
    EXPECT_EQ(png.substr(0, 8), kPngSignature);
    EXPECT_EQ(png.substr(12, 4), "IHDR");
    EXPECT_EQ(bigEndian(png, 16), 8u); // the scene's width and height
    EXPECT_EQ(bigEndian(png, 20), 6u);
}

// An empty --passes is a mistake, not "all"; an output named for another format than PNG or EXR
// is written as a PNG, and said so.
TEST_F(Cli, EmptyPassesIsAUsageErrorAndAForeignExtensionAWarning) {
    CliResult r = render(m_scene, "--passes ''");
    EXPECT_EQ(r.status, 2);
    EXPECT_TRUE(contains(r.err, "--passes")) << r.err;
    EXPECT_FALSE(fs::exists(m_output));
    const std::string jpg = (m_dir / "out.jpg").string();
    r = run("render " + quote(m_scene) + " -o " + quote(jpg));
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_TRUE(contains(r.err, "illum: warning: ")) << r.err;
    EXPECT_TRUE(contains(r.err, "out.jpg is written as a PNG")) << r.err;
    EXPECT_EQ(readFile(jpg).substr(0, 8), kPngSignature);
}

TEST_F(Cli, SizeFlagsOverrideTheScene) {
    CliResult r = render(m_scene, "--width 5 --height 3");
    ASSERT_EQ(r.status, 0) << r.err;
    std::string png = readFile(m_output);
    ASSERT_GE(png.size(), 24u);
    EXPECT_EQ(bigEndian(png, 16), 5u);
    EXPECT_EQ(bigEndian(png, 20), 3u);
}

TEST_F(Cli, BadSceneExitsTwoWithFileLineColumnAndWritesNothing) {
    std::string bad = m_dir.write("bad.json", R"({"camera": {"eye": [0, 0, 5], "target": [0, 0, 0],
 "fov": 0}, "objects": []})");
    CliResult r = render(bad);
    EXPECT_EQ(r.status, 2);
    EXPECT_EQ(r.err, "illum: error: " + bad +
                         ":2:9: value 0 is out of range [0.001, 179.999] (camera.fov)\n");
    EXPECT_EQ(r.out, "");
    EXPECT_FALSE(fs::exists(m_output));
}

TEST_F(Cli, MissingSceneExitsTwo) {
    std::string missing = (m_dir / "absent.json").string();
    CliResult r = render(missing);
    EXPECT_EQ(r.status, 2);
    EXPECT_EQ(r.err, "illum: error: " + missing + ": cannot open: No such file or directory\n");
    EXPECT_FALSE(fs::exists(m_output));
}

TEST_F(Cli, BadObjIsReportedInsideTheObj) {
    std::string obj = m_dir.write("bad.obj", "v 0 0 0\nv 1 0 0\nf 1 2 3\n");
    std::string scene = m_dir.write("mesh.json", R"({"camera": {"eye": [0, 0, 3],
 "target": [0, 0, 0]}, "objects": [{"mesh": "bad.obj"}]})");
    CliResult r = render(scene);
    EXPECT_EQ(r.status, 2);
    EXPECT_EQ(r.err, "illum: error: " + obj + ":3:7: vertex index 3 is out of range (2 defined)\n");
    EXPECT_FALSE(fs::exists(m_output));
}

TEST_F(Cli, FailedRunLeavesAnExistingOutputByteForByte) {
    const std::string previous("not a png, but someone's file\n\x00\xff", 32);
    std::string bad = m_dir.write("bad.json", R"({"camera": {"eye": [0, 0, 5]}, "objects": []})");
    // A bad scene, bad flags, and a size the z-buffer refuses only after the scene has loaded.
    for (const std::string& args :
         {quote(bad), quote(m_scene) + " --samples 0", quote(m_scene) + " --height 70000",
          quote(m_scene) + " --width 20000"}) {
        SCOPED_TRACE(args);
        m_dir.write("out.png", previous);
        CliResult r = run("render " + args + " -o " + quote(m_output));
        EXPECT_EQ(r.status, 2) << r.err;
        EXPECT_EQ(readFile(m_output), previous);
    }
}

TEST_F(Cli, SuccessfulRunReplacesAnExistingOutput) {
    m_dir.write("out.png", "old");
    CliResult r = render(m_scene);
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(readFile(m_output).substr(0, 8), kPngSignature);
}

TEST_F(Cli, EveryDocumentedHsrRenders) {
    for (const char* hsr : {"zbuffer", "painter", "scanline", "raycast"}) {
        SCOPED_TRACE(hsr);
        fs::remove(m_output);
        CliResult r = render(m_scene, std::string("--hsr ") + hsr);
        EXPECT_EQ(r.status, 0) << r.err;
        EXPECT_EQ(readFile(m_output).substr(0, 8), kPngSignature);
    }
}

TEST_F(Cli, EveryDocumentedShadowModeRenders) {
    for (const char* shadows : {"none", "map", "ray"}) {
        SCOPED_TRACE(shadows);
        fs::remove(m_output);
        CliResult r = render(m_scene, std::string("--shadows ") + shadows);
        EXPECT_EQ(r.status, 0) << r.err;
        EXPECT_EQ(readFile(m_output).substr(0, 8), kPngSignature);
    }
}

TEST_F(Cli, ImageTooLargeForTheAlgorithmExitsTwoSayingWhy) {
    CliResult r = render(m_scene, "--width 20000");
    EXPECT_EQ(r.status, 2);
    EXPECT_TRUE(startsWith(r.err, "illum: error: ")) << r.err;
    EXPECT_TRUE(contains(r.err, "--hsr scanline")) << r.err;
    EXPECT_FALSE(fs::exists(m_output));
}

TEST_F(Cli, OutOfRangeFlagsExitTwo) {
    for (const char* flag : {"--samples 0", "--width 0", "--height 70000", "--samples 257",
                             "--hsr zbufer", "--width abc"}) {
        SCOPED_TRACE(flag);
        fs::remove(m_output);
        CliResult r = render(m_scene, flag);
        EXPECT_EQ(r.status, 2);
        EXPECT_TRUE(startsWith(r.err, "illum: error: ")) << r.err;
        EXPECT_FALSE(fs::exists(m_output));
    }
}

// An integer flag is decimal digits, as the scene file's integers: CLI11's strtoll of base 0
// took 0x10 as 16, 010 as 8 (now 10) and +100 as 100, and called 1e2 "not in range".
TEST_F(Cli, IntegerFlagsAreDecimalDigits) {
    for (const auto& [flag, why] : std::vector<std::pair<std::string, std::string>>{
             {"--width 0x10", "--width: expected a whole number, found \"0x10\""},
             {"--width +100", "--width: expected a whole number, found \"+100\""},
             {"--width 1e2", "--width: expected a whole number, found \"1e2\""},
             {"--threads 0x2", "--threads: expected a whole number, found \"0x2\""},
             {"--width 99999999999999999999", "--width: Value 99999999999999999999 not in range "
                                              "1 to 65536"},
             {"--eye-filter 0x1,1,1",
              "--eye-filter: expected R,G,B, three numbers from 0 to 1, found \"0x1,1,1\""}}) {
        SCOPED_TRACE(flag);
        const CliResult r = render(m_scene, flag);
        EXPECT_EQ(r.status, 2);
        EXPECT_TRUE(startsWith(r.err, "illum: error: " + why)) << r.err;
        EXPECT_FALSE(fs::exists(m_output));
    }
    const CliResult r = render(m_scene, "--width 010 --eye-filter 1,0.5,1e-1");
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(bigEndian(readFile(m_output), 16), 10u);
}

TEST_F(Cli, OutputThatIsTheSceneExitsTwoAndKeepsTheScene) {
    const std::string before = readFile(m_scene);
    // The same file however it is spelled: as given, through "." and through a link.
    fs::create_symlink(m_scene, m_dir / "link.png");
    for (const std::string& output :
         {m_scene, (m_dir / "." / "scene.json").string(), (m_dir / "link.png").string()}) {
        SCOPED_TRACE(output);
        CliResult r = run("render " + quote(m_scene) + " -o " + quote(output));
        EXPECT_EQ(r.status, 2);
        EXPECT_TRUE(startsWith(r.err, "illum: error: ")) << r.err;
        EXPECT_TRUE(contains(r.err, "is the scene file itself")) << r.err;
        EXPECT_EQ(readFile(m_scene), before);
    }
    EXPECT_TRUE(fs::is_symlink(m_dir / "link.png"));
}

// Writing through a link replaces the file it points to, in the target's folder, and keeps the
// link; renaming over the link itself would replace it (-o /dev/stdout, as root, would turn the
// system's link into a PNG).
TEST_F(Cli, OutputThatIsALinkReplacesItsTargetAndKeepsTheLink) {
    fs::create_directory(m_dir / "elsewhere");
    m_dir.write("elsewhere/target.png", "old");
    fs::create_symlink("elsewhere/target.png", m_dir / "link.png");
    fs::create_symlink("link.png", m_dir / "link-to-link.png");
    for (const char* name : {"link.png", "link-to-link.png"}) {
        SCOPED_TRACE(name);
        CliResult r = run("render " + quote(m_scene) + " -o " + quote((m_dir / name).string()));
        ASSERT_EQ(r.status, 0) << r.err;
        EXPECT_TRUE(fs::is_symlink(m_dir / name));
        EXPECT_EQ(readFile(m_dir / "elsewhere" / "target.png").substr(0, 8), kPngSignature);
    }
    fs::create_symlink("loop-b.png", m_dir / "loop-a.png");
    fs::create_symlink("loop-a.png", m_dir / "loop-b.png");
    CliResult r = run("render " + quote(m_scene) + " -o " + quote((m_dir / "loop-a.png").string()));
    EXPECT_EQ(r.status, 2);
    EXPECT_EQ(r.err, "illum: error: cannot write " + (m_dir / "loop-a.png").string() +
                         ": Too many levels of symbolic links\n");
}

TEST_F(Cli, EmptyOutputPathExitsTwoBeforeRendering) {
    CliResult r = run("render " + quote(m_scene) + " -o ''");
    EXPECT_EQ(r.status, 2);
    EXPECT_EQ(r.err, "illum: error: the output path is empty\n");
}

// The size of the largest file `pid` has open in `folder` (named or not), or -1 if none.
long long openFileSizeIn(pid_t pid, const fs::path& folder) {
    long long largest = -1;
    std::error_code error;
    const fs::path fds = "/proc/" + std::to_string(pid) + "/fd";
    for (fs::directory_iterator it(fds, error), end; !error && it != end; it.increment(error)) {
        std::error_code linkError;
        fs::path target = fs::read_symlink(it->path(), linkError);
        struct stat info {};
        if (!linkError && target.parent_path() == folder && ::stat(it->path().c_str(), &info) == 0)
            largest = std::max(largest, static_cast<long long>(info.st_size));
    }
    return largest;
}

// SIGKILL cannot be caught, so no clean-up can run: only a file that has no name until it is
// complete keeps a killed render from leaving half an image. The scan-line run is killed while
// it streams rows into the file, the z-buffer run while it renders into memory with the file
// already open.
TEST_F(Cli, KilledMidRenderLeavesThePreviousOutputAndNoPartialFile) {
    const std::string slow = m_dir.write("slow.json", R"({
 "camera": {"eye": [0, 0, 3], "target": [0, 0, 0]},
 "lights": [{"type": "point", "position": [2, 2, 2]}],
 "objects": [{"sphere": {"segments": 256}}]})");
    struct Case {
        const char* hsr;
        long long bytesWritten; // kill once the open output has this many bytes
        const char* samples;    // enough work that the render is far from done by then
    };
    for (Case c : {Case{"scanline", 64 * 1024, "1"}, Case{"zbuffer", 0, "16"}}) {
        SCOPED_TRACE(c.hsr);
        const std::string previous = "the previous render, which must survive";
        m_dir.write("out.png", previous);
        const fs::path folder = fs::canonical(m_dir.path());
        pid_t child = ::fork();
        if (child == 0) {
            int null = ::open("/dev/null", O_RDWR);
            ::dup2(null, 1);
            ::dup2(null, 2);
            ::execl(ILLUM_CLI, ILLUM_CLI, "render", slow.c_str(), "-o", m_output.c_str(), "--hsr",
                    c.hsr, "--width", "8192", "--height", "4096", "--samples", c.samples,
                    "--threads", "1", static_cast<char*>(nullptr));
            ::_exit(127);
        }
        ASSERT_GT(child, 0);
        const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
        bool midRender = false;
        while (!midRender && std::chrono::steady_clock::now() < deadline) {
            midRender = openFileSizeIn(child, folder) >= c.bytesWritten;
            if (!midRender)
                std::this_thread::sleep_for(std::chrono::milliseconds(5));
        }
        ::kill(child, SIGKILL);
        int status = 0;
        ASSERT_EQ(::waitpid(child, &status, 0), child);
        EXPECT_TRUE(midRender) << "the render never had its output open with " << c.bytesWritten
                               << " bytes written";
        ASSERT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL)
            << "the render ended before the kill, so the kill proved nothing";
        EXPECT_EQ(readFile(m_output), previous);
        std::set<std::string> names;
        for (const auto& entry : fs::directory_iterator(m_dir.path()))
            names.insert(entry.path().filename().string());
        EXPECT_EQ(names, (std::set<std::string>{"scene.json", "slow.json", "out.png"}));
    }
}

// --timeout bounds loading and rendering together: a render that would take minutes is stopped
// after half a second with exit 1 and one line, and the previous output is left byte for byte,
// with nothing beside it. Within its time a render, its --stats and its errors are as without.
TEST_F(Cli, TimeoutStopsASlowRenderAndLeavesThePreviousOutput) {
    const std::string slow = m_dir.write("slow.json", R"({
 "camera": {"eye": [0, 0, 3], "target": [0, 0, 0]},
 "lights": [{"type": "point", "position": [2, 2, 2]}],
 "objects": [{"sphere": {"segments": 256}}]})");
    const std::string previous = "the previous render, which must survive";
    m_dir.write("out.png", previous);
    // A billion samples on one thread: minutes of work.
    CliResult stopped =
        render(slow, "--width 8192 --height 8192 --samples 16 --threads 1 --timeout 0.5");
    EXPECT_EQ(stopped.status, 1);
    EXPECT_EQ(stopped.err, "illum: error: the render took more than --timeout 0.5 seconds and "
                           "was stopped; " +
                               m_output + " was not written\n");
    EXPECT_EQ(stopped.out, "");
    EXPECT_EQ(readFile(m_output), previous);
    std::set<std::string> names;
    for (const auto& entry : fs::directory_iterator(m_dir.path()))
        names.insert(entry.path().filename().string());
    EXPECT_EQ(names, (std::set<std::string>{"scene.json", "slow.json", "out.png"}));

    CliResult inTime = render(m_scene, "--timeout 600 --stats");
    EXPECT_EQ(inTime.status, 0) << inTime.err;
    EXPECT_EQ(readFile(m_output).substr(0, 8), kPngSignature);
    EXPECT_TRUE(contains(inTime.out, "triangles in")) << inTime.out;

    const std::string bad = m_dir.write("bad.json", R"({"camera": {"eye": [0, 0, 3]}})");
    CliResult refused = render(bad, "--timeout 600");
    EXPECT_EQ(refused.status, 2);
    EXPECT_EQ(refused.err, "illum: error: " + bad +
                               ":1:12: missing required key \"target\" "
                               "(camera)\n");

    for (const char* seconds : {"0", "-1", "nan", "inf", "1e400", "soon"}) {
        SCOPED_TRACE(seconds);
        CliResult r = render(m_scene, std::string("--timeout ") + seconds);
        EXPECT_EQ(r.status, 2);
        EXPECT_TRUE(startsWith(r.err, "illum: error: --timeout: expected a positive, finite "
                                      "number of seconds"))
            << r.err;
    }
}

// The limits are lowered in tests/bad_input_test.cpp; here each flag raises one past its default.
TEST_F(Cli, LimitFlagsRaiseTheirLimits) {
    std::string lights;
    for (int i = 0; i < 1025; ++i)
        lights += std::string(i ? ", " : "") + R"({"type": "ambient", "color": [0, 0, 0.001]})";
    const std::string manyLights = m_dir.write("lights.json", R"({
 "image": {"width": 4, "height": 4},
 "camera": {"eye": [0, 0, 3], "target": [0, 0, 0]}, "lights": [)" +
                                                                  lights + R"(],
 "objects": [{"cube": {}}]})");
    CliResult refused = render(manyLights);
    EXPECT_EQ(refused.status, 2);
    EXPECT_TRUE(contains(refused.err, "more than 1024 lights; raise the limit with --max-lights"))
        << refused.err;
    CliResult raised = render(manyLights, "--max-lights 1025");
    EXPECT_EQ(raised.status, 0) << raised.err;

    // 64 levels is the default; one more is a file the depth check refuses until raised.
    const std::string deep = m_dir.write("deep.json", R"({
 "camera": {"eye": [0, 0, 3], "target": [0, 0, 0]},
 "objects": [{"cube": {}}], "x": )" + std::string(64, '[') +
                                                          std::string(64, ']') + "}");
    EXPECT_TRUE(contains(render(deep).err, "nesting deeper than 64 levels"));
    CliResult deeper = render(deep, "--max-json-depth 65");
    EXPECT_EQ(deeper.err, "illum: error: " + deep + ":3:29: unknown key \"x\" (x)\n");
}

TEST_F(Cli, StatsPrintsThePipelineCounters) {
    CliResult r = render(m_scene, "--stats");
    ASSERT_EQ(r.status, 0) << r.err;
    for (const char* counter :
         {"triangles in", "triangles clipped", "triangles culled", "triangles rasterized",
          "fragments", "depth-test passes", "rays:", "primary", "reflection", "refraction",
          "shadow", "deepest", "total"})
        EXPECT_TRUE(contains(r.out, counter)) << counter << " missing from:\n" << r.out;
    // The cube is 12 triangles.
    std::istringstream lines(r.out);
    std::string line;
    bool found = false;
    while (std::getline(lines, line)) {
        if (line.find("triangles in") != std::string::npos) {
            found = true;
            EXPECT_EQ(std::stol(line.substr(line.find("triangles in") + 12)), 12) << line;
        }
    }
    EXPECT_TRUE(found);
    CliResult quiet = render(m_scene);
    EXPECT_EQ(quiet.out, "") << "counters only with --stats";
}

TEST_F(Cli, PainterSaysOnceWhenItLeavesTrianglesToADepthTest) {
    m_dir.write("crossing.obj", test::crossingTrianglesObj(60));
    std::string scene = m_dir.write("crossing.json", R"({"image": {"width": 64, "height": 48},
 "camera": {"eye": [0, 0, 8], "target": [0, 0, 0]}, "objects": [{"mesh": "crossing.obj"}]})");
    CliResult r = render(scene, "--hsr painter --stats");
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_TRUE(startsWith(r.err, "illum: warning: the painter's depth sort left ")) << r.err;
    EXPECT_TRUE(contains(r.err, "triangles to a depth test: its budget for 60 triangles")) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_TRUE(contains(r.out, "depth-sort left over")) << r.out;
    EXPECT_TRUE(fs::exists(m_output));
}

TEST_F(Cli, WarningsGoToStderrAndTheRenderGoesOn) {
    fs::create_directory(m_dir / "model");
    m_dir.write("x.mtl", "newmtl evil\nKd 1 0 0\n");
    m_dir.write("model/tri.obj", "mtllib ../x.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
    std::string scene = m_dir.write("mesh.json", R"({"image": {"width": 4, "height": 4},
 "camera": {"eye": [0, 0, 3], "target": [0, 0, 0]}, "objects": [{"mesh": "model/tri.obj"}]})");
    CliResult r = render(scene);
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.err, "illum: warning: " + (m_dir / "model" / "tri.obj").string() +
                         ":1: material file ../x.mtl is outside the model's folder; ignored\n");
    EXPECT_TRUE(fs::exists(m_output));
}

// A model with faces gets its warnings too (they were once printed only for models without
// any), each once, even where two objects use the same file, with the file and line.
TEST_F(Cli, ModelWarningsArePrintedOnceWithTheirLine) {
    m_dir.write("m.mtl", "newmtl Hard Shiny\nKd 0.8\n");
    m_dir.write("m.obj", "mtllib m.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl Hard Shiny\nf 1 2 3\n"
                         "usemtl Soft\nf 1 3 2\n");
    std::string scene = m_dir.write("mesh.json", R"({"image": {"width": 4, "height": 4},
 "camera": {"eye": [0, 0, 3], "target": [0, 0, 0]},
 "objects": [{"mesh": "m.obj"}, {"mesh": "m.obj", "translate": [0, 0, -1]}]})");
    CliResult r = render(scene);
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.err, "illum: warning: " + (m_dir / "m.obj").string() +
                         ":7: usemtl Soft: no material file of the model defines it; its faces "
                         "get the default material\n");
}

// The eye's flags mean what the eye block means: the same render, byte for byte.
TEST_F(Cli, EyeFlagsRenderAsTheEyeBlockDoes) {
    const std::string withEye = m_dir.write("eye.json", R"({"image": {"width": 8, "height": 6},
 "camera": {"eye": [0, 0, 3], "target": [0, 0, 0]},
 "eye": {"filter": [0.5, 1, 0.25], "vision": "protanomaly", "severity": 0.35},
 "lights": [{"type": "directional", "direction": [0, 0, -1], "color": [1, 0.3, 0.2]}],
 "objects": [{"cube": {}}]})");
    ASSERT_EQ(render(withEye).status, 0);
    const std::string fromBlock = readFile(m_output);
    CliResult r = render(m_scene, "--eye-filter 0.5,1,0.25 --vision protanomaly:0.35 "
                                  "--shading phong");
    ASSERT_EQ(r.status, 0) << r.err;
    // m_scene's light is white: the same cube under the eye block's red light differs...
    EXPECT_NE(readFile(m_output), fromBlock);
    // ...and under the same light, flags and block agree.
    const std::string plain = m_dir.write("plain.json", R"({"image": {"width": 8, "height": 6},
 "camera": {"eye": [0, 0, 3], "target": [0, 0, 0]},
 "lights": [{"type": "directional", "direction": [0, 0, -1], "color": [1, 0.3, 0.2]}],
 "objects": [{"cube": {}}]})");
    r = render(plain, "--eye-filter 0.5,1,0.25 --vision protanomaly:0.35");
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(readFile(m_output), fromBlock);
    // A flag replaces the block's vision and severity together, and its model separately.
    r = render(withEye, "--vision deuteranopia --vision-model brettel");
    EXPECT_EQ(r.status, 0) << r.err;
}

TEST_F(Cli, CompareVisionShowsOneRenderAsEachVisionSeesIt) {
    CliResult r = run("compare " + quote(m_scene) + " -o " + quote(m_output) + " --vision all");
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_TRUE(contains(r.out, "seen by 11 visions")) << r.out;
    const std::string all = readFile(m_output);
    EXPECT_EQ(all.substr(0, 8), kPngSignature);
    r = run("compare " + quote(m_scene) + " -o " + quote(m_output) +
            " --vision normal,deuteranopia --vision-model brettel");
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_TRUE(contains(r.out, "seen by 2 visions")) << r.out;
    // Two cells in a row are narrower than four.
    EXPECT_LT(bigEndian(readFile(m_output), 16), bigEndian(all, 16));
    r = run("compare " + quote(m_scene) + " -o " + quote(m_output) + " --vision protanopia:0.5");
    EXPECT_EQ(r.status, 2);
    EXPECT_TRUE(contains(r.err, "only protanomaly, deuteranomaly and tritanomaly take a "
                                "severity"))
        << r.err;
}

// compare's lists are checked as render's: an empty --passes, an entry twice (bench's --hsr
// refused one; compare drew "depth,depth" once and "normal,normal" twice) and a model that does
// not simulate a listed vision (compare used Machado's instead, without a word) are refused.
TEST_F(Cli, CompareChecksItsListsAsRenderDoes) {
    const std::string compare = "compare " + quote(m_scene) + " -o " + quote(m_output);
    for (const auto& [args, why] : std::vector<std::pair<std::string, std::string>>{
             {"--passes ''", "--passes: expected all, or a comma-separated list of passes\n"},
             {"--passes depth,normal,depth",
              "--passes: depth named twice in \"depth,normal,depth\"; expected all, or a "
              "comma-separated list of passes\n"},
             {"--vision normal,normal",
              "--vision: normal named twice in \"normal,normal\"; expected all, or a "
              "comma-separated list of visions\n"},
             {"--vision normal,protanomaly:0.5 --vision-model brettel",
              "--vision-model: the brettel model simulates the dichromacies only (protanopia, "
              "deuteranopia, tritanopia); use machado for the others\n"}}) {
        SCOPED_TRACE(args);
        const CliResult r = run(compare + " " + args);
        EXPECT_EQ(r.status, 2);
        EXPECT_EQ(r.err, "illum: error: " + why);
        EXPECT_FALSE(fs::exists(m_output));
    }
    const CliResult r = run(compare + " --passes");
    EXPECT_EQ(r.status, 0) << r.err; // no value: all
    EXPECT_TRUE(contains(r.out, " passes")) << r.out;
}

// Every flag's comma list is split alike: an empty entry is refused, as --passes did and
// --vision let by.
TEST_F(Cli, CompareVisionRefusesAnEmptyEntry) {
    const CliResult r =
        run("compare " + quote(m_scene) + " -o " + quote(m_output) + " --vision protanopia,");
    EXPECT_EQ(r.status, 2);
    EXPECT_EQ(r.err, "illum: error: --vision: \"protanopia,\" has an empty entry; expected all, "
                     "or a comma-separated list of visions\n");
    EXPECT_FALSE(fs::exists(m_output));
}

// bench's --hsr is a list of algorithms, each named once, or all; its outputs are two files.
// Each mistake is refused before the study starts.
TEST_F(Cli, BenchRefusesAnEmptyOrRepeatedAlgorithmAndOneFileForPlotAndTable) {
    for (const auto& [args, why] : std::vector<std::pair<std::string, std::string>>{
             {"--hsr ''", "--hsr: expected all, or a comma-separated list of zbuffer"},
             {"--hsr ,zbuffer", "--hsr: \",zbuffer\" has an empty entry"},
             {"--hsr zbuffer,", "--hsr: \"zbuffer,\" has an empty entry"},
             {"--hsr zbuffer,zbuffer", "--hsr: zbuffer named twice"},
             {"--hsr zbufer", "--hsr: unknown algorithm \"zbufer\""},
             {"--plot " + quote(m_output) + " --table " + quote(m_output),
              "--plot and --table name the same file"},
             {"--plot not-yet.csv --table ./not-yet.csv",
              "--plot and --table name the same file"}}) {
        const CliResult r = run("bench " + args);
        EXPECT_EQ(r.status, 2) << args;
        EXPECT_TRUE(startsWith(r.err, "illum: error: " + why)) << r.err;
        EXPECT_EQ(r.out, "") << args;
    }
}

// compare --vision and --passes are stopped by --timeout as render is, with its message (a
// microsecond: not even the child starts in it).
TEST_F(Cli, CompareOfOneRenderIsStoppedByTheTimeoutAsRenderIs) {
    for (const std::string list : {"--vision all", "--passes diffuse"}) {
        const CliResult r = run("compare " + quote(m_scene) + " -o " + quote(m_output) + " " +
                                list + " --timeout 0.000001");
        EXPECT_EQ(r.status, 1) << list;
        EXPECT_EQ(r.err, "illum: error: the render took more than --timeout 1e-06 seconds and was "
                         "stopped; " +
                             m_output + " was not written\n");
        EXPECT_FALSE(fs::exists(m_output)) << list;
    }
}

// A study whose every run timed out (a microsecond: not even a process starts in it) is written,
// each row saying so, but the status says so too.
TEST_F(Cli, BenchFailsWhereEveryRunFailed) {
    const CliResult r =
        run("bench --hsr zbuffer --max-triangles 1000 --max-side 256 --timeout 0.000001 --table " +
            quote(m_output));
    EXPECT_EQ(r.status, 1);
    EXPECT_TRUE(fs::exists(m_output));
    EXPECT_NE(r.err.find("illum: error: every run failed (above); each took more than --timeout\n"),
              std::string::npos)
        << r.err;
}

// bench's plot is an image as render's -o is: a name of another extension is warned of before the
// study (it overwrote l1c.json with a PNG without a word); here a later mistake stops it.
TEST_F(Cli, BenchWarnsOfAPlotNamedAsAnotherFormat) {
    const std::string plot = (m_dir / "plot.json").string();
    const CliResult r = run("bench --plot " + quote(plot) + " --hsr zbufer");
    EXPECT_EQ(r.status, 2);
    EXPECT_TRUE(startsWith(r.err, "illum: warning: " + plot +
                                      " is written as a PNG (illum writes .png and .exr)\n"
                                      "illum: error: --hsr: unknown algorithm"))
        << r.err;
}

// A sheet whose every render failed is written (each cell says why), but the status says so:
// 2 where every failure was a limit, the input's fault.
TEST_F(Cli, CompareFailsWhereEveryCellFailed) {
    CliResult r = run("compare " + quote(m_scene) + " -o " + quote(m_output) +
                      " --width 400 --height 400 --max-memory 1");
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_TRUE(contains(r.err, "illum: error: every render failed")) << r.err;
    EXPECT_TRUE(fs::exists(m_output));
}

// A warning a render gives (here: Gouraud shading misses a spot's cone) reaches the user of
// compare too, once, though every algorithm renders in a child process of its own.
TEST_F(Cli, CompareSaysWhatTheRendersWarnedOfOnce) {
    const std::string scene = m_dir.write("spot.json", R"({"image": {"width": 8, "height": 6},
 "render": {"shading": "gouraud"},
 "camera": {"eye": [0, 6, 8], "target": [0, 0, 0]},
 "lights": [{"type": "spot", "position": [0.3, 4, 0.2], "direction": [0, -1, 0], "angle": 10}],
 "objects": [{"plane": {"size": 10, "segments": 1}}]})");
    const std::string warning = "illum: warning: spot light lights[0] falls on objects[0]";
    for (const char* extra : {"", " --vision all"}) {
        const CliResult r = run("compare " + quote(scene) + " -o " + quote(m_output) + extra);
        ASSERT_EQ(r.status, 0) << r.err;
        EXPECT_TRUE(startsWith(r.err, warning)) << extra << ": " << r.err;
        EXPECT_EQ(r.err.find(warning, 1), std::string::npos) << extra << ": " << r.err;
    }
}

// A name ending .exr asks for OpenEXR (its magic number 76 2f 31 01), in render and compare.
TEST_F(Cli, AnExrNameWritesOpenExr) {
    const std::string exr = (m_dir / "out.EXR").string();
    for (const std::string command : {"render ", "compare "}) {
        const CliResult r = run(command + quote(m_scene) + " -o " + quote(exr));
        ASSERT_EQ(r.status, 0) << command << r.err;
        EXPECT_EQ(readFile(exr).substr(0, 4), std::string("\x76\x2f\x31\x01", 4)) << command;
    }
}

TEST_F(Cli, RenderTakesOneVision) {
    CliResult r = render(m_scene, "--vision all");
    EXPECT_EQ(r.status, 2);
    EXPECT_EQ(r.err, "illum: error: --vision all is for illum compare; render takes one vision, "
                     "NAME[:SEVERITY]\n");
    EXPECT_FALSE(fs::exists(m_output));
}

// A flag is for the whole scene: --shading and --specular win over an object's own "shading"
// and a material's own "specular" too, so the render is the one of a file that sets neither.
TEST_F(Cli, ShadingAndSpecularFlagsWinOverObjectsAndMaterials) {
    auto scene = [&](const std::string& name, const std::string& own, const std::string& mine) {
        return m_dir.write(name, R"({"image": {"width": 16, "height": 12},
 "camera": {"eye": [0, 1, 3], "target": [0, 0, 0]},
 "materials": {"shiny": {"ks": 0.8, "shininess": 8)" +
                                     own + R"(}},
 "lights": [{"type": "point", "position": [1, 2, 2]}],
 "objects": [{"sphere": {"segments": 8}, "material": "shiny")" +
                                     mine + "}]}");
    };
    const std::string plain = scene("plain.json", "", "");
    const std::string own = scene("own.json", R"(, "specular": "fast")", R"(, "shading": "flat")");
    ASSERT_EQ(render(plain, "--shading gouraud --specular blinn").status, 0);
    const std::string expected = readFile(m_output);
    CliResult r = render(own, "--shading gouraud --specular blinn");
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.err, "");
    EXPECT_EQ(readFile(m_output), expected);
    // Without the flags the file's own settings hold.
    ASSERT_EQ(render(own).status, 0);
    EXPECT_NE(readFile(m_output), expected);
}

TEST_F(Cli, ToneFlagOverridesTheScene) {
    const std::string bright = m_dir.write("bright.json", R"({"image": {"width": 8, "height": 6},
 "camera": {"eye": [0, 0, 3], "target": [0, 0, 0]},
 "render": {"tone": "normalize"},
 "lights": [{"type": "directional", "direction": [0, 0, -1], "color": [3, 2, 1]}],
 "objects": [{"cube": {}}]})");
    const std::string clamped = m_dir.write("clamped.json", R"({"image": {"width": 8, "height": 6},
 "camera": {"eye": [0, 0, 3], "target": [0, 0, 0]},
 "lights": [{"type": "directional", "direction": [0, 0, -1], "color": [3, 2, 1]}],
 "objects": [{"cube": {}}]})");
    ASSERT_EQ(render(clamped).status, 0);
    const std::string expected = readFile(m_output);
    ASSERT_EQ(render(bright, "--tone clamp").status, 0);
    EXPECT_EQ(readFile(m_output), expected);
    ASSERT_EQ(render(bright).status, 0);
    EXPECT_NE(readFile(m_output), expected);
    EXPECT_EQ(render(bright, "--tone exposure").status, 2);
}

} // namespace
} // namespace illum
