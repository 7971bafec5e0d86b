// The rasteriser's back end, shared by the z-buffer and the painter's algorithm: per screen
// tile, in parallel, rasterise into a visibility buffer, hand each visible sample to the shader
// as a surface hit seen along the camera's ray, resolve.
// In: binned screen triangles, the camera's rays and a shader. Out: the frame: the linear image,
// or each pixel finished (through the eye and toned; as 8-bit codes for a Picture).
#pragma once

#include <algorithm>
#include <concepts>
#include <functional>
#include <optional>

#include "core/error.h"
#include "core/stats.h"
#include "image/clamped_codes.h"
#include "image/eye.h"
#include "image/image.h"
#include "image/picture.h"
#include "raster/assemble.h"
#include "raster/rasterize.h"
#include "raster/sample_lanes.h"
#include "ray/camera_rays.h"
#include "render_options.h"
#include "scene/scene.h"

namespace illum {

inline constexpr int kTileSize = 64;

/// What the tile loop needs of a shader: the colour of a camera sample, from its surface hit and
/// its eye-space depth, counting the rays it takes (shade/surface_shader.h is the one there is);
/// whether a mesh's samples may be shaded kLanes at a time, side by side, and that call;
/// the rays it took before any sample, and whether a mesh's samples need their pixel footprint
/// (only textured ones do, so an untextured render computes none).
template <class S>
concept SampleShader = requires(const S& shader, const SurfaceHit& hit, float zEye, RayCounts& rays,
                                int mesh, const SampleLanes& lanes, Colour* out) {
    { shader.shadeSample(hit, zEye, rays) } -> std::convertible_to<Colour>;
    { shader.shadesInLanes(mesh) } -> std::convertible_to<bool>;
    shader.shadeLanes(lanes, out);
    { shader.setupRays() } -> std::convertible_to<RayCounts>;
    { shader.needsFootprint(mesh) } -> std::convertible_to<bool>;
};

/// Rasterises every tile of `grid` in parallel, the holes of `cutOuts` (null: none) left open,
/// and calls `resolve` on each finished tile's visibility buffer (its samples kept only in its
/// rows' spans, the pixels triangles' boxes reached) with the tile's index, on the thread that
/// drew it; counts fragments into `stats`.
void rasterizeTiles(const BinnedTriangles& binned, const TileGrid& grid,
                    const std::vector<SampleOffset>& pattern, const CutOuts* cutOuts,
                    const RenderOptions& options, Stats& stats,
                    const std::function<void(const TileBuffer&, int)>& resolve);

/// Where the tile loop writes each pixel: what a pixel holds (`Pixel`), the pixel a linear colour
/// (the box filter of its samples) becomes, one at a time or `count` at once, and a row of a
/// tile's finished pixels, written into the frame from (x, y) on.
template <class F>
concept TileFrame = requires(F& frame, const F& constFrame, Colour linear, const Colour* linears,
                             typename F::Pixel* out, int x, int y, int count) {
    typename F::Pixel;
    { constFrame.pixel(linear) } -> std::convertible_to<typename F::Pixel>;
    constFrame.pixels(linears, count, out);
    frame.writeRow(x, y, static_cast<const typename F::Pixel*>(out), count);
};

/// The float image: each pixel linear, or, where `finish` is given, through the eye and clamped.
struct ImageFrame {
    using Pixel = Colour;
    Image& image;
    const ClampedThroughEye* finish = nullptr;

