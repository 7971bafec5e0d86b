#include "report/compare.h"

#include <cstdio>
#include <cstring>

#include "core/measure.h"
#include "illum.h"
#include "image/contact_sheet.h"

namespace illum {

namespace {

std::string serialize(const Image& image) {
    std::string bytes(2 * sizeof(int) + image.pixels.size() * sizeof(Colour), '\0');
    std::memcpy(bytes.data(), &image.width, sizeof(int));
    std::memcpy(bytes.data() + sizeof(int), &image.height, sizeof(int));
    std::memcpy(bytes.data() + 2 * sizeof(int), image.pixels.data(),
                image.pixels.size() * sizeof(Colour));
    return bytes;
}

Image deserialize(const std::string& bytes) {
    int size[2];
    std::memcpy(size, bytes.data(), sizeof size);
    Image image(size[0], size[1]);
    std::memcpy(image.pixels.data(), bytes.data() + sizeof size,
                image.pixels.size() * sizeof(Colour));
    return image;
}

std::string format(const char* pattern, double a, double b = 0) {
    char buffer[128];
    std::snprintf(buffer, sizeof buffer, pattern, a, b);
    return buffer;
}

} // namespace

std::vector<AlgorithmRun> runAlgorithms(const Scene& scene, const RenderOptions& options,
                                        const std::vector<Hsr>& algorithms, double timeoutSeconds,
                                        const Limits& limits) {
    std::vector<AlgorithmRun> runs;
    for (Hsr hsr : algorithms) {
        RenderOptions o = options;
        o.hsr = hsr;
        Measured m = measureInChild(
            [&] {
                Stats stats;
                return serialize(render(scene, o, stats, limits));
            },
            timeoutSeconds);
        AlgorithmRun run{hsr, m.ok, m.ok ? "" : m.result, m.inputError, m.ms, m.peakBytes, {}, {}};
        if (m.ok)
            run.image = deserialize(m.result);
        runs.push_back(std::move(run));
    }
    const AlgorithmRun* reference = nullptr;
    for (const AlgorithmRun& run : runs)
        if (run.ok && run.hsr == Hsr::ZBuffer)
            reference = &run;
    for (AlgorithmRun& run : runs)
        if (run.ok && reference)
            run.fromZBuffer = compareImages(run.image, reference->image, 1.5f / 255);
    return runs;
}

Image compareSheet(const std::vector<AlgorithmRun>& runs) {
    const AlgorithmRun* reference = nullptr;
    int width = 1, height = 1;
    for (const AlgorithmRun& run : runs) {
        if (run.ok && run.hsr == Hsr::ZBuffer)
            reference = &run;
        width = std::max(width, run.image.width);
        height = std::max(height, run.image.height);
    }
    std::vector<Captioned> cells;
    for (const AlgorithmRun& run : runs) {
        Captioned cell{run.ok ? run.image : Image(width, height, Colour(0.3f, 0.1f, 0.1f)),
                       {nameOf(kHsrNames, run.hsr)}};
        if (run.ok) {
            cell.lines.push_back(
                format("%.0f ms, %.1f MiB peak", run.ms, run.peakBytes / (1 << 20)));
            cell.lines.push_back(reference ? format("%.0f pixels differ from zbuffer",
                                                    double(run.fromZBuffer.differingPixels))
                                           : "no zbuffer render to compare");
        } else {
            cell.lines.push_back(run.error.substr(0, 60));
        }
        cells.push_back(std::move(cell));
    }
    for (const AlgorithmRun& run : runs) {
        Captioned cell{Image(width, height), {"difference x8"}};
        if (run.ok && reference)
            cell.image = differenceImage(run.image, reference->image, 8);
        cell.lines.push_back(run.ok && reference ? format("largest channel error %.3f",
                                                          double(run.fromZBuffer.largestError))
                                                 : "");
        cells.push_back(std::move(cell));
    }
    Font font;
    return contactSheet(cells, int(runs.size()), font);
}

} // namespace illum
