// MTL material libraries, read by illum: every statement illum uses is checked where it stands.
// In: one MTL file's text. Out: its materials, mapped onto illum's as docs/scene-format.md says,
// and warnings; or an InputError at the MTL file's line and column.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "scene/material.h"

namespace illum {

class ModelTextures;

/// The materials of an OBJ's material files, in the order they are defined.
struct MtlLibrary {
    std::vector<Material> materials;
    std::map<std::string, int> index; // name -> its first definition in `materials`
};

/// Reads the materials of one MTL file (`text`, lines ending at LF) into `library`. A name
/// already defined keeps its first definition; warnings are "FILE:LINE: what" (an unknown
/// texture map option's "FILE:LINE:COLUMN: what"). The texture maps' files are opened through
/// `textures`, relative to `file`'s folder; without it their statements are checked only.
void readMtl(const std::string& text, const std::string& file, MtlLibrary& library,
             std::vector<std::string>& warnings, ModelTextures* textures = nullptr);

/// The statements of one newmtl block illum uses, with the MTL specification's defaults where a
/// block leaves one out: colours black, Tf white, opaque (d 1), Ni 1, illum 2 (what exporters
/// that leave it out mean), and illum's own shininess.
struct MtlStatements {
    Colour Ka{0}, Kd{0}, Ks{0}, Ke{0};
    Colour Tf{1}; // transmission filter: the colour of what passes through
    float Ns = Material{}.shininess;
    float Ni = 1; // index of refraction
    float d = 1;  // dissolve: 1 opaque, 0 clear (Tr = 1 - d)
    int illum = 2;
    MaterialMaps
        maps; // map_Kd -> colour, map_Ka, map_Ks, map_Ke, map_Ns -> shininess, map_d -> alpha
};

/// The largest Ni an MTL file may give (the scene's "ior" has the same bound).
inline constexpr double kLargestIor = 1e6;

/// The illum material for an MTL material: Kd -> colour, Ka -> ka, Ks, Ke, Ns, and by the
/// illumination model (docs/scene-format.md): 0 unlit, 1 no highlights, 2 everything, 3 k_r = Ks,
/// 4 k_r = Ks and k_t = (1 - d) Tf at ior 1, 5 Fresnel at ior Ni, 6 k_r = Ks and k_t = (1 - d) Tf
/// at ior Ni, 7 Fresnel and k_t = (1 - d) Tf at ior Ni. The maps go onto their slots (under
/// illum 0, map_Kd drives the emission the colour became).
Material materialFromMtl(const std::string& name, const MtlStatements& mtl);

} // namespace illum
