// The illum command line: flags -> library call -> exit code; nothing else.
// Exit 0 on success, 2 on bad usage or bad input, 1 on any other failure.
#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <unistd.h>

#include "core/error.h"
#include "core/isa.h"
#include "core/measure.h"
#include "illum.h"
#include "image/image_writer.h"
#include "render_passes.h"
#include "report/compare.h"
#include "report/explain.h"
#include "report/passes_sheet.h"
#include "report/scaling.h"
#include "report/vision_sheet.h"

namespace {

using namespace illum;

/// The flags that override a scene's settings, shared by render and compare.
struct SceneFlags {
    std::string scene, output;
    std::optional<int> width, height, samples, threads;
    std::optional<std::string> hsr, shading, specular, shadows, tone, gi;
    std::optional<double> timeLimit;
    std::optional<std::string> eyeFilter, vision, visionModel, passes;
    bool stats = false, quiet = false;
    bool giSheet = false; // compare --gi: the illumination methods side by side
    std::optional<std::uint64_t> maxMemoryMiB, maxFileMiB;
    Limits limits;
};

// --timeout's value: CLI11's PositiveNumber names a range up to a double's largest, in full.
const CLI::Validator kSeconds(
    [](std::string& text) {
        char* end = nullptr;
        const double seconds = std::strtod(text.c_str(), &end);
        return end != text.c_str() && *end == '\0' && seconds > 0 && std::isfinite(seconds)
                   ? std::string()
                   : std::string("expected a positive number of seconds");
    },
    "SECONDS");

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

void addSceneFlags(CLI::App* command, SceneFlags& flags, bool withHsr, bool withOutput = true) {
    command->add_option("scene", flags.scene, "Scene file (JSON)")->required();
    if (withOutput)
        command
            ->add_option("-o,--output", flags.output,
                         "Output image: PNG, or OpenEXR (linear, untoned) for a name ending .exr")
            ->required();
    const Limits defaults;
    // The range checked here is the scan-line's; the others' smaller one is checked on the scene.
    const std::string sides = " (up to " + std::to_string(defaults.maxImageSide) + ", or " +
                              std::to_string(defaults.maxStreamedImageSide) +
                              " with --hsr scanline)";
    command->add_option("--width", flags.width, "Image width in pixels" + sides)
        ->check(CLI::Range(1, defaults.maxStreamedImageSide));
    command->add_option("--height", flags.height, "Image height in pixels" + sides)
        ->check(CLI::Range(1, defaults.maxStreamedImageSide));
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
            ->type_name("all|LIST")
            ->check([](const std::string& list) {
                return list.empty() ? std::string("expected all, or a list of passes") : "";
            });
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
            ->check(kSeconds);
    command
        ->add_option("--samples", flags.samples,
                     "Samples per pixel (up to " + std::to_string(defaults.maxSamples) + ", or " +
                         std::to_string(defaults.maxPathSamples) + " with --gi path)")
        ->check(CLI::Range(1, defaults.maxPathSamples));
    command->add_option("--threads", flags.threads, "Threads (0: one per core)")
        ->check(CLI::Range(0, 1024));
    command->add_flag("--stats", flags.stats,
                      "Print what the pipeline did and how long each stage took");
    // The limits (docs/robustness.md). Upper ends: triangle ids hold 65536 chunks of 8192 in 32
    // bits; nlohmann and the duplicate-key scan recurse once per nesting level.
    command->add_option("--max-memory", flags.maxMemoryMiB, "Largest estimated memory, MiB")
        ->default_str(std::to_string(defaults.maxMemoryBytes / kMiB))
        ->check(CLI::Range(1, 1 << 24));
    command->add_option("--max-triangles", flags.limits.maxTriangles, "Most triangles in a scene")
        ->capture_default_str()
        ->check(CLI::Range(1, 500'000'000));
    command->add_option("--max-lights", flags.limits.maxLights, "Most lights in a scene")
        ->capture_default_str()
        ->check(CLI::Range(1, 1'000'000));
    command
        ->add_option("--max-patches", flags.limits.maxPatches,
                     "Most radiosity patches (each draws a hemicube and holds a row of form "
                     "factors)")
        ->capture_default_str()
        ->check(CLI::Range(1, 1'000'000));
    command->add_option("--max-file-size", flags.maxFileMiB, "Largest scene or OBJ file, MiB")
        ->default_str(std::to_string(defaults.maxFileBytes / kMiB))
        ->check(CLI::Range(1, 1 << 20));
    // One folder an occurrence, so that the scene after it is not taken for a second.
    command
        ->add_option("--allow-path", flags.limits.allowedFolders,
                     "Also read meshes from this folder and below (repeatable); by default only "
                     "the scene's folder and below")
        ->check(CLI::ExistingDirectory)
        ->allow_extra_args(false);
    command->add_option("--max-json-depth", flags.limits.maxJsonDepth, "Deepest nesting in a scene")
        ->capture_default_str()
        ->check(CLI::Range(1, 4096));
}

// --eye-filter's R,G,B: three numbers from 0 to 1.
Colour parseFilter(const std::string& text) {
    Colour filter;
    const char* at = text.c_str();
    for (int c = 0; c < 3; ++c) {
        char* end = nullptr;
        const double value = std::strtod(at, &end);
        if (end == at || !(value >= 0 && value <= 1) || *end != (c < 2 ? ',' : '\0'))
            throw UsageError("--eye-filter: expected R,G,B, three numbers from 0 to 1, found \"" +
                             excerpt(text) + "\"");
        filter[c] = float(value);
        at = end + 1;
    }
    return filter;
}

// One --vision entry, NAME[:SEVERITY], into `eye` (vision and severity; the rest is kept).
Eye parseVision(const std::string& entry, Eye eye = {}) {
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
        char* end = nullptr;
        const double severity = std::strtod(text.c_str(), &end);
        if (text.empty() || *end != '\0' || !(severity >= 0 && severity <= 1))
            throw UsageError("--vision: the severity \"" + excerpt(text) +
                             "\" is not a number from 0 to 1");
        eye.severity = float(severity);
    }
    return eye;
}

