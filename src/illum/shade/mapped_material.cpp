#include "shade/mapped_material.h"

#include <set>
#include <utility>

namespace illum {

MapValues lookUp(const MaterialMaps& maps, TexCoord uv, UvFootprint footprint) {
    auto at = [&](const TextureMap& map) { return map.sample(uv, footprint); };
    MapValues v;
    if (maps.colour)
        v.colour = Colour(at(maps.colour));
    if (maps.ka)
        v.ka = Colour(at(maps.ka));
    if (maps.kd)
        v.kd = Colour(at(maps.kd));
    if (maps.ks)
        v.ks = Colour(at(maps.ks));
    if (maps.ke)
        v.ke = Colour(at(maps.ke));
    if (maps.shininess)
        v.shininess = at(maps.shininess).r;
    return v;
}

Material mapped(Material surface, const MapValues& map) {
    surface.colour *= map.colour;
    surface.ka *= map.ka;
    surface.kd *= map.kd;
    surface.ks *= map.ks;
    surface.ke *= map.ke;
    surface.shininess *= map.shininess;
    return surface;
}

Material plainOf(Material material) {
    material.name.clear();
    material.maps = {};
    return material;
}

MapValues mapsAt(const Mesh& mesh, const Material& material, std::uint32_t triangle, glm::vec3 bary,
                 bool flat, TexCoord uv, UvFootprint footprint) {
    MapValues map = lookUp(material.maps, uv, footprint);
    if (!mesh.colours.empty())
        map.colour *= Colour(vertexColourAt(mesh, triangle, flat ? glm::vec3(1.0f / 3) : bary));
    return map;
}

namespace {

bool anyChannel(Colour c) {
    return c.r > 0 || c.g > 0 || c.b > 0;
}

// The maps of `material` that Phong shading applies and flat and Gouraud do not ("ka, ke"), or
// "" where it has none that would change its colour.
std::string phongOnlyMaps(const Material& material) {
    const MaterialMaps& maps = material.maps;
    std::vector<std::string> names;
    if (maps.ka && anyChannel(material.ka))
        names.push_back("ka");
    // Under flat and Gouraud shading the colour map multiplies ke too.
    if (maps.ke && anyChannel(material.ke) && maps.ke.texture != maps.colour.texture)
        names.push_back("ke");
    if (maps.shininess)
        names.push_back("shininess");
    std::string list;
    for (std::size_t i = 0; i < names.size(); ++i)
        list += (i == 0 ? "" : i + 1 == names.size() ? " and " : ", ") + names[i];
    return list;
}

} // namespace

std::vector<std::string> phongOnlyMapWarnings(const Scene& scene, const RenderOptions& options) {
    std::set<std::pair<int, Shading>> bumpsTold, mapsTold;
    std::vector<std::string> warnings;
    for (const Mesh& mesh : scene.meshes) {
        const Shading shading = mesh.shading.value_or(options.shading);
        if (shading == Shading::Phong)
            continue;
        const Material& material = scene.materials[std::size_t(mesh.material)];
        const std::string object =
            mesh.object >= 0 ? "objects[" + std::to_string(mesh.object) + "]" : "a mesh";
        const std::string lights = shading == Shading::Gouraud
                                       ? "gouraud shading lights it at its vertices"
                                       : "flat shading lights it at its triangles' centroids";
        if (material.maps.bumpy() && bumpsTold.insert({mesh.object, shading}).second)
            warnings.push_back(object + " has a bump or normal map, but " + lights +
                               " with the mesh's own normals and cannot show a bump (phong "
                               "shading does)");
        const std::string maps = phongOnlyMaps(material);
        if (!maps.empty() && mapsTold.insert({mesh.object, shading}).second)
            warnings.push_back(object + " has a " + maps + " map, but " + lights +
                               " and cannot apply it (phong shading does; the colour, kd and ks "
                               "maps modulate what flat and gouraud shading light)");
    }
    return warnings;
}

} // namespace illum
