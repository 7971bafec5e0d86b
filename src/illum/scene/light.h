// Lights: ambient, directional, point, spot and area, with their attenuation.
// In: the scene's "lights". Out: what shade/ sums over.
#pragma once

#include "core/types.h"

namespace illum {

enum class LightType { Ambient, Directional, Point, Spot, Area };

/// The most points an area light may take per shaded point (each a shadow ray with
/// --shadows ray): 4096 costs as much as 4096 point lights.
inline constexpr int kMaxAreaLightSamples = 4096;

/// The two shapes of an area light: a parallelogram (normally a rectangle) or a disc.
enum class AreaShape { Rectangle, Disc };

/// f_att = min(1, 1 / (c1 + c2 d + c3 d^2)); inverse-square is (0, 0, 1); none is 1.
struct Attenuation {
    enum class Kind { None, Polynomial, InverseSquare };
    Kind kind = Kind::None;
    glm::vec3 coefficients{1, 0, 0}; // c1, c2, c3 for Polynomial
};

/// How a light's shadow map is made and read (shadow rays need none of it).
struct ShadowSettings {
    int resolution = 0;        // texels per side (0: 2048, or 1024 per cube face of a point light)
    float bias = 0.01f;        // world units: the lookup moves this far toward the light
    float normalOffset = 1.5f; // texels: and this far along the normal, scaled by the texel's size
    int filter = 3;            // percentage-closer filter: filter x filter texels (1: hard)
};

struct Light {
    LightType type = LightType::Point;
    Colour colour{1.0f};         // Ip (Ia for ambient); an area light's radiance L
    Point3 position{0.0f};       // point and spot; an area light's centre
    Vector3 direction{0, -1, 0}; // unit; the way the light travels (directional, spot); an area
                                 // light's front normal (u x v for a rectangle)
    float angle = 0;             // spot cut-off half-angle, degrees
    float penumbra = 0;          // spot smooth edge width, degrees, inside the cut-off
    float exponent = 0;          // spot falloff cos(alpha)^exponent (Warn)
    Attenuation attenuation;     // point and spot
    AreaShape shape = AreaShape::Rectangle;
    Vector3 u{0.0f}, v{0.0f}; // a rectangle's edge vectors, centred on `position`
    float radius = 0;         // a disc's radius
    int samples = 16;         // an area light's points per shaded point
    bool localOnly = false;   // lights the local model only: under --gi path and radiosity it is
                              // left out (the emissive surface it stands in for emits there)
    ShadowSettings shadow;

    /// An area light's area: |u x v|, or pi r^2.
    float area() const {
        return shape == AreaShape::Disc ? 3.14159265f * radius * radius
                                        : glm::length(glm::cross(u, v));
    }
};

} // namespace illum
