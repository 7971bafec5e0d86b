// Radiosity's patches: the scene's triangles cut into pieces no longer than render.patch_size.
// In: a scene. Out: the patch meshes (a Scene that every visibility algorithm can draw, each
// triangle one patch) and per patch its area, centre, normal, reflectance and emission.
#pragma once

#include <cstdint>
#include <vector>

#include "scene/scene.h"

namespace illum {

/// Each triangle of the scene's meshes cut into n^2 triangles by a regular barycentric grid, n
/// the same for each connected piece of a mesh (triangles joined through shared vertices):
/// ceil(the piece's longest edge / patchSize), so a small piece is not cut as finely as the
/// largest piece of its mesh. A vertex of the grid
/// on a shared edge (or corner) of the mesh is shared, as the mesh shares it, so radiosities
/// averaged to vertices are continuous where the mesh is, and no T-junction opens a crack.
struct Patches {
    Scene scene; // the patch meshes; materials, lights, camera and fog as the source scene's
    std::vector<std::uint32_t> firstPatch; // per mesh: the patch of its triangle 0
    std::vector<float> area;               // per patch, world units squared
    std::vector<Point3> centre;            // the centroid
    std::vector<Normal3> normal;           // unit, from the winding (front: counter-clockwise)
    std::vector<Colour> reflectance; // rho = kd Od times its maps' and vertex colours' mean over
                                     // the patch, each channel at most 1
    std::vector<Colour> emission;    // E = ke times its ke map's mean

    std::size_t count() const { return area.size(); }
    /// One past the last patch of patch mesh `mesh` (its first is firstPatch[mesh]).
    std::uint32_t endOf(std::size_t mesh) const {
        return mesh + 1 < firstPatch.size() ? firstPatch[mesh + 1] : std::uint32_t(count());
    }
    /// The patch of triangle `triangle` of patch mesh `mesh`.
    std::uint32_t of(std::int32_t mesh, std::uint32_t triangle) const {
        return firstPatch[std::size_t(mesh)] + triangle;
    }
};

/// Whether `mesh`'s reflectance or emission may vary within a patch: its material has a colour,
/// kd or ke map, or it has vertex colours.
bool variesWithinPatches(const Mesh& mesh, const Material& material);

/// The automatic patch size (render.patch_size 0): a sixteenth of the scene's bounding-box
/// diagonal.
float automaticPatchSize(const Scene& scene);

/// The most pieces a side of a triangle is cut into: past it the count passes any limit anyway.
inline constexpr std::uint32_t kMostCutsPerSide = 1u << 16;

/// How many pieces a side of each of `mesh`'s triangles is cut into, triangle by triangle: the
/// same for every triangle of a connected piece, at most kMostCutsPerSide.
std::vector<std::uint32_t> subdivisions(const Mesh& mesh, float patchSize);

/// How many patches makePatches() would make, counted without making them (for the limit). From
/// kMostCutsPerSide^2 on, a triangle's cuts may have been clamped: the count is a lower bound.
std::uint64_t patchCount(const Scene& scene, float patchSize);

/// At least the heap bytes of the patch meshes makePatches() would make, with a radiosity per
/// vertex (as Gouraud shading shows the solution): every grid point of every triangle counted,
/// shared or not. Flat shading's display unwelds them, 3 vertices a patch, which can be more;
/// it is made after the form factors' rows (radiosityBytes, far larger) are freed.
std::uint64_t patchMeshBytes(const Scene& scene, float patchSize);

/// The patches of `scene`, each mesh cut by subdivisions(); a reflectance channel above 1 is
/// clamped to 1 (and warned of in the patches' scene).
Patches makePatches(const Scene& scene, float patchSize);

/// Each patch mesh's vertex values: the area-weighted mean of the patch values around each
/// vertex (the radiosities Gouraud shading interpolates, Cohen & Greenberg 1985).
std::vector<std::vector<Colour>> vertexValues(const Patches& patches,
                                              const std::vector<Colour>& patchValues);

} // namespace illum
