// Compiler hints shared by the core's headers.
#pragma once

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
