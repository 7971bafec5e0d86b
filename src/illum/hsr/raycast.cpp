#include "hsr/raycast.h"

#include "core/parallel.h"
#include "hsr/render_shading.h"
#include "raster/sample_pattern.h"
#include "ray/camera_rays.h"

namespace illum {

Image renderRaycast(const Scene& scene, const RenderOptions& options, Stats& stats) {
    StageTimer timer;
    const Bvh bvh(scene, threadCount(options));
    stats.bvhNodes = std::int64_t(bvh.nodeCount());
    stats.trianglesIn += std::int64_t(bvh.triangleCount());
    stats.addStage("bvh build", timer.ms());

    timer = StageTimer();
    const RenderShading shading(scene, options, &bvh); // secondary rays reuse the BVH
    const SurfaceShader& shader = shading.shader();
    stats.addStage("shading setup", timer.ms());

    timer = StageTimer();
    const std::vector<SampleOffset> pattern = samplePattern(options.samples);
    const CameraRays camera(scene.camera, options.width, options.height);
    const RayDifferential differential = camera.differential();
    const int threads = threadCount(options);
    const float weight = 1.0f / float(pattern.size());
    Image image(options.width, options.height);
    constexpr int kRows = 8; // a band of rows per task
    const int bands = (options.height + kRows - 1) / kRows;
    std::vector<std::int64_t> hits(bands);
    std::vector<RayCounts> rays(bands);
    if (options.progress)
        options.progress->expect(bands);
    parallelFor(bands, threads, [&](int band) {
        for (int y = band * kRows; y < std::min(options.height, (band + 1) * kRows); ++y) {
            for (int x = 0; x < options.width; ++x) {
                Colour sum(0);
                std::uint32_t sample = 0;
                for (SampleOffset s : pattern) {
                    const std::uint32_t index = sample++;
                    const PrimaryRay primary = camera.at(float(x) + float(s.x) / kSubpixel,
                                                         float(y) + float(s.y) / kSubpixel);
                    auto hit = bvh.intersect(primary.ray, primary.tMin, primary.tMax);
                    if (!hit) {
                        sum += options.background;
                        continue;
                    }
                    ++hits[band];
                    const auto& t = scene.meshes[hit->mesh].triangles[hit->triangle];
                    const auto& p = scene.meshes[hit->mesh].positions;
                    // In double: a float cross product's sign is lost past sizes of about 1e19
                    // and below about 1e-20.
                    const glm::dvec3 winding =
                        glm::cross(glm::dvec3(p[t[1]] - p[t[0]]), glm::dvec3(p[t[2]] - p[t[0]]));
                    const bool frontFacing =
                        glm::dot(winding, glm::dvec3(primary.ray.direction)) < 0;
                    const PixelFootprint footprint =
                        shader.needsFootprint(hit->mesh)
                            ? footprintOnTriangle(primary.ray, differential, p[t[0]], p[t[1]],
                                                  p[t[2]])
                            : PixelFootprint{};
                    sum += shader.shadeSample({hit->mesh, hit->triangle, hit->bary, frontFacing,
                                               primary.ray, std::uint32_t(y * options.width + x),
                                               index, footprint},
                                              hit->t, rays[band]);
                }
                image.at(x, y) = sum * weight;
            }
        }
        if (options.progress)
            options.progress->done();
    });
    stats.rays += shader.setupRays();
    stats.rays.primary +=
        std::int64_t(options.width) * options.height * std::int64_t(pattern.size());
    for (const RayCounts& r : rays)
        stats.rays += r;
    for (std::int64_t h : hits)
        stats.fragments += h;
    stats.addStage("cast, shade", timer.ms());
    return image;
}

} // namespace illum