void checkEye(const Eye& eye) {
    if (const EyeProblem problem = eyeProblem(eye); !problem.message.empty())
        throw UsageError("--" + std::string(problem.key == "model" ? "vision-model" : "vision") +
                         ": " + problem.message);
}

void printWarnings(const std::vector<std::string>& warnings) {
    for (const std::string& warning : warnings)
        std::fprintf(stderr, "illum: warning: %s\n", warning.c_str());
}

Limits limitsOf(const SceneFlags& flags) {
    Limits limits = flags.limits;
    if (flags.maxMemoryMiB)
        limits.maxMemoryBytes = *flags.maxMemoryMiB * kMiB;
    if (flags.maxFileMiB)
        limits.maxFileBytes = *flags.maxFileMiB * kMiB;
    return limits;
}

// An output whose name ends in neither .png nor .exr is written as a PNG (formatOf): said where
// the name has some other extension, which a reader would take for the file's format.
std::vector<std::string> outputNameWarnings(const std::string& output) {
    if (formatNamedBy(output) || std::filesystem::path(output).extension().empty())
        return {};
    return {excerpt(output, kQuotedPath) + " is written as a PNG (illum writes .png and .exr)"};
}

// The scene and its render settings, the flags overriding the file (--vision too, unless it is
// compare's list of visions).
SceneFile loadFor(const SceneFlags& flags, bool oneVision = true) {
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
    SceneFile file = loadScene(flags.scene, limitsOf(flags));
    for (const std::string& input : file.scene.inputs)
        if (output && std::filesystem::equivalent(input, flags.output, error))
            throw UsageError("the output " + excerpt(flags.output, kQuotedPath) +
                             " is one of the scene's inputs (" + excerpt(input, kQuotedPath) + ")");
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
    Eye& eye = options.eye;
    if (filter)
        eye.filter = *filter;
    if (visionFlag) {
        eye.vision = vision.vision;
        eye.severity = vision.severity;
    }
    override(flags.visionModel, kVisionModelNames, eye.model);
    if (flags.passes) {
        options.passes =
            parsePassList(flags.passes->empty() ? "all" : *flags.passes, options.allPasses);
        for (const Pass& pass : options.passes)
            if (const std::string problem = passLightProblem(pass, file.scene.lights.size());
                !problem.empty())
                throw UsageError("--passes: " + problem);
    }
    if (visionFlag || (flags.visionModel && oneVision))
        checkEye(eye);
    return file;
}

