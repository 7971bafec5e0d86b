#include "shade/surface_shader.h"

#include "core/parallel.h"
#include "shadow/shadow_maps.h"
#include "shadow/shadow_rays.h"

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

SurfaceShader::SurfaceShader(const Scene& scene, const RenderOptions& options, const Bvh* bvh)
    : m_scene(scene) {
    const Point3 eye = scene.camera.eye;
    const int threads = threadCount(options);
    if (options.shadows == Shadows::Map)
        m_shadows = std::make_unique<ShadowMaps>(scene, options);
    else if (options.shadows == Shadows::Ray)
        m_shadows = std::make_unique<ShadowRays>(scene, bvh);
    const LightVisibility* shadows = m_shadows.get();
    for (const Mesh& mesh : scene.meshes) {
        const Material& material = scene.materials[mesh.material];
        MeshShading s{mesh.shading.value_or(options.shading),
                      material.specular.value_or(options.specular),
                      emissiveAndAmbient(material, scene.lights),
                      {},
                      {}};
        if (s.shading == Shading::Gouraud) {
            s.vertexColours.resize(mesh.positions.size());
            forEachChunked(mesh.positions.size(), threads, [&](std::size_t v) {
                s.vertexColours[v] = illuminate({mesh.positions[v], mesh.normals[v], true},
                                                material, s.specular, scene.lights, eye, shadows);
            });
        } else if (s.shading == Shading::Flat) {
            s.faceColours.resize(mesh.triangles.size());
            forEachChunked(mesh.triangles.size(), threads, [&](std::size_t f) {
                const auto& t = mesh.triangles[f];
                Point3 p0 = mesh.positions[t[0]], p1 = mesh.positions[t[1]],
                       p2 = mesh.positions[t[2]];
                Vector3 n = glm::cross(p1 - p0, p2 - p0);
                float length = glm::length(n);
                Point3 centroid = (p0 + p1 + p2) / 3.0f;
                s.faceColours[f] = length > 0 ? illuminate({centroid, n / length, true}, material,
                                                           s.specular, scene.lights, eye, shadows)
                                              : s.unlit;
            });
        }
        m_meshes.push_back(std::move(s));
    }
}

SurfaceShader::~SurfaceShader() = default;

Colour SurfaceShader::shade(int mesh, std::uint32_t triangle, glm::vec3 bary, bool frontFacing,
                            float zEye) const {
    const MeshShading& s = m_meshes[mesh];
    const Mesh& m = m_scene.meshes[mesh];
    const auto& t = m.triangles[triangle];
    Colour colour = s.unlit;
    if (frontFacing) {
        switch (s.shading) {
        case Shading::Flat: colour = s.faceColours[triangle]; break;
        case Shading::Gouraud:
            colour = bary[0] * s.vertexColours[t[0]] + bary[1] * s.vertexColours[t[1]] +
                     bary[2] * s.vertexColours[t[2]];
            break;
        case Shading::Phong: {
            Point3 p = bary[0] * m.positions[t[0]] + bary[1] * m.positions[t[1]] +
                       bary[2] * m.positions[t[2]];
            Normal3 n =
                bary[0] * m.normals[t[0]] + bary[1] * m.normals[t[1]] + bary[2] * m.normals[t[2]];
            float length = glm::length(n);
            colour = length > 0 ? illuminate({p, n / length, true}, m_scene.materials[m.material],
                                             s.specular, m_scene.lights, m_scene.camera.eye,
                                             m_shadows.get())
                                : s.unlit;
            break;
        }
        }
    }
    return m_scene.fog ? depthCue(colour, zEye, *m_scene.fog) : colour;
}

} // namespace illum
