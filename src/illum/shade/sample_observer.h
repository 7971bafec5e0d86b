// What watches a render's camera samples as they are shaded: the per-term images and `illum
// explain` see each sample the renderer shades, so they cannot drift from it.
// In: each camera sample's hit, eye depth and colour. Out: whatever the observer keeps.
#pragma once

#include "ray/ray.h"
#include "shade/terms.h"

namespace illum {

class SurfaceShader;

/// A camera sample's terms apart (SurfaceShader::sampleTerms), and what else a pass shows.
struct SampleTerms {
    Terms terms;         // depth-cued: each term times the fog factor s
    Colour fogLight{0};  // (1 - s) I_fog, the fog's share of the colour
    float fogFactor = 1; // s (1 without fog)
    Normal3 normal{0};   // the shading normal, unit, toward the viewer's side
    Colour albedo{0};    // kd Od, textured where the material has maps
};

/// Told of every camera sample as it is shaded, on the thread that shades it; each pixel's
/// samples are shaded by one thread, in order, so an observer may keep per-pixel sums unlocked.
class SampleObserver {
public:
    virtual ~SampleObserver() = default;
    /// A camera sample of pixel hit.pixel, shaded by `shader` to `colour` (depth-cued).
    virtual void observe(const SurfaceShader& shader, const SurfaceHit& hit, float zEye,
                         Colour colour) const = 0;
};

} // namespace illum
