#include "report/explain.h"

#include <cstdio>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>

#include "illum.h"
#include "image/eye.h"
#include "raster/sample_pattern.h"
#include "shade/surface_shader.h"

namespace illum {

namespace {

// illuminateInto()'s sink that records each light's pieces.
class RecordSink {
public:
    using Share = LightExplanation;
    explicit RecordSink(LitPointExplanation& out) : m_out(out) {}
    void emission(Colour ke) { m_out.emissive = ke; }
    void ambient(Colour term) { m_out.ambient += term; }
    void light(std::size_t i, Share share) {
        share.light = i;
        if (share.points > 0)
            share.visibility /= float(share.points);
        else
            share.visibility = Colour(1);
        m_out.lights.push_back(share);
    }
    static Share none(const LightSample& s) { return of(s, Colour(0), Colour(0)); }
    static Share shadowed(const LightSample& s) { return of(s, Colour(0), Colour(0)); }
    static Share lit(const LightSample& s, Colour weight, Colour diffuse, const Colour* specular) {
        return of(s, weight * diffuse, specular ? weight * *specular : Colour(0));
    }
    static void add(Share& into, const Share& share) {
        if (into.points == 0) { // the light's first point
            into = share;
            return;
        }
        const Colour seen = into.visibility + share.visibility;
        const int points = into.points + share.points;
        const Colour diffuse = into.diffuse + share.diffuse,
                     specular = into.specular + share.specular;
        into = share; // the last point's geometry
        into.visibility = seen;
        into.points = points;
        into.diffuse = diffuse;
        into.specular = specular;
    }
    static bool any(const Share& share) {
        return share.diffuse != Colour(0) || share.specular != Colour(0);
    }
    static void shade(Share& share, Colour visibility) {
        share.diffuse *= visibility;
        share.specular *= visibility;
        share.visibility = visibility * float(share.points);
    }
    static Share sum(Share front, const Share& behind) {
        if (behind.points > 0)
            add(front, behind);
        return front;
    }

private:
    static Share of(const LightSample& s, Colour diffuse, Colour specular) {
        Share share;
        share.points = 1;
        share.toLight = s.in.toLight;
        share.distance = s.in.distance;
        share.falloff = s.in.falloff;
        share.cosine = s.cosine;
        share.specularFactor = s.specular;
        share.visibility = s.visibility;
        share.behind = s.behind;
        share.diffuse = diffuse;
        share.specular = specular;
        return share;
    }
    LitPointExplanation& m_out;
};

// Watches the samples of the pixels asked for; each pixel's samples come from one thread.
class PixelWatch final : public SampleObserver {
public:
    PixelWatch(const Scene& scene, std::map<std::uint32_t, std::vector<std::size_t>> watched,
               std::vector<std::vector<SampleExplanation>>& out)
        : m_scene(scene), m_watched(std::move(watched)), m_out(out) {}

