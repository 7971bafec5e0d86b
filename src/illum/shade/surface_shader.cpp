#include "shade/surface_shader.h"

#include "core/parallel.h"

namespace illum {

namespace {

constexpr int kChunk = 4096;

// Runs body(i) for i in [0, count) in parallel chunks of kChunk.
template <class Body> void forEachChunked(std::size_t count, int threads, Body body) {
    int chunks = int((count + kChunk - 1) / kChunk);
    parallelFor(chunks, threads, [&](int c) {
        std::size_t end = std::min(count, std::size_t(c + 1) * kChunk);
        for (std::size_t i = std::size_t(c) * kChunk; i < end; ++i)
            body(i);
    });
}

} // namespace

std::optional<SurfacePoint> interpolatedPoint(const Mesh& mesh, const SurfaceHit& hit) {
    const auto& t = mesh.triangles[hit.triangle];
    const glm::vec3 b = hit.bary;
    Point3 p =
        b[0] * mesh.positions[t[0]] + b[1] * mesh.positions[t[1]] + b[2] * mesh.positions[t[2]];
    Normal3 n = b[0] * mesh.normals[t[0]] + b[1] * mesh.normals[t[1]] + b[2] * mesh.normals[t[2]];
    float length = glm::length(n);
    if (length == 0)
        return std::nullopt;
    return SurfacePoint{p, n / length, true};
}

SurfaceShader::SurfaceShader(const Scene& scene, const RenderOptions& options,
                             const LightVisibility* shadows)
    : m_scene(scene), m_shadows(shadows) {
    const Point3 eye = scene.camera.eye;
    const int threads = threadCount(options);
    for (std::size_t index = 0; index < scene.meshes.size(); ++index) {
        const Mesh& mesh = scene.meshes[index];
        const Material& material = scene.materials[mesh.material];
        m_meshes.push_back({mesh.shading.value_or(options.shading),
                            material.specular.value_or(options.specular),
                            emissiveAndAmbient(material, scene.lights),
                            {},
                            {}});
        MeshShading& s = m_meshes.back();
        if (s.shading == Shading::Gouraud) {
            s.vertexColours.resize(mesh.positions.size());
            forEachChunked(mesh.positions.size(), threads, [&](std::size_t v) {
                s.vertexColours[v] = vertexColour(int(index), std::uint32_t(v), eye);
            });
        } else if (s.shading == Shading::Flat) {
            s.faceColours.resize(mesh.triangles.size());
            forEachChunked(mesh.triangles.size(), threads, [&](std::size_t f) {
                s.faceColours[f] = faceColour(int(index), std::uint32_t(f), eye);
            });
        }
    }
}

Colour SurfaceShader::vertexColour(int mesh, std::uint32_t vertex, Point3 viewer) const {
    const Mesh& m = m_scene.meshes[mesh];
    return illuminate({m.positions[vertex], m.normals[vertex], true}, m_scene.materials[m.material],
                      m_meshes[mesh].specular, m_scene.lights, viewer, m_shadows);
}

Colour SurfaceShader::faceColour(int mesh, std::uint32_t triangle, Point3 viewer) const {
    const Mesh& m = m_scene.meshes[mesh];
    const auto& t = m.triangles[triangle];
    Point3 p0 = m.positions[t[0]], p1 = m.positions[t[1]], p2 = m.positions[t[2]];
    Vector3 n = glm::cross(p1 - p0, p2 - p0);
    float length = glm::length(n);
    Point3 centroid = (p0 + p1 + p2) / 3.0f;
    return length > 0 ? illuminate({centroid, n / length, true}, m_scene.materials[m.material],
                                   m_meshes[mesh].specular, m_scene.lights, viewer, m_shadows)
                      : m_meshes[mesh].unlit;
}

Colour SurfaceShader::shade(const SurfaceHit& hit) const {
    const MeshShading& s = m_meshes[hit.mesh];
    if (!hit.frontFacing)
        return s.unlit;
    const Mesh& m = m_scene.meshes[hit.mesh];
    const Point3 viewer = hit.ray.origin;
    // The colours computed up front are these same calls with the viewer at the eye.
    const bool fromEye = viewer == m_scene.camera.eye;
    switch (s.shading) {
    case Shading::Flat:
        return fromEye ? s.faceColours[hit.triangle] : faceColour(hit.mesh, hit.triangle, viewer);
    case Shading::Gouraud: {
        const auto& t = m.triangles[hit.triangle];
        Colour c[3];
        for (int i = 0; i < 3; ++i)
            c[i] = fromEye ? s.vertexColours[t[i]] : vertexColour(hit.mesh, t[i], viewer);
        return hit.bary[0] * c[0] + hit.bary[1] * c[1] + hit.bary[2] * c[2];
    }
    case Shading::Phong: {
        const std::optional<SurfacePoint> point = interpolatedPoint(m, hit);
        return point ? illuminate(*point, m_scene.materials[m.material], s.specular, m_scene.lights,
                                  viewer, m_shadows)
                     : s.unlit;
    }
    }
    return s.unlit;
}

} // namespace illum
