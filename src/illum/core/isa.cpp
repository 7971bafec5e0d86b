#include "core/isa.h"

#include <cstdlib>
#include <cstring>

namespace illum {

bool cpuRuns(Isa isa) {
    switch (isa) {
    case Isa::Baseline: return true;
    case Isa::Avx2:
#if defined(__x86_64__) || defined(__i386__)
        // libgcc's check includes the OS's saving of the YMM registers (XGETBV). Every CPU with
        // AVX2 that x86-64 compilers target has FMA too; the variant is compiled with both.
        return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
#else
        return false;
#endif
    }
    return false;
}

const char* isaName(Isa isa) {
    return isa == Isa::Avx2 ? "avx2" : "baseline";
}

std::optional<Isa> cappedIsa(Isa best, const char* cap) {
    if (!cap)
        return best;
    for (Isa isa : {Isa::Baseline, Isa::Avx2})
        if (std::strcmp(cap, isaName(isa)) == 0)
            return int(isa) < int(best) ? isa : best;
    return std::nullopt;
}

Isa hostIsa() {
    static const Isa chosen = [] {
        const Isa best = cpuRuns(Isa::Avx2) ? Isa::Avx2 : Isa::Baseline;
        return cappedIsa(best, std::getenv("ILLUM_ISA")).value_or(best);
    }();
    return chosen;
}

} // namespace illum
