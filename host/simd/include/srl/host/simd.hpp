// SPDX-License-Identifier: MIT
// The vector instruction set that host code runs srl::Population on, chosen at run time.
//
// The core compiles for the baseline of its target (x86-64: SSE2). run(isa, f) calls f() from
// a function compiled for `isa` that inlines everything f calls (GCC's `flatten` and `target`
// attributes), so the Population's lane loops in f run in AVX2 or AVX-512 registers where the
// CPU has them, and in SSE2 elsewhere: one binary for any x86-64. The instruction sets leave
// out FMA (and -ffp-contract=off keeps AVX-512's own fused forms out), so every path gives the
// same bits; tests/test_population_simd.cpp checks it on each.
//
//   selected()   the widest set this CPU supports, or SRL_SIMD=baseline|avx2|avx512 (a lower
//                one, to compare; a set the CPU lacks is refused with a message)
//   run(f)       f() on selected();  run(isa, f) on isa (which the CPU must support)
//
// Build with srl_host_simd (host/simd/CMakeLists.txt): it adds -fopenmp-simd and
// SRL_OPENMP_SIMD=1 (the lane loops' `omp simd`) and, for GCC, lets the vectoriser use the
// hardware gathers of the ziggurat's and exp's table look-ups (-mtune-ctrl=use_gather...).
#pragma once

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <initializer_list>

#include <srl/detail/lanes.hpp>

namespace srl::host::simd {

enum class Isa { baseline, avx2, avx512 };

inline const char* name(Isa isa) noexcept {
    switch (isa) {
        case Isa::baseline: return "baseline (SSE2)";
        case Isa::avx2: return "AVX2";
        case Isa::avx512: return "AVX-512";
    }
    return "?";
}

inline const char* option_name(Isa isa) noexcept {
    switch (isa) {
        case Isa::baseline: return "baseline";
        case Isa::avx2: return "avx2";
        case Isa::avx512: return "avx512";
    }
    return "?";
}

#if (defined(__x86_64__) || defined(__i386__)) && (defined(__GNUC__) || defined(__clang__))
#define SRL_SIMD_X86 1
// x86-64-v3 without FMA, and x86-64-v4 (AVX-512 F, VL, BW, DQ, CD) with 512-bit vectors.
#define SRL_SIMD_AVX2_TARGET "avx2,bmi,bmi2,f16c,lzcnt,movbe,popcnt"
#define SRL_SIMD_AVX512_TARGET SRL_SIMD_AVX2_TARGET ",avx512f,avx512vl,avx512bw,avx512dq,avx512cd,prefer-vector-width=512"
#else
#define SRL_SIMD_X86 0
#endif

/// The widest set this CPU (and its operating system) supports.
inline Isa detected() noexcept {
#if SRL_SIMD_X86
    __builtin_cpu_init();
    if (__builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512vl") && __builtin_cpu_supports("avx512bw") &&
        __builtin_cpu_supports("avx512dq") && __builtin_cpu_supports("avx512cd") && __builtin_cpu_supports("avx2") &&
        __builtin_cpu_supports("bmi2")) {
        return Isa::avx512;
    }
    if (__builtin_cpu_supports("avx2") && __builtin_cpu_supports("bmi") && __builtin_cpu_supports("bmi2") &&
        __builtin_cpu_supports("f16c") && __builtin_cpu_supports("lzcnt") && __builtin_cpu_supports("movbe") &&
        __builtin_cpu_supports("popcnt")) {
        return Isa::avx2;
    }
#endif
    return Isa::baseline;
}

/// isa can run here.
inline bool supported(Isa isa) noexcept { return static_cast<int>(isa) <= static_cast<int>(detected()); }

/// detected(), or the set SRL_SIMD names. An unknown name or a set this CPU lacks: a message on
/// stderr and exit status 2 (a run that cannot do what it was told must not pretend to).
inline Isa selected() {
    static const Isa isa = [] {
        const char* s = std::getenv("SRL_SIMD");
        if (s == nullptr || *s == '\0') return detected();
        for (Isa i : {Isa::baseline, Isa::avx2, Isa::avx512}) {
            if (std::strcmp(s, option_name(i)) != 0) continue;
            if (!supported(i)) {
                std::fprintf(stderr, "SRL_SIMD=%s: this CPU does not support %s (it supports up to %s)\n", s, name(i),
                             name(detected()));
                std::exit(2);
            }
            return i;
        }
        std::fprintf(stderr, "SRL_SIMD=%s: expected baseline, avx2 or avx512\n", s);
        std::exit(2);
    }();
    return isa;
}

namespace detail {
template <class F> __attribute__((flatten, noinline)) void run_baseline(F& f) { f(); }
#if SRL_SIMD_X86
template <class F> __attribute__((flatten, noinline, target(SRL_SIMD_AVX2_TARGET))) void run_avx2(F& f) { f(); }
template <class F> __attribute__((flatten, noinline, target(SRL_SIMD_AVX512_TARGET))) void run_avx512(F& f) {
#if SRL_LANES_WIDE_LOOKUPS
    // the lanes' kernels may use their AVX-512 table look-ups here (srl/detail/lanes.hpp)
    struct Wide {
        bool before = srl::detail::lanes::wide_lookups;
        Wide() noexcept { srl::detail::lanes::wide_lookups = true; }
        ~Wide() { srl::detail::lanes::wide_lookups = before; }
    } wide;
#endif
    f();
}
#endif
}  // namespace detail

/// f() compiled for isa, everything it calls inlined into it (calls to functions marked
/// noinline stay calls, to their baseline code: the rare slow paths). isa must be supported().
template <class F> void run(Isa isa, F&& f) {
#if SRL_SIMD_X86
    switch (isa) {
        case Isa::avx512: detail::run_avx512(f); return;
        case Isa::avx2: detail::run_avx2(f); return;
        case Isa::baseline: break;
    }
#else
    (void)isa;
#endif
    detail::run_baseline(f);
}

/// f() on selected().
template <class F> void run(F&& f) { run(selected(), f); }

}  // namespace srl::host::simd
