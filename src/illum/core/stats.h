// Counters of what the pipeline did, for --stats (pbrt's stat counters, llvmpipe's counters).
// In: increments from each stage. Out: a report the CLI prints.
#pragma once

#include <chrono>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace illum {

/// Rays by kind. Each thread's task (a tile, a band of rows, a chunk of vertices) counts its own,
/// and the tasks' counts are summed after, so counting takes no atomics and gives the same totals
/// on any thread count.
struct RayCounts {
    std::int64_t primary = 0;    // one per camera sample: traced by the ray caster, else rasterised
    std::int64_t reflection = 0; // mirror and glossy reflection, total internal reflection
    std::int64_t refraction = 0; // refracted and translucently transmitted rays
    std::int64_t shadow = 0;     // shadow rays (--shadows ray), whoever asked for them
    int deepest = 0; // the longest chain of reflected and refracted rays after a camera sample

    RayCounts& operator+=(const RayCounts& o) {
        primary += o.primary;
        reflection += o.reflection;
        refraction += o.refraction;
        shadow += o.shadow;
        deepest = deepest > o.deepest ? deepest : o.deepest;
        return *this;
    }
    std::int64_t total() const { return primary + reflection + refraction + shadow; }
};

/// What one render did: counts per stage and milliseconds per stage, in pipeline order.
struct Stats {
    std::int64_t trianglesIn = 0;
    std::int64_t trianglesClipped = 0; // crossed a clip plane and were cut
    std::int64_t trianglesCulled = 0;  // outside the view volume, of zero area, or between samples
    std::int64_t trianglesRasterized = 0;
    std::int64_t fragments = 0;       // samples covered by some triangle
    std::int64_t depthTestPasses = 0; // of those, the ones nearer than what was there
    std::int64_t bvhNodes = 0;
    RayCounts rays;
    std::int64_t depthSortSteps = 0;    // painter: grid and stack entries the sort went through
    std::int64_t depthSortSplits = 0;   // painter: triangles cut by another's plane
    std::int64_t depthSortLeftOver = 0; // painter: left unordered, drawn with a depth test
    std::vector<std::pair<std::string, double>> stageMs;
    std::vector<std::string> warnings; // worth telling the user once, not worth stopping for
    std::vector<std::string> notes;    // what the user asked to know (how far --time-limit got,
                                       // radiosity's patches, iterations and residual)

    void addStage(std::string name, double ms) { stageMs.emplace_back(std::move(name), ms); }
    std::string report() const;
};

/// Measures one stage: construct, do the work, then call stop() to get milliseconds.
class StageTimer {
public:
    StageTimer() : m_start(std::chrono::steady_clock::now()) {}
    double ms() const {
        return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - m_start)
            .count();
    }

private:
    std::chrono::steady_clock::time_point m_start;
};

} // namespace illum
