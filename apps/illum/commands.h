// The subcommands: each loads what it needs, runs the library and prints or writes the result;
// each returns the exit code, or throws (InputError and UsageError: status 2).
#pragma once

#include <optional>
#include <string>

#include "report/scaling.h"
#include "scene_flags.h"

namespace illum::cli {

/// illum render: the scene to -o, in a child process killed after `timeout` where one is given.
int renderCommand(const SceneFlags& flags, std::optional<double> timeout);

/// illum compare: every algorithm side by side, or (--vision, --passes, --gi) one render as
/// each vision sees it, beside each of its terms, or with each global illumination method.
int compareCommand(const SceneFlags& flags, double timeout);

/// illum explain X Y: the equation at one pixel, as the chosen algorithm and shading computed it.
int explainCommand(const SceneFlags& flags, int x, int y, bool json);

/// illum bench: time and peak memory of the algorithms in `hsrList` as triangles and pixels grow.
int benchCommand(const ScalingOptions& options, const std::string& hsrList, const std::string& plot,
                 const std::string& table);

} // namespace illum::cli
