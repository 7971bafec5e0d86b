// PLY files (Turk 1994, the Stanford format of the bunny), read by illum itself: ASCII and
// binary in either byte order, every property type; the header checked against the file's size
// before anything is allocated, every index and used number checked where it stands.
// In: a PLY path (or its bytes) and the limits. Out: one Mesh in object space (positions,
// normals, texture coordinates, faces split by ear clipping), no materials; or an InputError at the
// header's or the ASCII data's line and column, or at a binary value's byte offset.
#pragma once

#include <cstdint>
#include <string>

#include "core/limits.h"
#include "scene/obj_loader.h"

namespace illum {

/// Loads a PLY file; its element "vertex" gives x, y, z (and nx, ny, nz where it has all three;
/// u, v or s, t or texture_u, texture_v or texture_s, texture_t where it has a pair), its element
/// "face" the list vertex_indices (or vertex_index), of any size from 3. Other elements and
/// properties are read past. The model's meshes have material -1 (none). `trianglesBefore` and
/// `bytesBefore` are what the scene holds so far, as for loadObj.
ObjModel loadPly(const std::string& path, const Limits& limits = {},
                 std::uint64_t trianglesBefore = 0, std::uint64_t bytesBefore = 0);

/// The same from the file's bytes already in memory: `path` names it in errors.
ObjModel parsePly(const std::string& bytes, const std::string& path, const Limits& limits = {},
                  std::uint64_t trianglesBefore = 0, std::uint64_t bytesBefore = 0);

/// Header limits: a header must end (end_header) within this many bytes, declare at most this
/// many elements, and each element at most this many properties.
inline constexpr std::size_t kMaxPlyHeaderBytes = 64 * 1024;
inline constexpr std::size_t kMaxPlyElements = 64;
inline constexpr std::size_t kMaxPlyProperties = 256;

} // namespace illum
