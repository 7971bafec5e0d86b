// `illum explain SCENE X Y`: the lighting equation at one pixel, as the chosen algorithm and
// shading mode computed it, term by term, down to the 8-bit value written.
// In: a scene, options, pixels. Out: for each pixel its samples' hits and terms, as text or JSON.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/limits.h"
#include "core/stats.h"
#include "render_options.h"
#include "scene/scene.h"
#include "shade/sample_observer.h"

namespace illum {

/// One light at one lit point, as illuminateInto() handed it over.
struct LightExplanation {
    std::size_t light = 0;
    int points = 0;           // the light's points (an area light's samples) that reached it
    Vector3 toLight{0};       // L (an area light: its last point's)
    float distance = 0;       // d
    float falloff = 0;        // f_att times the spot factor (an area light: A cos / (n d^2))
    float cosine = 0;         // N.L (or -N.L, lit from behind)
    float specularFactor = 0; // (R.V)^n, (N.H)^n or Schlick's
    Colour visibility{1};     // S, the mean over the points where it was asked
    bool behind = false;      // a translucent surface lit through from behind
    Colour diffuse{0}, specular{0};
};

/// One point the local colour is lit at (see SurfaceShader::litPoints).
struct LitPointExplanation {
    std::string what; // "the hit (Phong)", "vertex 12 (Gouraud)", "centroid of triangle 7 (flat)"
    float weight = 1;
    Point3 position{0};
    Normal3 normal{0};
    Vector3 toViewer{0};
    Colour emissive{0}, ambient{0};
    std::vector<LightExplanation> lights;
    Colour sum{0}; // what the equation gives there
};

struct SampleExplanation {
    int sample = 0;
    bool hit = false;     // else the background
    int mesh = -1;        // "object" in the text and the JSON: the scene's mesh
    std::string material; // the mesh's material's name
    std::uint32_t triangle = 0;
    glm::vec3 bary{0};
    bool frontFacing = true;
    Point3 point{0};
    float zEye = 0;
    std::vector<LitPointExplanation> points;
    SampleTerms terms; // the sample's terms apart, depth-cued (the passes' numbers)
    Colour colour{0};  // as the renderer shaded it
};

struct PixelExplanation {
    int x = 0, y = 0;
    std::vector<SampleExplanation> samples;
    Colour light{0};   // the pixel as rendered: the mean of its samples, through the filter
    Colour termSum{0}; // the sum of its terms' means, through the filter: light, up to rounding
    Colour toned{0};   // after tone and vision
    int bytes[3] = {0, 0, 0};
};

struct Explanation {
    std::string hsr, shading;
    int width = 0, height = 0, samples = 1;
    Tone tone = Tone::Clamp;
    float largest = 0; // normalize: the image's largest value, which it divides by
    Display display = Display::Linear;
    Colour filter{1};
    std::string vision;
    std::vector<std::string> lightTypes;
    std::vector<PixelExplanation> pixels;
};

/// Renders once, watching the camera samples of `pixels` ((x, y), row 0 the top), and explains
/// each; throws UsageError for a pixel outside the image.
Explanation explain(const Scene& scene, const RenderOptions& options,
                    const std::vector<std::pair<int, int>>& pixels, Stats& stats,
                    const Limits& limits = {});

/// The explanation as text, for a person, and as JSON.
std::string explanationText(const Scene& scene, const Explanation& explanation);
std::string explanationJson(const Scene& scene, const Explanation& explanation);

} // namespace illum
