// A triangle mesh in world space with one material: what every visibility algorithm draws.
// In: OBJ files and primitives, transformed by their object's matrix. Out: triangles.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include "core/types.h"

namespace illum {

enum class Shading { Flat, Gouraud, Phong };

/// Triangles wind counter-clockwise seen from outside; normals[i] and uvs[i] belong to
/// positions[i].
struct Mesh {
    std::vector<Point3> positions;
    std::vector<Normal3> normals;   // unit, per vertex
    std::vector<TexCoord> uvs;      // per vertex, or empty: the mesh has no texture coordinates
    std::vector<glm::vec4> colours; // per vertex, linear RGBA, or empty: the mesh has none
    std::vector<Colour> radiosity;  // per vertex, the light a radiosity solution gives it
                                    // (gi/radiosity.h), or empty: lit by the local model alone
    int radiositySurface = -1;      // >= 0: `radiosity` is the light arriving, H, and this
                                    // material's reflectance and emission at each point make
                                    // the light leaving it, B = E + rho H
    std::vector<std::array<std::uint32_t, 3>> triangles;
    int material = 0;               // index into Scene::materials
    std::optional<Shading> shading; // overrides render.shading where set
    int object = -1;                // which of the scene's "objects" it came from, for messages
};

/// The texture coordinate at the point of `triangle` with barycentrics `bary`, interpolated from
/// its corners: uv = b0 uv0 + b1 uv1 + b2 uv2; (0, 0) where the mesh has none.
inline TexCoord uvAt(const Mesh& mesh, std::uint32_t triangle, glm::vec3 bary) {
    if (mesh.uvs.empty())
        return TexCoord(0);
    const auto& t = mesh.triangles[triangle];
    return bary[0] * mesh.uvs[t[0]] + bary[1] * mesh.uvs[t[1]] + bary[2] * mesh.uvs[t[2]];
}

/// The vertex colour at the point of `triangle` with barycentrics `bary`, interpolated from its
/// corners as uvAt() does; white and opaque where the mesh has none.
inline glm::vec4 vertexColourAt(const Mesh& mesh, std::uint32_t triangle, glm::vec3 bary) {
    if (mesh.colours.empty())
        return glm::vec4(1);
    const auto& t = mesh.triangles[triangle];
    return bary[0] * mesh.colours[t[0]] + bary[1] * mesh.colours[t[1]] +
           bary[2] * mesh.colours[t[2]];
}

/// How many vertices and triangles a mesh has, or will have: what its memory is sized by.
struct MeshSize {
    std::uint64_t vertices = 0, triangles = 0;
    bool uvs = true;        // whether each vertex has a texture coordinate
    bool colours = false;   // whether each vertex has a colour
    bool radiosity = false; // whether each vertex has a radiosity

    /// The heap bytes of a Mesh of this size whose vectors hold no spare room: a position, a
    /// normal and perhaps a texture coordinate and a colour per vertex, three indices per
    /// triangle.
    std::uint64_t bytes() const {
        return vertices * (sizeof(Point3) + sizeof(Normal3) + (uvs ? sizeof(TexCoord) : 0) +
                           (colours ? sizeof(glm::vec4) : 0) + (radiosity ? sizeof(Colour) : 0)) +
               triangles * sizeof(std::array<std::uint32_t, 3>);
    }
};

/// The size of `mesh`.
inline MeshSize sizeOf(const Mesh& mesh) {
    return {mesh.positions.size(), mesh.triangles.size(), !mesh.uvs.empty(), !mesh.colours.empty(),
            !mesh.radiosity.empty()};
}

/// `n` at unit length, or nothing where it has no direction (zero, or not finite). Scaled by its
/// largest component first, so that neither a huge (1e20) nor a tiny (1e-30) vector's squared
/// length leaves the range of a double, let alone a float.
std::optional<Normal3> unitNormal(glm::dvec3 n);

/// The unit normal of the mesh's `triangle` by its winding, (p1 - p0) x (p2 - p0) at unit length,
/// or nothing where it has no area. In float where the cross product's squared length is a
/// normal float, else in double: beyond sizes of about 1e9 it overflows, below about 1e-10 it
/// underflows, and a flat-shaded cube of size 1e10 was lit by its ambient term alone.
std::optional<Normal3> faceNormal(const Mesh& mesh, std::uint32_t triangle);

/// The centroid of the mesh's `triangle`, (p0 + p1 + p2) / 3, where flat shading lights it.
inline Point3 centroidOf(const Mesh& mesh, std::uint32_t triangle) {
    const auto& t = mesh.triangles[triangle];
    return (mesh.positions[t[0]] + mesh.positions[t[1]] + mesh.positions[t[2]]) / 3.0f;
}

/// Area-weighted vertex normals from the triangles' winding (a vertex no face uses gets +y).
std::vector<Normal3> vertexNormals(const std::vector<Point3>& positions,
                                   const std::vector<std::array<std::uint32_t, 3>>& triangles);

/// The normals a loaded mesh ends with (OBJ, PLY, glTF alike): each of the file's, `given` (one
/// per vertex, or none at all), at unit length where it has a direction; vertexNormals' for the
/// rest.
std::vector<Normal3>
givenOrComputedNormals(const std::vector<Point3>& positions,
                       const std::vector<std::array<std::uint32_t, 3>>& triangles,
                       const std::vector<Normal3>& given);

/// Flat normals, as a glTF primitive without NORMAL must have (glTF 2.0, 3.7.2.1): each
/// triangle's corners become vertices of their own (their texture coordinates, colours and
/// radiosity with them), all three with the face's normal n = (p1 - p0) x (p2 - p0) at unit
/// length (+y where the face has no area).
void unweldWithFaceNormals(Mesh& mesh);

} // namespace illum
