// What the fuzz targets share: small limits, a private folder for the files a target reads,
// and the checks that turn a wrong result (not only a crash) into a finding.
// In: the loaders' results and errors. Out: nothing, or an abort that libFuzzer reports.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

#include "illum.h"
#include "scene/obj_loader.h"

namespace illum::fuzz {

/// Limits small enough that every execution is quick and none waits on a huge but legal input:
/// a fuzzer then finds the inputs that get past a limit, not the ones that merely reach it.
Limits smallLimits();

/// A folder of this process's own, made once, removed at exit, holding tri.obj, tri.mtl,
/// tex.png (a 2 x 2 RGB image) and models/bunny.obj (so that a scene's "mesh" or an OBJ's "mtllib"
/// can name something real).
const std::string& workFolder();

/// The bytes as a string.
inline std::string text(const std::uint8_t* data, std::size_t size) {
    return std::string(reinterpret_cast<const char*>(data), size);
}

/// Aborts unless the scene keeps every promise the renderers rely on: indices in range,
/// finite coordinates, unit normals, materials that exist, options within the limits.
void checkScene(const SceneFile& file, const Limits& limits);
/// The same for an OBJ model on its own.
void checkModel(const ObjModel& model);
/// Aborts unless an InputError is a clear one: a message, and a location that makes sense.
void checkError(const InputError& error);

/// Runs `load`; an InputError or UsageError is the expected answer to a bad input and is only
/// checked. Any other exception escapes, and libFuzzer reports the abort as a crash.
template <class F> void expectOnlyInputErrors(F&& load) {
    try {
        load();
    } catch (const InputError& e) {
        checkError(e);
    } catch (const UsageError& e) {
        ILLUM_CHECK(e.what()[0] != '\0');
    }
}

} // namespace illum::fuzz
