#include "report/scaling.h"

#include <cmath>
#include <cstdio>
#include <map>

#include "core/measure.h"
#include "hsr/scanline.h"
#include "illum.h"
#include "report/plot.h"
#include "scene/primitives.h"
#include "scene/transform.h"

namespace illum {

namespace {

// A run's time in whole milliseconds and its peak memory in whole MiB, rounded alike in the
// progress lines and the table.
std::string timeOf(const ScalingRun& run) {
    return std::to_string(std::lround(run.ms));
}
std::string memoryOf(const ScalingRun& run) {
    return std::to_string(std::lround(run.peakBytes / (1 << 20)));
}

} // namespace

Scene sphereField(std::size_t triangles) {
    const int k = int(std::clamp(std::sqrt(double(triangles) / 2000), 1.0, 10.0)); // k x k spheres
    // A UV sphere of s slices has s (s/2) * 2 - 2 s = s^2 - 2 s triangles.
    const double perSphere = double(triangles) / (k * k);
    const int slices = std::max(4, int(std::lround(1 + std::sqrt(1 + perSphere))) & ~1);
    Scene scene;
    scene.camera.eye = {0, 0.9f * k, 1.2f * k};
    scene.camera.target = {0, 0, 0};
    scene.camera.fov = 50;
    scene.materials.emplace_back().name = "default";
    Material& shiny = scene.materials.emplace_back();
    shiny.name = "shiny";
    shiny.colour = {0.8f, 0.35f, 0.25f};
    shiny.ks = Colour(0.5f);
    shiny.shininess = 40;
    auto light = [&](LightType type, float intensity) -> Light& {
        Light& l = scene.lights.emplace_back();
        l.type = type;
        l.colour = Colour(intensity);
        return l;
    };
    light(LightType::Ambient, 0.1f);
    light(LightType::Directional, 0.8f).direction = glm::normalize(Vector3(-1, -2, -1));
    Light& point = light(LightType::Point, 0.6f);
    point.position = {0, 2, 2};
    point.attenuation = {Attenuation::Kind::Polynomial, {1, 0.1f, 0.02f}};
    for (int i = 0; i < k; ++i) {
        for (int j = 0; j < k; ++j) {
            Mesh sphere = makeSphere(0.45f, slices);
            sphere.material = 1;
            transformMesh(sphere, worldFromObject({i - (k - 1) / 2.0f, 0, j - (k - 1) / 2.0f},
                                                  Vector3(0), Vector3(1)));
            scene.meshes.push_back(std::move(sphere));
        }
    }
    return scene;
}

ScalingStudy runScalingStudy(const ScalingOptions& options,
                             const std::function<void(const std::string&)>& progress) {
    ScalingStudy study;
    auto measure = [&](bool triangleSweep, std::size_t triangles, int side) {
        Scene scene = sphereField(triangles);
        RenderOptions o;
        o.width = o.height = side;
        o.threads = options.threads;
        for (Hsr hsr : options.algorithms) {
            o.hsr = hsr;
            Measured m = measureInChild(
                [&] {
                    Stats stats;
                    if (hsr == Hsr::Scanline) { // streams its rows, as it does into a PNG
                        renderScanline(scene, o, stats, [](int, const Colour*) {});
                        return std::string("ok");
                    }
                    Image image = render(scene, o, stats);
                    return std::string(image.pixels.empty() ? "" : "ok");
                },
                options.timeoutSeconds);
            ScalingRun run{triangleSweep, hsr,         scene.triangleCount(),
                           side,          m.ok,        m.timedOut,
                           m.ms,          m.peakBytes, m.ok ? "" : m.result};
            char line[160];
            std::snprintf(line, sizeof line, "%-13s %9zu triangles %5d^2 pixels: %s",
                          nameOf(kHsrNames, hsr).c_str(), run.triangles, side,
                          m.ok ? (timeOf(run) + " ms, " + memoryOf(run) + " MiB").c_str()
                               : m.result.c_str());
            progress(line);
            study.runs.push_back(run);
        }
    };
    for (std::size_t t = 1000; t <= std::size_t(options.maxTriangles); t *= 10)
        measure(true, t, std::min(options.fixedSide, options.maxSide));
    for (int side = 256; side <= options.maxSide; side *= 2)
        measure(false, std::size_t(std::min(options.fixedTriangles, options.maxTriangles)), side);
    return study;
}

std::string scalingTable(const ScalingStudy& study) {
    std::string out = "| sweep | algorithm | triangles | pixels | time (ms) | peak memory (MiB) |\n"
                      "|---|---|---:|---:|---:|---:|\n";
    for (const ScalingRun& r : study.runs) {
        char line[200];
        const std::string time = r.ok ? timeOf(r) : (r.timedOut ? "timeout" : "failed");
        const std::string memory = r.ok ? memoryOf(r) : "";
        std::snprintf(line, sizeof line, "| %s | %s | %zu | %dx%d | %s | %s |\n",
                      r.triangleSweep ? "triangles" : "resolution",
                      nameOf(kHsrNames, r.hsr).c_str(), r.triangles, r.side, r.side, time.c_str(),
                      memory.c_str());
        out += line;
    }
    return out;
}

Image scalingPlot(const ScalingStudy& study) {
    const std::map<Hsr, Colour> colours = {{Hsr::ZBuffer, {0.1f, 0.4f, 0.8f}},
                                           {Hsr::Painter, {0.85f, 0.3f, 0.1f}},
                                           {Hsr::PainterNaive, {0.95f, 0.65f, 0.1f}},
                                           {Hsr::Scanline, {0.2f, 0.65f, 0.3f}},
                                           {Hsr::Raycast, {0.55f, 0.25f, 0.7f}}};
    auto series = [&](bool triangleSweep, bool memory) {
        std::map<Hsr, Series> byAlgorithm;
        for (const ScalingRun& r : study.runs) {
            if (r.triangleSweep != triangleSweep || !r.ok)
                continue;
            Series& s = byAlgorithm[r.hsr];
            s.name = nameOf(kHsrNames, r.hsr);
            s.colour = colours.at(r.hsr);
            double x = triangleSweep ? double(r.triangles) : double(r.side) * r.side;
            double y = memory ? std::max(r.peakBytes / (1 << 20), 0.1) : std::max(r.ms, 0.1);
            s.points.emplace_back(x, y);
        }
        std::vector<Series> out;
        for (auto& [hsr, s] : byAlgorithm)
            out.push_back(s);
        return out;
    };
    std::string side = "?", triangles = "?";
    for (const ScalingRun& r : study.runs) {
        if (r.triangleSweep)
            side = std::to_string(r.side) + "x" + std::to_string(r.side);
        else
            triangles = std::to_string(r.triangles);
    }
    Font font;
    const int w = 560, h = 400;
    return tile(
        {logLogPlot(series(true, false),
                    {"Time as the triangle count grows (" + side + ")", "triangles", "ms"}, w, h,
                    font),
         logLogPlot(series(false, false),
                    {"Time as the resolution grows (" + triangles + " triangles)", "pixels", "ms"},
                    w, h, font),
         logLogPlot(series(true, true),
                    {"Peak memory as the triangle count grows", "triangles", "MiB"}, w, h, font),
         logLogPlot(series(false, true), {"Peak memory as the resolution grows", "pixels", "MiB"},
                    w, h, font)},
        2);
}

} // namespace illum
