// The flags render, compare and explain share: what they override in a scene, the limits,
// and the scene they load with those overrides applied.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/measure.h"
#include "illum.h"

namespace CLI {
class App;
class Validator;
} // namespace CLI

namespace illum::cli {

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

/// A flag's value in seconds: a positive, finite number, in decimal.
CLI::Validator positiveSeconds();

/// An integer flag's value: decimal digits (a leading - where negative) from min to max, leading
/// zeros dropped; a transform (CLI::Option::transform), for it rewrites the text.
CLI::Validator wholeNumber(std::int64_t min, std::int64_t max);

/// Adds the scene flags to `command`: --hsr where `withHsr` (compare runs every algorithm), -o
/// where `withOutput` (explain writes nothing); compare's --vision and --passes take lists.
void addSceneFlags(CLI::App* command, SceneFlags& flags, bool withHsr, bool withOutput = true);

/// The limits the flags set, over the defaults.
Limits limitsOf(const SceneFlags& flags);

/// The scene and its render settings, the flags overriding the file (--vision too, unless it is
/// compare's list of visions).
SceneFile loadFor(const SceneFlags& flags, bool oneVision = true);

/// One --vision entry, NAME[:SEVERITY], into `eye` (vision and severity; the rest is kept).
Eye parseVision(const std::string& entry, Eye eye = {});

/// A UsageError naming the flag where `eye` cannot be simulated.
void checkEye(const Eye& eye);

/// Each warning on its own line on stderr.
void printWarnings(const std::vector<std::string>& warnings);

/// What a command killed by --timeout says: "the render took more than --timeout T seconds and was
/// stopped; OUTPUT was not written".
std::string stoppedByTimeout(double timeout, const std::string& output);

/// What a command run in a child killed after `timeout` (measureInChild) returned; throws what it
/// threw (UsageError for the user's mistake, its message, location and all), or
/// stoppedByTimeout's message.
std::string resultOf(const Measured& run, double timeout, const std::string& output);

/// An image output whose name ends in neither .png nor .exr is written as a PNG (formatOf): a
/// warning where the name has some other extension (.jpg, .json), which a reader would take for
/// the file's format.
std::vector<std::string> outputNameWarnings(const std::string& output);

} // namespace illum::cli
