#include "gi/path_tracer.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <set>

#include "core/colour.h"
#include "core/error.h"
#include "core/parallel.h"
#include "gi/brdf.h"
#include "gi/emitters.h"
#include "gi/rng.h"
#include "gi/sampling.h"
#include "ray/bvh.h"
#include "ray/camera_rays.h"
#include "ray/ray_offset.h"
#include "shade/bump.h"
#include "shade/lighting.h"
#include "shade/mapped_material.h"
#include "shade/surface_shader.h"

namespace illum {

namespace {

constexpr float kInfinity = std::numeric_limits<float>::infinity();

// What each of a bounce's random numbers is for (PathRng's dimensions).
enum Dimension : std::uint32_t {
    kPick, // which lobe of the BSDF
    kDirectionU,
    kDirectionV,
    kRoulette,
    kTriangle,
    kTriangleU,
    kTriangleV, // next-event estimation: a point on the emissive triangles
    kAreaLights // and one on each area light, kAreaLights + its index
};

class PathTracer {
public:
    PathTracer(const Scene& scene, const RenderOptions& options, const Bvh& bvh)
        : m_scene(scene), m_bvh(bvh), m_emitters(scene), m_background(options.background),
          m_maxDepth(options.maxDepth) {
        const std::vector<float> offsets = rayOffsets(scene);
        for (std::size_t i = 0; i < scene.lights.size(); ++i) {
            const LightType type = scene.lights[i].type;
            if (scene.lights[i].localOnly) // the emissive surface it stands in for emits
                continue;
            if (type == LightType::Area)
                m_areaLights.push_back(i);
            else if (type != LightType::Ambient)
                m_deltaLights.push_back(i);
        }
        for (std::size_t i = 0; i < scene.meshes.size(); ++i) {
            m_surfaces.push_back(surfaceOf(scene.meshes[i], options));
            m_surfaces.back().rayOffset = offsets[i];
        }
        for (const Material& material : scene.materials)
            m_plain.push_back(plainOf(material));
    }

    // What a camera ray `primary` brings back to the eye for sample `sample` of pixel `pixel`:
    // the radiance along it, depth-cued by the eye-space depth of its first hit exactly as the
    // local model cues a surface (I' = s I + (1 - s) I_fog); a ray that meets nothing sees the
    // background unfogged, as in the local model.
    Colour seen(std::uint32_t pixel, std::uint32_t sample, const PrimaryRay& primary,
                RayCounts& rays) const {
        float depth = kInfinity; // the first hit's t, eye-space depth along a primary ray
        const Colour light =
            trace(pixel, sample, primary.ray, primary.tMin, primary.tMax, rays, depth);
        return m_scene.fog && depth < kInfinity ? depthCue(light, depth, *m_scene.fog) : light;
    }

private:
    // The radiance arriving at the eye along `ray` (t in (tMin, tMax), in its own units) for
    // sample `sample` of pixel `pixel`: at each bounce, what the path meets emits (weighed
    // against next-event estimation, which found the same light one bounce earlier), the light
    // next-event estimation finds from here, then the next direction drawn from the BSDF. The
    // first hit's t is written to `firstHit` (left as it is where the ray meets nothing).
    Colour trace(std::uint32_t pixel, std::uint32_t sample, Ray ray, float tMin, float tMax,
                 RayCounts& rays, float& firstHit) const {
        const PathRng rng(pixel, sample);
        Colour light(0), throughput(1);
        Material mapped; // the material of a hit whose maps or vertex colours modulate it
        Arrival from;    // how the path arrived: a camera ray (or a delta lobe) is not weighed
        for (int bounce = 0;; ++bounce) {
            const std::optional<Hit> hit = m_bvh.intersect(ray, tMin, tMax);
            light += throughput * areaLightsMet(ray, tMin, hit ? hit->t : tMax, from);
            if (!hit) {
                light += throughput * m_background;
                break;
            }
            if (bounce == 0)
                firstHit = hit->t;
            const std::optional<PathVertex> at = vertexAt(*hit, ray, mapped);
            if (!at)
                break;
            if (at->material->ke != Colour(0))
                light += throughput * emissionMet(*at, *hit, ray, from);
            if (bounce >= m_maxDepth)
                break;
            const Bsdf bsdf = makeBsdf(*at->material, at->shading, at->geometric, at->d, at->front);
            const Vector3 wo = -at->d;
            if (bsdf.smooth())
                light += throughput * direct(bsdf, *at, wo, rng, bounce, rays);
            const std::optional<BsdfSample> next =
                illum::sample(bsdf, wo, rng.uniform(bounce, kPick),
                              {rng.uniform(bounce, kDirectionU), rng.uniform(bounce, kDirectionV)});
            if (!next)
                break;
            throughput *= next->weight;
            from = {next->delta, next->pdf};
            if (bounce + 1 >= kRouletteAfter) {
                // Russian roulette (Arvo & Kirk 1990): go on with probability q, weighted 1 / q.
                const float q = std::min(1.0f, largestChannel(throughput));
                if (!(rng.uniform(bounce, kRoulette) < q))
                    break;
                throughput /= q;
            }
            ray = {offsetAlong(*at, bsdf.geometric, next->wi), next->wi};
            tMin = 0;
            tMax = kInfinity;
            ++(next->transmitted ? rays.refraction : rays.reflection);
            rays.deepest = std::max(rays.deepest, bounce + 1);
        }
        return light;
    }

