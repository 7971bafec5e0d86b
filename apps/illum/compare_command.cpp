#include "commands.h"

#include <cstdio>

#include "core/comma_list.h"
#include "core/measure.h"
#include "render_passes.h"
#include "report/compare.h"
#include "report/passes_sheet.h"
#include "report/vision_sheet.h"

namespace illum::cli {

namespace {

// The sheet is written whatever failed, each failure in its cell; the status is 0 where some
// cell holds a picture (the failures warned of), else 2 where every failure was the input's
// (a limit refused it), 1 otherwise (a timeout, say).
int sheetStatus(const std::vector<AlgorithmRun>& runs, const std::string& output) {
    std::size_t failed = 0, inputs = 0;
    for (const AlgorithmRun& run : runs) {
        failed += !run.ok;
        inputs += !run.ok && run.usersMistake;
    }
    std::fflush(stdout); // the table "above" comes first where both go to one file
    if (failed < runs.size()) {
        if (failed > 0)
            printWarnings({std::to_string(failed) + " of the " + std::to_string(runs.size()) +
                           " renders failed (above)"});
        return 0;
    }
    std::fprintf(stderr, "illum: error: every render failed (above); %s shows why\n",
                 excerpt(output, kQuotedPath).c_str());
    return inputs == failed ? 2 : 1;
}

// compare --vision: one render (the scene's algorithm), as each vision in the list sees it.
int compareVisions(const SceneFlags& flags, double timeout) {
    const auto [scene, options] = loadFor(flags, false);
    std::vector<Eye> eyes;
    if (*flags.vision == "all") {
        eyes = everyVision(options.eye);
    } else {
        for (const std::string& entry : commaList("--vision", *flags.vision, "visions")) {
            const Eye eye = parseVision(entry, options.eye);
            checkEye(eye); // as render checks its --vision, the model included
            eyes.push_back(eye);
        }
    }
    RenderOptions normal = options;
    normal.eye = Eye();
    normal.eye.filter = options.eye.filter;
    const AlgorithmRun run =
        runAlgorithms(scene, normal, {normal.hsr}, timeout, limitsOf(flags)).front();
    if (!run.ok && run.usersMistake)
        throw UsageError(run.error);
    if (!run.ok)
        throw std::runtime_error(run.timedOut ? stoppedByTimeout(timeout, flags.output)
                                              : run.error);
    printWarnings(run.warnings);
    std::printf("%-14s %10.1f ms, seen by %zu visions\n", nameOf(kHsrNames, run.hsr).c_str(),
                run.ms, eyes.size());
    writeImage(visionSheet(run.image, eyes), flags.output, options.display);
    return 0;
}

// compare --passes: one render (the scene's algorithm) beside each of its terms, labelled; in a
// child process killed after `timeout`, as render --timeout runs.
int comparePasses(const SceneFlags& flags, double timeout) {
    const Measured run = measureInChild(
        [&] {
            const auto [scene, options] = loadFor(flags);
            Stats stats;
            const PassRender render = renderPasses(scene, options, stats, limitsOf(flags));
            printWarnings(stats.warnings);
            writeImage(passesSheet(render, options), flags.output, options.display);
            char line[64];
            std::snprintf(line, sizeof line, "%-14s %zu passes\n",
                          nameOf(kHsrNames, options.hsr).c_str(), render.passes.size());
            return std::string(line);
        },
        timeout);
    std::printf("%s", resultOf(run, timeout, flags.output).c_str());
    return 0;
}

// compare --gi: the local model and each global illumination method, side by side, labelled.
int compareIllumination(const SceneFlags& flags, double timeout) {
    const auto [scene, options] = loadFor(flags);
    const Limits limits = limitsOf(flags);
    std::vector<Gi> methods;
    std::vector<AlgorithmRun> runs;
    std::vector<std::string> notes;
    for (const auto& [name, gi] : kGiNames) {
        RenderOptions o = options;
        o.gi = gi;
        // A scene's samples past the local model's most are its path tracer's: the other cells
        // take the most they can.
        if (gi != Gi::Path && o.samples > limits.maxSamples) {
            notes.push_back(name + " takes " + std::to_string(limits.maxSamples) +
                            " samples a pixel, the most it can; the scene's " +
                            std::to_string(o.samples) + " are the path tracer's");
            o.samples = limits.maxSamples;
        }
        methods.push_back(gi);
        const AlgorithmRun& run = runs.emplace_back(runOnce(scene, o, timeout, limits));
        if (run.ok)
            std::printf("%-14s %10.1f ms %10.1f MiB peak\n", name.c_str(), run.ms,
                        run.peakBytes / (1 << 20));
        else
            std::printf("%-14s failed: %s\n", name.c_str(), run.error.c_str());
    }
    printWarnings(notes);
    printWarnings(warningsOf(runs));
    writeImage(giSheet(runs, methods), flags.output, options.display);
    return sheetStatus(runs, flags.output);
}

} // namespace

int compareCommand(const SceneFlags& flags, double timeout) {
    if (int(bool(flags.vision)) + int(bool(flags.passes)) + int(flags.giSheet) > 1)
        throw UsageError("compare takes one of --vision, --passes and --gi");
    if (flags.giSheet)
        return compareIllumination(flags, timeout);
    if (flags.vision)
        return compareVisions(flags, timeout);
    if (flags.passes)
        return comparePasses(flags, timeout);
    const auto [scene, options] = loadFor(flags);
    std::vector<Hsr> all;
    for (const auto& [name, hsr] : kHsrNames)
        all.push_back(hsr);
    std::vector<AlgorithmRun> runs = runAlgorithms(scene, options, all, timeout, limitsOf(flags));
    for (const std::string& line : compareTable(runs))
        std::printf("%s\n", line.c_str());
    printWarnings(warningsOf(runs));
    writeImage(compareSheet(runs), flags.output, options.display);
    return sheetStatus(runs, flags.output);
}

} // namespace illum::cli
