// MTL material libraries, read by illum: every statement illum uses is checked where it stands.
// In: one MTL file's text. Out: its materials, mapped onto illum's as docs/scene-format.md says,
// and warnings; or an InputError at the MTL file's line and column.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "scene/material.h"

namespace illum {

/// The materials of an OBJ's material files, in the order they are defined.
struct MtlLibrary {
    std::vector<Material> materials;
    std::map<std::string, int> index; // name -> its first definition in `materials`
};

/// Reads the materials of one MTL file (`text`, lines ending at LF) into `library`. A name
/// already defined keeps its first definition; warnings are "FILE:LINE: what".
void readMtl(const std::string& text, const std::string& file, MtlLibrary& library,
             std::vector<std::string>& warnings);

/// The illum material for an MTL material (Kd -> colour, Ka -> ka, Ks, Ke, Ns, illum 0/1/2).
Material materialFromMtl(const std::string& name, const Colour& Ka, const Colour& Kd,
                         const Colour& Ks, const Colour& Ke, float Ns, int illum);

} // namespace illum