    // How a path arrived at its current ray: by a delta lobe (or from the camera), which no other
    // strategy could have found, or drawn from smooth lobes with density `pdf` per solid angle.
    struct Arrival {
        bool delta = true;
        float pdf = 0;
    };

    // The weight of light a path met by BSDF sampling, which next-event estimation draws with
    // density `pdfLight` per solid angle (the power heuristic); 1 after a delta lobe.
    static float weightMet(const Arrival& from, float pdfLight) {
        return from.delta ? 1.0f : powerHeuristic(from.pdf, pdfLight);
    }

    // What the area lights crossed before the surface at tHit send back along the ray.
    Colour areaLightsMet(const Ray& ray, float tMin, float tHit, const Arrival& from) const {
        Colour sum(0);
        for (std::size_t i : m_areaLights) {
            const Light& area = m_scene.lights[i];
            const std::optional<float> t = Emitters::meetArea(area, ray, tMin, tHit);
            if (!t)
                continue;
            const float distance = *t * glm::length(ray.direction);
            const float cosAtLight = -glm::dot(area.direction, glm::normalize(ray.direction));
            const float weight = weightMet(from, distance * distance / (area.area() * cosAtLight));
            sum += (weight * kLightPower) * area.colour;
        }
        return sum;
    }

    // A surface a path met: its material, normals (geometric, and the one it is shaded with),
    // the ray's unit direction and which side it arrived from, and the point.
    struct PathVertex {
        const Material* material;
        Normal3 geometric, shading;
        Vector3 d;
        bool front;
        Point3 position;
        float offset; // its mesh's ray offset
    };

    // What a mesh's hits need beyond its material: whether it is shaded flat (with the geometric
    // normal), whether maps or vertex colours modulate it, and its vertices' dP/du and dP/dv
    // where a map bumps it (not flat).
    struct MeshSurface {
        bool flat = false;
        bool mapped = false;
        std::vector<SurfaceDerivatives> derivatives;
        float rayOffset = 0; // how far off it the next ray starts (ray/ray_offset.h)
    };

    MeshSurface surfaceOf(const Mesh& mesh, const RenderOptions& options) const {
        const MaterialMaps& maps = m_scene.materials[std::size_t(mesh.material)].maps;
        MeshSurface s;
        s.flat = mesh.shading.value_or(options.shading) == Shading::Flat;
        s.mapped = maps.any() || !mesh.colours.empty();
        if (maps.bumpy() && !s.flat)
            s.derivatives = vertexDerivatives(mesh);
        return s;
    }

