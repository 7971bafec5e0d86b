#include "shade/surface_shader.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <type_traits>

#include <glm/gtc/constants.hpp>

#include "core/colour.h"
#include "core/hash.h"
#include "core/parallel.h"
#include "ray/ray_offset.h"
#include "shade/ray_tree.h"

namespace illum {

namespace {

constexpr int kChunk = 4096;

// Runs body(i, rays) for i in [0, count) in parallel chunks of kChunk, each chunk counting into
// its own RayCounts; adds them all to `total`.
template <class Body>
void forEachChunked(std::size_t count, int threads, RayCounts& total, Body body) {
    int chunks = int((count + kChunk - 1) / kChunk);
    std::vector<RayCounts> rays(chunks);
    parallelFor(chunks, threads, [&](int c) {
        std::size_t end = std::min(count, std::size_t(c + 1) * kChunk);
        for (std::size_t i = std::size_t(c) * kChunk; i < end; ++i)
            body(i, rays[c]);
    });
    for (const RayCounts& r : rays)
        total += r;
}

// A shadow query that counts each question it passes on as one shadow ray.
class CountedShadowRays final : public LightVisibility {
public:
    CountedShadowRays(const LightVisibility& rays, RayCounts& counts)
        : m_rays(rays), m_counts(counts) {}
    Colour visible(std::size_t light, const SurfacePoint& point,
                   const Incidence& incidence) const override {
        ++m_counts.shadow;
        return m_rays.visible(light, point, incidence);
    }
    bool wholeLight(std::size_t light) const override { return m_rays.wholeLight(light); }

private:
    const LightVisibility& m_rays;
    RayCounts& m_counts;
};

} // namespace

Normal3 interpolatedNormal(const Mesh& mesh, const SurfaceHit& hit) {
    const auto& t = mesh.triangles[hit.triangle];
    const glm::vec3 b = hit.bary;
    return b[0] * mesh.normals[t[0]] + b[1] * mesh.normals[t[1]] + b[2] * mesh.normals[t[2]];
}

SurfaceHit foundAgain(const Mesh& mesh, const SurfaceHit& hit) {
    const auto& t = mesh.triangles[hit.triangle];
    SurfaceHit exact = hit;
    if (const std::optional<TriangleHit> again =
            intersectTriangle(ShearedRay(hit.ray), mesh.positions[t[0]], mesh.positions[t[1]],
                              mesh.positions[t[2]], 0, std::numeric_limits<float>::infinity()))
        exact.bary = again->bary;
    return exact;
}

std::optional<SurfacePoint> interpolatedPoint(const Mesh& mesh, const SurfaceHit& hit) {
    const auto& t = mesh.triangles[hit.triangle];
    const glm::vec3 b = hit.bary;
    Point3 p =
        b[0] * mesh.positions[t[0]] + b[1] * mesh.positions[t[1]] + b[2] * mesh.positions[t[2]];
    Normal3 n = interpolatedNormal(mesh, hit);
    float length = glm::length(n);
    if (length == 0)
        return std::nullopt;
    return SurfacePoint{p, n / length, true};
}

TexCoord interpolatedUv(const Mesh& mesh, const SurfaceHit& hit) {
    return uvAt(mesh, hit.triangle, hit.bary);
}

Normal3 bumpedUnitNormal(const Mesh& mesh, const MaterialMaps& maps,
                         const std::vector<SurfaceDerivatives>& derivatives, const SurfaceHit& hit,
                         TexCoord uv, UvFootprint footprint, Normal3 unit) {
    const SurfaceDerivatives d =
        interpolatedDerivatives(derivatives, mesh.triangles[hit.triangle], hit.bary);
    const Normal3 bumped = bumpedNormal(maps, interpolatedNormal(mesh, hit), d, uv, footprint);
    const float length = glm::length(bumped);
    return length > 0 ? bumped / length : unit;
}

UvFootprint uvFootprint(const Mesh& mesh, const SurfaceHit& hit, int samples) {
    if (mesh.uvs.empty())
        return {};
    const auto& t = mesh.triangles[hit.triangle];
    const TexCoord uv[3] = {mesh.uvs[t[0]], mesh.uvs[t[1]], mesh.uvs[t[2]]};
    const PixelFootprint& f = hit.footprint;
    const float share = 1 / std::sqrt(float(std::max(1, samples)));
    return {share * (f.dBaryDx[0] * uv[0] + f.dBaryDx[1] * uv[1] + f.dBaryDx[2] * uv[2]),
            share * (f.dBaryDy[0] * uv[0] + f.dBaryDy[1] * uv[1] + f.dBaryDy[2] * uv[2])};
}

SurfaceShader::SurfaceShader(const Scene& scene, const RenderOptions& options,
                             const LightVisibility* shadows, const Bvh* bvh)
    : m_scene(scene), m_shadows(shadows), m_observer(options.observer),
      m_shadowRays(shadows && options.shadows == Shadows::Ray), m_bvh(bvh),
      m_background(options.background), m_maxDepth(options.maxDepth),
      m_samples(std::max(1, options.samples)) {
    const Point3 eye = scene.camera.eye;
    const int threads = threadCount(options);
    m_plain.resize(scene.materials.size());
    for (std::size_t i = 0; i < scene.materials.size(); ++i) {
        const Material& plain = m_plain[i].plain = plainOf(scene.materials[i]);
        m_plain[i].unshiny = plain;
        m_plain[i].unshiny.ks = Colour(0);
    }
    bool anyTextured = false, anyArea = false;
    for (const Light& light : scene.lights)
        anyArea = anyArea || light.type == LightType::Area;
    for (const Mesh& mesh : scene.meshes)
        anyTextured = anyTextured || scene.materials[std::size_t(mesh.material)].maps.any() ||
                      mesh.radiositySurface >= 0;
    // Only rays leave from the offset: a frame without them (the z-buffer's usual one) skips the
    // pass over every vertex and, on a flat mesh, every face.
    const std::vector<float> offsets =
        bvh || shadows ? rayOffsets(scene) : std::vector<float>(scene.meshes.size(), 0);
    for (std::size_t index = 0; index < scene.meshes.size(); ++index) {
        const Mesh& mesh = scene.meshes[index];
        const Material& material = scene.materials[mesh.material];
        MeshShading& s = m_meshes.emplace_back();
        s.rayOffset = offsets[index];
        s.shading = mesh.shading.value_or(options.shading);
        s.specular = material.specular.value_or(options.specular);
        s.unlit = emissiveAndAmbient(material, scene.lights);
        s.twoSided = material.twoSided || material.tracesRays();
        s.textured = material.maps.any();
        s.coloured = !mesh.colours.empty();
        s.footprint =
            s.textured || (anyTextured && material.tracesRays()) || mesh.radiositySurface >= 0;
        const bool modulated = s.textured || s.coloured;
        if (material.maps.bumpy() && s.shading == Shading::Phong)
            s.derivatives = vertexDerivatives(mesh);
        // A radiosity solution's vertex light is added by shade(), which the lanes do not take.
        s.lanes = !modulated && !material.maps.any() && s.derivatives.empty() && !s.twoSided &&
                  !shadows && !m_observer && !anyArea && mesh.radiosity.empty();
        const PlainMaterial& p = m_plain[std::size_t(mesh.material)];
        // A textured or coloured flat or Gouraud mesh keeps its lit colours without specular,
        // and the specular apart, so that a sample can modulate the one and add the other.
        const Material& lit = modulated ? p.unshiny : material;
        if (s.shading == Shading::Gouraud && !shadows && !anyArea &&
            material.translucency == Colour(0)) {
            // The same colours vertexColour() gives, lit side by side.
            const std::size_t count = mesh.positions.size();
            s.vertexColours.resize(count);
            if (modulated)
                s.vertexSpeculars.resize(count);
            const int chunks = int((count + kChunk - 1) / kChunk);
            parallelFor(chunks, threads, [&](int c) {
                const std::size_t first = std::size_t(c) * kChunk,
                                  end = std::min(count, first + kChunk);
                vertexColourLanes(int(index), first, end, lit, &s.vertexColours[first]);
                if (!modulated)
                    return;
                vertexColourLanes(int(index), first, end, p.plain, &s.vertexSpeculars[first]);
                for (std::size_t v = first; v < end; ++v)
                    s.vertexSpeculars[v] = s.vertexSpeculars[v] - s.vertexColours[v];
            });
        } else if (s.shading == Shading::Gouraud) {
            s.vertexColours.resize(mesh.positions.size());
            if (modulated)
                s.vertexSpeculars.resize(mesh.positions.size());
            forEachChunked(
                mesh.positions.size(), threads, m_setupRays, [&](std::size_t v, RayCounts& rays) {
                    const auto vertex = std::uint32_t(v);
                    s.vertexColours[v] =
                        vertexColour<Colour>(int(index), vertex, eye, 1, lit, rays);
                    if (modulated)
                        s.vertexSpeculars[v] =
                            vertexColour<Colour>(int(index), vertex, eye, 1, p.plain, rays) -
                            s.vertexColours[v];
                });
        } else if (s.shading == Shading::Flat) {
            s.faceColours.resize(mesh.triangles.size());
            if (modulated)
                s.faceSpeculars.resize(mesh.triangles.size());
            forEachChunked(
                mesh.triangles.size(), threads, m_setupRays, [&](std::size_t f, RayCounts& rays) {
                    const auto face = std::uint32_t(f);
                    s.faceColours[f] = faceColour<Colour>(int(index), face, eye, 1, lit, rays);
                    if (modulated)
                        s.faceSpeculars[f] =
                            faceColour<Colour>(int(index), face, eye, 1, p.plain, rays) -
                            s.faceColours[f];
                });
        }
    }
}

template <class V>
V SurfaceShader::illuminateCounted(const SurfacePoint& point, const Material& material,
                                   SpecularModel model, Point3 viewer, RayCounts& rays) const {
    auto lightWith = [&](const LightVisibility* shadows) {
        if constexpr (std::is_same_v<V, Colour>) {
            return illuminate(point, material, model, m_scene.lights, viewer, shadows);
        } else {
            Terms terms(m_scene.lights.size());
            TermSink sink(terms);
            illuminateInto(sink, point, material, model, m_scene.lights, viewer, shadows);
            return terms;
        }
    };
    if (!m_shadowRays)
        return lightWith(m_shadows);
    const CountedShadowRays counted(*m_shadows, rays);
    return lightWith(&counted);
}

template <class V> V SurfaceShader::unlit(const Material& material) const {
    if constexpr (std::is_same_v<V, Colour>) {
        return emissiveAndAmbient(material, m_scene.lights);
    } else {
        Terms terms(m_scene.lights.size());
        TermSink sink(terms);
        illuminateInto(sink, SurfacePoint{Point3(0), Normal3(0), false}, material,
                       SpecularModel::Phong, m_scene.lights, m_scene.camera.eye, nullptr);
        return terms;
    }
}

template <class V>
V SurfaceShader::vertexColour(int mesh, std::uint32_t vertex, Point3 viewer, float side,
                              const Material& material, RayCounts& rays) const {
    const Mesh& m = m_scene.meshes[mesh];
    const MeshShading& s = m_meshes[mesh];
    return illuminateCounted<V>(
        {m.positions[vertex], side * m.normals[vertex], true, vertex, s.rayOffset}, material,
        s.specular, viewer, rays);
}

template <class V>
V SurfaceShader::faceColour(int mesh, std::uint32_t triangle, Point3 viewer, float side,
                            const Material& material, RayCounts& rays) const {
    const Mesh& m = m_scene.meshes[mesh];
    const MeshShading& s = m_meshes[mesh];
    const std::optional<Normal3> n = faceNormal(m, triangle);
    return n ? illuminateCounted<V>(
                   {centroidOf(m, triangle), side * *n, true, triangle, s.rayOffset}, material,
                   s.specular, viewer, rays)
             : unlit<V>(material);
}

template <class V>
V SurfaceShader::shade(const SurfaceHit& hit, int depth, float weight, RayCounts& rays) const {
    V colour = local<V>(hit, rays);
    // A radiosity solution's light (gi/radiosity.h), on the front it was solved for: Gouraud's
    // interpolation of the vertex radiosities, whatever the shading mode (which the highlights
    // the local model adds follow); the per-term images count it as emitted.
    if (!m_scene.meshes[hit.mesh].radiosity.empty() && hit.frontFacing) {
        const Colour b = radiosityAt(hit);
        if constexpr (std::is_same_v<V, Colour>)
            colour += b;
        else
            colour.emissive += b;
    }
    if (m_bvh && depth < m_maxDepth &&
        m_scene.materials[m_scene.meshes[hit.mesh].material].tracesRays())
        secondary(hit, depth, weight, rays, [&](bool reflected, Colour c) {
            if constexpr (std::is_same_v<V, Colour>)
                colour += c;
            else
                (reflected ? colour.reflection : colour.refraction) += c;
        });
    return colour;
}

// Radiosity at a point, B = E + rho H: the vertices' values interpolated as Gouraud's are, or
// where they are the light arriving, H, times the surface's diffuse reflectance rho = kd Od
// (each channel at most 1, as a patch's is) plus its emission E = ke, each as its maps and
// (interpolated, whatever the shading) vertex colours make it at the point.
Colour SurfaceShader::radiosityAt(const SurfaceHit& hit) const {
    const Mesh& m = m_scene.meshes[hit.mesh];
    const auto& t = m.triangles[hit.triangle];
    const Colour b = hit.bary[0] * m.radiosity[t[0]] + hit.bary[1] * m.radiosity[t[1]] +
                     hit.bary[2] * m.radiosity[t[2]];
    if (m.radiositySurface < 0)
        return b;
    const Material& surface = m_scene.materials[std::size_t(m.radiositySurface)];
    const TexCoord uv = interpolatedUv(m, hit);
    const Material at = mapped(m_plain[std::size_t(m.radiositySurface)].plain,
                               illum::mapsAt(m, surface, hit.triangle, hit.bary, false, uv,
                                             uvFootprint(m, hit, m_samples)));
    return at.ke + glm::clamp(at.kd * at.colour, Colour(0), Colour(1)) * b;
}

template <class V> V SurfaceShader::local(const SurfaceHit& hit, RayCounts& rays) const {
    const MeshShading& s = m_meshes[hit.mesh];
    if (s.textured || s.coloured)
        return texturedLocal<V>(hit, rays);
    const Mesh& m = m_scene.meshes[hit.mesh];
    const Material& material = m_scene.materials[m.material];
    if (!hit.frontFacing && !s.twoSided) {
        if constexpr (std::is_same_v<V, Colour>)
            return s.unlit;
        else
            return unlit<V>(material);
    }
    const Point3 viewer = hit.ray.origin;
    // A two-sided back face is lit as a front face whose normals are turned toward the viewer.
    const float side = hit.frontFacing ? 1.0f : -1.0f;
    // The colours computed up front are these same calls, front side, with the viewer at the eye.
    const bool upFront =
        std::is_same_v<V, Colour> && hit.frontFacing && viewer == m_scene.camera.eye;
    switch (s.shading) {
    case Shading::Flat:
        if constexpr (std::is_same_v<V, Colour>)
            if (upFront)
                return s.faceColours[hit.triangle];
        return faceColour<V>(hit.mesh, hit.triangle, viewer, side, material, rays);
    case Shading::Gouraud: {
        const auto& t = m.triangles[hit.triangle];
        V c[3];
        for (int i = 0; i < 3; ++i) {
            if constexpr (std::is_same_v<V, Colour>)
                if (upFront) {
                    c[i] = s.vertexColours[t[i]];
                    continue;
                }
            c[i] = vertexColour<V>(hit.mesh, t[i], viewer, side, material, rays);
        }
        return hit.bary[0] * c[0] + hit.bary[1] * c[1] + hit.bary[2] * c[2];
    }
    case Shading::Phong: {
        std::optional<SurfacePoint> point = phongPoint(hit, {}, {});
        if (!point)
            return unlit<V>(material);
        return illuminateCounted<V>(*point, material, s.specular, viewer, rays);
    }
    }
    return unlit<V>(material);
}

std::optional<SurfacePoint> SurfaceShader::phongPoint(const SurfaceHit& hit, TexCoord uv,
                                                      UvFootprint footprint) const {
    const MeshShading& s = m_meshes[hit.mesh];
    const Mesh& m = m_scene.meshes[hit.mesh];
    // Shadow rays leave from the ray caster's point, whichever algorithm found the hit (a ray
    // grazing an occluder from two points a snapping apart may pass the one and not the other).
    std::optional<SurfacePoint> point =
        interpolatedPoint(m, m_shadowRays ? foundAgain(m, hit) : hit);
    if (!point)
        return point;
    if (!s.derivatives.empty())
        point->normal = bumpedUnitNormal(m, m_scene.materials[m.material].maps, s.derivatives, hit,
                                         uv, footprint, point->normal);
    point->normal *= hit.frontFacing ? 1.0f : -1.0f;
    point->seed = hashMix(hit.pixel * 0x9e3779b9u ^ hashMix(hit.sample)); // area lights' points
    point->offset = s.rayOffset;
    return point;
}

MapValues SurfaceShader::mapsAt(const SurfaceHit& hit, TexCoord uv, UvFootprint footprint) const {
    const Mesh& m = m_scene.meshes[hit.mesh];
    return illum::mapsAt(m, m_scene.materials[m.material], hit.triangle, hit.bary,
                         m_meshes[hit.mesh].shading == Shading::Flat, uv, footprint);
}

template <class V> V SurfaceShader::texturedLocal(const SurfaceHit& hit, RayCounts& rays) const {
    const MeshShading& s = m_meshes[hit.mesh];
    const Mesh& m = m_scene.meshes[hit.mesh];
    const TexCoord uv = interpolatedUv(m, hit);
    const UvFootprint footprint = uvFootprint(m, hit, m_samples);
    const MapValues map = mapsAt(hit, uv, footprint);
    const PlainMaterial& p = m_plain[std::size_t(m.material)];
    const Material surface = mapped(p.plain, map);
    if (!hit.frontFacing && !s.twoSided)
        return unlit<V>(surface);
    const Point3 viewer = hit.ray.origin;
    const float side = hit.frontFacing ? 1.0f : -1.0f;
    const bool upFront = hit.frontFacing && viewer == m_scene.camera.eye;
    // Flat and Gouraud: OpenGL's modulate with separate specular, C = T (lit without specular)
    // + T_ks (specular), T the colour and kd maps' product; the other maps need Phong.
    const Colour modulate = map.colour * map.kd;
    if constexpr (!std::is_same_v<V, Colour>) {
        // The terms apart: each lit with the specular, then modulated term by term.
        (void)upFront;
        Terms terms;
        if (s.shading == Shading::Flat) {
            terms = faceColour<V>(hit.mesh, hit.triangle, viewer, side, p.plain, rays);
        } else if (s.shading == Shading::Gouraud) {
            const auto& t = m.triangles[hit.triangle];
            terms = hit.bary[0] * vertexColour<V>(hit.mesh, t[0], viewer, side, p.plain, rays) +
                    hit.bary[1] * vertexColour<V>(hit.mesh, t[1], viewer, side, p.plain, rays) +
                    hit.bary[2] * vertexColour<V>(hit.mesh, t[2], viewer, side, p.plain, rays);
        }
        if (s.shading != Shading::Phong) {
            modulateTerms(terms, modulate, map.ks);
            return terms;
        }
    } else {
        switch (s.shading) {
        case Shading::Flat: {
            if (upFront)
                return modulate * s.faceColours[hit.triangle] +
                       map.ks * s.faceSpeculars[hit.triangle];
            const Colour rest =
                faceColour<V>(hit.mesh, hit.triangle, viewer, side, p.unshiny, rays);
            return modulate * rest +
                   map.ks *
                       (faceColour<V>(hit.mesh, hit.triangle, viewer, side, p.plain, rays) - rest);
        }
        case Shading::Gouraud: {
            const auto& t = m.triangles[hit.triangle];
            Colour rest(0), specular(0);
            for (int i = 0; i < 3; ++i) {
                Colour r, sp;
                if (upFront) {
                    r = s.vertexColours[t[i]];
                    sp = s.vertexSpeculars[t[i]];
                } else {
                    r = vertexColour<V>(hit.mesh, t[i], viewer, side, p.unshiny, rays);
                    sp = vertexColour<V>(hit.mesh, t[i], viewer, side, p.plain, rays) - r;
                }
                rest += hit.bary[i] * r;
                specular += hit.bary[i] * sp;
            }
            return modulate * rest + map.ks * specular;
        }
        case Shading::Phong: break;
        }
    }
    const std::optional<SurfacePoint> point = phongPoint(hit, uv, footprint);
    if (!point)
        return unlit<V>(surface);
    return illuminateCounted<V>(*point, surface, s.specular, viewer, rays);
}

std::vector<SurfaceShader::LitPoint> SurfaceShader::litPoints(const SurfaceHit& hit) const {
    const MeshShading& s = m_meshes[hit.mesh];
    const Mesh& m = m_scene.meshes[hit.mesh];
    if (!hit.frontFacing && !s.twoSided)
        return {};
    const bool modulated = s.textured || s.coloured;
    const Material& material =
        modulated ? m_plain[std::size_t(m.material)].plain : m_scene.materials[m.material];
    const float side = hit.frontFacing ? 1.0f : -1.0f;
    const Point3 viewer = hit.ray.origin;
    const auto& t = m.triangles[hit.triangle];
    std::vector<LitPoint> out;
    switch (s.shading) {
    case Shading::Flat: {
        if (const std::optional<Normal3> n = faceNormal(m, hit.triangle))
            out.push_back(
                {{centroidOf(m, hit.triangle), side * *n, true, hit.triangle, s.rayOffset},
                 1,
                 hit.triangle,
                 material,
                 s.specular,
                 viewer});
        break;
    }
    case Shading::Gouraud:
        for (int i = 0; i < 3; ++i)
            out.push_back({{m.positions[t[i]], side * m.normals[t[i]], true, t[i], s.rayOffset},
                           hit.bary[i],
                           t[i],
                           material,
                           s.specular,
                           viewer});
        break;
    case Shading::Phong: {
        TexCoord uv{0};
        UvFootprint footprint{};
        Material surface = material;
        if (modulated) {
            uv = interpolatedUv(m, hit);
            footprint = uvFootprint(m, hit, m_samples);
            surface = mapped(surface, mapsAt(hit, uv, footprint));
        }
        if (const std::optional<SurfacePoint> point = phongPoint(hit, uv, footprint))
            out.push_back({*point, 1, hit.triangle, surface, s.specular, viewer});
        break;
    }
    }
    return out;
}

SampleTerms SurfaceShader::sampleTerms(const SurfaceHit& hit, float zEye) const {
    RayCounts uncounted; // the beauty's rays are the ones counted
    SampleTerms out{shade<Terms>(hit, 0, 1, uncounted)};
    if (m_scene.fog) {
        const float s = depthCueFactor(*m_scene.fog, zEye);
        out.fogFactor = s;
        out.terms.scaleLight(Colour(s));
        out.fogLight = (1 - s) * m_scene.fog->colour;
    }
    const MeshShading& ms = m_meshes[hit.mesh];
    const Mesh& m = m_scene.meshes[hit.mesh];
    const Material& material = m_scene.materials[m.material];
    out.albedo = material.kd * material.colour;
    TexCoord uv{0};
    UvFootprint footprint{};
    if (ms.textured || ms.coloured) {
        uv = interpolatedUv(m, hit);
        footprint = uvFootprint(m, hit, m_samples);
        const MapValues map = mapsAt(hit, uv, footprint);
        out.albedo *= map.kd * map.colour;
    }
    const float side = hit.frontFacing ? 1.0f : -1.0f;
    if (ms.shading == Shading::Flat) {
        if (const std::optional<Normal3> n = faceNormal(m, hit.triangle))
            out.normal = side * *n;
    } else if (ms.shading == Shading::Gouraud) {
        if (const std::optional<SurfacePoint> p = interpolatedPoint(m, hit))
            out.normal = side * p->normal;
    } else if (const std::optional<SurfacePoint> p = phongPoint(hit, uv, footprint)) {
        out.normal = p->normal;
    }
    return out;
}

namespace {

// Two numbers in [0, 1) from (pixel, sample, depth, which ray): a hash, never the thread.
glm::vec2 jitter(std::uint32_t pixel, std::uint32_t sample, int depth, std::uint32_t which) {
    const std::uint32_t a =
        hashMix(pixel * 0x9e3779b9u ^
                hashMix(sample + 0x632be5abu * std::uint32_t(depth) + 0x85ebca6bu * which));
    const std::uint32_t b = hashMix(a ^ 0x27d4eb2fu);
    return {unitFloat(a), unitFloat(b)};
}

// Igehy 1999: what a ray differential is carried on by at `hit` on `mesh`. P and the normal
// before it is made unit length, N' = sum b_i n_i, are linear in the barycentrics, so the
// footprint's derivatives give dP and dN'; dN = (dN' - (N.dN') N) / |N'|. The arriving unit
// direction's dD is the ray's own differential's, or for a camera ray (whose origin, the eye,
// does not move from pixel to pixel) found from dP: D = (P - O) / |P - O|, so
// dD = (dP - (D.dP) D) / |P - O|. All zero where the hit has no footprint.
HitDifferential hitDifferential(const Mesh& mesh, const SurfaceHit& hit, Point3 p, bool camera) {
    const PixelFootprint& f = hit.footprint;
    if (f.dBaryDx == glm::vec3(0) && f.dBaryDy == glm::vec3(0))
        return {};
    const auto& t = mesh.triangles[hit.triangle];
    auto combine = [&](const std::vector<glm::vec3>& corners, glm::vec3 db) {
        return db[0] * corners[t[0]] + db[1] * corners[t[1]] + db[2] * corners[t[2]];
    };
    // The derivative of v / |v| for dv.
    auto ofUnit = [](Vector3 v, Vector3 dv) {
        const float length = glm::length(v);
        if (!(length > 0))
            return Vector3(0);
        const Vector3 u = v / length;
        return (dv - glm::dot(u, dv) * u) / length;
    };
    HitDifferential h;
    h.dPdx = combine(mesh.positions, f.dBaryDx);
    h.dPdy = combine(mesh.positions, f.dBaryDy);
    const Normal3 n = interpolatedNormal(mesh, hit);
    h.dNdx = ofUnit(n, combine(mesh.normals, f.dBaryDx));
    h.dNdy = ofUnit(n, combine(mesh.normals, f.dBaryDy));
    if (camera) {
        h.dDdx = ofUnit(p - hit.ray.origin, h.dPdx);
        h.dDdy = ofUnit(p - hit.ray.origin, h.dPdy);
    } else {
        h.dDdx = hit.differential.dDirectionDx;
        h.dDdy = hit.differential.dDirectionDy;
    }
    return h;
}

} // namespace

template <class Add>
void SurfaceShader::secondary(const SurfaceHit& hit, int depth, float weight, RayCounts& rays,
                              Add add) const {
    const Mesh& m = m_scene.meshes[hit.mesh];
    const Material& material = m_scene.materials[m.material];
    const SurfaceHit exact = foundAgain(m, hit);
    const std::optional<SurfacePoint> point = interpolatedPoint(m, exact);
    const std::optional<Normal3> face = faceNormal(m, hit.triangle);
    if (!point || !face || glm::length(hit.ray.direction) == 0)
        return;
    // Both normals on the side the ray arrives from; inside a closed mesh (a back face) the ray
    // leaves through it, from ior to 1.
    const float side = hit.frontFacing ? 1.0f : -1.0f;
    const Normal3 n = side * point->normal;
    const Normal3 ng = side * *face;
    const Vector3 d = glm::normalize(hit.ray.direction);
    const float n1 = hit.frontFacing ? 1 : material.ior, n2 = hit.frontFacing ? material.ior : 1;
    const Interface interface = interfaceAt(material, d, n, n1, n2);
    const Colour kr = interface.reflected, kt = interface.transmitted;
    const std::optional<Vector3>& refracted = interface.refracted;
    // The rays' differentials, so that what they see is filtered by its footprint too (a
    // glossy ray takes its mirror ray's, a translucent one passes straight through); the
    // normals' derivatives turn with the normals to the arriving side.
    HitDifferential dHit;
    if (m_meshes[hit.mesh].footprint) {
        dHit = hitDifferential(m, exact, point->position, depth == 0);
        dHit.dNdx *= side;
        dHit.dNdy *= side;
    }
    const float offset = m_meshes[hit.mesh].rayOffset;
    const Point3 above = point->position + offset * ng, below = point->position - offset * ng;
    auto spread = [&](Vector3 axis, std::uint32_t which) {
        return material.gloss > 0 ? inCone(axis, material.gloss, int(hit.sample % m_samples),
                                           m_samples, jitter(hit.pixel, hit.sample, depth, which))
                                  : axis;
    };
    if (largestChannel(kr) * weight >= kLeastRayWeight) {
        Vector3 r = spread(mirror(d, n), 0);
        if (glm::dot(r, ng) <= 0) // the cone reaches below the surface: keep the mirror ray
            r = mirror(d, n);
        ++rays.reflection;
        add(true, kr * trace({above, r}, reflectedDifferential(dHit, d, n), hit, depth,
                             weight * largestChannel(kr), rays));
    }
    if (refracted && largestChannel(kt) * weight >= kLeastRayWeight) {
        ++rays.refraction;
        add(false, kt * trace({below, glm::normalize(*refracted)},
                              refractedDifferential(dHit, d, n, n1 / n2), hit, depth,
                              weight * largestChannel(kt), rays));
    }
    const Colour ktl = material.translucency;
    if (largestChannel(ktl) * weight >= kLeastRayWeight) {
        Vector3 through = spread(d, 1);
        if (glm::dot(through, ng) >= 0)
            through = d;
        ++rays.refraction;
        add(false, ktl * trace({below, through}, {dHit.dPdx, dHit.dPdy, dHit.dDdx, dHit.dDdy}, hit,
                               depth, weight * largestChannel(ktl), rays));
    }
}

Colour SurfaceShader::trace(const Ray& ray, const RayDifferential& differential,
                            const SurfaceHit& from, int depth, float weight,
                            RayCounts& rays) const {
    rays.deepest = std::max(rays.deepest, depth + 1);
    const std::optional<Hit> hit = m_bvh->intersect(ray, 0, std::numeric_limits<float>::infinity());
    if (!hit)
        return m_background;
    const Mesh& m = m_scene.meshes[hit->mesh];
    const auto& t = m.triangles[hit->triangle];
    const Vector3 ng =
        glm::cross(m.positions[t[1]] - m.positions[t[0]], m.positions[t[2]] - m.positions[t[0]]);
    const PixelFootprint footprint = m_meshes[hit->mesh].footprint
                                         ? footprintOnTriangle(ray, differential, m.positions[t[0]],
                                                               m.positions[t[1]], m.positions[t[2]])
                                         : PixelFootprint{};
    return shade<Colour>({hit->mesh, hit->triangle, hit->bary, glm::dot(ng, ray.direction) < 0, ray,
                          from.pixel, from.sample, footprint, differential},
                         depth + 1, weight, rays);
}

void SurfaceShader::shadeLanes(const SampleLanes& lanes, Colour* out) const {
    const MeshShading& s = m_meshes[std::size_t(lanes.mesh)];
    const Mesh& m = m_scene.meshes[std::size_t(lanes.mesh)];
    switch (s.shading) {
    case Shading::Flat:
        for (int i = 0; i < lanes.count; ++i)
            out[i] = lanes.frontFacing[i] ? s.faceColours[lanes.triangle[i]] : s.unlit;
        break;
    case Shading::Gouraud:
        // Neighbouring lanes mostly hold one triangle: its corners' colours are looked up once a
        // run of them.
        for (int i = 0; i < lanes.count;) {
            const std::uint32_t triangle = lanes.triangle[i];
            const auto& t = m.triangles[triangle];
            const Colour c0 = s.vertexColours[t[0]], c1 = s.vertexColours[t[1]],
                         c2 = s.vertexColours[t[2]];
            for (; i < lanes.count && lanes.triangle[i] == triangle; ++i) {
                const float b0 = lanes.bary[0][i], b1 = lanes.bary[1][i], b2 = lanes.bary[2][i];
                out[i] = b0 * c0 + b1 * c1 + b2 * c2;
                if (!lanes.frontFacing[i])
                    out[i] = s.unlit;
            }
        }
        break;
    case Shading::Phong: phongLanes(lanes, out); break;
    }
    if (m_scene.fog)
        for (int i = 0; i < lanes.count; ++i)
            out[i] = depthCue(out[i], lanes.zEye[i], *m_scene.fog);
}

// Flattened: each group's corners go to its lighting in registers, not through memory.
[[gnu::flatten]] void SurfaceShader::phongLanes(const SampleLanes& lanes, Colour* out) const {
    using V = Vec3<Floats>;
    const Mesh& m = m_scene.meshes[std::size_t(lanes.mesh)];
    constexpr int width = int(Floats::size());
    for (int g = 0; g < lanes.count; g += width) {
        const int used = std::min(width, lanes.count - g);
        const std::uint32_t* triangle = lanes.triangle + g;
        // The group's corners' positions and normals, [position or normal][corner]. Neighbouring
        // lanes mostly hold one triangle: where the group's all do, its corners in every lane;
        // else each lane's own (an unused lane none).
        V corner[2][3];
        if (std::all_of(triangle + 1, triangle + used, [&](auto t) { return t == triangle[0]; })) {
            const auto& t = m.triangles[triangle[0]];
            for (int k = 0; k < 3; ++k) {
                corner[0][k] = V(m.positions[t[k]]);
                corner[1][k] = V(m.normals[t[k]]);
            }
        } else {
            alignas(32) float lane[2][3][3][width] = {};
            for (int i = 0; i < used; ++i) {
                const auto& t = m.triangles[triangle[i]];
                for (int k = 0; k < 3; ++k)
                    for (int c = 0; c < 3; ++c) {
                        lane[0][k][c][i] = m.positions[t[k]][c];
                        lane[1][k][c][i] = m.normals[t[k]][c];
                    }
            }
            auto load = [](const float* at) { return Floats(at, stdx::element_aligned); };
            for (int which = 0; which < 2; ++which)
                for (int k = 0; k < 3; ++k)
                    corner[which][k] = V(load(lane[which][k][0]), load(lane[which][k][1]),
                                         load(lane[which][k][2]));
        }
        // An unused lane is unlit, whatever its barycentrics hold.
        const FloatMask front =
            Floats([&](auto i) {
                return int(i) < used && lanes.frontFacing[g + int(i)] ? 1.0f : 0.0f;
            }) != Floats(0);
        phongGroup(lanes, g, corner, front, out);
    }
}

// Flattened: the equation's small templates inlined into the one loop over the lights (GCC
// left incidenceOf, specularFactorOf and select as calls that pass registers through memory).
[[gnu::flatten]] void SurfaceShader::illuminateLanes(const Vec3<Floats>& position,
                                                     const Vec3<Floats>& normal,
                                                     const FloatMask& lit, const Material& material,
                                                     SpecularModel model, Point3 viewer,
                                                     Colour unlit, Floats* intensity) const {
    using V = Vec3<Floats>;
    // illuminateInto() with the BeautySink, by the same functions of the equation at F = Floats:
    // ke and the ambient terms (`unlit`), then each light's share where detail::lightShare()
    // gives one.
    V sum(Floats(unlit.r), Floats(unlit.g), Floats(unlit.b));
    if (stdx::any_of(lit)) {
        const V toViewer = normalize(V(viewer) - position);
        const bool shiny = material.ks != Colour(0);
        for (const Light& light : m_scene.lights) {
            if (light.type == LightType::Ambient)
                continue;
            const IncidenceOf<Floats> in = incidenceOf(light, position);
            const Floats cosine = lambertOf(normal, in.toLight);
            // Unshadowed and one-sided: nothing at the light itself, nor where N.L <= 0.
            const FloatMask reaches =
                lit && in.distance != Floats(0) && in.falloff != Floats(0) && cosine != Floats(0);
            if (!stdx::any_of(reaches))
                continue;
            const V weight = lightWeightOf(V(in.falloff, in.falloff, in.falloff), light.colour);
            const V diffuse = diffuseTermOf(material, cosine);
            const Floats specular =
                shiny ? specularFactorOf(model, normal, in.toLight, toViewer, material.shininess)
                      : Floats(0);
            const V share = shiny ? shareOf(weight, diffuse, specularTermOf(material, specular))
                                  : shareOf(weight, diffuse);
            stdx::where(reaches, sum.x) += share.x;
            stdx::where(reaches, sum.y) += share.y;
            stdx::where(reaches, sum.z) += share.z;
        }
    }
    intensity[0] = sum.x, intensity[1] = sum.y, intensity[2] = sum.z;
}

void SurfaceShader::vertexColourLanes(int mesh, std::size_t first, std::size_t end,
                                      const Material& material, Colour* out) const {
    const Mesh& m = m_scene.meshes[std::size_t(mesh)];
    const std::size_t width = Floats::size();
    const Colour unlit = emissiveAndAmbient(material, m_scene.lights);
    for (std::size_t v = first; v < end; v += width) {
        alignas(32) float p[3][kLanes] = {}, n[3][kLanes] = {}, front[kLanes] = {};
        const std::size_t count = std::min(width, end - v);
        for (std::size_t i = 0; i < count; ++i) {
            for (int c = 0; c < 3; ++c) {
                p[c][i] = m.positions[v + i][c];
                n[c][i] = m.normals[v + i][c];
            }
            front[i] = 1;
        }
        auto load = [](const float* lane) { return Floats(lane, stdx::element_aligned); };
        Floats intensity[3];
        illuminateLanes({load(p[0]), load(p[1]), load(p[2])}, {load(n[0]), load(n[1]), load(n[2])},
                        load(front) != Floats(0), material, m_meshes[std::size_t(mesh)].specular,
                        m_scene.camera.eye, unlit, intensity);
        for (std::size_t i = 0; i < count; ++i)
            out[v - first + i] = Colour(intensity[0][i], intensity[1][i], intensity[2][i]);
    }
}

void SurfaceShader::phongGroup(const SampleLanes& lanes, int g, const Vec3<Floats> (&corner)[2][3],
                               const FloatMask& front, Colour* out) const {
    using V = Vec3<Floats>;
    const MeshShading& s = m_meshes[std::size_t(lanes.mesh)];
    const Mesh& m = m_scene.meshes[std::size_t(lanes.mesh)];
    const Material& material = m_scene.materials[std::size_t(m.material)];
    auto bary = [&](int k) { return Floats(lanes.bary[k] + g, stdx::element_aligned); };
    auto interpolated = [&](int which) {
        V sum = bary(0) * corner[which][0];
        for (int k = 1; k < 3; ++k)
            sum = sum + bary(k) * corner[which][k];
        return sum;
    };
    // interpolatedPoint(): P and N from the corners; no normal where they cancel.
    const V position = interpolated(0), n = interpolated(1);
    const Floats size = length(n);
    const V normal = n / size;
    const FloatMask lit = front && size != Floats(0);
    Floats intensity[3];
    illuminateLanes(position, normal, lit, material, s.specular, m_scene.camera.eye, s.unlit,
                    intensity);
    for (int i = 0; i < int(Floats::size()) && g + i < lanes.count; ++i)
        out[g + i] = Colour(intensity[0][i], intensity[1][i], intensity[2][i]);
}

// The beauty's shading, which shade(hit, rays) in the header calls.
template Colour SurfaceShader::shade<Colour>(const SurfaceHit&, int, float, RayCounts&) const;

} // namespace illum
