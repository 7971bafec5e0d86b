// How to render: the scene's "image" and "render" settings, which command-line flags override.
// In: the scene file, then the flags. Out: what render() and the visibility algorithms obey.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "core/error.h"
#include "core/parallel.h"
#include "core/progress.h"
#include "core/types.h"
#include "image/eye.h"
#include "image/tone.h"
#include "scene/material.h"
#include "scene/mesh.h"

namespace illum {

class SampleObserver;

enum class Hsr { ZBuffer, Painter, PainterNaive, Scanline, Raycast };
enum class Shadows { None, Map, Ray };
/// Global illumination: none (the local model through --hsr), radiosity (its solution drawn
/// through --hsr) or path tracing (gi/).
enum class Gi { None, Radiosity, Path };

/// The names the scene file and the command line use, in one place.
template <class Enum> using Names = std::vector<std::pair<std::string, Enum>>;
inline const Names<Hsr> kHsrNames = {{"zbuffer", Hsr::ZBuffer},
                                     {"painter", Hsr::Painter},
                                     {"painter-naive", Hsr::PainterNaive},
                                     {"scanline", Hsr::Scanline},
                                     {"raycast", Hsr::Raycast}};
inline const Names<Shading> kShadingNames = {
    {"flat", Shading::Flat}, {"gouraud", Shading::Gouraud}, {"phong", Shading::Phong}};
inline const Names<SpecularModel> kSpecularNames = {{"phong", SpecularModel::Phong},
                                                    {"blinn", SpecularModel::Blinn},
                                                    {"fast", SpecularModel::Fast}};
inline const Names<Shadows> kShadowNames = {
    {"none", Shadows::None}, {"map", Shadows::Map}, {"ray", Shadows::Ray}};
inline const Names<Gi> kGiNames = {
    {"none", Gi::None}, {"radiosity", Gi::Radiosity}, {"path", Gi::Path}};
inline const Names<Tone> kToneNames = {{"clamp", Tone::Clamp}, {"normalize", Tone::Normalize}};
inline const Names<Vision> kVisionNames = {{"normal", Vision::Normal},
                                           {"protanopia", Vision::Protanopia},
                                           {"deuteranopia", Vision::Deuteranopia},
                                           {"tritanopia", Vision::Tritanopia},
                                           {"protanomaly", Vision::Protanomaly},
                                           {"deuteranomaly", Vision::Deuteranomaly},
                                           {"tritanomaly", Vision::Tritanomaly},
                                           {"achromatopsia", Vision::Achromatopsia}};
inline const Names<VisionModel> kVisionModelNames = {{"machado", VisionModel::Machado},
                                                     {"brettel", VisionModel::Brettel}};

/// The per-term images (--passes, render.passes; render_passes.h). The linear ones sum to the
/// beauty image (Emissive to FogLight, in this order); the others show one quantity each.
enum class PassKind {
    Emissive,
    Ambient,
    Diffuse,
    Specular,
    Reflection,
    Refraction,
    Background,
    FogLight,
    Shadow,
    Fog,
    Depth,
    Normal,
    Albedo,
    Object
};
inline const Names<PassKind> kPassNames = {
    {"emissive", PassKind::Emissive},     {"ambient", PassKind::Ambient},
    {"diffuse", PassKind::Diffuse},       {"specular", PassKind::Specular},
    {"reflection", PassKind::Reflection}, {"refraction", PassKind::Refraction},
    {"background", PassKind::Background}, {"fog_light", PassKind::FogLight},
    {"shadow", PassKind::Shadow},         {"fog", PassKind::Fog},
    {"depth", PassKind::Depth},           {"normal", PassKind::Normal},
    {"albedo", PassKind::Albedo},         {"object", PassKind::Object}};
/// One pass: a kind, and for diffuse, specular and shadow the light it is of (an index into the
/// scene's lights; -1: every light, summed, or for shadow one image per light).
struct Pass {
    PassKind kind;
    int light = -1;
    bool operator==(const Pass&) const = default;
};

/// The name of an enum value in its table.
template <class Enum> const std::string& nameOf(const Names<Enum>& names, Enum value) {
    for (const auto& [name, e] : names)
        if (e == value)
            return name;
    return names.front().first;
}

struct RenderOptions {
    int width = 800;
    int height = 600;
    Colour background{0.0f};
    Display display = Display::Linear;
    Hsr hsr = Hsr::ZBuffer;
    Shading shading = Shading::Phong;
    SpecularModel specular = SpecularModel::Phong;
    Shadows shadows = Shadows::None;
    Tone tone = Tone::Clamp;
    Gi gi = Gi::None; // render.gi: the local model, or global illumination (render.cpp)
    Eye eye;          // the filter before tone, the vision after it
    int samples = 1;  // per pixel
    int maxDepth = 5; // render.max_depth: reflected and refracted rays traced at most this deep;
                      // path tracing: bounces at most
    double timeLimit = 0; // --time-limit seconds: path tracing stops at the whole number of
                          // samples per pixel it reaches by then, at least 1 (0: no limit)
    int threads = 0;      // 0: one per core
    float patchSize = 0;  // render.patch_size: radiosity's, world units; 0: automatic
    float radiosityTolerance = 1e-3f; // render.radiosity_tolerance: unshot energy fraction left
    bool radiositySpecular = false;   // render.radiosity_specular: the local highlights on top
    std::vector<Pass> passes;         // the per-term images asked for, besides the beauty image
    bool allPasses = false;           // "all": every pass the scene has (render_passes.h)
    Progress* progress = nullptr;     // told how far the render has got (the CLI's line), or none
    // Shown every camera sample as it is shaded (the per-term images, `illum explain`), or none.
    const SampleObserver* observer = nullptr;
    // Where the scene file set image.width and image.height (line 0: not from the file, or a
    // flag has overridden it), so that a side too large for the algorithm is reported there.
    SourceLocation widthAt, heightAt;
    // Where the scene file set render.samples (line 0: not from the file, or --samples has
    // overridden it): how many are allowed depends on gi, which a flag may still change.
    SourceLocation samplesAt;
    // Where the scene file set render.gi (line 0: not from the file, or --gi has overridden it),
    // so that what that gi refuses (--passes, explain) is reported there.
    SourceLocation giAt;
    // Where the scene file set render.passes and render.patch_size (line 0: not from the file,
    // or a flag has overridden it): whether they may be used depends on gi and the limits.
    SourceLocation passesAt, patchSizeAt;
};

/// The threads to use (options.threads, where 0 means one per core).
inline int threadCount(const RenderOptions& options) {
    return options.threads > 0 ? options.threads : defaultThreadCount();
}

} // namespace illum
