#include "report/compare.h"

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <regex>

#include "core/measure.h"
#include "illum.h"
#include "image/contact_sheet.h"

namespace illum {

namespace {

// What a child sends back: the image's size and pixels, then each warning and note on a line
// of its own, marked 'w' or 'n'.
std::string serialize(const Image& image, const Stats& stats) {
    std::string bytes(2 * sizeof(int) + image.pixels.size() * sizeof(Colour), '\0');
    std::memcpy(bytes.data(), &image.width, sizeof(int));
    std::memcpy(bytes.data() + sizeof(int), &image.height, sizeof(int));
    std::memcpy(bytes.data() + 2 * sizeof(int), image.pixels.data(),
                image.pixels.size() * sizeof(Colour));
    for (const std::string& warning : stats.warnings)
        bytes += 'w' + warning + '\n';
    for (const std::string& note : stats.notes)
        bytes += 'n' + note + '\n';
    return bytes;
}

void deserialize(const std::string& bytes, AlgorithmRun& run) {
    int size[2];
    std::memcpy(size, bytes.data(), sizeof size);
    run.image = Image(size[0], size[1]);
    const std::size_t pixelBytes = run.image.pixels.size() * sizeof(Colour);
    std::memcpy(run.image.pixels.data(), bytes.data() + sizeof size, pixelBytes);
    std::size_t at = sizeof size + pixelBytes;
    for (std::size_t end; (end = bytes.find('\n', at)) != std::string::npos; at = end + 1)
        (bytes[at] == 'n' ? run.notes : run.warnings).push_back(bytes.substr(at + 1, end - at - 1));
}

std::string format(const char* pattern, double a, double b = 0) {
    char buffer[128];
    std::snprintf(buffer, sizeof buffer, pattern, a, b);
    return buffer;
}

// A failure as a cell shows it: the reason, without the file position an input error starts
// with (stdout has the whole line), cut to what a cell holds.
std::string failureCaption(const std::string& error) {
    static const std::regex position(R"(^.*?:[0-9]+:[0-9]+: )");
    return std::regex_replace(error, position, "", std::regex_constants::format_first_only)
        .substr(0, 60);
}

// The z-buffer's render among `runs`, which the others are compared with; null where it failed
// or is not there.
const AlgorithmRun* zbufferReference(const std::vector<AlgorithmRun>& runs) {
    const AlgorithmRun* reference = nullptr;
    for (const AlgorithmRun& run : runs)
        if (run.ok && run.hsr == Hsr::ZBuffer)
            reference = &run;
    return reference;
}

// How many of a render's pixels differ from the z-buffer's in their 8-bit codes, every code
// counted, or, where there is none to compare with (`compared` false), that there is none.
std::string differenceFromZBuffer(const AlgorithmRun& run, bool compared) {
    const long differing = run.fromZBuffer.differingPixels;
    return !compared        ? "no zbuffer render to compare"
           : differing == 1 ? "1 pixel differs from zbuffer"
                            : std::to_string(differing) + " pixels differ from zbuffer";
}

// By how many codes a render differs from the z-buffer's at most (1 is rounding).
std::string largestCodes(const AlgorithmRun& run) {
    const int codes = run.fromZBuffer.largestCodes;
    return codes == 1 ? "1 code" : std::to_string(codes) + " codes";
}

} // namespace

AlgorithmRun runOnce(const Scene& scene, const RenderOptions& options, double timeoutSeconds,
                     const Limits& limits) {
    Measured m = measureInChild(
        [&] {
            Stats stats;
            const Image image = render(scene, options, stats, limits);
            return serialize(image, stats);
        },
        timeoutSeconds);
    AlgorithmRun run;
    run.hsr = options.hsr;
    run.ok = m.ok;
    run.error = m.ok ? "" : m.result;
    run.usersMistake = m.inputError;
    run.timedOut = m.timedOut;
    run.ms = m.ms;
    run.peakBytes = m.peakBytes;
    if (m.ok)
        deserialize(m.result, run);
    return run;
}

std::vector<AlgorithmRun> runAlgorithms(const Scene& scene, const RenderOptions& options,
                                        const std::vector<Hsr>& algorithms, double timeoutSeconds,
                                        const Limits& limits) {
    std::vector<AlgorithmRun> runs;
    for (Hsr hsr : algorithms) {
        RenderOptions o = options;
        o.hsr = hsr;
        runs.push_back(runOnce(scene, o, timeoutSeconds, limits));
    }
    const AlgorithmRun* reference = zbufferReference(runs);
    for (AlgorithmRun& run : runs)
        if (run.ok && reference) {
            run.fromZBuffer = compareCodes(run.image, reference->image, options.display);
            run.largestError = compareImages(run.image, reference->image, 0).largestError;
        }
    return runs;
}

std::vector<std::string> warningsOf(const std::vector<AlgorithmRun>& runs) {
    std::vector<std::string> all;
    for (const AlgorithmRun& run : runs)
        for (const std::string& warning : run.warnings)
            if (std::find(all.begin(), all.end(), warning) == all.end())
                all.push_back(warning);
    return all;
}

std::vector<std::string> algorithmCaption(const AlgorithmRun& run, bool compared) {
    if (!run.ok)
        return {failureCaption(run.error)};
    return {format("%.0f ms, %.1f MiB peak", run.ms, run.peakBytes / (1 << 20)),
            differenceFromZBuffer(run, compared)};
}

std::vector<std::string> compareTable(const std::vector<AlgorithmRun>& runs) {
    const bool compared = zbufferReference(runs) != nullptr;
    std::vector<std::string> lines;
    for (const AlgorithmRun& run : runs) {
        char name[16];
        std::snprintf(name, sizeof name, "%-14s", nameOf(kHsrNames, run.hsr).c_str());
        lines.push_back(name + (run.ok ? format(" %10.1f ms %10.1f MiB peak  ", run.ms,
                                                run.peakBytes / (1 << 20)) +
                                             differenceFromZBuffer(run, compared) +
                                             (compared && run.fromZBuffer.differingPixels > 0
                                                  ? ", by up to " + largestCodes(run)
                                                  : "")
                                       : " failed: " + run.error));
    }
    return lines;
}

Image compareSheet(const std::vector<AlgorithmRun>& runs) {
    const AlgorithmRun* reference = zbufferReference(runs);
    int width = 1, height = 1;
    for (const AlgorithmRun& run : runs) {
        width = std::max(width, run.image.width);
        height = std::max(height, run.image.height);
    }
    std::vector<Captioned> cells;
    for (const AlgorithmRun& run : runs) {
        Captioned cell{run.ok ? run.image : Image(width, height, Colour(0.3f, 0.1f, 0.1f)),
                       {nameOf(kHsrNames, run.hsr)}};
        for (std::string& line : algorithmCaption(run, reference != nullptr))
            cell.lines.push_back(std::move(line));
        cells.push_back(std::move(cell));
    }
    for (const AlgorithmRun& run : runs) {
        Captioned cell{Image(width, height), {"difference x8"}};
        if (run.ok && reference)
            cell.image = differenceImage(run.image, reference->image, 8);
        cell.lines.push_back(run.ok && reference ? "largest error " + largestCodes(run) +
                                                       format(" (%.3f)", double(run.largestError))
                                                 : "");
        cells.push_back(std::move(cell));
    }
    Font font;
    return contactSheet(cells, int(runs.size()), font);
}

Image giSheet(const std::vector<AlgorithmRun>& runs, const std::vector<Gi>& methods) {
    int width = 1, height = 1;
    for (const AlgorithmRun& run : runs) {
        width = std::max(width, run.image.width);
        height = std::max(height, run.image.height);
    }
    std::vector<Captioned> cells;
    for (std::size_t i = 0; i < runs.size(); ++i) {
        const AlgorithmRun& run = runs[i];
        const Gi gi = methods[i];
        Captioned cell{run.ok ? run.image : Image(width, height, Colour(0.3f, 0.1f, 0.1f)),
                       {gi == Gi::None ? "local model (" + nameOf(kHsrNames, run.hsr) + ")"
                                       : nameOf(kGiNames, gi)}};
        if (run.ok) {
            cell.lines.push_back(format("%.0f ms", run.ms));
            for (const std::string& note : run.notes) // "radiosity: 3804 patches ...": the rest
                cell.lines.push_back(
                    note.substr(note.find(": ") == std::string::npos ? 0 : note.find(": ") + 2));
        } else {
            cell.lines.push_back(failureCaption(run.error));
        }
        cells.push_back(std::move(cell));
    }
    Font font;
    return contactSheet(cells, int(runs.size()), font);
}

} // namespace illum
