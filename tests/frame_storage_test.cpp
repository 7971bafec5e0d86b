// The z-buffer front end's arrays kept between frames (raster/frame_storage.h): a frame drawn with
// a kept storage is the picture a one-shot render gives, whatever the storage held before; the
// arrays are reused where the frame fits them exactly, and hold no more than the last frame's.
#include <gtest/gtest.h>

#include "test_util.h"

namespace illum {
namespace {

std::size_t capacityOf(const FrameStorage& storage) {
    std::size_t n = 0;
    for (const auto& positions : storage.clip)
        n += positions.capacity();
    for (const MeshVertices& mesh : storage.vertices)
        n += mesh.codes.capacity() + mesh.screen.capacity();
    return n;
}

std::size_t vertexCount(const Scene& scene) {
    std::size_t n = 0;
    for (const Mesh& mesh : scene.meshes)
        n += mesh.positions.size();
    return n;
}

// Scene 13 (spheres, flat, Gouraud and Phong), then scene 07 (other meshes), then 13 again at
// two sizes: each frame's arrays made anew where the scene changed, kept where it did not.
TEST(FrameStorage, AKeptStoragesFramesAreOneShotFrames) {
    FrameStorage storage;
    Picture picture;
    std::string previous;
    for (const auto& [name, width, height] :
         {std::tuple{"13-shading-modes.json", 48, 30}, std::tuple{"07-several-lights.json", 40, 30},
          std::tuple{"13-shading-modes.json", 32, 24},
          std::tuple{"13-shading-modes.json", 48, 30}}) {
        SceneFile file = loadScene(std::string(ILLUM_SOURCE_DIR) + "/scenes/" + name);
        RenderOptions& options = file.options;
        options.hsr = Hsr::ZBuffer;
        options.tone = Tone::Clamp;
        options.width = width;
        options.height = height;
        Stats stats;
        Picture expected;
        renderPicture(file.scene, options, expected, stats);
        const ScreenTriangle* before = storage.triangles ? storage.triangles->slots : nullptr;
        const Point4* positionsBefore = storage.clip.empty() ? nullptr : storage.clip[0].data();
        renderPicture(file.scene, options, picture, storage, stats);
        EXPECT_TRUE(picture.pixels == expected.pixels) << name << " at " << width;

        // Exactly this frame's arrays: 3 per vertex, a slot per triangle.
        ASSERT_TRUE(storage.triangles);
        EXPECT_EQ(storage.triangles->count, file.scene.triangleCount()) << name;
        EXPECT_EQ(capacityOf(storage), 3 * vertexCount(file.scene)) << name;
        if (previous == name) { // kept for the same scene
            EXPECT_EQ(storage.triangles->slots, before);
            EXPECT_EQ(storage.clip[0].data(), positionsBefore);
        }
        previous = name;
    }
}

} // namespace
} // namespace illum