    Colour pixel(Colour linear) const { return finish ? (*finish)(linear) : linear; }
    void pixels(const Colour* linear, int count, Colour* out) const {
        for (int i = 0; i < count; ++i)
            out[i] = pixel(linear[i]);
    }
    void writeRow(int x, int y, const Colour* row, int count) {
        std::copy_n(row, count, image.pixels.begin() + std::ptrdiff_t(y) * image.width + x);
    }
};

/// The 8-bit picture: each pixel through the eye, clamped and encoded for the picture's display,
/// the bytes writePng(image) would have written. For a linear display seen with normal vision,
/// pixels() takes their channels in SIMD lanes (image/clamped_codes.h: the same bytes).
struct PictureFrame {
    using Pixel = Rgb8;
    Picture& picture;
    const ClampedThroughEye& finish;
    ClampedCodes codes = clampedCodesFor(hostIsa());
    CodesFilter filter = codesFilter(finish.filter.r, finish.filter.g, finish.filter.b);

    Rgb8 pixel(Colour linear) const { return encoded(finish(linear), picture.display); }
    void pixels(const Colour* linear, int count, Rgb8* out) const {
        static_assert(sizeof(Colour) == 3 * sizeof(float) && sizeof(Rgb8) == 3);
        if (picture.display == Display::Linear && finish.vision.identity()) {
            codes(reinterpret_cast<const float*>(linear), std::size_t(count) * 3, filter.channels,
                  reinterpret_cast<std::uint8_t*>(out));
            return;
        }
        for (int i = 0; i < count; ++i)
            out[i] = pixel(linear[i]);
    }
    void writeRow(int x, int y, const Rgb8* row, int count) {
        std::copy_n(row, count, picture.pixels.begin() + std::ptrdiff_t(y) * picture.width + x);
    }
};

/// Draws into `frame`, options.width x options.height: each visible sample shaded (a shader
/// template, so no call per sample is indirect), each pixel the box filter of its samples made
/// into the frame's pixel; the holes of `cutOuts` (null: none) show what is behind them. Each
/// pixel is written once, by the one tile that holds it (so the frame may start unset, and no
/// pass over it follows).
template <SampleShader Shader, TileFrame Frame>
void renderTiles(const BinnedTriangles& binned, const TileGrid& grid, const CameraRays& camera,
                 const Shader& shader, const CutOuts* cutOuts, const RenderOptions& options,
                 Stats& stats, Frame& frame) {
    StageTimer timer;
    const std::vector<SampleOffset> pattern = samplePattern(options.samples);
    const int n = int(pattern.size());
    const float weight = 1.0f / float(n);
    const InterpolateInLanes interpolation = interpolateInLanesFor(hostIsa());
    std::vector<RayCounts> rays(grid.count()); // each tile its own
    rasterizeTiles(
        binned, grid, pattern, cutOuts, options, stats, [&](const TileBuffer& tile, int index) {
            // Each sample's colour, row by row, a row's samples at one offset at a time, along
            // runs of pixels that see one triangle (each sample is shaded alone, so the order is
            // no part of its colour); samples of one mesh that the shader takes side by side are
            // gathered kLanes at a time. With one sample a
            // pixel, a colour becomes its pixel at once, as the box filter of one sample,
            // (0 + c) * 1; with more, it goes into `colours`, resolved after. Either way a
            // sample's target is its slot (with one sample a pixel, its pixel's place in the
            // tile). The tile's pixels are kept here and written into the frame row by row: a
            // pixel of 8-bit codes stored through the frame's own memory may alias anything, and
            // the loop would reload all it holds after each one.
            using Pixel = typename Frame::Pixel;
            ILLUM_CHECK(tile.width() <= kTileSize && tile.y1 - tile.y0 <= kTileSize);
            Pixel pixels[kTileSize * kTileSize];
            const bool direct = n == 1;
            const auto stride = std::size_t(n); // from a pixel's sample to the next pixel's
            std::vector<Colour> colours(direct ? 0 : tile.samples.size());
            auto store = [&](std::size_t into, Colour c) {
                if (direct)
                    pixels[into] = frame.pixel((Colour(0) + c) * weight);
                else
                    colours[into] = c;
            };
            // The background, as store() makes it, made once, and a row of it.
            const Pixel background = frame.pixel((Colour(0) + options.background) * weight);
            Pixel backgroundRow[kTileSize];
            std::fill_n(backgroundRow, tile.width(), background);
            // Neighbouring samples mostly see one triangle: its terms are looked up once a run.
            std::uint32_t seen = kNoTriangle;
            const ScreenTriangle* triangle = nullptr;
            std::optional<Interpolator> interpolator;
            SampleLanes lanes;
            std::size_t targets[kLanes];
            // The edge functions of lanes [run, lanes.count), samples of `triangle` all,
            // interpolated together when the triangle changes or the lanes are shaded.
            EdgeLanes edges{};
            int run = 0;
            auto interpolateRun = [&] {
                if (run < lanes.count)
                    interpolateLanes(*interpolator, edges, run, lanes, interpolation);
                run = lanes.count;
            };
            auto flush = [&] {
                interpolateRun();
                Colour out[kLanes];
                shader.shadeLanes(lanes, out);
                if (direct) {
                    // The box filter of one sample, (0 + c) * weight, channel by channel as
                    // Colour's operators take it, so in whole registers.
                    Pixel finished[kLanes];
                    float* channels = reinterpret_cast<float*>(out);
                    for (int j = 0; j < 3 * lanes.count; ++j)
                        channels[j] = (0.0f + channels[j]) * weight;
                    frame.pixels(out, lanes.count, finished);
                    for (int i = 0; i < lanes.count; ++i)
                        pixels[targets[i]] = finished[i];
                } else {
                    for (int i = 0; i < lanes.count; ++i)
                        colours[targets[i]] = out[i];
                }
                lanes.count = run = 0;
            };
            bool inLanes = false;
            const int width = tile.width();
            // The samples [first, first + count * n) at stride n, from `first`, no triangle's.
            auto backgroundRun = [&](std::size_t first, int count) {
                if (direct)
                    std::copy_n(backgroundRow, count, pixels + first);
                else
                    for (int k = 0; k < count; ++k)
                        colours[first + std::size_t(k) * stride] = options.background;
            };
            // Sample s of pixels [x, end) of row y, `first` the first one's slot, all seen by
            // triangle `id`: its edge functions are edgesAt() at the run's start, then a pixel's
            // step at each pixel (linear, with integer steps: the same values exactly).
            auto drawnRun = [&](std::uint32_t id, int x, int end, int y, int s, std::size_t first) {
                if (id != seen) {
                    interpolateRun();
                    seen = id;
                    triangle = &binned[seen];
                    interpolator.emplace(*triangle);
                    inLanes = shader.shadesInLanes(triangle->mesh);
                }
                const ScreenTriangle& t = *triangle;
                std::int64_t e[3], step[3];
                edgesAt(t, x, y, pattern[s], e);
                pixelSteps(t, step);
                std::size_t slot = first;
                if (inLanes) {
                    if (lanes.count > 0 && lanes.mesh != t.mesh)
                        flush();
                    lanes.mesh = t.mesh;
                    for (int left = end - x; left > 0;) {
                        const int take = std::min(left, kLanes - lanes.count);
                        for (int i = lanes.count; i < lanes.count + take; ++i, slot += stride) {
                            lanes.triangle[i] = t.triangle;
                            for (int k = 0; k < 3; ++k) {
                                edges[k][i] = double(e[k]);
                                e[k] += step[k];
                            }
                            lanes.frontFacing[i] = t.frontFacing;
                            targets[i] = slot;
                        }
                        lanes.count += take;
                        left -= take;
                        if (lanes.count == kLanes)
                            flush();
                    }
                    return;
                }
                for (; x < end; ++x, slot += stride) {
                    const Interpolated at = interpolator->at(e[0], e[1], e[2]);
                    for (int k = 0; k < 3; ++k)
                        e[k] += step[k];
                    const Ray ray = camera
                                        .at(float(x) + float(pattern[s].x) / kSubpixel,
                                            float(y) + float(pattern[s].y) / kSubpixel)
                                        .ray;
                    const auto pixel = std::uint32_t(y * options.width + x);
                    store(slot,
                          shader.shadeSample({t.mesh, t.triangle, at.bary, t.frontFacing, ray,
                                              pixel, std::uint32_t(s),
                                              shader.needsFootprint(t.mesh) ? pixelFootprint(t, at)
                                                                            : PixelFootprint{}},
                                             at.w, rays[index]));
                }
            };
            for (int y = tile.y0; y < tile.y1; ++y) {
                // Outside the row's span no triangle was drawn: its samples are empty, unread.
                const RowSpan span = tile.span(y);
                const std::size_t row = std::size_t(y - tile.y0) * std::size_t(width);
                auto slotOf = [&](int x, int s) {
                    return (row + std::size_t(x - tile.x0)) * stride + std::size_t(s);
                };
                for (int s = 0; s < n; ++s) {
                    backgroundRun(slotOf(tile.x0, s), span.first - tile.x0);
                    backgroundRun(slotOf(span.end, s), tile.x1 - span.end);
                    // Runs of samples that see one triangle, or none, along the row.
                    for (int x = span.first; x < span.end;) {
                        const std::size_t first = slotOf(x, s);
                        const std::uint32_t id = tile.samples[first].triangle;
                        int end = x + 1;
                        while (end < span.end && tile.samples[slotOf(end, s)].triangle == id)
                            ++end;
                        if (id == kNoTriangle)
                            backgroundRun(first, end - x);
                        else
                            drawnRun(id, x, end, y, s, first);
                        x = end;
                    }
                }
            }
            if (lanes.count > 0)
                flush();
            if (!direct) { // each pixel the box filter of its samples
                std::size_t sample = 0, pixel = 0;
                Colour row[kTileSize];
                for (int y = tile.y0; y < tile.y1; ++y, pixel += std::size_t(width)) {
                    for (int x = 0; x < width; ++x) {
                        Colour sum(0);
                        for (int s = 0; s < n; ++s)
                            sum += colours[sample++];
                        row[x] = sum * weight;
                    }
                    frame.pixels(row, width, pixels + pixel);
                }
            }
            for (int y = tile.y0; y < tile.y1; ++y)
                frame.writeRow(tile.x0, y, pixels + std::size_t(y - tile.y0) * width, width);
        });
    stats.rays += shader.setupRays();
    stats.rays.primary += std::int64_t(options.width) * options.height * n;
    for (const RayCounts& r : rays)
        stats.rays += r;
    stats.addStage("rasterize, shade", timer.ms());
}

/// renderTiles() into a new float image (ImageFrame: linear, or through `finish`).
template <SampleShader Shader>
Image renderTiles(const BinnedTriangles& binned, const TileGrid& grid, const CameraRays& camera,
                  const Shader& shader, const CutOuts* cutOuts, const RenderOptions& options,
                  Stats& stats, const ClampedThroughEye* finish = nullptr) {
    Image image = Image::unset(options.width, options.height);
    ImageFrame frame{image, finish};
    renderTiles(binned, grid, camera, shader, cutOuts, options, stats, frame);
    return image;
}

/// clipFromWorld for the scene's camera at the options' aspect ratio.
Matrix4 clipFromWorld(const Scene& scene, const RenderOptions& options);

/// The scene's camera's near and far planes, for clipping.
DepthPlanes cameraPlanes(const Scene& scene);

/// The vertex stage for the scene's camera, timed into `stats`: clip-space positions per mesh
/// and vertex.
std::vector<std::vector<Point4>> cameraVertices(const Scene& scene, const RenderOptions& options,
                                                Stats& stats);

/// The same, into `storage`'s clip positions, kept from the frame before; returns them.
const std::vector<std::vector<Point4>>& cameraVertices(const Scene& scene,
                                                       const RenderOptions& options, Stats& stats,
                                                       FrameStorage& storage);

} // namespace illum