    // The path vertex of a hit; where the mesh is mapped, its material is written to `mapped`,
    // which the vertex then points to.
    std::optional<PathVertex> vertexAt(const Hit& hit, const Ray& ray, Material& mapped) const {
        const Mesh& mesh = m_scene.meshes[std::size_t(hit.mesh)];
        const std::optional<Normal3> face = faceNormal(mesh, hit.triangle);
        if (!face)
            return std::nullopt;
        const Normal3 geometric = *face;
        const Vector3 d = glm::normalize(ray.direction);
        const bool front = glm::dot(geometric, d) < 0;
        const SurfaceHit surface{hit.mesh, hit.triangle, hit.bary, front, ray};
        const std::optional<SurfacePoint> at = interpolatedPoint(mesh, surface);
        if (!at)
            return std::nullopt;
        const MeshSurface& s = m_surfaces[std::size_t(hit.mesh)];
        PathVertex v{&m_scene.materials[std::size_t(mesh.material)],
                     geometric,
                     s.flat ? geometric : at->normal,
                     d,
                     front,
                     at->position,
                     s.rayOffset};
        if (s.mapped) {
            const TexCoord uv = interpolatedUv(mesh, surface);
            mapped = mappedAt(mesh, s, hit, uv);
            v.material = &mapped;
            if (!s.derivatives.empty())
                v.shading =
                    bumpedUnitNormal(mesh, m_scene.materials[std::size_t(mesh.material)].maps,
                                     s.derivatives, surface, uv, {}, at->normal);
        }
        return v;
    }

    // The mesh's coefficients times its maps at `uv` (the finest level: a pixel's many samples
    // filter them) and its vertex colours (a flat face's the mean of its corners', as the local
    // model takes them).
    Material mappedAt(const Mesh& mesh, const MeshSurface& s, const Hit& hit, TexCoord uv) const {
        const std::size_t material = std::size_t(mesh.material);
        return mapped(m_plain[material], mapsAt(mesh, m_scene.materials[material], hit.triangle,
                                                hit.bary, s.flat, uv, {}));
    }

    // What the emissive surface at `at` sends back along the ray.
    Colour emissionMet(const PathVertex& at, const Hit& hit, const Ray& ray,
                       const Arrival& from) const {
        const float distance = hit.t * glm::length(ray.direction);
        const float cosAtLight = std::abs(glm::dot(at.geometric, at.d));
        return weightMet(from,
                         m_emitters.trianglePdfArea(hit.mesh) * distance * distance / cosAtLight) *
               at.material->ke;
    }

    // The point a ray toward `w` leaves `at` from: off the surface on w's side.
    static Point3 offsetAlong(const PathVertex& at, Normal3 geometric, Vector3 w) {
        return at.position + (glm::dot(geometric, w) > 0 ? at.offset : -at.offset) * geometric;
    }

    // Whether the light `distance` away along `toLight` reaches `at`: the segment stops short of
    // it by as much as it starts off the surface, and by 1e-4 of its length, as shadow rays do
    // (an emitter's own surface is not in the way).
    bool unoccluded(const PathVertex& at, Normal3 geometric, Vector3 toLight, float distance,
                    RayCounts& rays) const {
        ++rays.shadow;
        const float tMax =
            std::isfinite(distance) ? distance * (1 - 1e-4f) - 2 * at.offset : kInfinity;
        return tMax > 0 && !m_bvh.occluded({offsetAlong(at, geometric, toLight), toLight}, 0, tMax);
    }

