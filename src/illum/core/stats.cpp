#include "core/stats.h"

#include <cstdio>

namespace illum {

std::string Stats::report() const {
    std::string out;
    auto line = [&out](const char* name, double value, const char* unit) {
        char buffer[128];
        std::snprintf(buffer, sizeof buffer, "  %-22s %14.*f%s\n", name, unit[0] ? 2 : 0, value,
                      unit);
        out += buffer;
    };
    out += "pipeline:\n";
    line("triangles in", double(trianglesIn), "");
    line("triangles clipped", double(trianglesClipped), "");
    line("triangles culled", double(trianglesCulled), "");
    line("triangles rasterized", double(trianglesRasterized), "");
    line("fragments", double(fragments), "");
    line("depth-test passes", double(depthTestPasses), "");
    if (depthSortSteps > 0) {
        line("depth-sort steps", double(depthSortSteps), "");
        line("depth-sort splits", double(depthSortSplits), "");
        line("depth-sort left over", double(depthSortLeftOver), "");
    }
    if (bvhNodes > 0)
        line("bvh nodes", double(bvhNodes), "");
    out += "rays:\n";
    line("primary", double(rays.primary), "");
    line("reflection", double(rays.reflection), "");
    line("refraction", double(rays.refraction), "");
    line("shadow", double(rays.shadow), "");
    line("deepest", double(rays.deepest), "");
    out += "time:\n";
    double total = 0;
    for (const auto& [name, ms] : stageMs) {
        line(name.c_str(), ms, " ms");
        total += ms;
    }
    line("total", total, " ms");
    return out;
}

} // namespace illum
