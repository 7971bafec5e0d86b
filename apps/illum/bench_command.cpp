#include "commands.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "core/comma_list.h"

namespace illum::cli {

namespace {

// --hsr's list other than "all": algorithm names separated by commas, each once (commaList).
std::vector<Hsr> algorithmList(const std::string& text) {
    std::string names;
    for (const auto& [name, hsr] : kHsrNames)
        names += (names.empty() ? "" : ", ") + name;
    const auto refuse = [&](const std::string& what) {
        return UsageError("--hsr: " + what + " in \"" + excerpt(text) +
                          "\"; expected all, or a comma-separated list of " + names);
    };
    std::vector<Hsr> out;
    for (const std::string& name : commaList("--hsr", text, names)) {
        const auto known = std::find_if(kHsrNames.begin(), kHsrNames.end(),
                                        [&](const auto& entry) { return entry.first == name; });
        if (known == kHsrNames.end())
            throw refuse("unknown algorithm \"" + excerpt(name) + "\"");
        out.push_back(known->second);
    }
    return out;
}

} // namespace

int benchCommand(const ScalingOptions& options, const std::string& hsrList, const std::string& plot,
                 const std::string& table) {
    // Before the study, which takes minutes: a typo in a folder should not wait for it.
    for (const std::string& output : {plot, table})
        if (!output.empty())
            checkOutputPath(output);
    // Neither file need exist yet: the paths are compared, symbolic links resolved.
    namespace fs = std::filesystem;
    std::error_code plotError, tableError;
    if (!plot.empty() && !table.empty() &&
        fs::weakly_canonical(fs::absolute(plot), plotError) ==
            fs::weakly_canonical(fs::absolute(table), tableError) &&
        !plotError && !tableError)
        throw UsageError("--plot and --table name the same file, " + excerpt(plot, kQuotedPath));
    if (!plot.empty())
        printWarnings(outputNameWarnings(plot));
    ScalingOptions o = options;
    if (hsrList != "all")
        o.algorithms = algorithmList(hsrList);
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
    // As compare's sheet: written whatever failed, and a study of no measurement is a failure.
    if (std::none_of(study.runs.begin(), study.runs.end(),
                     [](const ScalingRun& run) { return run.ok; })) {
        std::fflush(stdout);
        const bool timedOut =
            !study.runs.empty() && std::all_of(study.runs.begin(), study.runs.end(),
                                               [](const ScalingRun& run) { return run.timedOut; });
        std::fprintf(stderr, "illum: error: every run failed (above)%s\n",
                     timedOut ? "; each took more than --timeout" : "");
        return 1;
    }
    return 0;
}

} // namespace illum::cli
