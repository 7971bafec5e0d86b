#include "hsr/zbuffer.h"

#include "core/error.h"
#include "hsr/render_shading.h"
#include "raster/tile_renderer.h"

namespace illum {

namespace {

// The z-buffer into `frame` (raster/tile_renderer.h's TileFrame), the front end's arrays in
// `storage`'s.
template <class Frame>
void drawZBuffer(const Scene& scene, const RenderOptions& options, Stats& stats, Frame& frame,
                 FrameStorage& storage) {
    StageTimer timer;
    const RenderShading shading(scene, options);
    stats.addStage("shading setup", timer.ms());

    const auto& clip = cameraVertices(scene, options, stats, storage);

    timer = StageTimer();
    const Viewport viewport{options.width, options.height};
    const TileGrid grid(viewport, kTileSize);
    BinnedTriangles binned =
        assembleTriangles(scene, clip, viewport, cameraPlanes(scene), grid, threadCount(options),
                          stats, SampleBox::of(samplePattern(options.samples)), storage);
    stats.addStage("clip, setup, bin", timer.ms());

    const CutOuts cutOuts(scene);
    renderTiles(binned, grid, CameraRays(scene.camera, options.width, options.height),
                shading.shader(), &cutOuts, options, stats, frame);
    keepTileLists(std::move(binned), storage);
}

} // namespace

Image renderZBuffer(const Scene& scene, const RenderOptions& options, Stats& stats,
                    const ClampedThroughEye* finish) {
    Image image = Image::unset(options.width, options.height);
    ImageFrame frame{image, finish};
    FrameStorage storage;
    drawZBuffer(scene, options, stats, frame, storage);
    return image;
}

void renderZBuffer(const Scene& scene, const RenderOptions& options, Stats& stats,
                   const ClampedThroughEye& finish, Picture& picture, FrameStorage& storage) {
    ILLUM_CHECK(picture.width == options.width && picture.height == options.height);
    PictureFrame frame{picture, finish};
    drawZBuffer(scene, options, stats, frame, storage);
}

} // namespace illum
