// Materials: the coefficients of the local illumination equation for one surface.
// In: the scene's "materials" or an OBJ's MTL. Out: what shade/ multiplies light by.
#pragma once

#include <optional>
#include <string>

#include "core/types.h"

namespace illum {

enum class SpecularModel { Phong, Blinn, Fast };

/// ka, kd, ks are per channel; colour (Od) tints ambient and diffuse, never specular.
struct Material {
    std::string name;
    Colour colour{1.0f};                   // Od
    Colour ka{0.2f};                       // ambient reflectance
    Colour kd{0.8f};                       // diffuse reflectance
    Colour ks{0.0f};                       // specular reflectance
    Colour ke{0.0f};                       // emission
    float shininess = 32;                  // specular exponent n
    std::optional<SpecularModel> specular; // overrides render.specular where set
};

} // namespace illum