    // Next-event estimation: light reaching p straight from each light, through the BSDF's
    // smooth lobes: every delta light (point, spot, directional) once; one point on each area
    // light and one on the emissive triangles, each weighted against BSDF sampling by the power
    // heuristic.
    Colour direct(const Bsdf& bsdf, const PathVertex& at, Vector3 wo, const PathRng& rng,
                  int bounce, RayCounts& rays) const {
        const Point3 p = at.position;
        Colour sum(0);
        for (std::size_t i : m_deltaLights) {
            const Light& delta = m_scene.lights[i];
            const std::optional<Incidence> in = incidence(delta, p);
            if (!in || in->falloff == 0)
                continue;
            const Colour f = evaluate(bsdf, wo, in->toLight);
            if (f == Colour(0) || !unoccluded(at, bsdf.geometric, in->toLight, in->distance, rays))
                continue;
            sum += f * (std::abs(glm::dot(bsdf.normal, in->toLight)) * kLightPower * in->falloff) *
                   delta.colour;
        }
        // A point y on an emitter of radiance `radiance`, normal `normal` (two-sided or not),
        // drawn with density pdfArea per unit area.
        auto fromPoint = [&](Point3 y, Normal3 normal, bool twoSided, Colour radiance,
                             float pdfArea) {
            const Vector3 offset = y - p;
            const float distance = glm::length(offset);
            if (!(distance > 0))
                return;
            const Vector3 wi = offset / distance;
            float cosAtLight = -glm::dot(normal, wi);
            if (twoSided)
                cosAtLight = std::abs(cosAtLight);
            if (!(cosAtLight > 0))
                return;
            const Colour f = evaluate(bsdf, wo, wi);
            if (f == Colour(0))
                return;
            const float pdfLight = pdfArea * distance * distance / cosAtLight;
            if (!(pdfLight > 0) || !std::isfinite(pdfLight) ||
                !unoccluded(at, bsdf.geometric, wi, distance, rays))
                return;
            const float weight = powerHeuristic(pdfLight, density(bsdf, wo, wi));
            sum += f * radiance * (std::abs(glm::dot(bsdf.normal, wi)) * weight / pdfLight);
        };
        for (std::size_t k = 0; k < m_areaLights.size(); ++k) {
            const Light& area = m_scene.lights[m_areaLights[k]];
            const auto seed = std::uint32_t(rng.bits(bounce, kAreaLights + std::uint32_t(k)) >> 32);
            fromPoint(areaLightPoint(area, 0, seed), area.direction, false,
                      kLightPower * area.colour, 1 / area.area());
        }
        if (m_emitters.anyTriangle()) {
            const EmitterPoint e = m_emitters.sampleTriangle(
                rng.uniformDouble(bounce, kTriangle),
                {rng.uniform(bounce, kTriangleU), rng.uniform(bounce, kTriangleV)});
            fromPoint(e.point, e.normal, true, e.radiance, e.pdfArea);
        }
        return sum;
    }

