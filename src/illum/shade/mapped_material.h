// A material's texture maps at a point: the value of each map, and the coefficients they make.
// In: a material's maps, a texture coordinate and its footprint. Out: the mapped coefficients
// that the local model (shade/surface_shader.h) and the path tracer (gi/path_tracer.h) light.
#pragma once

#include <string>
#include <vector>

#include "core/types.h"
#include "render_options.h"
#include "scene/material.h"
#include "scene/mesh.h"
#include "scene/scene.h"

namespace illum {

/// The value of each texture map of a material at a hit: 1 where there is none.
struct MapValues {
    Colour colour{1}, ka{1}, kd{1}, ks{1}, ke{1};
    float shininess = 1;
};

/// Each of `maps`' colour and coefficient maps at `uv`, filtered over `footprint` (zero: the
/// finest level); its bump, normal and alpha maps are read elsewhere.
MapValues lookUp(const MaterialMaps& maps, TexCoord uv, UvFootprint footprint);

/// A material's coefficients times the maps' values: Od, ka, kd, ks, ke per channel, n by the
/// shininess map's first channel.
Material mapped(Material surface, const MapValues& map);

/// A material's coefficients without its name and maps, which a mapped hit copies at no cost and
/// modulates.
Material plainOf(Material material);

/// `material`'s maps at `uv` (lookUp()), with the vertex colours of `mesh` multiplying the colour
/// map as a colour map does (glTF COLOR_0): interpolated at barycentrics `bary` of `triangle`
/// as the texture coordinates are, a `flat` face's the mean of its corners'.
MapValues mapsAt(const Mesh& mesh, const Material& material, std::uint32_t triangle, glm::vec3 bary,
                 bool flat, TexCoord uv, UvFootprint footprint);

/// What flat and Gouraud shading cannot show, which light the untextured material at centroids
/// or vertices (docs/textures.md): one warning per object whose material is bumpy (they light
/// with the mesh's own normals), and one per object whose material has a ka, ke or shininess map
/// (only the colour, kd and ks maps modulate what they lit; a ke map that is the colour map, as
/// MTL illum 0 makes, is applied all the same).
std::vector<std::string> phongOnlyMapWarnings(const Scene& scene, const RenderOptions& options);

} // namespace illum
