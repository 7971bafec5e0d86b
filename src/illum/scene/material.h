// Materials: the coefficients of the local illumination equation for one surface.
// In: the scene's "materials" or an OBJ's MTL. Out: what shade/ multiplies light by.
#pragma once

#include <cmath>
#include <memory>
#include <optional>
#include <string>

#include "core/types.h"
#include "texture/sampler.h"

namespace illum {

enum class SpecularModel { Phong, Blinn, Fast };

/// A material's texture slot: which texture, how it is filtered and wrapped, and where on the
/// mesh's texture coordinates it lies: it is looked up at R(rotation) (scale * uv) + offset, R
/// turning counter-clockwise by `rotation` radians (MTL -s and -o; glTF's KHR_texture_transform
/// also rotates).
struct TextureMap {
    std::shared_ptr<const Texture> texture; // none where null
    TextureSampling sampling;
    TexCoord scale{1}, offset{0};
    float rotation = 0;

    explicit operator bool() const { return texture != nullptr; }
    /// R(rotation) diag(scale): how the texture's coordinates move with the mesh's.
    glm::mat2 linear() const {
        if (rotation == 0)
            return {scale.x, 0, 0, scale.y};
        const float c = std::cos(rotation), s = std::sin(rotation);
        return {c * scale.x, s * scale.x, -s * scale.y, c * scale.y};
    }
    /// Where the texture is looked up for the mesh's coordinate uv.
    TexCoord place(TexCoord uv) const {
        return rotation == 0 ? uv * scale + offset : linear() * uv + offset;
    }
    /// A footprint on the mesh's coordinates carried onto the texture's.
    UvFootprint footprint(UvFootprint f) const {
        if (rotation == 0)
            return {f.dx * scale, f.dy * scale};
        const glm::mat2 l = linear();
        return {l * f.dx, l * f.dy};
    }
    /// The texture's value at the mesh's coordinate uv, filtered over the mesh's footprint.
    glm::vec4 sample(TexCoord uv, UvFootprint f) const {
        return sampleTexture(*texture, sampling, place(uv), footprint(f));
    }
};

/// What textures may drive: each multiplies its coefficient per channel (shininess by the first
/// channel); `alpha` cuts the surface out (MTL map_d); `bump` (a height, its first channel, times
/// bumpScale) and `normal` (a tangent-space normal, its x and y times normalScale) tilt the
/// shading normal (shade/bump.h).
struct MaterialMaps {
    TextureMap colour; // Od: MTL map_Kd, since Kd becomes Od
    TextureMap ka, kd, ks, ke, shininess;
    TextureMap alpha;        // cut-out: MTL map_d, the scene's alpha_map; holes by scene/cut_out.h
    TextureMap bump, normal; // MTL bump (map_bump) and norm; glTF normalTexture
    float bumpScale = 1, normalScale = 1;

    /// Whether the surface's normal is tilted by a map.
    bool bumpy() const { return bump || normal; }
    /// Whether a map modulates the lighting equation's coefficients or its normal (alpha does
    /// neither).
    bool any() const { return colour || ka || kd || ks || ke || shininess || bumpy(); }
};

/// A point whose alpha is below this is a hole, unless its material says otherwise.
inline constexpr float kCutOutAlpha = 0.5f;

/// How a material is cut out (scene/cut_out.h): a point is a hole where its alpha is below
/// `cutoff`. Its alpha is its alpha map's (maps.alpha), 1 where there is none; where `mask`
/// (glTF's alphaMode MASK, and BLEND drawn as MASK) times `factor` (baseColorFactor's alpha) and
/// the mesh's vertex colours' alpha (glTF COLOR_0), so a mask holes a surface without a map too.
struct CutOutRule {
    float cutoff = kCutOutAlpha;
    bool mask = false;
    float factor = 1;
};

/// ka, kd, ks are per channel; colour (Od) tints ambient and diffuse, never specular.
struct Material {
    std::string name;
    std::string origin;                    // the model file it comes from; "" for the scene's
    Colour colour{1.0f};                   // Od
    Colour ka{0.2f};                       // ambient reflectance
    Colour kd{0.8f};                       // diffuse reflectance
    Colour ks{0.0f};                       // specular reflectance
    Colour ke{0.0f};                       // emission
    float shininess = 32;                  // specular exponent n
    std::optional<SpecularModel> specular; // overrides render.specular where set
    Colour reflectivity{0.0f};             // k_r: mirror reflection (Whitted 1980)
    float gloss = 0;                       // degrees: reflected rays spread over this cone
    Colour transparency{0.0f};             // k_t: refracted transmission
    float ior = 1;                         // index of refraction inside the surface
    bool fresnel = false;                  // reflection vs transmission by Schlick; k_r from ior
    Colour translucency{0.0f};             // k_tl: diffuse transmission of a thin surface
    MaterialMaps maps;                     // textures over the coefficients above
    CutOutRule cutOut;                     // where maps.alpha (or a glTF mask) makes holes
    bool twoSided = false;                 // a back face lit as a front (glTF doubleSided)

    /// Whether shading this material traces rays of its own (reflected or transmitted).
    bool tracesRays() const {
        return reflectivity != Colour(0) || transparency != Colour(0) ||
               translucency != Colour(0) || fresnel;
    }
};

} // namespace illum
