#include "commands.h"

#include <cstdio>
#include <fstream>
#include <sstream>

namespace illum::cli {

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

} // namespace illum::cli
