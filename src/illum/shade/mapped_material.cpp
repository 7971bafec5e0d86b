#include "shade/mapped_material.h"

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

} // namespace illum
