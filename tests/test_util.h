// Helpers the tests share: scenes from inline JSON, renders with default stats, temp folders.
#pragma once

#include <array>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "illum.h"

namespace illum::test {

/// Parses a scene file from JSON text; relative mesh paths resolve against `directory`.
SceneFile sceneFileFromJson(const std::string& json, const std::string& directory = ".");
/// The same, the scene alone (its render settings dropped).
Scene sceneFromJson(const std::string& json, const std::string& directory = ".");

/// Renders with the file's own options, as the CLI would without flags.
Image renderScene(const SceneFile& file);
Image renderScene(const Scene& scene, const RenderOptions& options);

/// Triangles on screen, corners in pixels.
using ScreenTriangles = std::vector<std::array<glm::vec2, 3>>;

/// Where a clip-space point lands on a width x height screen, in pixels (y down).
glm::vec2 toScreen(Point4 clip, int width, int height);

/// Screen positions of every triangle's corners under the file's camera and image size (all
/// corners must be in front of the eye).
ScreenTriangles screenTriangles(const SceneFile& file);

/// Pixels of `a` and `b` whose channels differ by more than `threshold` and all of whose
/// samples lie farther than `edgeDistance` pixels from every edge of `edges`.
int differencesAwayFromEdges(const Image& a, const Image& b, const ScreenTriangles& edges,
                             int samples, float threshold, float edgeDistance);

/// An OBJ of an n x n grid of quads with texture coordinates and normals: (n + 1)^2 vertices,
/// 2 n^2 triangles.
std::string gridObj(int n);

/// An OBJ of `count` equilateral triangles of circumradius 2 about the origin, each in its own
/// plane (normals spread over the half sphere facing +z): every pair crosses along a line
/// through the origin, and cycles run through them all, the depth sort's worst case.
std::string crossingTrianglesObj(int count);

/// A PNG in memory: `samples` row by row (row 0 the top), of libpng's `colourType` (its
/// PNG_COLOR_TYPE_* value) and `bits` bits a sample (16: big-endian).
std::string pngOf(int width, int height, int colourType, int bits,
                  const std::vector<unsigned char>& samples);
/// An 8-bit RGB PNG of `rgb` (three samples a texel, row 0 the top).
std::string rgbPng(int width, int height, const std::vector<unsigned char>& rgb);

/// A 2 x 2 RGB PNG: red, green on the top row; blue, white below.
std::string fourTexelPng();

/// `bytes` in base64 (RFC 4648), for data URIs.
std::string base64(const std::string& bytes);

/// The bytes of `values`, as a buffer holds them.
template <class T> std::string bytesOf(const std::vector<T>& values) {
    std::string out(values.size() * sizeof(T), '\0');
    if (!out.empty())
        std::memcpy(out.data(), values.data(), out.size());
    return out;
}

/// A glTF 2.0 square of side 2 facing +z with the one material `material` (JSON), whose one
/// texture (index 0) is the image `imageUri` names, sampled by `sampler` (JSON; none if empty);
/// TEXCOORD_0 puts the image's top-left corner (glTF's (0, 0)) at the square's top-left corner.
/// Its buffer is embedded as a data URI.
std::string gltfSquare(const std::string& material, const std::string& imageUri,
                       const std::string& sampler = "");
/// Expects a 66 x 66 image of a square filling it, textured with fourTexelPng() the right way
/// up, to show each texel at its quarter's centre (pixels 16 and 49: 16.5 / 66 = 1/4, 49.5 / 66
/// = 3/4, texel centres, where every filter returns the texel itself).
void expectFourTexelQuarters(const Image& image);

/// A file's bytes, or "" if it cannot be read.
std::string readFile(const std::filesystem::path& path);

/// `word` in single quotes for the shell (it must hold none itself).
std::string quote(const std::string& word);

/// Expects each coordinate of `actual` within `eps` of `expected`'s.
void expectNear(const glm::vec3& actual, const glm::vec3& expected, float eps = 1e-5f);

/// A fresh empty folder under the system temp folder, removed when the object dies.
class TempDir {
public:
    TempDir();
    ~TempDir();
    const std::filesystem::path& path() const { return m_path; }
    std::filesystem::path operator/(const std::string& name) const { return m_path / name; }
    /// Writes `text` to a file in this folder and returns its path.
    std::string write(const std::string& name, const std::string& text) const;

private:
    std::filesystem::path m_path;
};

} // namespace illum::test
