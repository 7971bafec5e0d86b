// The three shading modes over any visibility algorithm: flat, Gouraud and Phong.
// In: a surface hit (which triangle, where in it, the ray it came from) and, for a camera sample,
// its eye depth. Out: the colour leaving the hit toward the ray's origin, before tone.
#pragma once

#include <cstdint>
#include <vector>

#include "core/stats.h"
#include "raster/sample_lanes.h"
#include "ray/bvh.h"
#include "ray/ray.h"
#include "render_options.h"
#include "scene/scene.h"
#include "shade/bump.h"
#include "shade/lighting.h"
#include "shade/mapped_material.h"
#include "shade/sample_observer.h"
#include "shade/terms.h"

namespace illum {

/// Shades points on the scene's triangles, seen from the origin of the ray that found them, so
/// one call shades a camera sample or a secondary ray. Flat colours (lit at each triangle's
/// centroid) and Gouraud colours (lit at each vertex) seen from the eye are computed up front, in
/// parallel, and looked up for camera samples; from anywhere else they are lit as asked. Phong
/// lights every hit. Every mode calls illuminate(), so modes agree wherever lighting is linear.
/// Where a material reflects or transmits (k_r, k_t, k_tl) and `bvh` is given, Whitted 1980:
/// I = I_local + k_r I(reflected ray) + k_t I(refracted ray) + k_tl I(diffusely transmitted ray),
/// the rays traced through `bvh` and shaded by this same call, up to render.max_depth deep and
/// while their weight is at least 1/256 (Hall & Greenberg 1983); a ray that escapes sees the
/// background. Glossy reflection and translucent transmission spread over a cone, one ray per
/// pixel sample, stratified over the pixel's samples (Cook, Porter & Carpenter 1984). Every ray
/// it traces, and every shadow ray it asks for, is counted into the caller's RayCounts.
class SurfaceShader {
public:
    /// `shadows` (null for none) and `bvh` (null: no secondary rays) must outlive the shader.
    SurfaceShader(const Scene& scene, const RenderOptions& options, const LightVisibility* shadows,
                  const Bvh* bvh = nullptr);

    /// The colour leaving the hit toward hit.ray.origin; the rays it takes counted into `rays`.
    Colour shade(const SurfaceHit& hit, RayCounts& rays) const {
        return shade<Colour>(hit, 0, 1, rays);
    }
    Colour shade(const SurfaceHit& hit) const {
        RayCounts ignored;
        return shade(hit, ignored);
    }
    /// A camera sample's colour: shade(hit), depth-cued at eye-space depth zEye; shown to the
    /// options' observer, if any.
    Colour shadeSample(const SurfaceHit& hit, float zEye, RayCounts& rays) const {
        const Colour colour = shade(hit, rays);
        const Colour seen = m_scene.fog ? depthCue(colour, zEye, *m_scene.fog) : colour;
        if (m_observer)
            m_observer->observe(*this, hit, zEye, seen);
        return seen;
    }
    /// Whether the camera samples of `mesh` may be shaded by shadeLanes(): a mesh with no maps,
    /// vertex colours or bumps, lit one-sidedly (it neither reflects nor lets light through), in a
    /// render with no shadows, no area lights and no observer. Any other sample takes
    /// shadeSample(), lane by lane.
    bool shadesInLanes(int mesh) const { return m_meshes[std::size_t(mesh)].lanes; }
    /// The colours shadeSample() gives these camera samples, to the bit, computed side by side:
    /// Phong's interpolation and lighting in SIMD lanes, flat and Gouraud colours looked up.
    void shadeLanes(const SampleLanes& lanes, Colour* out) const;
    /// A camera sample's terms apart, by the same calls as shadeSample (the flat and Gouraud
    /// colours lit again rather than looked up, their rays not counted), so that they sum to its
    /// colour up to rounding: each term depth-cued (times s), the fog's own share (1 - s) I_fog
    /// apart; and the sample's shading normal and albedo.
    SampleTerms sampleTerms(const SurfaceHit& hit, float zEye) const;

