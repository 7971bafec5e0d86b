#include "core/isa.h"

#include <cstdlib>
#include <cstring>

namespace illum {

bool cpuRuns(Isa isa) {
    switch (isa) {
    case Isa::Baseline: return true;
    case Isa::Avx2:
#if defined(__x86_64__) || defined(__i386__)
        // libgcc's check includes the OS's saving of the YMM registers (XGETBV).
        return __builtin_cpu_supports("avx2");
#else
        return false;
#endif
    }
    return false;
}

const char* isaName(Isa isa) {
    return isa == Isa::Avx2 ? "avx2" : "baseline";
}

Isa hostIsa() {
    static const Isa chosen = [] {
        Isa best = cpuRuns(Isa::Avx2) ? Isa::Avx2 : Isa::Baseline;
        if (const char* cap = std::getenv("ILLUM_ISA"); cap && std::strcmp(cap, "baseline") == 0)
            best = Isa::Baseline;
        return best;
    }();
    return chosen;
}

} // namespace illum
