// What loading a mesh file may cost, checked before it is spent: the memory against
// --max-memory, the triangles against --max-triangles. Every model reader (OBJ, PLY, glTF)
// refuses a file the same way, with the same words.
// In: a file's path, what loading it would take, and what the scene holds already. Out: nothing,
// or an InputError naming the flag that raises the limit.
#pragma once

#include <cstdint>
#include <string>

#include "core/limits.h"

namespace illum {

/// Refuses a load that would take `bytes`, with the scene's `bytesBefore`, beyond
/// limits.maxMemoryBytes; `estimate` ("about ", "at least ") says how `bytes` was found.
void checkLoadMemory(const std::string& path, std::uint64_t bytes, std::uint64_t bytesBefore,
                     const Limits& limits, const char* estimate);

/// A model file's bytes, read whole once what reading it holds (`copies` times its size, its
/// text growing) is checked against the limit with the scene's `bytesBefore`.
std::string readModelFile(const std::string& path, const Limits& limits, std::uint64_t bytesBefore,
                          std::uint64_t copies);

/// "the scene has more than N triangles; raise the limit with --max-triangles".
std::string triangleLimitMessage(const Limits& limits);

} // namespace illum