// Loads and renders; returns what --stats prints.
std::string renderNow(const SceneFlags& flags) {
    auto [scene, options] = loadFor(flags);
    // The line is for a person watching: on a terminal only, and not with --quiet.
    std::optional<ProgressLine> progress;
    if (!flags.quiet && ::isatty(STDERR_FILENO))
        options.progress = &progress.emplace(stderr);
    Stats stats;
    renderToFile(scene, options, flags.output, stats, limitsOf(flags));
    if (progress)
        progress->finish();
    printWarnings(stats.warnings);
    for (const std::string& note : stats.notes)
        std::fprintf(stderr, "illum: %s\n", note.c_str());
    return flags.stats ? stats.report() : "";
}

int renderCommand(const SceneFlags& flags, std::optional<double> timeout) {
    if (!timeout) {
        std::printf("%s", renderNow(flags).c_str());
        return 0;
    }
    // Loading and rendering run in a child process that is killed on time, as compare runs each
    // algorithm; a killed render leaves the output as it was (the PNG has no name until whole).
    Measured run = measureInChild([&] { return renderNow(flags); }, *timeout);
    if (run.timedOut) {
        char seconds[32];
        std::snprintf(seconds, sizeof seconds, "%g", *timeout);
        throw std::runtime_error("the render took more than --timeout " + std::string(seconds) +
                                 " seconds and was stopped; " + flags.output + " was not written");
    }
    if (run.inputError)
        throw UsageError(run.result); // the child's message, location and all
    if (!run.ok)
        throw std::runtime_error(run.result);
    std::printf("%s", run.result.c_str());
    return 0;
}

// compare --vision: one render (the scene's algorithm), as each vision in the list sees it.
int compareVisions(const SceneFlags& flags, double timeout) {
    const auto [scene, options] = loadFor(flags, false);
    std::vector<Eye> eyes;
    if (*flags.vision == "all") {
        eyes = everyVision(options.eye);
    } else {
        std::stringstream list(*flags.vision);
        for (std::string entry; std::getline(list, entry, ',');) {
            Eye eye = parseVision(entry, options.eye);
            if (!brettelSimulates(eye.vision))
                eye.model = VisionModel::Machado; // --vision-model is for the dichromacies
            checkEye(eye);
            eyes.push_back(eye);
        }
        if (eyes.empty())
            throw UsageError("--vision: expected all, or a comma-separated list of visions");
    }
    RenderOptions normal = options;
    normal.eye = Eye();
    normal.eye.filter = options.eye.filter;
    const AlgorithmRun run =
        runAlgorithms(scene, normal, {normal.hsr}, timeout, limitsOf(flags)).front();
    if (!run.ok && run.usersMistake)
        throw UsageError(run.error);
    if (!run.ok)
        throw std::runtime_error(run.error);
    printWarnings(run.warnings);
    std::printf("%-14s %10.1f ms, seen by %zu visions\n", nameOf(kHsrNames, run.hsr).c_str(),
                run.ms, eyes.size());
    writeImage(visionSheet(run.image, eyes), flags.output, options.display);
    return 0;
}

// compare --passes: one render (the scene's algorithm) beside each of its terms, labelled.
int comparePasses(const SceneFlags& flags) {
    const auto [scene, options] = loadFor(flags);
    Stats stats;
    const PassRender render = renderPasses(scene, options, stats, limitsOf(flags));
    printWarnings(stats.warnings);
    std::printf("%-14s %zu passes\n", nameOf(kHsrNames, options.hsr).c_str(), render.passes.size());
    writeImage(passesSheet(render, options), flags.output, options.display);
    return 0;
}

// compare --gi: the local model and each global illumination method, side by side, labelled.
int compareIllumination(const SceneFlags& flags, double timeout) {
    const auto [scene, options] = loadFor(flags);
    std::vector<Gi> methods;
    std::vector<AlgorithmRun> runs;
    for (const auto& [name, gi] : kGiNames) {
        RenderOptions o = options;
        o.gi = gi;
        methods.push_back(gi);
        const AlgorithmRun& run = runs.emplace_back(runOnce(scene, o, timeout, limitsOf(flags)));
        if (run.ok)
            std::printf("%-14s %10.1f ms %10.1f MiB peak\n", name.c_str(), run.ms,
                        run.peakBytes / (1 << 20));
        else
            std::printf("%-14s failed: %s\n", name.c_str(), run.error.c_str());
    }
    printWarnings(warningsOf(runs));
    writeImage(giSheet(runs, methods), flags.output, options.display);
    return 0;
}

