#include "hsr/zbuffer.h"

#include "hsr/render_shading.h"
#include "raster/tile_renderer.h"

namespace illum {

Image renderZBuffer(const Scene& scene, const RenderOptions& options, Stats& stats,
                    const ClampedThroughEye* finish) {
    StageTimer timer;
    const RenderShading shading(scene, options);
    stats.addStage("shading setup", timer.ms());

    const auto clip = cameraVertices(scene, options, stats);

    timer = StageTimer();
    const Viewport viewport{options.width, options.height};
    const TileGrid grid(viewport, kTileSize);
    const BinnedTriangles binned =
        assembleTriangles(scene, clip, viewport, cameraPlanes(scene), grid, threadCount(options),
                          stats, SampleBox::of(samplePattern(options.samples)));
    stats.addStage("clip, setup, bin", timer.ms());

    const CutOuts cutOuts(scene);
    return renderTiles(binned, grid, CameraRays(scene.camera, options.width, options.height),
                       shading.shader(), &cutOuts, options, stats, finish);
}

} // namespace illum
