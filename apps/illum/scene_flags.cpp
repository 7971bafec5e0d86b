#include "scene_flags.h"

#include <CLI/CLI.hpp>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <filesystem>

#include "render_passes.h"
#include "shade/ray_tree.h"

namespace illum::cli {

namespace {

template <class Enum> std::vector<std::string> keys(const Names<Enum>& names) {
    std::vector<std::string> out;
    for (const auto& [name, e] : names)
        out.push_back(name);
    return out;
}

template <class Enum>
void override(const std::optional<std::string>& flag, const Names<Enum>& names, Enum& field) {
    for (const auto& [name, e] : names)
        if (flag && *flag == name)
            field = e;
}

// A number as JSON writes one, in decimal: strtod's hexadecimal (0x1), leading + and leading
// space are not, nor is anything after it. Nothing where `text` is not one.
std::optional<double> decimalNumber(std::string_view text) {
    double value = 0;
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (error != std::errc() || end != text.data() + text.size() || !std::isfinite(value))
        return std::nullopt;
    return value;
}

// --eye-filter's R,G,B: three numbers from 0 to 1.
Colour parseFilter(const std::string& text) {
    Colour filter;
    std::size_t at = 0;
    for (int c = 0; c < 3; ++c) {
        const std::size_t end = c < 2 ? text.find(',', at) : text.size();
        const std::optional<double> value =
            end == std::string::npos ? std::nullopt
                                     : decimalNumber(std::string_view(text).substr(at, end - at));
        if (!value || !(*value >= 0 && *value <= 1))
            throw UsageError("--eye-filter: expected R,G,B, three numbers from 0 to 1, found \"" +
                             excerpt(text) + "\"");
        filter[c] = float(*value);
        at = end + 1;
    }
    return filter;
}

} // namespace

std::vector<std::string> outputNameWarnings(const std::string& output) {
    if (formatNamedBy(output) || std::filesystem::path(output).extension().empty())
        return {};
    return {excerpt(output, kQuotedPath) + " is written as a PNG (illum writes .png and .exr)"};
}

// --timeout's value: CLI11's PositiveNumber names a range up to a double's largest, in full.
CLI::Validator positiveSeconds() {
    return CLI::Validator(
        [](std::string& text) {
            const std::optional<double> seconds = decimalNumber(text);
            return seconds && *seconds > 0
                       ? std::string()
                       : std::string("expected a positive, finite number of seconds");
        },
        "SECONDS");
}

// An integer flag's value from min to max, in decimal digits alone (a leading - where negative),
// as a scene file's integers: CLI11's own conversion (strtoll of base 0) took 0x10 as 16, 010 as
// 8 and +100 as 100, and its Range said a non-integer such as 1e2 was "not in range".
CLI::Validator wholeNumber(std::int64_t min, std::int64_t max) {
    return CLI::Validator(
        [min, max](std::string& text) {
            const std::size_t sign = !text.empty() && text[0] == '-' ? 1 : 0;
            if (text.size() == sign ||
                text.find_first_not_of("0123456789", sign) != std::string::npos)
                return "expected a whole number, found \"" + excerpt(text) + "\"";
            std::int64_t value = 0;
            const auto [end, error] =
                std::from_chars(text.data(), text.data() + text.size(), value);
            if (error != std::errc() || value < min || value > max)
                return "Value " + excerpt(text) + " not in range " + std::to_string(min) + " to " +
                       std::to_string(max);
            text = std::to_string(value); // without leading zeros, which strtoll reads as octal
            return std::string();
        },
        "INT in [" + std::to_string(min) + " - " + std::to_string(max) + "]");
}

void addSceneFlags(CLI::App* command, SceneFlags& flags, bool withHsr, bool withOutput) {
    command->add_option("scene", flags.scene, "Scene file (JSON)")->required();
    if (withOutput)
        command
            ->add_option("-o,--output", flags.output,
                         "Output image: PNG, or OpenEXR (linear, untoned) for a name ending .exr")
            ->required();
    const Limits defaults;
    // The range checked here is the scan-line's; the others' smaller one is checked on the scene.
    // compare has no --hsr: there the scan-line algorithm's render alone goes beyond.
    const std::string sides = " (up to " + std::to_string(defaults.maxImageSide) + ", or " +
                              std::to_string(defaults.maxStreamedImageSide) +
                              (withHsr ? " with --hsr scanline)" : " by the scanline algorithm)");
    command->add_option("--width", flags.width, "Image width in pixels" + sides)
        ->transform(wholeNumber(1, defaults.maxStreamedImageSide));
    command->add_option("--height", flags.height, "Image height in pixels" + sides)
        ->transform(wholeNumber(1, defaults.maxStreamedImageSide));
    if (withHsr)
        command->add_option("--hsr", flags.hsr, "Hidden-surface algorithm")
            ->check(CLI::IsMember(keys(kHsrNames)));
    command
        ->add_option("--shading", flags.shading,
                     "Shading mode, for every object (an object's own \"shading\" included)")
        ->check(CLI::IsMember(keys(kShadingNames)));
    command
        ->add_option("--specular", flags.specular,
                     "Specular model, for every material (its own \"specular\" included): "
                     "phong (R.V)^n, blinn (N.H)^n, fast t/(n-nt+t)")
        ->check(CLI::IsMember(keys(kSpecularNames)));
    command
        ->add_option("--tone", flags.tone,
                     "Tone: clamp, or normalize (divide by the image's largest value)")
        ->check(CLI::IsMember(keys(kToneNames)));
    command->add_option("--shadows", flags.shadows, "Shadows")
        ->check(CLI::IsMember(keys(kShadowNames)));
    command
        ->add_option("--eye-filter", flags.eyeFilter,
                     "The eye's filter: R,G,B from 0 to 1, times the light arriving, before tone")
        ->type_name("R,G,B");
    command
        ->add_option("--vision", flags.vision,
                     withHsr ? "Colour vision: normal, protanopia, deuteranopia, tritanopia, "
                               "achromatopsia, or protanomaly, deuteranomaly, tritanomaly with "
                               ":SEVERITY from 0 to 1"
                             : "Instead of the algorithms, the render as each vision sees it: "
                               "all, or a comma-separated list of NAME[:SEVERITY]")
        ->type_name(withHsr ? "NAME[:SEVERITY]" : "all|LIST");
    command
        ->add_option("--vision-model", flags.visionModel,
                     "How a dichromacy is simulated: machado (Machado et al. 2009) or brettel "
                     "(Brettel et al. 1997)")
        ->check(CLI::IsMember(keys(kVisionModelNames)));
    if (withHsr && withOutput)
        command
            ->add_option("--passes", flags.passes,
                         "Per-term images besides the beauty (OUT.NAME.png, or layers of one "
                         "EXR): all, or a list of emissive, ambient, diffuse[:LIGHT], "
                         "specular[:LIGHT], reflection, refraction, background, fog_light, "
                         "shadow[:LIGHT], fog, depth, normal, albedo, object")
            ->type_name("all|LIST");
    else if (!withHsr)
        command
            ->add_option("--passes", flags.passes,
                         "Instead of the algorithms, the per-term images side by side with the "
                         "beauty, each labelled with its formula: all (no value), or a list")
            ->type_name("[all|LIST]")
            ->expected(0, 1)
            ->default_str("all");
    if (withHsr)
        command
            ->add_option("--gi", flags.gi,
                         withOutput
                             ? "Global illumination: none (the local model), radiosity "
                               "(progressive refinement over patches, hemicubes drawn by the "
                               "z-buffer, the solution shown through --hsr), or path (Monte Carlo "
                               "path tracing through the ray caster's BVH, whatever --hsr says)"
                             : "Global illumination: explain shows the local model's equation, so "
                               "none only (over a scene's radiosity or path)")
            ->check(CLI::IsMember(keys(kGiNames)));
    if (withHsr && withOutput)
        command
            ->add_option("--time-limit", flags.timeLimit,
                         "Path tracing: stop at the whole number of samples per pixel reached "
                         "in this many seconds of tracing (at least one; the clock starts after "
                         "the BVH is built), and say how many")
            ->check(positiveSeconds());
    // compare renders the local model in every panel, so its samples stop at the local model's.
    const std::string most = std::to_string(defaults.maxSamples);
    command
        ->add_option("--samples", flags.samples,
                     withHsr ? "Samples per pixel (up to " + most + ", or " +
                                   std::to_string(defaults.maxPathSamples) + " with --gi path)"
                             : "Samples per pixel (up to " + most + ")")
        ->transform(wholeNumber(1, withHsr ? defaults.maxPathSamples : defaults.maxSamples));
    command->add_option("--threads", flags.threads, "Threads (0: one per core)")
        ->transform(wholeNumber(0, 1024));
    command->add_flag("--stats", flags.stats,
                      "Print what the pipeline did and how long each stage took");
    // The limits (docs/robustness.md). Upper ends: triangle ids hold 65536 chunks of 8192 in 32
    // bits; nlohmann and the duplicate-key scan recurse once per nesting level.
    command->add_option("--max-memory", flags.maxMemoryMiB, "Largest estimated memory, MiB")
        ->default_str(std::to_string(defaults.maxMemoryBytes / kMiB))
        ->transform(wholeNumber(1, 1 << 24));
    command->add_option("--max-triangles", flags.limits.maxTriangles, "Most triangles in a scene")
        ->capture_default_str()
        ->transform(wholeNumber(1, 500'000'000));
    command->add_option("--max-lights", flags.limits.maxLights, "Most lights in a scene")
        ->capture_default_str()
        ->transform(wholeNumber(1, 1'000'000));
    command
        ->add_option("--max-patches", flags.limits.maxPatches,
                     "Most radiosity patches (each draws a hemicube and holds a row of form "
                     "factors)")
        ->capture_default_str()
        ->transform(wholeNumber(1, 1'000'000));
    command->add_option("--max-file-size", flags.maxFileMiB, "Largest scene or OBJ file, MiB")
        ->default_str(std::to_string(defaults.maxFileBytes / kMiB))
        ->transform(wholeNumber(1, 1 << 20));
    // One folder an occurrence, so that the scene after it is not taken for a second.
    command
        ->add_option("--allow-path", flags.limits.allowedFolders,
                     "Also read meshes from this folder and below (repeatable); by default only "
                     "the scene's folder and below")
        ->check(CLI::ExistingDirectory)
        ->allow_extra_args(false);
    command->add_option("--max-json-depth", flags.limits.maxJsonDepth, "Deepest nesting in a scene")
        ->capture_default_str()
        ->transform(wholeNumber(1, 4096));
}

Limits limitsOf(const SceneFlags& flags) {
    Limits limits = flags.limits;
    if (flags.maxMemoryMiB)
        limits.maxMemoryBytes = *flags.maxMemoryMiB * kMiB;
    if (flags.maxFileMiB)
        limits.maxFileBytes = *flags.maxFileMiB * kMiB;
    return limits;
}

SceneFile loadFor(const SceneFlags& flags, bool oneVision) {
    std::error_code error;
    const bool output = !flags.output.empty(); // explain writes none
    if (output && std::filesystem::equivalent(flags.scene, flags.output, error))
        throw UsageError("the output " + excerpt(flags.output, kQuotedPath) +
                         " is the scene file itself");
    // Before the scene is read: a typo in the output's folder or a flag should not wait for it.
    if (output)
        checkOutputPath(flags.output);
    const std::optional<Colour> filter =
        flags.eyeFilter ? std::optional(parseFilter(*flags.eyeFilter)) : std::nullopt;
    const bool visionFlag = flags.vision && oneVision;
    if (visionFlag && *flags.vision == "all")
        throw UsageError("--vision all is for illum compare; render takes one vision, "
                         "NAME[:SEVERITY]");
    const Eye vision = visionFlag ? parseVision(*flags.vision) : Eye();
    // render's list and compare's alike (compare's bare --passes is "all"): '' is refused.
    bool allPasses = false;
    const std::vector<Pass> passes =
        flags.passes ? parsePassList(*flags.passes, allPasses) : std::vector<Pass>();
    SceneFile file = loadScene(flags.scene, limitsOf(flags));
    if (output)
        checkNotAnInput(file.scene.inputs, flags.output, "the output");
    printWarnings(file.scene.warnings);
    if (output)
        printWarnings(outputNameWarnings(flags.output));
    RenderOptions& options = file.options;
    if (flags.width) {
        options.width = *flags.width;
        options.widthAt = {};
    }
    if (flags.height) {
        options.height = *flags.height;
        options.heightAt = {};
    }
    if (flags.samples) {
        options.samples = *flags.samples;
        options.samplesAt = {};
    }
    if (flags.threads)
        options.threads = *flags.threads;
    override(flags.hsr, kHsrNames, options.hsr);
    override(flags.gi, kGiNames, options.gi);
    if (flags.gi)
        options.giAt = {};
    if (flags.timeLimit)
        options.timeLimit = *flags.timeLimit;
    // A flag is for the whole scene: it wins over the file's defaults and over what an object
    // or a material sets for itself.
    override(flags.shading, kShadingNames, options.shading);
    if (flags.shading)
        for (Mesh& mesh : file.scene.meshes)
            mesh.shading.reset();
    override(flags.specular, kSpecularNames, options.specular);
    if (flags.specular)
        for (Material& material : file.scene.materials)
            material.specular.reset();
    override(flags.tone, kToneNames, options.tone);
    override(flags.shadows, kShadowNames, options.shadows);
    if (flags.shadows && options.gi == Gi::Path)
        printWarnings({"--shadows is the local model's; --gi path finds shadows by its own rays to "
                       "the lights"});
    Eye& eye = options.eye;
    if (filter)
        eye.filter = *filter;
    if (visionFlag) {
        eye.vision = vision.vision;
        eye.severity = vision.severity;
    }
    override(flags.visionModel, kVisionModelNames, eye.model);
    if (flags.passes) {
        options.passes = passes;
        options.allPasses = allPasses;
        options.passesAt = {};
        for (const Pass& pass : options.passes)
            if (const std::string problem = passLightProblem(pass, file.scene.lights);
                !problem.empty())
                throw UsageError("--passes: " + problem);
    }
    if (visionFlag || (flags.visionModel && oneVision))
        checkEye(eye);
    printWarnings(rayTreeWarnings(file.scene, options)); // now: the render may never report
    return file;
}

Eye parseVision(const std::string& entry, Eye eye) {
    const std::size_t colon = entry.find(':');
    const std::string name = entry.substr(0, colon);
    bool known = false;
    for (const auto& [n, vision] : kVisionNames)
        if (n == name) {
            eye.vision = vision;
            known = true;
        }
    if (!known) {
        std::string choices;
        for (const auto& [n, vision] : kVisionNames)
            choices += (choices.empty() ? "" : ", ") + n;
        throw UsageError("--vision: unknown vision \"" + excerpt(name) + "\"; expected one of " +
                         choices);
    }
    eye.severity.reset();
    if (colon != std::string::npos) {
        const std::string text = entry.substr(colon + 1);
        const std::optional<double> severity = decimalNumber(text);
        if (!severity || !(*severity >= 0 && *severity <= 1))
            throw UsageError("--vision: the severity \"" + excerpt(text) +
                             "\" is not a number from 0 to 1");
        eye.severity = float(*severity);
    }
    return eye;
}

void checkEye(const Eye& eye) {
    if (const EyeProblem problem = eyeProblem(eye); !problem.message.empty())
        throw UsageError("--" + std::string(problem.key == "model" ? "vision-model" : "vision") +
                         ": " + problem.message);
}

std::string stoppedByTimeout(double timeout, const std::string& output) {
    char seconds[32];
    std::snprintf(seconds, sizeof seconds, "%g", timeout);
    return "the render took more than --timeout " + std::string(seconds) +
           " seconds and was stopped; " + output + " was not written";
}

std::string resultOf(const Measured& run, double timeout, const std::string& output) {
    if (run.timedOut)
        throw std::runtime_error(stoppedByTimeout(timeout, output));
    if (run.inputError)
        throw UsageError(run.result);
    if (!run.ok)
        throw std::runtime_error(run.result);
    return run.result;
}

void printWarnings(const std::vector<std::string>& warnings) {
    for (const std::string& warning : warnings)
        std::fprintf(stderr, "illum: warning: %s\n", warning.c_str());
}

} // namespace illum::cli