    void observe(const SurfaceShader& shader, const SurfaceHit& hit, float zEye,
                 Colour colour) const override {
        const auto at = m_watched.find(hit.pixel);
        if (at == m_watched.end())
            return;
        SampleExplanation e;
        e.sample = int(hit.sample);
        e.hit = true;
        e.mesh = hit.mesh;
        const Mesh& mesh = m_scene.meshes[std::size_t(hit.mesh)];
        e.material = m_scene.materials[std::size_t(mesh.material)].name;
        e.triangle = hit.triangle;
        e.bary = hit.bary;
        e.frontFacing = hit.frontFacing;
        const auto& t = mesh.triangles[hit.triangle];
        e.point = hit.bary[0] * mesh.positions[t[0]] + hit.bary[1] * mesh.positions[t[1]] +
                  hit.bary[2] * mesh.positions[t[2]];
        e.zEye = zEye;
        e.colour = colour;
        e.terms = shader.sampleTerms(hit, zEye);
        for (const SurfaceShader::LitPoint& p : shader.litPoints(hit)) {
            LitPointExplanation& point = e.points.emplace_back();
            point.weight = p.weight;
            point.position = p.point.position;
            point.normal = p.point.normal;
            point.toViewer = glm::normalize(p.viewer - p.point.position);
            RecordSink sink(point);
            illuminateInto(sink, p.point, p.material, p.specular, m_scene.lights, p.viewer,
                           shader.shadows());
            point.sum = point.emissive + point.ambient;
            for (const LightExplanation& l : point.lights)
                point.sum += l.diffuse + l.specular;
            point.what = std::to_string(p.index);
        }
        const std::lock_guard lock(m_mutex);
        for (std::size_t i : at->second) // a pixel asked for twice is explained twice
            m_out[i].push_back(e);
    }

private:
    const Scene& m_scene;
    std::map<std::uint32_t, std::vector<std::size_t>> m_watched;
    std::vector<std::vector<SampleExplanation>>& m_out;
    mutable std::mutex m_mutex;
};

std::string triple(Colour c) {
    char text[96];
    std::snprintf(text, sizeof text, "(%.6g, %.6g, %.6g)", double(c.r), double(c.g), double(c.b));
    return text;
}

nlohmann::json array(glm::vec3 v) {
    return nlohmann::json::array({v.x, v.y, v.z});
}

} // namespace

Explanation explain(const Scene& scene, const RenderOptions& options,
                    const std::vector<std::pair<int, int>>& pixels, Stats& stats,
                    const Limits& limits) {
    std::map<std::uint32_t, std::vector<std::size_t>> watched;
    for (std::size_t i = 0; i < pixels.size(); ++i) {
        const auto [x, y] = pixels[i];
        if (x < 0 || y < 0 || x >= options.width || y >= options.height)
            throw UsageError("the pixel (" + std::to_string(x) + ", " + std::to_string(y) +
                             ") is outside the " + std::to_string(options.width) + " x " +
                             std::to_string(options.height) + " image");
        watched[std::uint32_t(y * options.width + x)].push_back(i);
    }
    std::vector<std::vector<SampleExplanation>> samples(pixels.size());
    const PixelWatch watch(scene, watched, samples);
    RenderOptions watching = options;
    watching.observer = &watch;
    watching.eye.vision = Vision::Normal; // after tone, below
    watching.eye.severity.reset();
    watching.eye.model = VisionModel::Machado;
    const Image light = renderLight(scene, watching, stats, limits);

    Explanation out;
    out.hsr = nameOf(kHsrNames, options.hsr);
    out.shading = nameOf(kShadingNames, options.shading);
    out.width = options.width;
    out.height = options.height;
    out.samples = int(samplePattern(options.samples).size());
    out.tone = options.tone;
    out.largest = largestChannel(light);
    out.display = options.display;
    out.filter = options.eye.filter;
    out.vision = nameOf(kVisionNames, options.eye.vision);
    const float scale = options.tone == Tone::Normalize ? normalizeScale(out.largest) : 1.0f;
    const VisionSimulation vision(options.eye);
    for (std::size_t i = 0; i < pixels.size(); ++i) {
        PixelExplanation& p = out.pixels.emplace_back();
        p.x = pixels[i].first;
        p.y = pixels[i].second;
        // Every sample in order, the background where none was shaded.
        std::vector<SampleExplanation> all(std::size_t(out.samples));
        for (int s = 0; s < out.samples; ++s)
            all[std::size_t(s)].sample = s;
        for (SampleExplanation& e : samples[i])
            all[std::size_t(e.sample)] = std::move(e);
        Colour terms(0);
        for (SampleExplanation& e : all) {
            if (!e.hit)
                e.colour = options.background;
            terms += e.hit ? e.terms.terms.sum() + e.terms.fogLight : options.background;
        }
        p.samples = std::move(all);
        p.light = light.at(p.x, p.y);
        p.termSum = terms / float(out.samples) * options.eye.filter;
        Colour toned = glm::clamp(p.light * scale, 0.0f, 1.0f);
        applyVision(&toned, 1, vision);
        p.toned = toned;
        for (int c = 0; c < 3; ++c)
            p.bytes[c] = encode(toned[c], options.display);
    }
    for (const Light& l : scene.lights) {
        const char* names[] = {"ambient", "directional", "point", "spot", "area"};
        out.lightTypes.push_back(names[int(l.type)]);
    }
    return out;
}

std::string explanationText(const Scene& scene, const Explanation& e) {
    std::string text;
    auto line = [&](const std::string& s) { text += s + "\n"; };
    char buffer[512];
    for (const PixelExplanation& p : e.pixels) {
        std::snprintf(buffer, sizeof buffer,
                      "pixel (%d, %d) of %d x %d: --hsr %s, --shading %s (unless an object sets "
                      "its own), %d sample%s",
                      p.x, p.y, e.width, e.height, e.hsr.c_str(), e.shading.c_str(), e.samples,
                      e.samples == 1 ? "" : "s");
        line(buffer);
        for (const SampleExplanation& s : p.samples) {
            if (!s.hit) {
                line("  sample " + std::to_string(s.sample) + ": no surface; the background " +
                     triple(s.colour));
                continue;
            }
            std::snprintf(
                buffer, sizeof buffer,
                "  sample %d: object %d (material %s), triangle %u, barycentrics (%.6g, %.6g, "
                "%.6g), %s face",
                s.sample, s.mesh, s.material.c_str(), s.triangle, double(s.bary[0]),
                double(s.bary[1]), double(s.bary[2]), s.frontFacing ? "front" : "back");
            line(buffer);
            line("    point " + triple(s.point) + ", z_eye " + std::to_string(s.zEye));
            if (s.points.empty())
                line("    a one-sided back face: only ke + ka Ia Od");
            for (const LitPointExplanation& point : s.points) {
                std::snprintf(buffer, sizeof buffer, "    lit at %s (weight %.6g)",
                              s.points.size() == 3 ? ("vertex " + point.what).c_str()
                                                   : ("point of triangle " + point.what).c_str(),
                              double(point.weight));
                line(buffer);
                line("      P " + triple(point.position) + ", N " + triple(point.normal) + ", V " +
                     triple(point.toViewer));
                line("      emissive ke = " + triple(point.emissive));
                line("      ambient ka Ia Od = " + triple(point.ambient));
                for (const LightExplanation& l : point.lights) {
                    const Light& light = scene.lights[l.light];
                    std::string about = "      light " + std::to_string(l.light) + " (" +
                                        e.lightTypes[l.light] + "): ";
                    if (light.type == LightType::Area) {
                        about += std::to_string(l.points) + " points";
                    } else {
                        about += "L " + triple(l.toLight) + ", d " + std::to_string(l.distance);
                        const float f = attenuation(light.attenuation, l.distance);
                        const Attenuation& a = light.attenuation;
                        const float d = l.distance;
                        const float raw = a.kind == Attenuation::Kind::Polynomial
                                              ? a.coefficients[0] +
                                                    (a.coefficients[1] + a.coefficients[2] * d) * d
                                          : a.kind == Attenuation::Kind::InverseSquare ? d * d
                                                                                       : 1;
                        std::snprintf(buffer, sizeof buffer, ", f_att %.6g%s", double(f),
                                      a.kind != Attenuation::Kind::None && raw <= 1
                                          ? " (clamped by min(1, .))"
                                          : "");
                        about += buffer;
                        if (light.type == LightType::Spot) {
                            std::snprintf(buffer, sizeof buffer, ", spot %.6g",
                                          double(spotFactor(light, -l.toLight)));
                            about += buffer;
                        }
                    }
                    std::snprintf(buffer, sizeof buffer, ", S %s, %s %.6g, specular factor %.6g",
                                  triple(l.visibility).c_str(), l.behind ? "-N.L" : "N.L",
                                  double(l.cosine), double(l.specularFactor));
                    about += buffer;
                    line(about);
                    line("        diffuse " + triple(l.diffuse) + ", specular " +
                         triple(l.specular));
                }
                line("      sum " + triple(point.sum));
            }
            const Terms& t = s.terms.terms;
            line("    terms (times s): emissive " + triple(t.emissive) + ", ambient " +
                 triple(t.ambient) + ", reflection " + triple(t.reflection) + ", refraction " +
                 triple(t.refraction));
            std::snprintf(buffer, sizeof buffer, "    fog: s %.6g, (1 - s) I_fog ",
                          double(s.terms.fogFactor));
            line(buffer + triple(s.terms.fogLight));
            line("    sample colour " + triple(s.colour));
        }
        line("  pixel: the mean of its samples " + triple(p.light / e.filter) +
             ", through the eye's filter " + triple(e.filter) + ": " + triple(p.light) +
             " (its terms sum to " + triple(p.termSum) + ")");
        if (e.tone == Tone::Normalize) {
            std::snprintf(buffer, sizeof buffer,
                          "  tone normalize: divided by the image's largest value %.6g, clamped",
                          double(e.largest));
            line(buffer);
        } else {
            line("  tone clamp: min(1, max(0, x))");
        }
        line("  vision " + e.vision + ": " + triple(p.toned));
        std::snprintf(buffer, sizeof buffer, "  8-bit (%s display): %d, %d, %d",
                      e.display == Display::Srgb ? "sRGB" : "linear", p.bytes[0], p.bytes[1],
                      p.bytes[2]);
        line(buffer);
    }
    return text;
}

std::string explanationJson(const Scene& scene, const Explanation& e) {
    nlohmann::json out;
    out["hsr"] = e.hsr;
    out["shading"] = e.shading;
    out["width"] = e.width;
    out["height"] = e.height;
    out["samples"] = e.samples;
    out["tone"] = nameOf(kToneNames, e.tone);
    out["largest"] = e.largest;
    out["display"] = e.display == Display::Srgb ? "srgb" : "linear";
    out["filter"] = array(e.filter);
    out["vision"] = e.vision;
    for (const PixelExplanation& p : e.pixels) {
        nlohmann::json pixel;
        pixel["x"] = p.x;
        pixel["y"] = p.y;
        for (const SampleExplanation& s : p.samples) {
            nlohmann::json sample;
            sample["sample"] = s.sample;
            sample["colour"] = array(s.colour);
            if (s.hit) {
                sample["object"] = s.mesh;
                sample["material"] = s.material;
                sample["triangle"] = s.triangle;
                sample["barycentrics"] = array(s.bary);
                sample["front_facing"] = s.frontFacing;
                sample["point"] = array(s.point);
                sample["z_eye"] = s.zEye;
                for (const LitPointExplanation& point : s.points) {
                    nlohmann::json lit;
                    lit["index"] = point.what;
                    lit["weight"] = point.weight;
                    lit["P"] = array(point.position);
                    lit["N"] = array(point.normal);
                    lit["V"] = array(point.toViewer);
                    lit["emissive"] = array(point.emissive);
                    lit["ambient"] = array(point.ambient);
                    for (const LightExplanation& l : point.lights) {
                        const Light& light = scene.lights[l.light];
                        nlohmann::json j;
                        j["light"] = l.light;
                        j["type"] = e.lightTypes[l.light];
                        j["points"] = l.points;
                        j["L"] = array(l.toLight);
                        j["distance"] = l.distance;
                        j["falloff"] = l.falloff;
                        if (light.type != LightType::Area)
                            j["f_att"] = attenuation(light.attenuation, l.distance);
                        if (light.type == LightType::Spot)
                            j["spot"] = spotFactor(light, -l.toLight);
                        j["S"] = array(l.visibility);
                        j[l.behind ? "minus_N_dot_L" : "N_dot_L"] = l.cosine;
                        j["specular_factor"] = l.specularFactor;
                        j["diffuse"] = array(l.diffuse);
                        j["specular"] = array(l.specular);
                        lit["lights"].push_back(j);
                    }
                    lit["sum"] = array(point.sum);
                    sample["lit_at"].push_back(lit);
                }
                sample["fog_factor"] = s.terms.fogFactor;
                sample["fog_light"] = array(s.terms.fogLight);
                sample["reflection"] = array(s.terms.terms.reflection);
                sample["refraction"] = array(s.terms.terms.refraction);
            }
            pixel["samples"].push_back(sample);
        }
        pixel["light"] = array(p.light);
        pixel["term_sum"] = array(p.termSum);
        pixel["toned"] = array(p.toned);
        pixel["rgb8"] = {p.bytes[0], p.bytes[1], p.bytes[2]};
        out["pixels"].push_back(pixel);
    }
    return out.dump(2) + "\n";
}

} // namespace illum
