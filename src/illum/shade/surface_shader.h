// The three shading modes over any visibility algorithm: flat, Gouraud and Phong.
// In: which triangle a sample sees and where in it (perspective-correct barycentrics), the eye
// depth there. Out: the sample's colour, with depth cueing, before tone.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "render_options.h"
#include "scene/scene.h"
#include "shade/lighting.h"

namespace illum {

class Bvh;

/// Shades points on the scene's triangles. Flat colours (lit once at each triangle's centroid)
/// and Gouraud colours (lit at each vertex) are computed up front, in parallel; Phong lights
/// every sample. Every mode calls illuminate(), so modes agree wherever lighting is linear.
/// With options.shadows set, the shader owns the shadow maps or shadow rays every mode asks;
/// shadow rays trace through `bvh` where the caller has one (the ray caster), else their own.
class SurfaceShader {
public:
    SurfaceShader(const Scene& scene, const RenderOptions& options, const Bvh* bvh = nullptr);
    ~SurfaceShader();

    /// The colour of triangle `triangle` of mesh `mesh` at barycentrics `bary`.
    Colour shade(int mesh, std::uint32_t triangle, glm::vec3 bary, bool frontFacing,
                 float zEye) const;

    Shading shadingOf(int mesh) const { return m_meshes[mesh].shading; }

private:
    struct MeshShading {
        Shading shading;
        SpecularModel specular;
        Colour unlit;                      // ke + ka Ia Od: all a back face gets
        std::vector<Colour> vertexColours; // Gouraud
        std::vector<Colour> faceColours;   // flat
    };
    const Scene& m_scene;
    std::unique_ptr<LightVisibility> m_shadows;
    std::vector<MeshShading> m_meshes;
};

} // namespace illum
