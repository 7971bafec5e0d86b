#include "scene/mesh.h"

#include <algorithm>
#include <cmath>

#include "scene/scene.h"

namespace illum {

std::optional<Normal3> unitNormal(glm::dvec3 n) {
    const double largest = std::max({std::abs(n.x), std::abs(n.y), std::abs(n.z)});
    if (!(largest > 0) || !std::isfinite(largest))
        return std::nullopt;
    n /= largest; // now its largest component is +-1: the squared length is within [1, 3]
    return Normal3(n / glm::length(n));
}

std::optional<Normal3> faceNormal(const Mesh& mesh, std::uint32_t triangle) {
    const auto& t = mesh.triangles[triangle];
    const Point3 p0 = mesh.positions[t[0]], p1 = mesh.positions[t[1]], p2 = mesh.positions[t[2]];
    const Vector3 n = glm::cross(p1 - p0, p2 - p0);
    const float squared = glm::dot(n, n);
    if (std::isnormal(squared))
        return Normal3(n / std::sqrt(squared));
    return unitNormal(glm::cross(glm::dvec3(p1) - glm::dvec3(p0), glm::dvec3(p2) - glm::dvec3(p0)));
}

std::vector<Normal3> vertexNormals(const std::vector<Point3>& positions,
                                   const std::vector<std::array<std::uint32_t, 3>>& triangles) {
    // The cross product's length is twice the face's area, so summing unnormalised face normals
    // weights each face by its area. In double: coordinates near a float's largest (OBJ allows
    // them) would overflow a float product to infinity, and inf / inf is a NaN normal.
    std::vector<glm::dvec3> sum(positions.size(), glm::dvec3(0));
    for (const auto& t : triangles) {
        glm::dvec3 a(positions[t[0]]), b(positions[t[1]]), c(positions[t[2]]);
        glm::dvec3 n = glm::cross(b - a, c - a);
        for (std::uint32_t v : t)
            sum[v] += n;
    }
    std::vector<Normal3> normals(positions.size());
    for (std::size_t i = 0; i < sum.size(); ++i)
        normals[i] = unitNormal(sum[i]).value_or(Normal3(0, 1, 0));
    return normals;
}

std::vector<Normal3>
givenOrComputedNormals(const std::vector<Point3>& positions,
                       const std::vector<std::array<std::uint32_t, 3>>& triangles,
                       const std::vector<Normal3>& given) {
    std::vector<Normal3> normals = vertexNormals(positions, triangles);
    for (std::size_t i = 0; i < given.size() && i < normals.size(); ++i)
        normals[i] = unitNormal(glm::dvec3(given[i])).value_or(normals[i]);
    return normals;
}

namespace {

// What each vertex holds, once for each corner that names it; empty where it holds nothing.
template <class T>
std::vector<T> perCorner(const std::vector<T>& perVertex,
                         const std::vector<std::array<std::uint32_t, 3>>& triangles) {
    std::vector<T> corners;
    if (perVertex.empty())
        return corners;
    corners.reserve(3 * triangles.size());
    for (const auto& t : triangles)
        for (std::uint32_t v : t)
            corners.push_back(perVertex[v]);
    return corners;
}

} // namespace

void unweldWithFaceNormals(Mesh& mesh) {
    mesh.normals.clear();
    mesh.normals.reserve(3 * mesh.triangles.size());
    for (const auto& t : mesh.triangles) {
        // In double, as vertexNormals does: a float cross product may overflow.
        const glm::dvec3 a(mesh.positions[t[0]]), b(mesh.positions[t[1]]), c(mesh.positions[t[2]]);
        const Normal3 n = unitNormal(glm::cross(b - a, c - a)).value_or(Normal3(0, 1, 0));
        mesh.normals.insert(mesh.normals.end(), 3, n);
    }
    mesh.positions = perCorner(mesh.positions, mesh.triangles);
    mesh.uvs = perCorner(mesh.uvs, mesh.triangles);
    mesh.colours = perCorner(mesh.colours, mesh.triangles);
    mesh.radiosity = perCorner(mesh.radiosity, mesh.triangles);
    for (std::size_t i = 0; i < mesh.triangles.size(); ++i) {
        const auto first = std::uint32_t(3 * i);
        mesh.triangles[i] = {first, first + 1, first + 2};
    }
}

Bounds Scene::bounds() const {
    Bounds b;
    for (const Mesh& mesh : meshes)
        for (Point3 p : mesh.positions)
            b.grow(p);
    return b;
}

} // namespace illum
