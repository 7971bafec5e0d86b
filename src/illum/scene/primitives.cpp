#include "scene/primitives.h"

#include <algorithm>
#include <glm/gtc/constants.hpp>

namespace illum {

namespace {

// Adds the quad a, b, c, d (counter-clockwise seen from outside) as two triangles.
void addQuad(Mesh& mesh, std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t d) {
    mesh.triangles.push_back({a, b, c});
    mesh.triangles.push_back({a, c, d});
}

// Reserved to the exact size, so that building a mesh never holds a vector and its doubled copy
// (a plane of 4096 segments took twice its 768 MiB that way).
Mesh reserved(MeshSize size) {
    Mesh mesh;
    mesh.positions.reserve(size.vertices);
    mesh.normals.reserve(size.vertices);
    mesh.uvs.reserve(size.vertices);
    mesh.triangles.reserve(size.triangles);
    return mesh;
}

// The axes a cube face's texture runs along, u x v = n so that no face is mirrored: a side face
// upright as seen from outside (v up +y, u to the viewer's right); the top's v toward -z and the
// bottom's toward +z, u along +x, so that, as in a box's unfolded cross around the +z face, the
// top's lower edge is the +z face's upper edge and the bottom's upper edge its lower edge.
std::pair<Vector3, Vector3> cubeTextureAxes(Normal3 n) {
    if (n.y != 0)
        return {{1, 0, 0}, {0, 0, -n.y}};
    const Vector3 up(0, 1, 0);
    return {glm::cross(up, n), up};
}

} // namespace

MeshSize sphereSize(int segments) {
    // A grid of (stacks + 1) x (slices + 1) vertices (the seam and the poles repeated); one
    // triangle per cell at each pole's stack, two everywhere else.
    const std::uint64_t slices = std::uint64_t(std::max(3, segments));
    const std::uint64_t stacks = std::uint64_t(std::max(2, segments / 2));
    return {(stacks + 1) * (slices + 1), slices * (2 * stacks - 2)};
}

MeshSize planeSize(int segments) {
    const std::uint64_t n = std::uint64_t(std::max(1, segments));
    return {(n + 1) * (n + 1), 2 * n * n};
}

MeshSize cubeSize() {
    return {24, 12}; // four corners a face, each face with its own normal
}

Mesh makeSphere(float radius, int segments) {
    const int slices = std::max(3, segments);
    const int stacks = std::max(2, segments / 2);
    Mesh mesh = reserved(sphereSize(segments));
    for (int i = 0; i <= stacks; ++i) {
        float theta = glm::pi<float>() * float(i) / float(stacks); // from the north pole
        for (int j = 0; j <= slices; ++j) {
            float phi = glm::two_pi<float>() * float(j) / float(slices);
            Normal3 n(std::sin(theta) * std::sin(phi), std::cos(theta),
                      std::sin(theta) * std::cos(phi));
            mesh.positions.push_back(radius * n);
            mesh.normals.push_back(n);
            // Longitude and latitude: u around from +z toward +x, v from the south pole up.
            mesh.uvs.emplace_back(float(j) / float(slices), 1 - float(i) / float(stacks));
        }
    }
    auto vertex = [slices](int i, int j) { return std::uint32_t(i * (slices + 1) + j); };
    for (int i = 0; i < stacks; ++i) {
        for (int j = 0; j < slices; ++j) {
            std::uint32_t a = vertex(i, j), b = vertex(i + 1, j), c = vertex(i + 1, j + 1),
                          d = vertex(i, j + 1);
            if (i != 0)
                mesh.triangles.push_back({a, b, d});
            if (i != stacks - 1)
                mesh.triangles.push_back({b, c, d});
        }
    }
    return mesh;
}

Mesh makePlane(float size, int segments) {
    const int n = std::max(1, segments);
    Mesh mesh = reserved(planeSize(segments));
    for (int i = 0; i <= n; ++i) {
        for (int j = 0; j <= n; ++j) {
            float x = size * (float(j) / float(n) - 0.5f);
            float z = size * (float(i) / float(n) - 0.5f);
            mesh.positions.emplace_back(x, 0, z);
            mesh.normals.emplace_back(0, 1, 0);
            // The extent: u along +x, v along -z, so an image reads upright seen from +y with
            // -z up the page.
            mesh.uvs.emplace_back(float(j) / float(n), 1 - float(i) / float(n));
        }
    }
    auto vertex = [n](int i, int j) { return std::uint32_t(i * (n + 1) + j); };
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) // seen from +y, x right and z down the page: counter-clockwise
            addQuad(mesh, vertex(i, j), vertex(i + 1, j), vertex(i + 1, j + 1), vertex(i, j + 1));
    return mesh;
}

Mesh makeCube(float size) {
    Mesh mesh = reserved(cubeSize());
    const float h = size / 2;
    for (int axis = 0; axis < 3; ++axis) {
        for (float side : {-1.0f, 1.0f}) {
            Normal3 n(0);
            n[axis] = side;
            // u, v span the face so that u x v = n: the corners below wind counter-clockwise.
            Vector3 u(0), v(0);
            u[(axis + 1) % 3] = 1;
            v[(axis + 2) % 3] = 1;
            if (side < 0)
                std::swap(u, v);
            auto first = std::uint32_t(mesh.positions.size());
            const auto [tu, tv] = cubeTextureAxes(n);
            for (auto [a, b] : {std::pair{-1, -1}, {1, -1}, {1, 1}, {-1, 1}}) {
                const Vector3 corner = float(a) * u + float(b) * v;
                mesh.positions.push_back(h * (n + corner));
                mesh.normals.push_back(n);
                mesh.uvs.emplace_back((glm::dot(corner, tu) + 1) / 2,
                                      (glm::dot(corner, tv) + 1) / 2);
            }
            addQuad(mesh, first, first + 1, first + 2, first + 3);
        }
    }
    return mesh;
}

} // namespace illum
