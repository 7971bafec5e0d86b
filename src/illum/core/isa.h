// Instruction sets chosen at run time: one binary runs on any x86-64 (the SSE2 baseline every
// build assumes) and takes AVX2 where the CPU and the OS have it. Code written once over
// <experimental/simd> is compiled once per set (cmake/isa.cmake's illum_isa_variants: the same
// source with its own -m flags into namespace illum::baseline or illum::avx2, whose native simd
// types are 4 or 8 floats wide), and its caller picks the variant hostIsa() allows.
// In: the CPU (cpuid) and ILLUM_ISA. Out: which compiled variant to call.
//
// A variant's source calls no inline function that baseline code also instantiates (glm's,
// <algorithm>'s): the linker keeps one copy of each, which could be the AVX2 one. Its own
// functions sit in an anonymous namespace or its ISA namespace; <experimental/simd>'s
// implementation types carry the instruction set in their names, so they never collide.
#pragma once

#include <optional>

namespace illum {

enum class Isa {
    Baseline, // x86-64's SSE2 (or any other architecture's own baseline)
    Avx2,     // AVX2 and FMA: 8-float vectors
};

/// The best set this process may use: the best the CPU and OS run (cpuid, through
/// __builtin_cpu_supports), capped by the environment variable ILLUM_ISA ("baseline" or "avx2"),
/// which lets the baseline be tested on a machine that has more. Decided once; a value of
/// ILLUM_ISA that names no set is ignored (the CLI warns of it).
Isa hostIsa();
/// The set `best` capped by `cap` (ILLUM_ISA's value, or null where it is not set): the lower of
/// the two; nothing where `cap` names no set.
std::optional<Isa> cappedIsa(Isa best, const char* cap);
/// Whether this CPU and OS run code compiled for `isa`.
bool cpuRuns(Isa isa);
/// "baseline" or "avx2".
const char* isaName(Isa isa);

} // namespace illum
