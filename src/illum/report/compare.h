// The contact sheet of `illum compare`: one scene through every hidden-surface algorithm, each
// labelled with its time and peak memory, and its difference from the z-buffer.
// In: a scene and options. Out: the runs' figures and a sheet image that explains them.
#pragma once

#include <string>
#include <vector>

#include "core/limits.h"
#include "image/compare.h"
#include "image/image.h"
#include "render_options.h"
#include "scene/scene.h"

namespace illum {

struct AlgorithmRun {
    Hsr hsr = Hsr::ZBuffer;
    bool ok = false;
    std::string error;          // why it did not run, if !ok
    bool usersMistake = false;  // it failed on an InputError or UsageError (a limit refused it)
    bool timedOut = false;      // it was stopped after the timeout
    double ms = 0;              // render time, tone included
    double peakBytes = 0;       // peak memory of the render above the loaded scene
    Image image;                // toned
    CodeDifference fromZBuffer; // its 8-bit codes against the z-buffer render's, as PNGs hold them
    float largestError = 0;     // its largest channel difference from the z-buffer render (toned)
    std::vector<std::string> warnings; // what the render warned of (Stats::warnings)
    std::vector<std::string> notes;    // what it reported of its work (Stats::notes)
};

/// Renders once with `options`, in a child process to measure its memory; one that `limits`
/// refuse is a failed run that says why.
AlgorithmRun runOnce(const Scene& scene, const RenderOptions& options, double timeoutSeconds,
                     const Limits& limits = {});

/// Each warning of `runs`, once, in the order they first appear.
std::vector<std::string> warningsOf(const std::vector<AlgorithmRun>& runs);

/// Renders with each algorithm in `algorithms`, each in a child process to measure its memory;
/// one that `limits` refuse is a failed run that says why.
std::vector<AlgorithmRun> runAlgorithms(const Scene& scene, const RenderOptions& options,
                                        const std::vector<Hsr>& algorithms, double timeoutSeconds,
                                        const Limits& limits = {});

/// compare's table on standard output, a line per render: its algorithm, time, peak memory and
/// how many pixels' 8-bit codes differ from the z-buffer render's and by how many codes at most,
/// as its cell on the sheet says (or that there is no z-buffer render to compare, where that one
/// failed), or why it failed.
std::vector<std::string> compareTable(const std::vector<AlgorithmRun>& runs);

/// The lines under a render on the sheet: its time and peak memory and how many pixels differ
/// from the z-buffer's (where there is one to compare with, `compared`), or why it failed.
std::vector<std::string> algorithmCaption(const AlgorithmRun& run, bool compared);

/// The sheet: the renders in a row with captions, and under each its difference from the
/// z-buffer's render, amplified 8 times.
Image compareSheet(const std::vector<AlgorithmRun>& runs);

/// The sheet of `illum compare --gi`: the scene under each illumination method of `runs` (their
/// options' gi: the local model, radiosity, ...), side by side, each labelled with its method,
/// its time and what it reported of its work.
Image giSheet(const std::vector<AlgorithmRun>& runs, const std::vector<Gi>& methods);

} // namespace illum
