// Limits on what an input may ask for, each checked before the work it bounds is done, so that
// a hostile or mistaken file gets a clear error instead of a crash, a hang or an exhausted machine.
// In: defaults generous for real work, raised by the CLI's --max-* flags. Out: what the loaders
// and render() refuse (InputError at the offending place in a file, UsageError for an option).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace illum {

inline constexpr std::uint64_t kMiB = std::uint64_t(1) << 20;

/// Every resource limit in one place; passed to the loaders and to render(), never global.
struct Limits {
    // Representation limits: fixed, because the rasteriser's fixed-point screen coordinates
    // and the sample patterns are designed for them (docs/robustness.md).
    int maxImageSide = 16384;         // pixels a side, algorithms that hold the whole image
    int maxStreamedImageSide = 65536; // pixels a side, the scan-line algorithm (streams rows)
    int maxSamples = 256;             // per pixel
    // Per pixel under --gi path, which accumulates them one at a time (its memory does not grow
    // with them; its time does, linearly: --time-limit bounds it).
    int maxPathSamples = 65536;

    // Resource limits: raised with --max-memory, --max-triangles, --max-lights,
    // --max-patches, --max-file-size, --max-json-depth.
    std::uint64_t maxMemoryBytes = 8192 * kMiB; // a render's estimated peak, before allocating
    std::uint64_t maxTriangles = 100'000'000;   // in the whole scene
    std::uint64_t maxLights = 1024;             // every light costs every shaded sample
    std::uint64_t maxPatches = 16384; // radiosity: each draws a hemicube of all, and holds a row
    std::uint64_t maxFileBytes = 1024 * kMiB; // each scene or OBJ file
    int maxJsonDepth = 64;                    // nlohmann copies and dumps recursively
    std::uint64_t maxMtlBytes = 64 * kMiB;    // each MTL file; a larger one is ignored, warned

    // Where a scene may read: its mesh files must lie in the scene's folder or below, or in one
    // of these folders or below (--allow-path), links and dot-dots resolved.
    std::vector<std::string> allowedFolders;
};

// Number limits, fixed because a float carries them through the renderer.
/// The largest magnitude of a number in a scene and of a world coordinate after an object's
/// transform: a product of three (a cross product's squared length, a ray-triangle determinant)
/// stays within a float.
inline constexpr double kLargestCoordinate = 1e12;
/// The smallest length a scene may give (the camera's near, a primitive's radius or size), the
/// reciprocal of the largest: a product of three stays a normal float (1e-36 > 1.2e-38), and
/// 1 / near stays far within one.
inline constexpr double kSmallestLength = 1 / kLargestCoordinate;
/// The largest colour or reflectance channel (scene or MTL): reflectance x light x colour,
/// summed over a million lights, stays within a float.
inline constexpr double kBrightest = 1e9;

/// A size as the limit flags take it: "64 MiB", or "1000 bytes" where it is not whole MiB.
inline std::string formatBytes(std::uint64_t bytes) {
    return bytes % kMiB == 0 ? std::to_string(bytes / kMiB) + " MiB"
                             : std::to_string(bytes) + " bytes";
}

} // namespace illum
