#include "test_util.h"

#include "raster/sample_pattern.h"
#include "raster/tile_renderer.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <random>
#include <sstream>

#include <gtest/gtest.h>
#include <png.h>

namespace illum::test {

std::string pngOf(int width, int height, int colourType, int bits,
                  const std::vector<unsigned char>& samples) {
    std::string out;
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
    png_infop info = png_create_info_struct(png);
    png_set_write_fn(
        png, &out,
        [](png_structp p, png_bytep data, png_size_t n) {
            static_cast<std::string*>(png_get_io_ptr(p))->append(reinterpret_cast<char*>(data), n);
        },
        nullptr);
    png_set_IHDR(png, info, png_uint_32(width), png_uint_32(height), bits, colourType,
                 PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    png_write_info(png, info);
    const std::size_t row = samples.size() / std::size_t(height);
    for (int y = 0; y < height; ++y)
        png_write_row(png, samples.data() + std::size_t(y) * row);
    png_write_end(png, nullptr);
    png_destroy_write_struct(&png, &info);
    return out;
}

std::string fourTexelPng() {
    return rgbPng(2, 2, {255, 0, 0, 0, 255, 0, 0, 0, 255, 255, 255, 255});
}

void expectFourTexelQuarters(const Image& image) {
    ASSERT_EQ(image.width, 66);
    ASSERT_EQ(image.height, 66);
    expectNear(image.at(16, 16), Colour(1, 0, 0));
    expectNear(image.at(49, 16), Colour(0, 1, 0));
    expectNear(image.at(16, 49), Colour(0, 0, 1));
    expectNear(image.at(49, 49), Colour(1, 1, 1));
}

std::string rgbPng(int width, int height, const std::vector<unsigned char>& rgb) {
    return pngOf(width, height, PNG_COLOR_TYPE_RGB, 8, rgb);
}

SceneFile sceneFileFromJson(const std::string& json, const std::string& directory) {
    return parseScene(json, "test.json", directory);
}

Scene sceneFromJson(const std::string& json, const std::string& directory) {
    return sceneFileFromJson(json, directory).scene;
}

Image renderScene(const SceneFile& file) {
    return renderScene(file.scene, file.options);
}

Image renderScene(const Scene& scene, const RenderOptions& options) {
    Stats stats;
    return render(scene, options, stats);
}

glm::vec2 toScreen(Point4 clip, int width, int height) {
    return {(clip.x / clip.w * 0.5f + 0.5f) * float(width),
            (0.5f - clip.y / clip.w * 0.5f) * float(height)};
}

ScreenTriangles screenTriangles(const SceneFile& file) {
    const Matrix4 clipFromWorldMatrix = clipFromWorld(file.scene, file.options);
    ScreenTriangles out;
    for (const Mesh& mesh : file.scene.meshes) {
        for (const auto& t : mesh.triangles) {
            std::array<glm::vec2, 3> s;
            for (int i = 0; i < 3; ++i)
                s[i] = toScreen(clipFromWorldMatrix * Point4(mesh.positions[t[i]], 1),
                                file.options.width, file.options.height);
            out.push_back(s);
        }
    }
    return out;
}

static float distanceToSegment(glm::vec2 p, glm::vec2 a, glm::vec2 b) {
    glm::vec2 ab = b - a;
    float t = glm::clamp(glm::dot(p - a, ab) / std::max(glm::dot(ab, ab), 1e-20f), 0.0f, 1.0f);
    return glm::length(p - (a + t * ab));
}

int differencesAwayFromEdges(const Image& a, const Image& b, const ScreenTriangles& edges,
                             int samples, float threshold, float edgeDistance) {
    const auto pattern = samplePattern(samples);
    int count = 0;
    for (int y = 0; y < a.height; ++y) {
        for (int x = 0; x < a.width; ++x) {
            Colour e = glm::abs(a.at(x, y) - b.at(x, y));
            if (std::max({e.r, e.g, e.b}) <= threshold)
                continue;
            bool nearEdge = false;
            for (SampleOffset s : pattern) {
                glm::vec2 p(float(x) + float(s.x) / kSubpixel, float(y) + float(s.y) / kSubpixel);
                for (const auto& t : edges)
                    for (int i = 0; i < 3 && !nearEdge; ++i)
                        nearEdge = distanceToSegment(p, t[i], t[(i + 1) % 3]) < edgeDistance;
            }
            count += !nearEdge;
        }
    }
    return count;
}

std::string crossingTrianglesObj(int count) {
    std::string obj;
    for (int i = 0; i < count; ++i) {
        // A Fibonacci spiral over the normals with z in [0.5, 1], the triangle turned a little more
        // each time, so that no two are alike.
        const double z = 0.5 + 0.5 * (i + 0.5) / count, r = std::sqrt(1 - z * z);
        const double phi = 2.399963 * i;
        const glm::dvec3 n(r * std::cos(phi), r * std::sin(phi), z);
        const glm::dvec3 u = glm::normalize(glm::cross(n, glm::dvec3(0, 0, 1)));
        const glm::dvec3 v = glm::cross(n, u);
        for (int k = 0; k < 3; ++k) {
            const double t = 0.7 * i + 2 * 3.14159265358979 * k / 3;
            const glm::dvec3 p = 2.0 * (std::cos(t) * u + std::sin(t) * v);
            obj += "v " + std::to_string(p.x) + " " + std::to_string(p.y) + " " +
                   std::to_string(p.z) + "\n";
        }
        obj += "f " + std::to_string(3 * i + 1) + " " + std::to_string(3 * i + 2) + " " +
               std::to_string(3 * i + 3) + "\n";
    }
    return obj;
}

TempDir::TempDir() {
    std::random_device seed;
    m_path = std::filesystem::temp_directory_path() / ("illum-test-" + std::to_string(seed()));
    std::filesystem::create_directories(m_path);
}

TempDir::~TempDir() {
    std::error_code ignored;
    std::filesystem::remove_all(m_path, ignored);
}

std::string TempDir::write(const std::string& name, const std::string& text) const {
    std::filesystem::path file = m_path / name;
    std::ofstream(file, std::ios::binary) << text;
    return file.string();
}

std::string gridObj(int n) {
    std::ostringstream text;
    for (int i = 0; i <= n; ++i)
        for (int j = 0; j <= n; ++j)
            text << "v " << i << ' ' << j << " 0\nvt 0.5 0.5\nvn 0 0 1\n";
    auto corner = [n, &text](int a, int b) {
        int v = a * (n + 1) + b + 1;
        text << ' ' << v << '/' << v << '/' << v;
    };
    for (int i = 0; i < n; ++i) {
        for (int j = 0; j < n; ++j) {
            text << 'f';
            corner(i, j);
            corner(i + 1, j);
            corner(i + 1, j + 1);
            corner(i, j + 1);
            text << '\n';
        }
    }
    return text.str();
}

std::string readFile(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream bytes;
    bytes << in.rdbuf();
    return bytes.str();
}

std::string quote(const std::string& word) {
    std::string quoted(1, '\'');
    quoted += word;
    quoted += '\'';
    return quoted;
}

void expectNear(const glm::vec3& actual, const glm::vec3& expected, float eps) {
    EXPECT_NEAR(actual.x, expected.x, eps);
    EXPECT_NEAR(actual.y, expected.y, eps);
    EXPECT_NEAR(actual.z, expected.z, eps);
}

std::string base64(const std::string& bytes) {
    static const char* kDigits = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    for (std::size_t i = 0; i < bytes.size(); i += 3) {
        std::uint32_t v = std::uint32_t(std::uint8_t(bytes[i])) << 16;
        if (i + 1 < bytes.size())
            v |= std::uint32_t(std::uint8_t(bytes[i + 1])) << 8;
        if (i + 2 < bytes.size())
            v |= std::uint8_t(bytes[i + 2]);
        out += kDigits[(v >> 18) & 63];
        out += kDigits[(v >> 12) & 63];
        out += i + 1 < bytes.size() ? kDigits[(v >> 6) & 63] : '=';
        out += i + 2 < bytes.size() ? kDigits[v & 63] : '=';
    }
    return out;
}

std::string gltfSquare(const std::string& material, const std::string& imageUri,
                       const std::string& sampler) {
    const std::string data = bytesOf(std::vector<float>{-1, -1, 0, 1, -1, 0, 1, 1, 0, -1, 1, 0}) +
                             bytesOf(std::vector<float>{0, 1, 1, 1, 1, 0, 0, 0}) +
                             bytesOf(std::vector<std::uint16_t>{0, 1, 2, 0, 2, 3});
    const std::string texture =
        sampler.empty() ? R"({"source": 0})" : R"({"source": 0, "sampler": 0})";
    return R"({"asset": {"version": "2.0"}, "scenes": [{"nodes": [0]}], "nodes": [{"mesh": 0}],
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "TEXCOORD_0": 1},
                                    "indices": 2, "material": 0}]}],
        "materials": [)" +
           material + R"(], "textures": [)" + texture + "]," +
           (sampler.empty() ? std::string() : R"("samplers": [)" + sampler + "],") +
           R"("images": [{"uri": ")" + imageUri + R"("}],
        "accessors": [{"bufferView": 0, "componentType": 5126, "type": "VEC3", "count": 4},
                      {"bufferView": 1, "componentType": 5126, "type": "VEC2", "count": 4},
                      {"bufferView": 2, "componentType": 5123, "type": "SCALAR", "count": 6}],
        "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 48},
                        {"buffer": 0, "byteOffset": 48, "byteLength": 32},
                        {"buffer": 0, "byteOffset": 80, "byteLength": 12}],
        "buffers": [{"byteLength": 92, "uri": "data:application/octet-stream;base64,)" +
           base64(data) + R"("}]})";
}

} // namespace illum::test