    const Scene& m_scene;
    const Bvh& m_bvh;
    Emitters m_emitters;
    Colour m_background;
    int m_maxDepth;
    std::vector<std::size_t> m_areaLights, m_deltaLights;
    std::vector<MeshSurface> m_surfaces; // per mesh
    std::vector<Material> m_plain;       // per material: its coefficients without name or maps
};

void warn(const Scene& scene, const RenderOptions& options, Stats& stats) {
    for (const Mesh& mesh : scene.meshes) {
        const Material& m = scene.materials[std::size_t(mesh.material)];
        if (m.ks != Colour(0) && m.specular.value_or(options.specular) != SpecularModel::Phong) {
            stats.warnings.push_back("material \"" + m.name +
                                     "\": the specular models blinn and fast are the local "
                                     "model's; --gi path reflects by the normalised Phong lobe "
                                     "(R.V)^n of every material");
            break;
        }
    }
    for (std::size_t i = 0; i < scene.lights.size(); ++i)
        if (scene.lights[i].type == LightType::Ambient) {
            stats.warnings.push_back(
                "lights[" + std::to_string(i) +
                "]: ambient lights are ignored under --gi path, which traces the light the "
                "ambient term stands for");
            break;
        }
    // Once for each material by its name and the file it comes from (three copies of one model
    // file, each with its own materials, say it once).
    std::set<std::string> told;
    for (const Material& m : scene.materials) {
        const std::string material =
            "material \"" + m.name + "\"" +
            (m.origin.empty() ? "" : " of " + excerpt(m.origin, kQuotedPath));
        if (makesEnergy(m) && told.insert(material).second)
            stats.warnings.push_back(
                material +
                ": kd Od + ks + translucency + reflectivity + transparency exceed 1, so the "
                "path tracer scales them down together to reflect no more light than arrives");
    }
}

} // namespace

Image renderPathTraced(const Scene& scene, const RenderOptions& options, Stats& stats) {
    warn(scene, options, stats);
    StageTimer timer;
    const int threads = threadCount(options);
    const Bvh bvh(scene, threads);
    stats.bvhNodes = std::int64_t(bvh.nodeCount());
    stats.trianglesIn += std::int64_t(bvh.triangleCount());
    stats.addStage("bvh build", timer.ms());

    timer = StageTimer();
    const PathTracer tracer(scene, options, bvh);
    const CameraRays camera(scene.camera, options.width, options.height);
    // Each pixel's sum of samples, in double: at thousands of samples a float sum loses the
    // low bits of each one added.
    std::vector<glm::dvec3> sums(std::size_t(options.width) * std::size_t(options.height));
    constexpr int kRows = 8; // a band of rows per task
    const int bands = (options.height + kRows - 1) / kRows;
    std::vector<RayCounts> rays(bands);
    std::vector<std::int64_t> dropped(bands); // samples not finite, counted as black
    const auto start = std::chrono::steady_clock::now();
    auto elapsed = [&] {
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    };
    // Samples [first, last) of every pixel, added to its sum in sample order, so that a render
    // done in several passes sums exactly as one done in one.
    auto pass = [&](int first, int last) {
        if (options.progress)
            options.progress->expect(bands);
        parallelFor(bands, threads, [&](int band) {
            for (int y = band * kRows; y < std::min(options.height, (band + 1) * kRows); ++y)
                for (int x = 0; x < options.width; ++x) {
                    const auto pixel = std::uint32_t(y * options.width + x);
                    const PathRng shift(pixel, 0xffffffffu);
                    const glm::vec2 offset(shift.uniform(0, 0), shift.uniform(0, 1));
                    glm::dvec3& sum = sums[pixel];
                    for (int s = first; s < last; ++s) {
                        const glm::vec2 in = pixelSample(std::uint32_t(s), offset);
                        const PrimaryRay primary = camera.at(float(x) + in.x, float(y) + in.y);
                        ++rays[band].primary;
                        const Colour c = tracer.seen(pixel, std::uint32_t(s), primary, rays[band]);
                        // One NaN or infinite sample (a degenerate normal, a density that
                        // overflowed) would spoil the pixel for good: it is left out.
                        if (std::isfinite(c.r) && std::isfinite(c.g) && std::isfinite(c.b))
                            sum += glm::dvec3(c);
                        else
                            ++dropped[band];
                    }
                }
            if (options.progress)
                options.progress->done();
        });
    };
    int reached = 0;
    while (reached < options.samples) {
        int next = options.samples;
        if (options.timeLimit > 0 && reached > 0) {
            // As many whole samples per pixel as the time left holds at the rate so far.
            const double perSample = elapsed() / reached;
            const double fit = (options.timeLimit - elapsed()) / perSample;
            if (!(fit >= 1))
                break;
            next = reached + int(std::min<double>(fit, options.samples - reached));
        } else if (options.timeLimit > 0) {
            next = 1;
        }
        pass(reached, next);
        reached = next;
    }
    Image image(options.width, options.height);
    for (std::size_t i = 0; i < sums.size(); ++i)
        image.pixels[i] = Colour(sums[i] / double(reached));
    for (const RayCounts& r : rays)
        stats.rays += r;
    std::int64_t notFinite = 0;
    for (const std::int64_t d : dropped)
        notFinite += d;
    if (notFinite > 0)
        stats.warnings.push_back(std::to_string(notFinite) +
                                 " path samples were not finite (NaN or infinite) and were "
                                 "counted as black in their pixels' means");
    stats.addStage("path trace", timer.ms());
    if (options.timeLimit > 0) {
        char seconds[32];
        std::snprintf(seconds, sizeof seconds, "%g", options.timeLimit);
        stats.notes.push_back("--time-limit " + std::string(seconds) +
                              " s: " + std::to_string(reached) + " of " +
                              std::to_string(options.samples) + " samples per pixel path traced");
    }
    return image;
}

} // namespace illum
