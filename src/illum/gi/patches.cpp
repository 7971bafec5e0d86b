#include "gi/patches.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <unordered_map>

#include "shade/mapped_material.h"

namespace illum {

namespace {

// A grid vertex on an edge of a source triangle: the edge's vertices, the lower index first, and
// how many steps from the lower one.
struct EdgeKey {
    std::uint32_t lo, hi, step;
    bool operator==(const EdgeKey&) const = default;
};
struct EdgeKeyHash {
    std::size_t operator()(const EdgeKey& k) const {
        std::uint64_t h = (std::uint64_t(k.lo) << 32 | k.hi) * 0x9e3779b97f4a7c15ull;
        return std::size_t(h ^ (h >> 29) ^ (std::uint64_t(k.step) * 0xbf58476d1ce4e5b9ull));
    }
};

template <class T> T lerp(const T& a, const T& b, float t) {
    return a + t * (b - a);
}

// The patch mesh of `mesh`, triangle t cut cuts[t] x cuts[t] (the same for triangles that
// share an edge).
Mesh subdivide(const Mesh& mesh, const std::vector<std::uint32_t>& cuts) {
    Mesh out;
    out.material = mesh.material;
    out.shading = mesh.shading;
    out.object = mesh.object;
    const bool uvs = !mesh.uvs.empty(), colours = !mesh.colours.empty();
    // The source vertices keep their indices, so corners are shared as the mesh shares them.
    out.positions = mesh.positions;
    out.normals = mesh.normals;
    out.uvs = mesh.uvs;
    out.colours = mesh.colours;
    std::unordered_map<EdgeKey, std::uint32_t, EdgeKeyHash> onEdges;
    auto add = [&](Point3 p, Normal3 normal, TexCoord uv, glm::vec4 colour) {
        out.positions.push_back(p);
        const float length = glm::length(normal);
        out.normals.push_back(length > 0 ? normal / length : Normal3(0, 1, 0));
        if (uvs)
            out.uvs.push_back(uv);
        if (colours)
            out.colours.push_back(colour);
        return std::uint32_t(out.positions.size() - 1);
    };
    std::uint32_t n = 1; // the current triangle's cuts
    // The grid vertex `step` of n along the edge from u to v.
    auto edgeVertex = [&](std::uint32_t u, std::uint32_t v, std::uint32_t step) {
        if (step == 0)
            return u;
        if (step == n)
            return v;
        const EdgeKey key = u < v ? EdgeKey{u, v, step} : EdgeKey{v, u, n - step};
        if (auto it = onEdges.find(key); it != onEdges.end())
            return it->second;
        // From the lower vertex, so both triangles of a shared edge place it bit for bit alike.
        const float t = float(key.step) / float(n);
        const std::uint32_t index =
            add(lerp(mesh.positions[key.lo], mesh.positions[key.hi], t),
                lerp(mesh.normals[key.lo], mesh.normals[key.hi], t),
                uvs ? lerp(mesh.uvs[key.lo], mesh.uvs[key.hi], t) : TexCoord(0),
                colours ? lerp(mesh.colours[key.lo], mesh.colours[key.hi], t) : glm::vec4(1));
        onEdges.emplace(key, index);
        return index;
    };
    std::vector<std::uint32_t> grid;
    for (std::size_t index = 0; index < mesh.triangles.size(); ++index) {
        const auto& t = mesh.triangles[index];
        n = cuts[index];
        // Grid point (i, j), i + j <= n, has barycentrics ((n - i - j), i, j) / n.
        grid.assign(std::size_t(n + 1) * (n + 1), 0);
        auto at = [&](std::uint32_t i, std::uint32_t j) -> std::uint32_t& {
            return grid[std::size_t(j) * (n + 1) + i];
        };
        for (std::uint32_t j = 0; j <= n; ++j)
            for (std::uint32_t i = 0; i + j <= n; ++i) {
                if (j == 0)
                    at(i, j) = edgeVertex(t[0], t[1], i);
                else if (i == 0)
                    at(i, j) = edgeVertex(t[0], t[2], j);
                else if (i + j == n)
                    at(i, j) = edgeVertex(t[1], t[2], j);
                else {
                    const glm::vec3 b(float(n - i - j) / float(n), float(i) / float(n),
                                      float(j) / float(n));
                    auto mix = [&](const auto& values) {
                        return b[0] * values[t[0]] + b[1] * values[t[1]] + b[2] * values[t[2]];
                    };
                    at(i, j) = add(mix(mesh.positions), mix(mesh.normals),
                                   uvs ? mix(mesh.uvs) : TexCoord(0),
                                   colours ? mix(mesh.colours) : glm::vec4(1));
                }
            }
        for (std::uint32_t j = 0; j < n; ++j)
            for (std::uint32_t i = 0; i + j < n; ++i) {
                out.triangles.push_back({at(i, j), at(i + 1, j), at(i, j + 1)});
                if (i + j + 1 < n)
                    out.triangles.push_back({at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)});
            }
    }
    return out;
}

// `material` with its nearest and bilinear maps read trilinearly, the filters that follow a
// footprint (every texture has its pyramid), so that a lookup over a patch's extent is a mean.
Material averaging(Material material) {
    MaterialMaps& maps = material.maps;
    for (TextureMap* map : {&maps.colour, &maps.ka, &maps.kd, &maps.ks, &maps.ke, &maps.shininess})
        if (map->sampling.filter == TextureFilter::Nearest ||
            map->sampling.filter == TextureFilter::Bilinear)
            map->sampling.filter = TextureFilter::Trilinear;
    return material;
}

// The mean of `material`'s maps (averaging()) and vertex colours over patch `triangle` of
// `patches`: looked up at its centroid, filtered over its extent in texture space (its edges
// from corner 0 as the footprint), so that a patch takes the mean colour of the texels it covers.
MapValues meanOverPatch(const Mesh& patches, const Material& material, std::uint32_t triangle) {
    const glm::vec3 centroid(1.0f / 3);
    UvFootprint extent{};
    if (!patches.uvs.empty()) {
        const auto& t = patches.triangles[triangle];
        extent = {patches.uvs[t[1]] - patches.uvs[t[0]], patches.uvs[t[2]] - patches.uvs[t[0]]};
    }
    return mapsAt(patches, material, triangle, centroid, false, uvAt(patches, triangle, centroid),
                  extent);
}

} // namespace

