#include "fuzz_support.h"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>

namespace illum::fuzz {

namespace {

bool finite(glm::vec3 v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

bool unit(glm::vec3 n) {
    return std::abs(glm::length(n) - 1) < 1e-3f;
}

void checkMesh(const Mesh& mesh, bool fromObj) {
    ILLUM_CHECK(mesh.normals.size() == mesh.positions.size());
    for (const auto& t : mesh.triangles)
        for (std::uint32_t v : t)
            ILLUM_CHECK(v < mesh.positions.size());
    for (const Point3& p : mesh.positions)
        ILLUM_CHECK(finite(p));
    for (const Normal3& n : mesh.normals) {
        ILLUM_CHECK(finite(n));
        // A loaded model's normals are unit (given ones normalised, missing or unusable ones
        // computed): a zero normal would take all light from its vertex.
        ILLUM_CHECK(!fromObj || unit(n));
    }
}

class Folder {
public:
    Folder() {
        std::string pattern =
            (std::filesystem::temp_directory_path() / "illum-fuzz-XXXXXX").string();
        ILLUM_CHECK(::mkdtemp(pattern.data()) != nullptr);
        m_path = pattern;
        std::ofstream(m_path + "/tri.obj") << "mtllib tri.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\n"
                                              "usemtl red\nf 1 2 3\n";
        std::ofstream(m_path + "/tri.mtl")
            << "newmtl red\nKd 1 0 0\nKs 0.5 0.5 0.5\nNs 20\nillum 2\n";
        // The gallery's scenes name models/bunny.obj; as seeds they reach further if it exists,
        // and a tetrahedron loads in microseconds where the bunny takes milliseconds.
        // A 2 x 2 RGB PNG for the MTL seeds' texture maps to name.
        static const char kTexture[] =
            "\x89\x50\x4e\x47\x0d\x0a\x1a\x0a\x00\x00\x00\x0d\x49\x48\x44\x52\x00\x00\x00\x02"
            "\x00\x00\x00\x02\x08\x02\x00\x00\x00\xfd\xd4\x9a\x73\x00\x00\x00\x12\x49\x44\x41"
            "\x54\x78\x9c\x63\xf8\xcf\xc0\xc0\x00\xc2\x0c\xff\x81\x00\x00\x1f\xee\x05\xfb\x0b"
            "\xd9\x68\x8b\x00\x00\x00\x00\x49\x45\x4e\x44\xae\x42\x60\x82";
        std::ofstream(m_path + "/tex.png", std::ios::binary)
            .write(kTexture, std::streamsize(sizeof kTexture - 1));
        std::filesystem::create_directory(m_path + "/models");
        std::ofstream(m_path + "/models/bunny.obj") << "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\n"
                                                       "f 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n";
    }
    ~Folder() {
        std::error_code ignored;
        std::filesystem::remove_all(m_path, ignored);
    }
    const std::string& path() const { return m_path; }

private:
    std::string m_path;
};

} // namespace

Limits smallLimits() {
    Limits limits;
    limits.maxImageSide = 1024;
    limits.maxStreamedImageSide = 1024;
    limits.maxSamples = 16;
    limits.maxPathSamples = 64;
    limits.maxPatches = 1024;
    limits.maxMemoryBytes = 64 * kMiB;
    limits.maxTriangles = 20000;
    limits.maxLights = 16;
    limits.maxFileBytes = 1 * kMiB;
    limits.maxMtlBytes = 64 * 1024;
    return limits;
}

const std::string& workFolder() {
    static const Folder folder;
    return folder.path();
}

void checkScene(const SceneFile& file, const Limits& limits) {
    const Scene& scene = file.scene;
    ILLUM_CHECK(!scene.materials.empty());
    std::uint64_t triangles = 0;
    for (const Mesh& mesh : scene.meshes) {
        checkMesh(mesh, false);
        ILLUM_CHECK(mesh.material >= 0 && std::size_t(mesh.material) < scene.materials.size());
        triangles += mesh.triangles.size();
    }
    ILLUM_CHECK(triangles <= limits.maxTriangles);
    ILLUM_CHECK(scene.lights.size() <= limits.maxLights);
    for (const Light& light : scene.lights)
        ILLUM_CHECK(finite(light.colour) && finite(light.position) && finite(light.direction));
    const RenderOptions& o = file.options;
    ILLUM_CHECK(o.width >= 1 && o.width <= limits.maxStreamedImageSide);
    ILLUM_CHECK(o.height >= 1 && o.height <= limits.maxStreamedImageSide);
    // The loader grants path tracing's limit whatever the file's gi: render() checks the one
    // that applies, once --gi has had its say.
    ILLUM_CHECK(o.samples >= 1 && o.samples <= limits.maxPathSamples);
    const Camera& c = scene.camera;
    ILLUM_CHECK(finite(c.eye) && finite(c.target) && finite(c.up) && c.eye != c.target);
    ILLUM_CHECK(c.fov > 0 && c.fov < 180 && c.near > 0 && c.far > c.near);
}

void checkModel(const ObjModel& model) {
    for (const Mesh& mesh : model.meshes) {
        checkMesh(mesh, true);
        ILLUM_CHECK(mesh.material >= -1 && mesh.material < int(model.materials.size()));
    }
    for (const Material& m : model.materials)
        ILLUM_CHECK(finite(m.colour) && finite(m.ka) && finite(m.kd) && finite(m.ks) &&
                    finite(m.ke) && std::isfinite(m.shininess) && m.shininess >= 0);
}

void checkError(const InputError& error) {
    ILLUM_CHECK(!error.message().empty());
    ILLUM_CHECK(!error.where().file.empty());
    const SourceLocation& at = error.where();
    ILLUM_CHECK((at.line == 0 && at.column == 0) || (at.line >= 1 && at.column >= 1));
}

} // namespace illum::fuzz
