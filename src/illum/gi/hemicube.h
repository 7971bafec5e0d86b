// Form factors by the hemicube (Cohen & Greenberg 1985), drawn by illum's own z-buffer: the
// rasteriser (raster/vertex, assemble, rasterize) as a visibility oracle, each sample naming the
// nearest patch instead of shading it.
// In: the patches and a point with its normal (a patch's centre, or a point on an area light).
// Out: the form factor from a differential area there to every patch.
#pragma once

#include <cstdint>
#include <vector>

#include "gi/patches.h"
#include "scene/cut_out.h"

namespace illum {

inline constexpr std::uint32_t kNoPatch = 0xFFFFFFFFu;

/// A unit hemicube of `side` x `side` pixels on its top face and `side` x `side`/2 on each of its
/// four sides, with each pixel's delta form factor: top face dF = dA / (pi (x^2 + y^2 + 1)^2),
/// a side dF = z dA / (pi (x^2 + z^2 + 1)^2) (Cohen & Greenberg 1985), scaled so that they sum to
/// exactly 1 (the pixels' centres give 1 less about 1e-5 at 128). Drawing it renders the
/// patches five times with one sample per pixel at its centre.
class Hemicube {
public:
    /// `side` even, at least 2.
    explicit Hemicube(int side);

    int side() const { return m_side; }
    /// Adds to row[j] the form factor F from a differential area at `origin`, facing the unit
    /// `normal`, to every patch j whose front it sees; `self` (a patch, or kNoPatch) is not seen.
    /// A pixel that sees nothing or the back of a surface adds to no patch. `cutOuts` (of the
    /// patches' scene, or null) lets light through holes. Returns the form factor to the sky:
    /// the pixels that see nothing. One thread; the sums run in pixel order, so a row is the
    /// same bytes however many hemicubes run at once.
    float formFactors(const Patches& patches, const CutOuts* cutOuts, Point3 origin, Normal3 normal,
                      std::uint32_t self, float* row) const;

private:
    int m_side;
    std::vector<float> m_top, m_wall; // delta form factors, row-major, a wall's top row first
};

} // namespace illum
