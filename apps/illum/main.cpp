// The illum command line: flags -> library call -> exit code; nothing else.
// Exit 0 on success, 2 on bad usage or bad input, 1 on any other failure.

#include <CLI/CLI.hpp>
#include <cstdio>
#include <cstdlib>

#include "commands.h"
#include "core/isa.h"

namespace {

using namespace illum;
using namespace illum::cli;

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
        ->check(positiveSeconds());
    render->add_flag("--quiet", renderFlags.quiet,
                     "No progress line (a long render on a terminal shows one on stderr)");

    SceneFlags compareFlags;
    double timeout = 300;
    CLI::App* compare = app.add_subcommand(
        "compare",
        "Render a scene with every hidden-surface algorithm; write a labelled contact sheet");
    addSceneFlags(compare, compareFlags, false);
    compare->add_option("--timeout", timeout, "Seconds one algorithm may take")
        ->check(positiveSeconds());
    compare->add_flag("--gi", compareFlags.giSheet,
                      "Instead of the algorithms, the local model and each global illumination "
                      "method side by side (through the scene's \"hsr\")");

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
        ->transform(wholeNumber(1000, 10000000));
    bench->add_option("--max-side", scaling.maxSide, "Largest image side")
        ->transform(wholeNumber(256, 16384));
    bench->add_option("--timeout", scaling.timeoutSeconds, "Seconds one run may take")
        ->check(positiveSeconds());
    bench->add_option("--threads", scaling.threads, "Threads (0: one per core)")
        ->transform(wholeNumber(0, 1024));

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
