// The three shading modes over any visibility algorithm: flat, Gouraud and Phong.
// In: a surface hit (which triangle, where in it, the ray it came from) and, for a camera sample,
// its eye depth. Out: the colour leaving the hit toward the ray's origin, before tone.
#pragma once

#include <cstdint>
#include <vector>

#include "ray/ray.h"
#include "render_options.h"
#include "scene/scene.h"
#include "shade/lighting.h"

namespace illum {

/// Shades points on the scene's triangles, seen from the origin of the ray that found them, so
/// one call shades a camera sample or a secondary ray. Flat colours (lit at each triangle's
/// centroid) and Gouraud colours (lit at each vertex) seen from the eye are computed up front, in
/// parallel, and looked up for camera samples; from anywhere else they are lit as asked. Phong
/// lights every hit. Every mode calls illuminate(), so modes agree wherever lighting is linear.
class SurfaceShader {
public:
    /// `shadows` (null for none; it must outlive the shader) answers every mode's shadow queries.
    SurfaceShader(const Scene& scene, const RenderOptions& options, const LightVisibility* shadows);

    /// The colour leaving the hit toward hit.ray.origin.
    Colour shade(const SurfaceHit& hit) const;
    /// A camera sample's colour: shade(hit), depth-cued at eye-space depth zEye.
    Colour shadeSample(const SurfaceHit& hit, float zEye) const {
        const Colour colour = shade(hit);
        return m_scene.fog ? depthCue(colour, zEye, *m_scene.fog) : colour;
    }

private:
    struct MeshShading {
        Shading shading;
        SpecularModel specular;
        Colour unlit;                      // ke + ka Ia Od: all a back face gets
        std::vector<Colour> vertexColours; // Gouraud, seen from the eye
        std::vector<Colour> faceColours;   // flat, seen from the eye
    };
    Colour vertexColour(int mesh, std::uint32_t vertex, Point3 viewer) const;
    Colour faceColour(int mesh, std::uint32_t triangle, Point3 viewer) const;

    const Scene& m_scene;
    const LightVisibility* m_shadows;
    std::vector<MeshShading> m_meshes;
};

/// The shading point of a hit on `mesh`: the position and the unit normal interpolated from the
/// triangle's corners; nothing where the corners' normals cancel.
std::optional<SurfacePoint> interpolatedPoint(const Mesh& mesh, const SurfaceHit& hit);

} // namespace illum
