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

} // namespace illum
