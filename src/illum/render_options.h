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

enum class Hsr { ZBuffer, Painter, PainterNaive, Scanline, Raycast };
enum class Shadows { None, Map, Ray };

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
    Eye eye;          // the filter before tone, the vision after it
    int samples = 1;  // per pixel
    int maxDepth = 5; // render.max_depth: reflected and refracted rays traced at most this deep
    int threads = 0;  // 0: one per core
    Progress* progress = nullptr; // told how far the render has got (the CLI's line), or none
    // Where the scene file set image.width and image.height (line 0: not from the file, or a
    // flag has overridden it), so that a side too large for the algorithm is reported there.
    SourceLocation widthAt, heightAt;
};

/// The threads to use (options.threads, where 0 means one per core).
inline int threadCount(const RenderOptions& options) {
    return options.threads > 0 ? options.threads : defaultThreadCount();
}

} // namespace illum