bool variesWithinPatches(const Mesh& mesh, const Material& material) {
    return material.maps.colour || material.maps.kd || material.maps.ke || !mesh.colours.empty();
}

float automaticPatchSize(const Scene& scene) {
    const Bounds b = scene.bounds();
    const float diagonal = b.empty() ? 0.0f : glm::length(b.hi - b.lo);
    return diagonal > 0 ? diagonal / 16 : 1.0f;
}

std::vector<std::uint32_t> subdivisions(const Mesh& mesh, float patchSize) {
    // The connected pieces (triangles joined through shared vertices), by union-find.
    std::vector<std::uint32_t> parent(mesh.positions.size());
    std::iota(parent.begin(), parent.end(), 0u);
    auto root = [&](std::uint32_t v) {
        while (parent[v] != v)
            v = parent[v] = parent[parent[v]];
        return v;
    };
    for (const auto& t : mesh.triangles)
        for (int i = 1; i < 3; ++i)
            parent[root(t[i])] = root(t[0]);
    std::vector<float> longest(mesh.positions.size(), 0.0f); // per piece, at its root
    for (const auto& t : mesh.triangles)
        for (int i = 0; i < 3; ++i) {
            float& l = longest[root(t[0])];
            l = std::max(l, glm::length(mesh.positions[t[(i + 1) % 3]] - mesh.positions[t[i]]));
        }
    std::vector<std::uint32_t> cuts;
    cuts.reserve(mesh.triangles.size());
    for (const auto& t : mesh.triangles)
        cuts.push_back(std::uint32_t(std::clamp(std::ceil(double(longest[root(t[0])]) / patchSize),
                                                1.0, double(kMostCutsPerSide))));
    return cuts;
}

