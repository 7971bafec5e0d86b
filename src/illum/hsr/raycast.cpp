#include "hsr/raycast.h"

#include "core/parallel.h"
#include "raster/sample_pattern.h"
#include "shade/surface_shader.h"

namespace illum {

PrimaryRay primaryRay(const Camera& camera, int width, int height, float x, float y) {
    // The frame glm::lookAt builds (in double, as Camera::cameraFromWorld does), and
    // gluPerspective's extent at unit depth.
    const glm::dvec3 f = glm::normalize(glm::dvec3(camera.target) - glm::dvec3(camera.eye));
    const glm::dvec3 r = glm::normalize(glm::cross(f, glm::dvec3(camera.up)));
    const Vector3 forward(f), right(r), up(glm::cross(r, f));
    const float halfHeight = std::tan(glm::radians(camera.fov) / 2);
    const float halfWidth = halfHeight * float(width) / float(height);
    const float ndcX = 2 * x / float(width) - 1, ndcY = 1 - 2 * y / float(height);
    // Unit length along `forward`: t is then the eye-space depth the rasteriser calls w.
    const Vector3 direction = forward + ndcX * halfWidth * right + ndcY * halfHeight * up;
    return {{camera.eye, direction}, camera.near, camera.far};
}

Image renderRaycast(const Scene& scene, const RenderOptions& options, Stats& stats) {
    StageTimer timer;
    const Bvh bvh(scene);
    stats.bvhNodes = std::int64_t(bvh.nodeCount());
    stats.trianglesIn += std::int64_t(bvh.triangleCount());
    stats.addStage("bvh build", timer.ms());

    timer = StageTimer();
    const SurfaceShader shader(scene, options, &bvh); // shadow rays reuse the BVH
    stats.addStage("shading setup", timer.ms());

    timer = StageTimer();
    const std::vector<SampleOffset> pattern = samplePattern(options.samples);
    const int threads = threadCount(options);
    const float weight = 1.0f / float(pattern.size());
    Image image(options.width, options.height);
    constexpr int kRows = 8; // a band of rows per task
    const int bands = (options.height + kRows - 1) / kRows;
    std::vector<std::int64_t> hits(bands);
    parallelFor(bands, threads, [&](int band) {
        for (int y = band * kRows; y < std::min(options.height, (band + 1) * kRows); ++y) {
            for (int x = 0; x < options.width; ++x) {
                Colour sum(0);
                for (SampleOffset s : pattern) {
                    PrimaryRay primary = primaryRay(scene.camera, options.width, options.height,
                                                    float(x) + float(s.x) / kSubpixel,
                                                    float(y) + float(s.y) / kSubpixel);
                    auto hit = bvh.intersect(primary.ray, primary.tMin, primary.tMax);
                    if (!hit) {
                        sum += options.background;
                        continue;
                    }
                    ++hits[band];
                    const auto& t = scene.meshes[hit->mesh].triangles[hit->triangle];
                    const auto& p = scene.meshes[hit->mesh].positions;
                    Vector3 geometricNormal = glm::cross(p[t[1]] - p[t[0]], p[t[2]] - p[t[0]]);
                    bool frontFacing = glm::dot(geometricNormal, primary.ray.direction) < 0;
                    sum += shader.shade(hit->mesh, hit->triangle, hit->bary, frontFacing, hit->t);
                }
                image.at(x, y) = sum * weight;
            }
        }
    });
    stats.rays = std::int64_t(options.width) * options.height * std::int64_t(pattern.size());
    for (std::int64_t h : hits)
        stats.fragments += h;
    stats.addStage("cast, shade", timer.ms());
    return image;
}

} // namespace illum
