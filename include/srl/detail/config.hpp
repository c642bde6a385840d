// SPDX-License-Identifier: MIT
// The core's compiler hints and target switches: one macro family, SRL_*.
#pragma once

// SRL_ALWAYS_INLINE forces inlining where a call would cost more than the body: the
// operators and helpers of srl::fixed (a few instructions each, which -Os would outline),
// functions whose arguments must fold at compile time (div_count's reciprocal of a constant
// dimension), and generator steps whose state would otherwise go to memory.
// SRL_NOINLINE keeps rare slow paths out of the hot loop.
#if defined(__GNUC__) || defined(__clang__)
#define SRL_ALWAYS_INLINE __attribute__((always_inline)) inline
#define SRL_NOINLINE __attribute__((noinline))
#define SRL_LIKELY(x) __builtin_expect(!!(x), 1)
#define SRL_UNLIKELY(x) __builtin_expect(!!(x), 0)
#else
#define SRL_ALWAYS_INLINE inline
#define SRL_NOINLINE
#define SRL_LIKELY(x) (x)
#define SRL_UNLIKELY(x) (x)
#endif

// SRL_SIZE_INLINE forces inlining only when the compiler optimises for size (-Os, where it would
// call a function of a hot loop, such as the exponential of the logistic, rather than inline it);
// optimising for speed it decides itself (it inlines those anyway, and a forced inline there can
// make it stop inlining their caller).
#if (defined(__GNUC__) || defined(__clang__)) && defined(__OPTIMIZE_SIZE__)
#define SRL_SIZE_INLINE SRL_ALWAYS_INLINE
#else
#define SRL_SIZE_INLINE inline
#endif

/// Unroll the loop that follows completely when its trip count is a small constant (the
/// network's dimensions): the indices fold into addressing and the loop overhead goes, which
/// -Os would otherwise keep. Loops longer than 8 are unrolled by 8.
#if defined(__clang__)
#define SRL_UNROLL _Pragma("clang loop unroll_count(8)")
#elif defined(__GNUC__)
#define SRL_UNROLL _Pragma("GCC unroll 8")
#else
#define SRL_UNROLL
#endif

// SRL_NO_LONG_MULTIPLY: the target has no 32 x 32 -> 64-bit multiply instruction (ARMv6-M,
// ARMv8-M Baseline, RISC-V without the M extension: a 64-bit product is a library call).
// Then srl::fixed's 32-bit products and the Gaussian sampler build the 64-bit product from
// four 16 x 16 -> 32-bit multiplies (detail::fx::mul_wide), bit for bit the same result.
// Define it to 0 or 1 to override the detection.
#ifndef SRL_NO_LONG_MULTIPLY
#if defined(__ARM_ARCH_6M__) || defined(__ARM_ARCH_8M_BASE__)
#define SRL_NO_LONG_MULTIPLY 1
#else
#define SRL_NO_LONG_MULTIPLY 0
#endif
#endif

// SRL_HOST_MARKS_PASS: Agent::learn forms its range check's marks in a pass over the new values
// after the update loops (the same marks, an OR per value) instead of inside them: on the hosts
// (x86, AArch64), where that pass vectorises; 0 elsewhere (firmware keeps the fused loops).
// Define it to 0 or 1 to override.
#ifndef SRL_HOST_MARKS_PASS
#if defined(__x86_64__) || defined(__i386__) || defined(__aarch64__)
#define SRL_HOST_MARKS_PASS 1
#else
#define SRL_HOST_MARKS_PASS 0
#endif
#endif
