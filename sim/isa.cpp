#include "sim/isa.h"

#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace eulerlab {

namespace {

Isa best_isa() { return isa_supported(Isa::avx2) ? Isa::avx2 : Isa::baseline; }

// EULERLAB_ISA: baseline, avx2, auto or empty. A value this build cannot honour is named
// on stderr once and the best path runs instead (a library has no exit status to give).
Isa isa_from_environment() {
    const char* v = std::getenv("EULERLAB_ISA");
    if (v == nullptr || *v == '\0' || std::strcmp(v, "auto") == 0) return best_isa();
    if (std::strcmp(v, "baseline") == 0) return Isa::baseline;
    if (std::strcmp(v, "avx2") == 0 && isa_supported(Isa::avx2)) return Isa::avx2;
    std::fprintf(stderr, "eulerlab: EULERLAB_ISA=%s is not baseline, avx2 (on a CPU with it) or auto; using %s\n", v,
                 to_string(best_isa()));
    return best_isa();
}

std::atomic<int>& active() {
    static std::atomic<int> isa{static_cast<int>(isa_from_environment())};
    return isa;
}

}  // namespace

const char* to_string(Isa isa) { return isa == Isa::avx2 ? "avx2" : "baseline"; }

bool isa_supported(Isa isa) {
    if (isa == Isa::baseline) return true;
#if EULERLAB_ISA_DISPATCH
    // libgcc's check also asks the OS (XGETBV) whether it saves the 256-bit registers.
    __builtin_cpu_init();
    return __builtin_cpu_supports("avx2");
#else
    return false;
#endif
}

Isa active_isa() { return static_cast<Isa>(active().load(std::memory_order_relaxed)); }

bool set_isa(Isa isa) {
    if (!isa_supported(isa)) return false;
    active().store(static_cast<int>(isa), std::memory_order_relaxed);
    return true;
}

}  // namespace eulerlab
