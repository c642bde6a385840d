// Compiler hints shared by the core's headers.
#pragma once

#if defined(__GNUC__) || defined(__clang__)
#define SRL_LIKELY(x) __builtin_expect(!!(x), 1)
#define SRL_NOINLINE __attribute__((noinline))
/// Forces inlining where a call would cost more than the body, and would put a generator's
/// state in memory (GCC at -Os does not inline Xoshiro128ss::next() or the sampler on its own).
#define SRL_ALWAYS_INLINE __attribute__((always_inline))
#else
#define SRL_LIKELY(x) (x)
#define SRL_NOINLINE
#define SRL_ALWAYS_INLINE
#endif

/// Unroll the loop that follows completely when its trip count is a small constant (the
/// network's dimensions): the indices fold into addressing and the loop overhead goes, which
/// -Os would otherwise keep (measured on Cortex-M4F: docs/PERFORMANCE.md). Loops longer than
/// 8 are unrolled by 8.
#if defined(__clang__)
#define SRL_UNROLL _Pragma("clang loop unroll_count(8)")
#elif defined(__GNUC__)
#define SRL_UNROLL _Pragma("GCC unroll 8")
#else
#define SRL_UNROLL
#endif
