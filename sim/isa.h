// The instruction set the fast path's hot loops run in, chosen once at run time, so that
// one portable binary (built for baseline x86-64, SSE2) still steps with AVX2 where the
// CPU has it, as numerics libraries ship.
//
// Each hot loop is compiled twice from one source: as the build's flags give it and in a
// function with GCC's target("avx2") attribute (never FMA, and -ffp-contract=off holds
// for both), into which the loop's always-inline body is inlined and vectorised with
// 256-bit registers. Every operation of the loop is the same IEEE operation in both (add,
// multiply, divide, square root and conversions are correctly rounded, a blend keeps one
// of two values), only more lanes at once, so both give the same bits (tests/test_isa.cpp).
//
// EULERLAB_ISA=baseline in the environment forces the build's own code; unset, empty or
// "auto", the best the CPU supports. On a non-x86-64 build there is only the baseline.
#pragma once

namespace eulerlab {

enum class Isa { baseline, avx2 };

const char* to_string(Isa isa);

// Whether this build has the path and this CPU (and its OS) runs it.
bool isa_supported(Isa isa);

// The path the hot loops take: EULERLAB_ISA read at the first call, else the best one.
Isa active_isa();

// Makes `isa` the active path (tests, benchmarks); false, and nothing changes, if it is
// not supported here. Not for use while another thread steps.
bool set_isa(Isa isa);

#if defined(__x86_64__) && defined(__GNUC__)
#define EULERLAB_ISA_DISPATCH 1
#else
#define EULERLAB_ISA_DISPATCH 0
#endif

// The always-inline attribute for a hot loop's body and for the lambda that calls it,
// so that the body is compiled inside each path's function.
#define EULERLAB_HOT_INLINE __attribute__((always_inline))

namespace isa_detail {

template <class F>
__attribute__((noinline)) void run_baseline(const F& f) {
    f();
}

#if EULERLAB_ISA_DISPATCH
template <class F>
__attribute__((noinline, target("avx2"))) void run_avx2(const F& f) {
    f();
}
#endif

}  // namespace isa_detail

// Calls kernel() compiled for the active path. kernel is a lambda declared
// `[&]() EULERLAB_HOT_INLINE { ... }` whose loops are EULERLAB_HOT_INLINE functions.
template <class F>
inline void with_active_isa(const F& kernel) {
#if EULERLAB_ISA_DISPATCH
    if (active_isa() == Isa::avx2) {
        isa_detail::run_avx2(kernel);
        return;
    }
#endif
    isa_detail::run_baseline(kernel);
}

}  // namespace eulerlab
