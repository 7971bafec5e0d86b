#include "render_passes.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <memory>

#include "core/comma_list.h"
#include "illum.h"
#include "image/exr_writer.h"
#include "image/eye.h"
#include "image/image_writer.h"
#include "raster/sample_pattern.h"
#include "shade/surface_shader.h"

namespace illum {

namespace {

bool perLight(PassKind kind) {
    return kind == PassKind::Diffuse || kind == PassKind::Specular || kind == PassKind::Shadow;
}

// Distinct colours for object ids: hues a golden-ratio step apart, bright and not grey.
Colour falseColour(int id) {
    const float hue = std::fmod(0.13f + 0.618034f * float(id), 1.0f) * 6;
    const float f = hue - std::floor(hue), v = 0.9f, s = 0.65f;
    const float p = v * (1 - s), q = v * (1 - s * f), t = v * (1 - s * (1 - f));
    switch (int(hue)) {
    case 0: return {v, t, p};
    case 1: return {q, v, p};
    case 2: return {p, v, t};
    case 3: return {p, q, v};
    case 4: return {t, p, v};
    default: return {v, p, q};
    }
}

// What a sample adds to a pass (the background's and the object's are made at the end).
Colour sampleValue(const Pass& pass, const SampleTerms& t, float zEye) {
    auto lightSum = [&](Colour LightTerms::*term) {
        if (pass.light >= 0)
            return t.terms.lights[std::size_t(pass.light)].*term;
        Colour sum(0);
        for (const LightTerms& light : t.terms.lights)
            sum += light.*term;
        return sum;
    };
    switch (pass.kind) {
    case PassKind::Emissive: return t.terms.emissive;
    case PassKind::Ambient: return t.terms.ambient;
    case PassKind::Diffuse: return lightSum(&LightTerms::diffuse);
    case PassKind::Specular: return lightSum(&LightTerms::specular);
    case PassKind::Reflection: return t.terms.reflection;
    case PassKind::Refraction: return t.terms.refraction;
    case PassKind::FogLight: return t.fogLight;
    case PassKind::Shadow: return t.terms.lights[std::size_t(pass.light)].visibility;
    case PassKind::Fog: return Colour(t.fogFactor);
    case PassKind::Depth: return Colour(zEye);
    case PassKind::Normal: return t.normal;
    case PassKind::Albedo: return t.albedo;
    case PassKind::Background:
    case PassKind::Object: break;
    }
    return Colour(0);
}

// Watches the camera samples: per pass and pixel the sum of what each sample adds, and per pixel
// how many samples hit a surface and the first one's object. Each pixel is one thread's.
class PassBuffers final : public SampleObserver {
public:
    PassBuffers(std::vector<Pass> passes, int width, int height)
        : m_passes(std::move(passes)), m_pixels(std::size_t(width) * std::size_t(height)),
          m_sums(m_passes.size(), std::vector<Colour>(m_pixels, Colour(0))), m_hits(m_pixels, 0),
          m_object(m_pixels, 0) {}

    void observe(const SurfaceShader& shader, const SurfaceHit& hit, float zEye,
                 Colour) const override {
        const SampleTerms terms = shader.sampleTerms(hit, zEye);
        const std::size_t pixel = hit.pixel;
        if (m_hits[pixel]++ == 0)
            m_object[pixel] = hit.mesh;
        for (std::size_t p = 0; p < m_passes.size(); ++p)
            m_sums[p][pixel] += sampleValue(m_passes[p], terms, zEye);
    }