std::uint64_t patchCount(const Scene& scene, float patchSize) {
    std::uint64_t count = 0;
    for (const Mesh& mesh : scene.meshes)
        for (const std::uint64_t n : subdivisions(mesh, patchSize))
            count += n * n;
    return count;
}

std::uint64_t patchMeshBytes(const Scene& scene, float patchSize) {
    std::uint64_t bytes = 0;
    for (const Mesh& mesh : scene.meshes) {
        MeshSize size{mesh.positions.size(), 0, !mesh.uvs.empty(), !mesh.colours.empty(), true};
        for (const std::uint64_t n : subdivisions(mesh, patchSize)) {
            size.vertices += (n + 1) * (n + 2) / 2;
            size.triangles += n * n;
        }
        bytes += size.bytes();
    }
    return bytes;
}

Patches makePatches(const Scene& scene, float patchSize) {
    Patches p;
    p.scene.camera = scene.camera;
    p.scene.fog = scene.fog;
    p.scene.materials = scene.materials;
    // A local-only light stands in for an emissive surface, which emits here itself.
    for (const Light& light : scene.lights)
        if (!light.localOnly)
            p.scene.lights.push_back(light);
    p.scene.inputs = scene.inputs;
    bool clamped = false;
    for (const Mesh& mesh : scene.meshes) {
        p.firstPatch.push_back(std::uint32_t(p.count()));
        Mesh& patches = p.scene.meshes.emplace_back(subdivide(mesh, subdivisions(mesh, patchSize)));
        const Material& material = scene.materials[std::size_t(mesh.material)];
        const bool mapped = variesWithinPatches(mesh, material);
        const Material averaged = mapped ? averaging(material) : Material{};
        for (std::uint32_t triangle = 0; triangle < patches.triangles.size(); ++triangle) {
            const auto& t = patches.triangles[triangle];
            const Point3 a = patches.positions[t[0]], b = patches.positions[t[1]],
                         c = patches.positions[t[2]];
            const glm::dvec3 cross = glm::cross(glm::dvec3(b - a), glm::dvec3(c - a));
            const double twiceArea = glm::length(cross);
            p.area.push_back(float(twiceArea / 2));
            p.centre.push_back((a + b + c) / 3.0f);
            p.normal.push_back(twiceArea > 0 ? Normal3(cross / twiceArea) : Normal3(0));
            const MapValues map = mapped ? meanOverPatch(patches, averaged, triangle) : MapValues{};
            const Colour rho = material.kd * material.colour * map.colour * map.kd;
            clamped = clamped || glm::any(glm::greaterThan(rho, Colour(1)));
            p.reflectance.push_back(glm::clamp(rho, Colour(0), Colour(1)));
            p.emission.push_back(material.ke * map.ke);
        }
    }
    if (clamped)
        p.scene.warnings.push_back("radiosity: a material's kd x color is above 1 (it would "
                                   "reflect more light than it receives); clamped to 1");
    return p;
}

std::vector<std::vector<Colour>> vertexValues(const Patches& patches,
                                              const std::vector<Colour>& patchValues) {
    std::vector<std::vector<Colour>> out;
    for (std::size_t m = 0; m < patches.scene.meshes.size(); ++m) {
        const Mesh& mesh = patches.scene.meshes[m];
        std::vector<Colour> sum(mesh.positions.size(), Colour(0));
        std::vector<float> weight(mesh.positions.size(), 0.0f);
        for (std::uint32_t t = 0; t < mesh.triangles.size(); ++t) {
            const std::uint32_t patch = patches.of(std::int32_t(m), t);
            const float area = patches.area[patch];
            for (std::uint32_t v : mesh.triangles[t]) {
                sum[v] += area * patchValues[patch];
                weight[v] += area;
            }
        }
        for (std::size_t v = 0; v < sum.size(); ++v)
            if (weight[v] > 0)
                sum[v] /= weight[v];
        out.push_back(std::move(sum));
    }
    return out;
}

} // namespace illum