    /// A point the local colour of a hit is lit at, with what it is lit with and its weight.
    struct LitPoint {
        SurfacePoint point;
        float weight;        // Gouraud: the corner's barycentric; else 1
        std::uint32_t index; // the vertex (Gouraud) or the triangle (flat, Phong)
        Material material;   // a textured Phong hit's mapped coefficients; flat and Gouraud
                             // light the plain ones and modulate after (docs/textures.md)
        SpecularModel specular;
        Point3 viewer;
    };
    /// Where the local colour of a camera hit is lit, as local() lights it: Phong at the hit,
    /// Gouraud at the triangle's corners (weights the barycentrics), flat at its centroid; none
    /// on a one-sided back face, which only ke + ka Ia Od reach.
    std::vector<LitPoint> litPoints(const SurfaceHit& hit) const;
    /// The shadow method the shader asks (null: no shadows).
    const LightVisibility* shadows() const { return m_shadows; }
    /// Whether mesh's hits read textures, or trace rays in a scene with textures (which carry
    /// the footprint on), so that a camera sample's pixel footprint is worth computing.
    bool needsFootprint(int mesh) const { return m_meshes[std::size_t(mesh)].footprint; }
    /// The shadow rays the flat and Gouraud colours seen from the eye took, up front.
    const RayCounts& setupRays() const { return m_setupRays; }

private:
    struct MeshShading {
        Shading shading;
        SpecularModel specular;
        Colour unlit;  // ke + ka Ia Od: all a one-sided back face gets
        bool twoSided; // two_sided, or reflects or lets light through: lit from either side
        std::vector<Colour> vertexColours; // Gouraud, seen from the eye (textured: no specular)
        std::vector<Colour> faceColours;   // flat, seen from the eye (textured: no specular)
        // Textured flat and Gouraud: the specular, apart (seen from the eye). Vertex colours
        // (`coloured`) modulate as a colour map does.
        bool textured = false, coloured = false;
        bool footprint = false; // see needsFootprint()
        bool lanes = false;     // see shadesInLanes()
        std::vector<Colour> vertexSpeculars, faceSpeculars;
        // Phong shading of a bumpy material: each vertex's dP/du and dP/dv (shade/bump.h).
        std::vector<SurfaceDerivatives> derivatives;
        float rayOffset = 0; // how far off it secondary rays start (ray/ray_offset.h)
    };
    // A material's coefficients without its name and maps, which a textured or coloured sample
    // copies at no cost and modulates; and the same with ks = 0, which flat and Gouraud light
    // apart from the specular that is added after.
    struct PlainMaterial {
        Material plain, unshiny;
    };
    // The member templates below take V = Colour (the beauty: the equation summed) or Terms
    // (its terms apart), so both go through the same code.
    // `side` 1 lights the front, -1 the back (the normal turned round), with `material` (the
    // mesh's, or its plain coefficients where it is textured).
    template <class V>
    V vertexColour(int mesh, std::uint32_t vertex, Point3 viewer, float side,
                   const Material& material, RayCounts& rays) const;
    template <class V>
    V faceColour(int mesh, std::uint32_t triangle, Point3 viewer, float side,
                 const Material& material, RayCounts& rays) const;
    template <class V> V unlit(const Material& material) const;
    template <class V> V local(const SurfaceHit& hit, RayCounts& rays) const;
    template <class V> V texturedLocal(const SurfaceHit& hit, RayCounts& rays) const;
    // The material's maps at a hit, vertex colours in the colour map's place.
    MapValues mapsAt(const SurfaceHit& hit, TexCoord uv, UvFootprint footprint) const;
    // The light a radiosity solution shows at a front-facing hit (gi/radiosity.h).
    Colour radiosityAt(const SurfaceHit& hit) const;
    // The Phong shading point of a hit: interpolated, bumped where the mesh has derivatives, its
    // normal turned toward the viewer on a two-sided back face; nothing where it has no normal.
    std::optional<SurfacePoint> phongPoint(const SurfaceHit& hit, TexCoord uv,
                                           UvFootprint footprint) const;
    // `depth`: rays traced before this hit; `weight`: what its colour is multiplied by at the eye.
    template <class V>
    V shade(const SurfaceHit& hit, int depth, float weight, RayCounts& rays) const;
    // Calls add(reflected, colour) for each secondary ray's weighted colour, in order.
    template <class Add>
    void secondary(const SurfaceHit& hit, int depth, float weight, RayCounts& rays, Add add) const;
    Colour trace(const Ray& ray, const RayDifferential& differential, const SurfaceHit& from,
                 int depth, float weight, RayCounts& rays) const;
    // Lights a point with the shadow query counting each of its shadow rays into `rays`.
    // Phong at kLanes samples of one mesh, side by side: shadeLanes()' local colour.
    void phongLanes(const SampleLanes& lanes, Colour* out) const;
    // illuminateInto() with the BeautySink at Floats::size() points side by side, one-sided,
    // unshadowed, no area light; `lit` the lanes lit (the others get only `unlit`, the
    // material's ke + ka Ia Od: emissiveAndAmbient()).
    void illuminateLanes(const Vec3<Floats>& position, const Vec3<Floats>& normal,
                         const FloatMask& lit, const Material& material, SpecularModel model,
                         Point3 viewer, Colour unlit, Floats* intensity) const;
    // vertexColour<Colour>() of vertices [first, end) of `mesh` seen from the eye, front side.
    void vertexColourLanes(int mesh, std::size_t first, std::size_t end, const Material& material,
                           Colour* out) const;
    // Lanes [g, g + Floats::size()) of a batch, one register wide: their triangles' corners
    // [position or normal][corner], `front` the lanes lit from the front.
    void phongGroup(const SampleLanes& lanes, int g, const Vec3<Floats> (&corner)[2][3],
                    const FloatMask& front, Colour* out) const;
    template <class V>
    V illuminateCounted(const SurfacePoint& point, const Material& material, SpecularModel model,
                        Point3 viewer, RayCounts& rays) const;

