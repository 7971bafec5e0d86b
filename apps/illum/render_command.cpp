#include "commands.h"

#include <cstdio>
#include <unistd.h>

#include "core/measure.h"
#include "core/progress.h"

namespace illum::cli {

namespace {

// The progress line is for a person watching: on a terminal only, and not with --quiet.
bool showsProgress(const SceneFlags& flags) {
    return !flags.quiet && ::isatty(STDERR_FILENO);
}

// Loads and renders; returns what --stats prints.
std::string renderNow(const SceneFlags& flags) {
    auto [scene, options] = loadFor(flags);
    std::optional<ProgressLine> progress;
    if (showsProgress(flags))
        options.progress = &progress.emplace(stderr);
    Stats stats;
    renderToFile(scene, options, flags.output, stats, limitsOf(flags));
    if (progress)
        progress->finish();
    printWarnings(stats.warnings);
    for (const std::string& note : stats.notes)
        std::fprintf(stderr, "illum: %s\n", note.c_str());
    return flags.stats ? stats.report() : "";
}

} // namespace

int renderCommand(const SceneFlags& flags, std::optional<double> timeout) {
    if (!timeout) {
        std::printf("%s", renderNow(flags).c_str());
        return 0;
    }
    // Loading and rendering run in a child process that is killed on time, as compare runs each
    // algorithm; a killed render leaves the output as it was (the PNG has no name until whole).
    Measured run = measureInChild([&] { return renderNow(flags); }, *timeout);
    if (!run.ok && showsProgress(flags))
        std::fputs("\r\x1b[K", stderr); // the killed child's line, never finished, erased
    std::printf("%s", resultOf(run, *timeout, flags.output).c_str());
    return 0;
}

} // namespace illum::cli
