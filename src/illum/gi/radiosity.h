// Radiosity by progressive refinement (Cohen, Chen, Wallace & Greenberg 1988): the light the
// scene's emitters and lights put into its patches, shot on from the brightest unshot patch
// through hemicube form factors until little is left unshot; then the scene as the solution
// shows it, for any visibility algorithm to draw.
// In: the patches (gi/patches.h), the scene's lights. Out: each patch's radiosity B, and the
// display scene whose meshes carry B at their vertices.
#pragma once

#include <cstdint>
#include <vector>

#include "core/limits.h"
#include "core/stats.h"
#include "gi/patches.h"
#include "render_options.h"

namespace illum {

struct RadiositySettings {
    float tolerance = 1e-3f; // stop when the unshot energy is this fraction of what was put in
    int hemicubeSide = 0;    // pixels across a hemicube's top face; 0: 6 sqrt(patches), 32 .. 128
    int threads = 0;         // 0: one per core
    std::int64_t maxIterations = 0; // 0: 100 shots per patch
    Colour sky{0.0f}; // the radiance from every direction where no surface is (image.background)
};

struct RadiositySolution {
    std::vector<Colour> radiosity; // B per patch: emitted plus reflected (exitance)
    std::vector<Colour> arriving;  // H per patch: the light arriving, so that B = E + rho H
    std::int64_t iterations = 0;   // shots from patches (the lights' own shots come first)
    double residual = 0;           // unshot energy / the energy the emitters and lights put in
    bool converged = true;         // residual <= tolerance (else maxIterations stopped it)
};

/// Progressive refinement: every emitter first puts its light into the patches: a patch with
/// ke > 0 has E = ke unshot; an area light shoots from each of its `samples` points (its
/// lattice, as the local model takes them) with exitance pi L over a 1/samples share of its area
/// through a hemicube; point, spot and directional lights by shadow rays from points on each
/// patch (gi/light_power.h); the sky L_sky F_sky A_j, F_sky the share of j's hemicube that sees
/// no surface; a patch j receiving power P_j gets rho_j P_j / A_j unshot. Then, until
/// the unshot energy sum_i A_i dB_i (channels summed) is at most `tolerance` of what was put in:
/// the patch i with most unshot energy shoots, dB_j += rho_j dB_i F_ij A_i / A_j into every j
/// its hemicube sees (B_j likewise), and dB_i = 0. Ambient lights put nothing in. The shots are
/// sequential; the hemicubes of the next patches to shoot are drawn in parallel, each on one
/// thread, so the result is the same bytes at any thread count.
RadiositySolution solveRadiosity(const Patches& patches, const RadiositySettings& settings);

/// The bytes solveRadiosity() and the display may hold at most for `patches` patches: a row of
/// form factors per patch (4 bytes each) and its vectors, and the BVH the lights' shadow rays walk.
std::uint64_t radiosityBytes(std::uint64_t patches);

/// The scene as `--gi radiosity` shows it: the patch meshes, each vertex carrying the
/// area-weighted mean radiosity of its patches (Mesh::radiosity, which the shader interpolates
/// as Gouraud shading does), their materials' ka, kd and ke set to 0 (the radiosity holds that
/// light) and ks too unless render.radiosity_specular, so that the local model adds only the
/// highlights. Throws UsageError, before any work, where the patches would exceed
/// limits.maxPatches or the solution's memory limits.maxMemoryBytes. Reports the patches,
/// iterations and residual in stats.notes and warns where the solution stopped short.
Scene radiosityScene(const Scene& scene, const RenderOptions& options, Stats& stats,
                     const Limits& limits);

} // namespace illum