    const Scene& m_scene;
    const LightVisibility* m_shadows;
    const SampleObserver* m_observer;
    bool m_shadowRays; // m_shadows traces a ray for each query (else it looks up a map)
    const Bvh* m_bvh;
    std::vector<MeshShading> m_meshes;
    std::vector<PlainMaterial> m_plain; // per material; filled for textured ones
    RayCounts m_setupRays;
    Colour m_background;
    int m_maxDepth, m_samples;
};

/// `hit` with the barycentrics where its ray meets the triangle, found again by the ray caster's
/// watertight test: a rasteriser's are those of its corners snapped to 1/256 pixel, up to that
/// far from the exact point, and through a lens (a glass ball) or off a curved mirror that much
/// moves what a ray sees by whole checker squares. Found again, the point is the ray caster's
/// own, whichever algorithm found the triangle; a sample the snapped triangle covers and the
/// exact one does not (a hair from an edge) keeps its barycentrics. Secondary and shadow rays
/// leave from it.
SurfaceHit foundAgain(const Mesh& mesh, const SurfaceHit& hit);

/// The shading point of a hit on `mesh`: the position and the unit normal interpolated from the
/// triangle's corners; nothing where the corners' normals cancel.
std::optional<SurfacePoint> interpolatedPoint(const Mesh& mesh, const SurfaceHit& hit);

/// The normal interpolated from the triangle's corners, before it is made unit length.
Normal3 interpolatedNormal(const Mesh& mesh, const SurfaceHit& hit);

/// The texture coordinate of a hit on `mesh`, interpolated from the triangle's corners by the
/// hit's barycentrics (perspective-correct: every visibility algorithm gives them in the
/// triangle's own space); (0, 0) where the mesh has none.
TexCoord interpolatedUv(const Mesh& mesh, const SurfaceHit& hit);

/// The unit shading normal of a hit on `mesh` tilted by `maps` at `uv` (bumpedNormal()) over the
/// frame interpolated from its vertices' `derivatives` (vertexDerivatives()): made unit after
/// the tilt, as interpolatedPoint() makes the plain one, so a map that tilts nothing leaves it
/// bit for bit; `unit` where the tilted normal has no length.
Normal3 bumpedUnitNormal(const Mesh& mesh, const MaterialMaps& maps,
                         const std::vector<SurfaceDerivatives>& derivatives, const SurfaceHit& hit,
                         TexCoord uv, UvFootprint footprint, Normal3 unit);

/// The texture coordinate's screen derivatives at a hit on `mesh`: its pixel footprint's
/// barycentric derivatives carried to the corners' coordinates, duv/dx = sum (db_i/dx) uv_i (the
/// same for y), shrunk by 1/sqrt(samples) so that a pixel's samples share its footprint and the
/// pixel's box filter does the rest; zero where the mesh has no coordinates or the hit no
/// footprint (the finest level).
UvFootprint uvFootprint(const Mesh& mesh, const SurfaceHit& hit, int samples);

} // namespace illum