int compareCommand(const SceneFlags& flags, double timeout) {
    if (int(bool(flags.vision)) + int(bool(flags.passes)) + int(flags.giSheet) > 1)
        throw UsageError("compare takes one of --vision, --passes and --gi");
    if (flags.giSheet)
        return compareIllumination(flags, timeout);
    if (flags.vision)
        return compareVisions(flags, timeout);
    if (flags.passes)
        return comparePasses(flags);
    const auto [scene, options] = loadFor(flags);
    std::vector<Hsr> all;
    for (const auto& [name, hsr] : kHsrNames)
        all.push_back(hsr);
    std::vector<AlgorithmRun> runs = runAlgorithms(scene, options, all, timeout, limitsOf(flags));
    for (const AlgorithmRun& run : runs) {
        if (run.ok)
            std::printf("%-14s %10.1f ms %10.1f MiB peak %8ld pixels differ from zbuffer\n",
                        nameOf(kHsrNames, run.hsr).c_str(), run.ms, run.peakBytes / (1 << 20),
                        run.fromZBuffer.differingPixels);
        else
            std::printf("%-14s failed: %s\n", nameOf(kHsrNames, run.hsr).c_str(),
                        run.error.c_str());
    }
    printWarnings(warningsOf(runs));
    writeImage(compareSheet(runs), flags.output, options.display);
    return 0;
}

// explain X Y: the equation at one pixel, as the chosen algorithm and shading mode computed it.
int explainCommand(const SceneFlags& flags, int x, int y, bool json) {
    const auto [scene, options] = loadFor(flags);
    Stats stats;
    const Explanation explanation = explain(scene, options, {{x, y}}, stats, limitsOf(flags));
    printWarnings(stats.warnings);
    const std::string text =
        json ? explanationJson(scene, explanation) : explanationText(scene, explanation);
    std::fwrite(text.data(), 1, text.size(), stdout);
    return 0;
}

int benchCommand(const ScalingOptions& options, const std::string& hsrList, const std::string& plot,
                 const std::string& table) {
    // Before the study, which takes minutes: a typo in a folder should not wait for it.
    for (const std::string& output : {plot, table})
        if (!output.empty())
            checkOutputPath(output);
    ScalingOptions o = options;
    if (hsrList != "all") {
        o.algorithms.clear();
        std::stringstream list(hsrList);
        for (std::string name; std::getline(list, name, ',');) {
            bool known = false;
            for (const auto& [n, hsr] : kHsrNames)
                if (n == name) {
                    o.algorithms.push_back(hsr);
                    known = true;
                }
            if (!known)
                throw UsageError("--hsr: unknown algorithm \"" + excerpt(name) + "\"");
        }
    }
    ScalingStudy study = runScalingStudy(o, [](const std::string& line) {
        std::printf("%s\n", line.c_str());
        std::fflush(stdout);
    });
    std::string markdown = scalingTable(study);
    std::printf("\n%s", markdown.c_str());
    if (!table.empty()) {
        std::ofstream out(table);
        out << markdown;
        if (!out)
            throw std::runtime_error("cannot write " + excerpt(table, kQuotedPath));
    }
    if (!plot.empty())
        writeImage(scalingPlot(study), plot);
    return 0;
}

// A usage error from CLI11 as one line: each argument it quotes shortened as every message
// quotes a token (an argument may be 128 KiB), and where to read the usage: the named
// subcommand's help, or the program's.
std::string usageMessage(const CLI::ParseError& e, const CLI::App& app, int argc, char** argv) {
    std::string message = e.what();
    for (int i = 1; i < argc; ++i) {
        const std::string argument = argv[i], shown = excerpt(argument);
        if (argument.empty() || shown == argument)
            continue;
        for (std::size_t at = message.find(argument); at != std::string::npos;
             at = message.find(argument, at + shown.size()))
            message.replace(at, argument.size(), shown);
    }
    const CLI::App* sub = app.get_subcommands().empty() ? nullptr : app.get_subcommands().front();
    const std::string help = sub ? "illum " + sub->get_name() + " --help" : "illum --help";
    return printable(message) + "; run '" + help + "' for usage";
}

} // namespace

