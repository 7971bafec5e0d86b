// The one switch: RenderOptions::gi picks the local model or a global illumination method, and
// for the local model RenderOptions::hsr the visibility algorithm; the eye and tone come after,
// for all: the eye's filter on the linear image, tone (not for an EXR, which keeps the
// light as it arrives), then the eye's vision.
#include "illum.h"

#include <cstdio>
#include <type_traits>
#include <vector>

#include "core/colour.h"
#include "gi/path_tracer.h"
#include "gi/radiosity.h"
#include "hsr/painter.h"
#include "hsr/raycast.h"
#include "hsr/scanline.h"
#include "hsr/zbuffer.h"
#include "image/exr_writer.h"
#include "image/image_writer.h"
#include "render_memory.h"
#include "render_passes.h"
#include "shade/mapped_material.h"
#include "shade/spot_sampling.h"

namespace illum {

namespace {

// Everything a render will ask for is checked against the limits before any of it is allocated.
void checkOptions(const Scene& scene, const RenderOptions& options, const Limits& limits,
                  bool streamed) {
    if (options.width < 1 || options.height < 1)
        throw UsageError("the image must be at least 1 pixel a side");
    int side = std::max(options.width, options.height);
    if (side > limits.maxStreamedImageSide)
        throw UsageError("images are at most " + std::to_string(limits.maxStreamedImageSide) +
                         " pixels a side");
    if (options.hsr != Hsr::Scanline && side > limits.maxImageSide) {
        const std::string message =
            "the image is " + std::to_string(options.width) + " x " +
            std::to_string(options.height) + "; images larger than " +
            std::to_string(limits.maxImageSide) +
            " pixels a side need --hsr scanline, which streams rows instead of holding the whole "
            "image";
        // At the side the scene file gives, if it is the one too large (not a flag's).
        const bool byWidth = options.width > limits.maxImageSide;
        const SourceLocation& where = byWidth ? options.widthAt : options.heightAt;
        if (where.line > 0)
            throw InputError(where, message);
        throw UsageError(message);
    }
    const Eye& eye = options.eye;
    if (!(glm::all(glm::greaterThanEqual(eye.filter, Colour(0))) &&
          glm::all(glm::lessThanEqual(eye.filter, Colour(1)))))
        throw UsageError("the eye's filter must be from 0 to 1 in each channel");
    if (eye.severity && !(*eye.severity >= 0 && *eye.severity <= 1))
        throw UsageError("the eye's severity must be from 0 to 1");
    if (const EyeProblem problem = eyeProblem(eye); !problem.message.empty())
        throw UsageError("the eye: " + problem.message);
    const int maxSamples = options.gi == Gi::Path ? limits.maxPathSamples : limits.maxSamples;
    if (options.samples < 1 || options.samples > maxSamples) {
        const std::string message =
            "samples must be between 1 and " + std::to_string(maxSamples) +
            (options.gi == Gi::Path
                 ? " under --gi path"
                 : " (up to " + std::to_string(limits.maxPathSamples) + " with --gi path)");
        // At the scene file's render.samples, where it is the file's (not --samples').
        if (options.samplesAt.line > 0)
            throw InputError(options.samplesAt, message);
        throw UsageError(message);
    }
    if (options.timeLimit > 0 && options.gi != Gi::Path)
        throw UsageError("--time-limit is for --gi path, which stops at a whole number of samples "
                         "per pixel; --timeout bounds any render");
    if (options.gi != Gi::None && (!options.passes.empty() || options.allPasses)) {
        const std::string why = " are the local model's terms; they are not drawn when gi is " +
                                nameOf(kGiNames, options.gi);
        // At the scene file's render.passes, where they are the file's (not --passes'); else at
        // its render.gi, where that is the file's (not --gi's), with the way out.
        if (options.passesAt.line > 0)
            throw InputError(options.passesAt, "the passes" + why);
        if (options.giAt.line > 0)
            throw InputError(options.giAt, "--passes" + why + "; pass --gi none to draw them");
        throw UsageError("--passes" + why);
    }
    if (options.gi != Gi::None && options.observer) {
        const std::string gi = nameOf(kGiNames, options.gi);
        if (options.giAt.line > 0) // the scene's gi, not a flag: said where, with the way out
            throw InputError(options.giAt, "illum explain shows the local model's equation, not " +
                                               gi + "'s; pass --gi none to explain it");
        throw UsageError("illum explain shows the local model's equation; it does not take --gi " +
                         gi);
    }
    if (scene.lights.size() > limits.maxLights)
        throw UsageError("the scene has more than " + std::to_string(limits.maxLights) +
                         " lights; raise the limit with --max-lights");
    if (scene.triangleCount() > limits.maxTriangles)
        throw UsageError("the scene has more than " + std::to_string(limits.maxTriangles) +
                         " triangles; raise the limit with --max-triangles");
    // The scene's meshes stay while it renders: the limit is on both together. The bound first,
    // from the meshes' boxes: where it fits, so does the estimate, which projects every vertex
    // (36 bytes of scratch a vertex). Where even the estimate without bin entries exceeds the
    // limit, it is refused without that pass (a sphere of 4096 segments, 449 MiB, peaked at
    // 890 MB in it, over a 500 MiB limit).
    std::uint64_t meshes = 0;
    for (const Mesh& mesh : scene.meshes)
        meshes += sizeOf(mesh).bytes();
    auto refuse = [&](std::uint64_t bytes, const char* about) {
        throw UsageError("the render would take " + std::string(about) +
                         std::to_string(bytes / kMiB + 1) + " MiB, more than the limit of " +
                         formatBytes(limits.maxMemoryBytes) + "; raise it with --max-memory");
    };
    if (const std::uint64_t least =
            estimateRenderBytes(scene, options, streamed, BinEntries::None) + meshes;
        least > limits.maxMemoryBytes)
        refuse(least, "at least ");
    if (estimateRenderBytes(scene, options, streamed, BinEntries::Bounded) + meshes >
        limits.maxMemoryBytes) {
        const std::uint64_t bytes = estimateRenderBytes(scene, options, streamed) + meshes;
        if (bytes > limits.maxMemoryBytes)
            refuse(bytes, "about ");
    }
}

// The scan-line algorithm streams rows into the file. Into a PNG, toned: normalize needs the
// image's largest value before the first row is written, so it renders twice, the first time
// only to find it. Into an EXR, as the light arrives, untoned.
template <class Writer>
void streamScanline(const Scene& scene, const RenderOptions& options, Writer& writer, bool toned,
                    Stats& stats) {
    const Colour filter = options.eye.filter;
    float scale = 1;
    if (toned && options.tone == Tone::Normalize) {
        float largest = 0;
        Stats firstPass;
        renderScanline(scene, options, firstPass, [&](int, const Colour* row) {
            for (int x = 0; x < options.width; ++x) {
                const Colour seen = row[x] * filter;
                largest = std::max({largest, seen.r, seen.g, seen.b});
            }
        });
        scale = normalizeScale(largest);
        stats.addStage("normalize pass",
                       firstPass.stageMs.empty() ? 0 : firstPass.stageMs.back().second);
    }
    const VisionSimulation vision(options.eye);
    std::vector<Colour> out(options.width);
    renderScanline(scene, options, stats, [&](int, const Colour* row) {
        std::copy(row, row + options.width, out.begin());
        applyEyeFilter(out.data(), out.size(), filter);
        if (toned)
            scaleAndClamp(out.data(), out.size(), scale);
        applyVision(out.data(), out.size(), vision);
        writer.writeRow(out.data());
    });
    writer.commit();
}

// What the scene may not render as its author expects: spots Gouraud misses, bumps and maps
// flat and Gouraud shading cannot show (ray trees that may never finish are the caller's to say
// first: rayTreeWarnings).
void warnOfTheScene(const Scene& scene, const RenderOptions& options, Stats& stats) {
    for (std::string& warning : missedSpotWarnings(scene, options))
        stats.warnings.push_back(std::move(warning));
    for (std::string& warning : phongOnlyMapWarnings(scene, options))
        stats.warnings.push_back(std::move(warning));
}

// What a render obeys: the options as given, except that path tracing finds every surface
// through the ray caster's BVH whatever --hsr says, so it is checked and sized as the ray caster.
RenderOptions resolved(const RenderOptions& options) {
    RenderOptions out = options;
    if (out.gi == Gi::Path)
        out.hsr = Hsr::Raycast;
    return out;
}

// The local model's image: `options.hsr` picks the visibility algorithm.
Image renderLocal(const Scene& scene, const RenderOptions& options, Stats& stats,
                  const Limits& limits) {
    switch (options.hsr) {
    case Hsr::ZBuffer: return renderZBuffer(scene, options, stats);
    case Hsr::Painter: return renderPainter(scene, options, stats, limits);
    case Hsr::PainterNaive: return renderPainterNaive(scene, options, stats);
    case Hsr::Scanline: return renderScanline(scene, options, stats);
    case Hsr::Raycast: return renderRaycast(scene, options, stats);
    }
    return {};
}

// Whether the image is finished in the z-buffer's tiles, each pixel as it is written, so that no
// pass over the image follows: a clamped one (normalize needs the whole image's largest value
// first; an EXR, untoned, keeps the light as it arrives).
bool finishedInTiles(const RenderOptions& options, bool tone) {
    return options.gi == Gi::None && options.hsr == Hsr::ZBuffer && tone &&
           options.tone == Tone::Clamp;
}

ClampedThroughEye clampedThroughEye(const RenderOptions& options) {
    return {options.eye.filter, VisionSimulation(options.eye)};
}

// The image `options.gi` renders (the local model through `options.hsr`, or a global method),
// through the eye: its filter, then (where `tone`) the tone, then its vision.
Image renderThroughEye(const Scene& scene, const RenderOptions& options, Stats& stats,
                       const Limits& limits, bool tone) {
    checkOptions(scene, options, limits, false);
    if (finishedInTiles(options, tone)) {
        warnOfTheScene(scene, options, stats);
        const ClampedThroughEye finish = clampedThroughEye(options);
        return renderZBuffer(scene, options, stats, &finish);
    }
    Image image;
    switch (options.gi) {
    case Gi::None:
        warnOfTheScene(scene, options, stats);
        image = renderLocal(scene, options, stats, limits);
        break;
    case Gi::Radiosity:
        // render() and renderToFile() hand its display scene here as the local model's.
        ILLUM_CHECK(options.gi != Gi::Radiosity);
        break;
    case Gi::Path: image = renderPathTraced(scene, options, stats); break;
    }
    StageTimer timer;
    if (tone)
        filterAndTone(image, options.eye.filter, options.tone);
    else
        applyEyeFilter(image.pixels.data(), image.pixels.size(), options.eye.filter);
    applyVision(image.pixels.data(), image.pixels.size(), VisionSimulation(options.eye));
    stats.addStage(tone ? "tone" : "eye", timer.ms());
    return image;
}

// renderPicture() for options already resolved().
void renderResolvedPicture(const Scene& scene, const RenderOptions& options, Picture& picture,
                           FrameStorage& storage, Stats& stats, const Limits& limits) {
    if (finishedInTiles(options, true)) {
        checkOptions(scene, options, limits, false);
        warnOfTheScene(scene, options, stats);
        picture.reshape(options.width, options.height, options.display);
        renderZBuffer(scene, options, stats, clampedThroughEye(options), picture, storage);
        return;
    }
    const Image image = renderThroughEye(scene, options, stats, limits, true);
    StageTimer timer;
    encodeInto(image, options.display, picture);
    stats.addStage("encode", timer.ms());
}

template <class Writer>
void renderInto(Writer& writer, const Scene& scene, const RenderOptions& options, bool toned,
                Stats& stats, const Limits& limits) {
    if (options.hsr == Hsr::Scanline) {
        warnOfTheScene(scene, options, stats);
        streamScanline(scene, options, writer, toned, stats);
        return;
    }
    // A PNG holds the picture: where the tiles write its codes, no float image is made.
    if constexpr (std::is_same_v<Writer, PngWriter>) {
        if (finishedInTiles(options, toned)) {
            Picture picture;
            FrameStorage storage;
            renderResolvedPicture(scene, options, picture, storage, stats, limits);
            StageTimer timer;
            writer.writeRows(picture);
            writer.commit();
            stats.addStage("png", timer.ms());
            return;
        }
    }
    const Image image = renderThroughEye(scene, options, stats, limits, toned);
    StageTimer timer;
    for (int y = 0; y < image.height; ++y)
        writer.writeRow(&image.at(0, y));
    writer.commit();
    stats.addStage(toned ? "png" : "exr", timer.ms());
}

// --gi radiosity: the scene as its radiosity solution shows it (gi/radiosity.h), drawn as the
// local model is, by any --hsr. The options are checked on the scene first, so that a mistaken
// one costs no solution.
template <class Draw>
auto throughRadiosity(const Scene& scene, const RenderOptions& options, Stats& stats,
                      const Limits& limits, Draw draw) {
    checkOptions(scene, options, limits, options.hsr == Hsr::Scanline);
    const Scene shown = radiosityScene(scene, options, stats, limits);
    RenderOptions local = options;
    local.gi = Gi::None;
    return draw(shown, local);
}

} // namespace

void checkLimits(const Scene& scene, const RenderOptions& options, const Limits& limits) {
    checkOptions(scene, resolved(options), limits, false);
}

Image render(const Scene& scene, const RenderOptions& options, Stats& stats, const Limits& limits) {
    if (options.gi == Gi::Radiosity)
        return throughRadiosity(scene, options, stats, limits,
                                [&](const Scene& shown, const RenderOptions& local) {
                                    return render(shown, local, stats, limits);
                                });
    return renderThroughEye(scene, resolved(options), stats, limits, true);
}

void renderPicture(const Scene& scene, const RenderOptions& options, Picture& picture, Stats& stats,
                   const Limits& limits) {
    FrameStorage storage;
    renderPicture(scene, options, picture, storage, stats, limits);
}

void renderPicture(const Scene& scene, const RenderOptions& options, Picture& picture,
                   FrameStorage& storage, Stats& stats, const Limits& limits) {
    if (options.gi == Gi::Radiosity) {
        throughRadiosity(scene, options, stats, limits,
                         [&](const Scene& shown, const RenderOptions& local) {
                             renderPicture(shown, local, picture, storage, stats, limits);
                         });
        return;
    }
    renderResolvedPicture(scene, resolved(options), picture, storage, stats, limits);
}

Image renderLight(const Scene& scene, const RenderOptions& options, Stats& stats,
                  const Limits& limits) {
    if (options.gi == Gi::Radiosity)
        return throughRadiosity(scene, options, stats, limits,
                                [&](const Scene& shown, const RenderOptions& local) {
                                    return renderLight(shown, local, stats, limits);
                                });
    return renderThroughEye(scene, resolved(options), stats, limits, false);
}

void renderToFile(const Scene& scene, const RenderOptions& given, const std::string& path,
                  Stats& stats, const Limits& limits) {
    if (given.gi == Gi::Radiosity) {
        throughRadiosity(scene, given, stats, limits,
                         [&](const Scene& shown, const RenderOptions& local) {
                             renderToFile(shown, local, path, stats, limits);
                         });
        return;
    }
    const RenderOptions options = resolved(given);
    if (!options.passes.empty() || options.allPasses) {
        if (options.gi != Gi::None)
            checkOptions(scene, options, limits, false); // which refuses them
        renderPassesToFile(scene, options, path, stats, limits);
        return;
    }
    checkOptions(scene, options, limits, options.hsr == Hsr::Scanline);
    // The file is opened before the render, so that an output that cannot be written is
    // reported at once, not after minutes of work.
    if (formatOf(path) == ImageFormat::Exr) {
        ExrWriter writer(path, options.width, options.height);
        renderInto(writer, scene, options, false, stats, limits);
    } else {
        PngWriter writer(path, options.width, options.height, options.display);
        renderInto(writer, scene, options, true, stats, limits);
    }
}

} // namespace illum
