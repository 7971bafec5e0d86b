#include "raster/vertex.h"

#include "core/parallel.h"
#include "raster/frame_storage.h"

namespace illum {

std::vector<std::vector<Point4>> transformVertices(const Scene& scene, const Matrix4& clipFromWorld,
                                                   int threads) {
    std::vector<std::vector<Point4>> clip;
    transformVertices(scene, clipFromWorld, threads, clip);
    return clip;
}

void transformVertices(const Scene& scene, const Matrix4& clipFromWorld, int threads,
                       std::vector<std::vector<Point4>>& clip) {
    constexpr std::size_t kChunk = 16384;
    clip.resize(scene.meshes.size());
    for (std::size_t m = 0; m < scene.meshes.size(); ++m) {
        const auto& positions = scene.meshes[m].positions;
        FrameStorage::resize(clip[m], positions.size());
        int chunks = int((positions.size() + kChunk - 1) / kChunk);
        parallelFor(chunks, threads, [&](int c) {
            std::size_t end = std::min(positions.size(), (std::size_t(c) + 1) * kChunk);
            for (std::size_t v = std::size_t(c) * kChunk; v < end; ++v)
                clip[m][v] = clipFromWorld * Point4(positions[v], 1);
        });
    }
}

} // namespace illum