    // The passes' images for `samples` samples a pixel: light the mean over every sample,
    // through the eye's filter; the rest the mean over the samples that hit.
    std::vector<PassImage> images(int width, int height, int samples, Colour background,
                                  Colour filter) const {
        std::vector<PassImage> out;
        const float n = float(samples);
        for (std::size_t p = 0; p < m_passes.size(); ++p) {
            const PassKind kind = m_passes[p].kind;
            PassImage& pass = out.emplace_back(PassImage{m_passes[p], Image(width, height)});
            for (std::size_t i = 0; i < m_pixels; ++i) {
                const int hits = m_hits[i];
                Colour& v = pass.image.pixels[i];
                if (kind == PassKind::Background)
                    v = background * (float(samples - hits) / n) * filter;
                else if (isLinear(kind))
                    v = m_sums[p][i] / n * filter;
                else if (hits == 0)
                    v = Colour(0);
                else if (kind == PassKind::Object)
                    v = falseColour(m_object[i]);
                else
                    v = m_sums[p][i] / float(hits);
            }
        }
        return out;
    }

private:
    std::vector<Pass> m_passes;
    std::size_t m_pixels;
    mutable std::vector<std::vector<Colour>> m_sums;
    mutable std::vector<int> m_hits;
    mutable std::vector<int> m_object;
};

} // namespace

std::optional<Pass> parsePass(const std::string& entry, std::string& why) {
    const std::size_t colon = entry.find(':');
    const std::string name = entry.substr(0, colon);
    std::optional<Pass> pass;
    for (const auto& [n, kind] : kPassNames)
        if (n == name)
            pass = Pass{kind};
    if (!pass) {
        std::string choices;
        for (const auto& [n, kind] : kPassNames)
            choices += (choices.empty() ? "" : ", ") + n;
        why = "unknown pass \"" + excerpt(name) + "\"; expected all, or a list of " + choices;
        return std::nullopt;
    }
    if (colon == std::string::npos)
        return pass;
    if (!perLight(pass->kind)) {
        why = "the pass \"" + name +
              "\" is of no one light; only diffuse, specular and shadow "
              "take :LIGHT";
        return std::nullopt;
    }
    const std::string index = entry.substr(colon + 1);
    const bool digits =
        !index.empty() && index.size() <= 9 &&
        std::all_of(index.begin(), index.end(), [](char c) { return c >= '0' && c <= '9'; });
    if (!digits) {
        why = "expected NAME:LIGHT, LIGHT an index into the scene's lights from 0, found \"" +
              excerpt(entry) + "\"";
        return std::nullopt;
    }
    pass->light = std::stoi(index);
    return pass;
}

std::vector<Pass> parsePassList(const std::string& list, bool& all) {
    all = false;
    std::vector<Pass> passes;
    if (list == "all") {
        all = true;
        return passes;
    }
    for (const std::string& entry : commaList("--passes", list, "passes")) {
        std::string why;
        const std::optional<Pass> pass = parsePass(entry, why);
        if (!pass)
            throw UsageError("--passes: " + why);
        passes.push_back(*pass);
    }
    return passes;
}

std::string passLightProblem(const Pass& pass, const std::vector<Light>& lights) {
    const std::size_t lightCount = lights.size();
    const std::string named = "the pass " + nameOf(kPassNames, pass.kind) + ":" +
                              std::to_string(pass.light) + " names light " +
                              std::to_string(pass.light);
    if (pass.light < 0)
        return "";
    if (std::size_t(pass.light) < lightCount)
        return lights[std::size_t(pass.light)].type == LightType::Ambient
                   ? named + ", an ambient light: its term is the pass ambient"
                   : "";
    const std::string has = lightCount == 0   ? "no lights"
                            : lightCount == 1 ? "1 light (index 0)"
                                              : std::to_string(lightCount) + " lights (0 to " +
                                                    std::to_string(lightCount - 1) + ")";
    return named + ", but the scene has " + has;
}

std::vector<Pass> expandPasses(const Scene& scene, const RenderOptions& options) {
    std::vector<Pass> asked = options.passes;
    if (options.allPasses) {
        bool traces = false;
        for (const Mesh& mesh : scene.meshes)
            traces = traces || scene.materials[std::size_t(mesh.material)].tracesRays();
        traces = traces && options.maxDepth > 0;
        asked.clear();
        for (const auto& [name, kind] : kPassNames) {
            if ((kind == PassKind::Reflection || kind == PassKind::Refraction) && !traces)
                continue;
            if (kind == PassKind::Background && options.background == Colour(0))
                continue;
            if ((kind == PassKind::FogLight || kind == PassKind::Fog) && !scene.fog)
                continue;
            asked.push_back({kind});
        }
    }
    std::vector<Pass> out;
    auto add = [&](Pass pass) {
        if (std::find(out.begin(), out.end(), pass) == out.end())
            out.push_back(pass);
    };
    for (const Pass& pass : asked) {
        if (pass.kind != PassKind::Shadow || pass.light >= 0) {
            add(pass);
            continue;
        }
        for (std::size_t i = 0; i < scene.lights.size(); ++i)
            if (scene.lights[i].type != LightType::Ambient)
                add({PassKind::Shadow, int(i)});
    }
    return out;
}

std::string passName(const Pass& pass) {
    const std::string& name = nameOf(kPassNames, pass.kind);
    return pass.light >= 0 ? name + "_" + std::to_string(pass.light) : name;
}

bool isLinear(PassKind kind) {
    return kind <= PassKind::FogLight;
}

bool isScalar(PassKind kind) {
    return kind == PassKind::Fog || kind == PassKind::Depth;
}

std::string passFormula(const Pass& pass) {
    const std::string sum = pass.light >= 0 ? "" : "sum ";
    switch (pass.kind) {
    case PassKind::Emissive: return "s ke";
    case PassKind::Ambient: return "s ka Ia Od";
    case PassKind::Diffuse: return sum + "s f_att spot S Ip kd (N.L) Od";
    case PassKind::Specular: return sum + "s f_att spot S Ip ks spec";
    case PassKind::Reflection: return "s k_r I(reflected ray)";
    case PassKind::Refraction: return "s (k_t I(refracted) + k_tl I(through))";
    case PassKind::Background: return "background, where no surface";
    case PassKind::FogLight: return "(1 - s) I_fog";
    case PassKind::Shadow: return "S, light " + std::to_string(pass.light) + "'s visibility";
    case PassKind::Fog: return "s, the depth cue factor";
    case PassKind::Depth: return "z_eye: near white, far black";
    case PassKind::Normal: return "N: (N + 1) / 2";
    case PassKind::Albedo: return "kd Od";
    case PassKind::Object: return "one colour per mesh";
    }
    return "";
}

PassRender renderPasses(const Scene& scene, const RenderOptions& options, Stats& stats,
                        const Limits& limits) {
    const std::vector<Pass> passes = expandPasses(scene, options);
    for (const Pass& pass : passes)
        if (const std::string problem = passLightProblem(pass, scene.lights); !problem.empty())
            throw UsageError(problem);
    checkLimits(scene, options, limits); // the estimate counts the buffers, made next
    const PassBuffers buffers(passes, options.width, options.height);
    RenderOptions watched = options;
    watched.observer = &buffers;
    watched.eye.vision = Vision::Normal; // the vision comes after tone, as the file is written
    watched.eye.severity.reset();
    watched.eye.model = VisionModel::Machado;
    PassRender out;
    out.beauty = renderLight(scene, watched, stats, limits);
    StageTimer timer;
    out.passes =
        buffers.images(options.width, options.height, int(samplePattern(options.samples).size()),
                       options.background, options.eye.filter);
    stats.addStage("passes", timer.ms());
    return out;
}

Image passPicture(const PassImage& pass, const RenderOptions& options, float scale) {
    Image picture = pass.image;
    auto& pixels = picture.pixels;
    switch (pass.pass.kind) {
    case PassKind::Depth: {
        float nearest = INFINITY, farthest = 0;
        for (const Colour& c : pixels)
            if (c.r > 0) {
                nearest = std::min(nearest, c.r);
                farthest = std::max(farthest, c.r);
            }
        const float range = farthest > nearest ? farthest - nearest : 1;
        for (Colour& c : pixels)
            c = c.r > 0 ? Colour(1 - (c.r - nearest) / range) : Colour(0);
        break;
    }
    case PassKind::Normal:
        for (Colour& c : pixels)
            c = c == Colour(0) ? c : (c + 1.0f) / 2.0f;
        break;
    default:
        if (isLinear(pass.pass.kind)) {
            scaleAndClamp(pixels.data(), pixels.size(), scale);
            applyVision(pixels.data(), pixels.size(), VisionSimulation(options.eye));
        }
        break;
    }
    scaleAndClamp(pixels.data(), pixels.size(), 1);
    return picture;
}

std::string passPath(const std::string& output, const Pass& pass) {
    std::string stem = output;
    if (stem.size() >= 4) {
        std::string end = stem.substr(stem.size() - 4);
        std::transform(end.begin(), end.end(), end.begin(),
                       [](unsigned char c) { return char(std::tolower(c)); });
        if (end == ".png")
            stem.resize(stem.size() - 4);
    }
    return stem + "." + passName(pass) + ".png";
}

namespace {

// The channels of a pass in a multi-layer EXR, in the order its values are interleaved.
std::vector<std::string> channelsOf(const Pass& pass) {
    const std::string layer = passName(pass);
    if (isScalar(pass.kind))
        return {layer + ".Y"};
    return {layer + ".R", layer + ".G", layer + ".B"};
}

void writeExr(const PassRender& render, const RenderOptions& options, ExrWriter& writer) {
    const VisionSimulation vision(options.eye);
    std::vector<Image> linear; // the beauty, then the passes, as the eye sees them
    linear.push_back(render.beauty);
    for (const PassImage& pass : render.passes)
        linear.push_back(pass.image);
    for (std::size_t i = 0; i < linear.size(); ++i)
        if (i == 0 || isLinear(render.passes[i - 1].pass.kind))
            applyVision(linear[i].pixels.data(), linear[i].pixels.size(), vision);
    std::vector<float> row;
    for (int y = 0; y < options.height; ++y) {
        row.clear();
        for (int x = 0; x < options.width; ++x)
            for (std::size_t i = 0; i < linear.size(); ++i) {
                const Colour c = linear[i].at(x, y);
                if (i > 0 && isScalar(render.passes[i - 1].pass.kind)) {
                    row.push_back(c.r);
                } else {
                    row.push_back(c.r);
                    row.push_back(c.g);
                    row.push_back(c.b);
                }
            }
        writer.writeRow(row.data());
    }
    writer.commit();
}

} // namespace

void renderPassesToFile(const Scene& scene, const RenderOptions& options, const std::string& output,
                        Stats& stats, const Limits& limits) {
    const std::vector<Pass> passes = expandPasses(scene, options);
    if (formatOf(output) == ImageFormat::Png)
        for (const Pass& pass : passes)
            // Named after the output, a pass's image must not land on a file the scene was
            // read from (a texture named brick.normal.png), which the output's check misses.
            checkNotAnInput(scene.inputs, passPath(output, pass), "the pass image",
                            "; give -o another name");
    // Every file opened before the render, so that one that cannot be written stops it at once.
    if (formatOf(output) == ImageFormat::Exr) {
        std::vector<std::string> channels = {"R", "G", "B"};
        for (const Pass& pass : passes)
            for (std::string& channel : channelsOf(pass))
                channels.push_back(std::move(channel));
        ExrWriter writer(output, options.width, options.height, channels);
        const PassRender render = renderPasses(scene, options, stats, limits);
        StageTimer timer;
        writeExr(render, options, writer);
        stats.addStage("exr", timer.ms());
        return;
    }
    std::vector<std::unique_ptr<PngWriter>> writers;
    writers.push_back(
        std::make_unique<PngWriter>(output, options.width, options.height, options.display));
    for (const Pass& pass : passes)
        writers.push_back(std::make_unique<PngWriter>(
            passPath(output, pass), options.width, options.height,
            isLinear(pass.kind) || pass.kind == PassKind::Albedo ? options.display
                                                                 : Display::Linear));
    PassRender render = renderPasses(scene, options, stats, limits);
    StageTimer timer;
    const float scale =
        options.tone == Tone::Normalize ? normalizeScale(largestChannel(render.beauty)) : 1.0f;
    Image& beauty = render.beauty;
    scaleAndClamp(beauty.pixels.data(), beauty.pixels.size(), scale);
    applyVision(beauty.pixels.data(), beauty.pixels.size(), VisionSimulation(options.eye));
    std::vector<Image> pictures = {std::move(beauty)};
    for (const PassImage& pass : render.passes)
        pictures.push_back(passPicture(pass, options, scale));
    for (std::size_t i = 0; i < writers.size(); ++i) {
        for (int y = 0; y < options.height; ++y)
            writers[i]->writeRow(&pictures[i].at(0, y));
    }
    for (const auto& writer : writers) // only once every file is whole
        writer->commit();
    stats.addStage("png", timer.ms());
}

} // namespace illum
