#include "commands.h"

#include <cstdio>

#include "report/explain.h"

namespace illum::cli {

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

} // namespace illum::cli
