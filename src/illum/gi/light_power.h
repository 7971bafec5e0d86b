// The light a point, spot or directional light puts onto radiosity's patches, by shadow rays: the
// local model's irradiance at points spread over each patch, each where it sees the light
// (Wallace, Elmquist & Haines 1989 cast rays to the light for the same reason: a z-buffer's
// pixels alias on patches smaller than they are, or seen edge-on).
// In: the patches, a BVH over their scene, a light. Out: the power each patch receives from it.
#pragma once

#include <vector>

#include "core/colour.h"
#include "gi/patches.h"
#include "ray/bvh.h"
#include "scene/cut_out.h"
#include "scene/light.h"

namespace illum {

/// Points per side of a patch's grid: kLightPointsPerSide^2 shadow rays a patch.
inline constexpr int kLightPointsPerSide = 8;

/// Adds to power[j] what `light` (point, spot or directional; others add nothing) puts onto
/// patch j's front: sum over the centroids x of the m x m triangles of a regular barycentric grid
/// over it, each 1/m^2 of its area A_j, of Ip f_att(d) spot N.L (the local model's irradiance)
/// A_j / m^2 where x is not a hole of `cutOuts` (of patches.scene) and a shadow ray from x
/// through `bvh` (over patches.scene; holes let it through) reaches the light. Each patch on one
/// thread: the same bytes at any thread count.
void lightPower(const Patches& patches, const Bvh& bvh, const CutOuts& cutOuts, const Light& light,
                int threads, std::vector<Colour>& power);

} // namespace illum