int main(int argc, char** argv) {
    // The library ignores an ILLUM_ISA that names no instruction set (core/isa.h); say so.
    if (const char* cap = std::getenv("ILLUM_ISA"); cap && !cappedIsa(Isa::Baseline, cap))
        printWarnings(
            {"ILLUM_ISA=" + excerpt(cap) + " names no instruction set (baseline, avx2): ignored"});
    CLI::App app{"illum: a software renderer of the classic local illumination model and "
                 "hidden-surface algorithms.",
                 "illum"};
    app.set_version_flag("--version", std::string("illum ") + kVersion);
    app.require_subcommand(1);

    SceneFlags renderFlags;
    std::optional<double> renderTimeout;
    CLI::App* render = app.add_subcommand("render", "Render a JSON scene to a PNG image");
    addSceneFlags(render, renderFlags, true);
    render
        ->add_option("--timeout", renderTimeout,
                     "Seconds loading and rendering may take; then exit 1, the output untouched")
        ->check(kSeconds);
    render->add_flag("--quiet", renderFlags.quiet,
                     "No progress line (a long render on a terminal shows one on stderr)");

    SceneFlags compareFlags;
    double timeout = 300;
    CLI::App* compare = app.add_subcommand(
        "compare",
        "Render a scene with every hidden-surface algorithm; write a labelled contact sheet");
    addSceneFlags(compare, compareFlags, false);
    compare->add_option("--timeout", timeout, "Seconds one algorithm may take")->check(kSeconds);
    compare->add_flag("--gi", compareFlags.giSheet,
                      "Instead of the algorithms, the local model and each global illumination "
                      "method side by side (through the scene's --hsr)");

    SceneFlags explainFlags;
    int explainX = 0, explainY = 0;
    bool explainJson = false;
    CLI::App* explainApp = app.add_subcommand(
        "explain", "Print the lighting equation at one pixel, term by term, to its 8-bit value");
    addSceneFlags(explainApp, explainFlags, true, false);
    explainApp->add_option("x", explainX, "Pixel column, 0 at the left")->required();
    explainApp->add_option("y", explainY, "Pixel row, 0 at the top")->required();
    explainApp->add_flag("--json", explainJson, "The same as JSON");

    ScalingOptions scaling;
    std::string hsrList = "all", plot, table;
    CLI::App* bench = app.add_subcommand(
        "bench", "Measure time and peak memory of the algorithms as triangles and pixels grow");
    bench->add_option("--hsr", hsrList, "Algorithms: all, or a comma-separated list");
    bench->add_option("--plot", plot, "Write the plot to this PNG");
    bench->add_option("--table", table, "Write the table (Markdown) to this file");
    bench->add_option("--max-triangles", scaling.maxTriangles, "Largest triangle count")
        ->check(CLI::Range(1000, 10000000));
    bench->add_option("--max-side", scaling.maxSide, "Largest image side")
        ->check(CLI::Range(256, 16384));
    bench->add_option("--timeout", scaling.timeoutSeconds, "Seconds one run may take")
        ->check(kSeconds);
    bench->add_option("--threads", scaling.threads, "Threads (0: one per core)")
        ->check(CLI::Range(0, 1024));

    // CLI11 would call a word that names no subcommand a missing one.
    const std::string first = argc > 1 ? argv[1] : "-";
    if ((first.empty() || first[0] != '-') &&
        app.get_subcommands([&](CLI::App* sub) { return sub->check_name(first); }).empty()) {
        std::fprintf(stderr,
                     "illum: error: unknown subcommand \"%s\"; expected render, compare, "
                     "explain or bench; run 'illum --help' for usage\n",
                     excerpt(argv[1]).c_str());
        return 2;
    }
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        if (e.get_exit_code() == 0)
            return app.exit(e);
        std::fprintf(stderr, "illum: error: %s\n", usageMessage(e, app, argc, argv).c_str());
        return 2;
    }
    try {
        if (render->parsed())
            return renderCommand(renderFlags, renderTimeout);
        if (compare->parsed())
            return compareCommand(compareFlags, timeout);
        if (explainApp->parsed())
            return explainCommand(explainFlags, explainX, explainY, explainJson);
        return benchCommand(scaling, hsrList, plot, table);
    } catch (const InputError& e) {
        std::fprintf(stderr, "illum: error: %s\n", e.what());
        return 2;
    } catch (const UsageError& e) {
        std::fprintf(stderr, "illum: error: %s\n", e.what());
        return 2;
    } catch (const std::bad_alloc&) {
        std::fprintf(stderr, "illum: error: out of memory\n");
        return 1;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "illum: error: %s\n", e.what());
        return 1;
    }
}
