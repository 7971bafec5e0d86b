// The eye, the lecture's last material property: a coloured filter over the light arriving at it,
// and the colour vision behind it (normal, or one of the deficiencies, simulated).
// In: the linear image (filter, before tone) or the toned one (vision, after tone, before the
// display's encoding). Out: the same pixels as that eye sees them.
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <string>

#include "core/types.h"
#include "image/tone.h"

namespace illum {

/// Which colour vision: normal, a dichromacy (one cone type missing), an anomalous trichromacy
/// (one cone type's sensitivity shifted, by a severity from 0 to 1), or none at all (rods only).
enum class Vision {
    Normal,
    Protanopia,
    Deuteranopia,
    Tritanopia,
    Protanomaly,
    Deuteranomaly,
    Tritanomaly,
    Achromatopsia
};

/// How a deficiency is simulated: Machado, Oliveira & Fernandes 2009 (every deficiency, at any
/// severity), or Brettel, Viénot & Mollon 1997 (the three dichromacies).
enum class VisionModel { Machado, Brettel };

/// The scene's "eye" block.
struct Eye {
    Colour filter{1};                         // transmittance per channel, 0..1
    Vision vision = Vision::Normal;           // who looks
    std::optional<float> severity;            // 0..1: the anomalous trichromacies need it
    VisionModel model = VisionModel::Machado; // how the deficiency is simulated
};

/// True for the anomalous trichromacies, the only visions that take a severity.
bool takesSeverity(Vision vision);
/// True for the visions Brettel, Viénot & Mollon's model simulates: the three dichromacies.
bool brettelSimulates(Vision vision);

/// What is wrong with an eye whose values are each in range: `key` ("severity", "vision" or
/// "model") is the one at fault. Empty `message` if nothing is.
struct EyeProblem {
    std::string key;
    std::string message;
};
EyeProblem eyeProblem(const Eye& eye);

/// 3 x 3 matrices on linear RGB, rows as the papers print them: out[i] = sum_j m[i][j] in[j].
using RgbMatrix = std::array<std::array<float, 3>, 3>;

/// Deficiencies of one cone type: L (protan), M (deutan), S (tritan).
enum class Cone { L, M, S };

/// Machado, Oliveira & Fernandes 2009: the simulation matrix for a deficiency of `cone` at
/// `severity` (0 normal, 1 the dichromacy), interpolated linearly between the two nearest of
/// the published matrices, which are given at steps of 0.1.
RgbMatrix machadoMatrix(Cone cone, float severity);

/// Brettel, Viénot & Mollon 1997 for a dichromat missing `cone`: a colour is projected onto one
/// of two half-planes, the one on its side of the separation plane (normal · rgb >= 0: first).
struct BrettelProjection {
    RgbMatrix first, second;
    Colour separationNormal;
};
const BrettelProjection& brettelProjection(Cone cone);

/// Rec. 709 (ITU-R BT.709) luminance weights of linear R, G, B; achromatopsia sees Y alone.
inline constexpr Colour kRec709Luminance{0.2126f, 0.7152f, 0.0722f};

/// How one eye's vision turns a linear colour into the one shown: built once per image.
class VisionSimulation {
public:
    explicit VisionSimulation(const Eye& eye);
    /// True for normal vision (and severity 0): the colour is left exactly as it is.
    bool identity() const { return m_kind == Kind::Identity; }
    /// The colour as this eye sees it, clamped to [0, 1] (what a display can show).
    Colour operator()(Colour linear) const;

private:
    enum class Kind { Identity, Matrix, TwoPlanes };
    Kind m_kind = Kind::Identity;
    RgbMatrix m_matrix{};
    const BrettelProjection* m_planes = nullptr;
};

/// A pixel through the eye under clamp tone: the filter and the tone (filterAndTone()'s
/// arithmetic), then the vision; each pixel's bits what those passes over a clamped image give,
/// so that a renderer may finish each pixel as it writes it (raster/tile_renderer.h).
struct ClampedThroughEye {
    Colour filter;
    VisionSimulation vision;

    Colour operator()(Colour linear) const {
        const Colour toned = filteredAndToned(linear, filter, 1.0f);
        return vision.identity() ? toned : vision(toned);
    }
};

/// The filter: each pixel times `filter`, channel by channel (before tone).
void applyEyeFilter(Colour* pixels, std::size_t count, Colour filter);
/// The vision: each toned pixel as `simulation` sees it (after tone, before display encoding).
void applyVision(Colour* pixels, std::size_t count, const VisionSimulation& simulation);

} // namespace illum
