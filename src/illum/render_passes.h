// The per-term images (--passes): the lighting equation's terms, each light's visibility, the
// fog factor, depth, normal, albedo and object id, made beside the beauty image by watching the
// same render's camera samples (shade/sample_observer.h).
// In: a scene, options with passes. Out: the beauty image and one image per pass.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/limits.h"
#include "core/stats.h"
#include "image/image.h"
#include "render_options.h"
#include "scene/scene.h"

namespace illum {

/// One entry of a pass list, NAME or NAME:LIGHT (diffuse, specular, shadow); nothing, with
/// `why` said, for an unknown name or a light index on another pass.
std::optional<Pass> parsePass(const std::string& entry, std::string& why);
/// A comma-separated list of passes, or "all" (sets `all`); throws UsageError ("--passes: ...").
std::vector<Pass> parsePassList(const std::string& list, bool& all);
/// Why a pass names a light the scene lacks, or an ambient one (which has no diffuse,
/// specular or shadow term of its own); "" where it names none, or one it can show.
std::string passLightProblem(const Pass& pass, const std::vector<Light>& lights);

/// The passes a render makes, in order: options.passes, or every pass where options.allPasses
/// (reflection and refraction where a material traces rays, background where it is not black,
/// fog_light and fog where the scene has fog), a shadow of every light as one shadow per light
/// that is not ambient, each once.
std::vector<Pass> expandPasses(const Scene& scene, const RenderOptions& options);

/// The pass's name in file names and EXR layers: "diffuse", or "diffuse_1" for light 1.
std::string passName(const Pass& pass);
/// Whether the pass is light that, with the other linear passes, sums to the beauty image.
bool isLinear(PassKind kind);
/// Whether the pass is one number per pixel (fog, depth), written as EXR channel Y.
bool isScalar(PassKind kind);
/// What the pass is, as the lecture writes it: "kd Ip max(0, N.L) Od f_att spot S".
std::string passFormula(const Pass& pass);

struct PassImage {
    Pass pass;
    Image image;
};

/// A render with its passes. The beauty is the light arriving through the eye's filter, before
/// tone and vision (renderLight's, less the vision); each linear pass likewise, so the linear
/// passes sum to the beauty within rounding; the others hold their values: S per channel, s,
/// eye-space z, the unit normal's x, y, z, kd Od, the object's false colour (0 where no sample
/// of the pixel hit a surface; an average over those that did, the object the first one's).
struct PassRender {
    Image beauty;
    std::vector<PassImage> passes;
};
PassRender renderPasses(const Scene& scene, const RenderOptions& options, Stats& stats,
                        const Limits& limits = {});

/// A pass as a picture in [0, 1]: a linear one toned as the beauty is (`scale` the beauty's
/// normalising factor, 1 for clamp), then seen by the eye's vision; shadow, fog and albedo as
/// they are; depth from white (nearest) to black (farthest surface); the normal as (n + 1) / 2;
/// the object's false colour.
Image passPicture(const PassImage& pass, const RenderOptions& options, float scale);

/// The PNG of a pass beside the beauty's: "OUT.png" -> "OUT.diffuse.png".
std::string passPath(const std::string& output, const Pass& pass);

/// Writes the beauty and its passes: a PNG each (the beauty at `output`), or, where `output`
/// ends in .exr, one multi-layer OpenEXR file (R, G, B the beauty; "diffuse.R", ..., "fog.Y").
/// Every file is opened before the render and put in place only when complete.
void renderPassesToFile(const Scene& scene, const RenderOptions& options, const std::string& output,
                        Stats& stats, const Limits& limits = {});

} // namespace illum
