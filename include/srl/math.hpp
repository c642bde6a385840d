// SPDX-License-Identifier: MIT
// Portable elementary functions for float and double, built from IEEE-754
// additions, multiplications and divisions only (no libm), so that the same
// source gives the same bits on a workstation and on a Cortex-M, and so that
// the Gaussian sampler's tables can be computed at compile time.
//
// Accuracy (asserted by tests/test_math.cpp against the host's libm):
//   exp: |error| <= 1 ulp over the whole finite range (subnormal results: 1 ulp of the
//        subnormal grid); a table of 2^(j/N) with a relative tail, N = 128 / 32,
//        Cody-Waite reduction, Taylor polynomial of degree 5 / 3;
//   log: |error| < 1 ulp for positive normal inputs (atanh series on
//        m in [sqrt(1/2), sqrt(2))).
// Compile with -ffp-contract=off (the CMake target srl::srl adds it, option SRL_EXACT_FP:
// docs/INTEGRATION.md) so no compiler fuses a multiply and an add differently on different targets.
#pragma once

#include <cstdint>
#include <cstring>
#include <limits>

#include "detail/config.hpp"
#include "detail/exp2_table.hpp"

namespace srl::math {
namespace detail {

constexpr bool constant_evaluated() noexcept {
#if defined(__GNUC__) || defined(__clang__) || defined(_MSC_VER)
    return __builtin_is_constant_evaluated();
#else
    return true;  // always take the loop paths: correct, slower
#endif
}

template <class F> struct bits_of;
template <> struct bits_of<double> {
    using uint = std::uint64_t;
    static constexpr int mantissa = 52, bias = 1023, min_exp = -1022, max_exp = 1023;
};
template <> struct bits_of<float> {
    using uint = std::uint32_t;
    static constexpr int mantissa = 23, bias = 127, min_exp = -126, max_exp = 127;
};

/// 2^k for min_exp <= k <= max_exp, exactly.
template <class F> constexpr F pow2(int k) noexcept {
    using B = bits_of<F>;
    if (constant_evaluated()) {
        F p = F(1);
        for (; k > 0; --k) p *= F(2);
        for (; k < 0; ++k) p *= F(0.5);
        return p;
    }
    const auto u = static_cast<typename B::uint>(static_cast<typename B::uint>(k + B::bias) << B::mantissa);
    F p{};
    std::memcpy(&p, &u, sizeof p);
    return p;
}

/// x * 2^k with a single rounding (exact unless the result is subnormal or overflows).
template <class F> constexpr F scale2(F x, int k) noexcept {
    using B = bits_of<F>;
    if (k > B::max_exp) return x * pow2<F>(k - 1) * F(2);
    if (k < B::min_exp) return x * pow2<F>(k + 60) * pow2<F>(-60);
    return x * pow2<F>(k);
}

/// Splits a positive finite x into m * 2^e with m in [1, 2).
template <class F> constexpr F split_exponent(F x, int& e) noexcept {
    using B = bits_of<F>;
    e = 0;
    if (x < std::numeric_limits<F>::min()) {  // subnormal: make it normal first
        x *= pow2<F>(60);
        e = -60;
    }
    if (constant_evaluated()) {
        while (x >= F(2)) { x *= F(0.5); ++e; }
        while (x < F(1)) { x *= F(2); --e; }
        return x;
    }
    typename B::uint u{};
    std::memcpy(&u, &x, sizeof u);
    const int biased = static_cast<int>(u >> B::mantissa);
    e += biased - B::bias;
    const typename B::uint mask = (static_cast<typename B::uint>(1) << B::mantissa) - 1U;
    u = static_cast<typename B::uint>((u & mask) | (static_cast<typename B::uint>(B::bias) << B::mantissa));
    F m{};
    std::memcpy(&m, &u, sizeof m);
    return m;
}

template <class F> constexpr int round_to_int(F v) noexcept {
    return static_cast<int>(v < F(0) ? v - F(0.5) : v + F(0.5));
}

/// The table and the limits of e^x for each type. fast: below it in magnitude the
/// result is normal and finite, so 2^e can be put into the exponent bits directly.
template <class F> struct exp_limits;
template <> struct exp_limits<double> {
    using table = exp2_table_double;
    static constexpr double fast = 708.0;                       // e^-708 > 2^-1022, e^708 < 2^1022
    static constexpr double overflow = 709.782712893383973096;  // ln(DBL_MAX)
    static constexpr double underflow = -745.133219101941108420; // ln(denorm_min / 2)
};
template <> struct exp_limits<float> {
    using table = exp2_table_float;
    static constexpr float fast = 87.0f;                        // e^-87 > 2^-126, e^87 < 2^127
    static constexpr float overflow = 88.7228394f;
    static constexpr float underflow = -103.972084f;
};

/// The reduction shared by both paths: e^x = 2^(k/N) e^r, k = round(x N / ln2) by the
/// shift trick (no conversion, no branch: ties to even), r = x - k ln2/N in two
/// Cody-Waite parts (k * step_hi and the first subtraction are exact), |r| <= ln2/(2N)
/// (plus a rounding), and p = e^r - 1 by its Taylor polynomial (Horner).
template <class F> struct exp_reduction {
    F shifted;  // k + shift: its low bits are k
    F kd;       // k
    F p;        // e^r - 1
};
template <class F> SRL_ALWAYS_INLINE constexpr exp_reduction<F> exp_reduce(F x) noexcept {
    using T = typename exp_limits<F>::table;
    const F shifted = x * T::inv_step + T::shift;
    const F kd = shifted - T::shift;
    const F r = (x - kd * T::step_hi) - kd * T::step_lo;
    F q = F(0);  // (e^r - 1) / r - 1
    if constexpr (sizeof(T::c) / sizeof(T::c[0]) == 6) {
        q = r * (T::c[2] + r * (T::c[3] + r * (T::c[4] + r * T::c[5])));
    } else {
        static_assert(sizeof(T::c) / sizeof(T::c[0]) == 4, "exp: degree 3 or 5");
        q = r * (T::c[2] + r * T::c[3]);
    }
    return {shifted, kd, r * (F(1) + q)};
}

/// The bits of red.shifted, whose low bits are k (exp_fast's table index is k mod N).
template <class F> SRL_ALWAYS_INLINE typename bits_of<F>::uint exp_shifted_bits(const exp_reduction<F>& red) noexcept {
    typename bits_of<F>::uint kb{};
    std::memcpy(&kb, &red.shifted, sizeof kb);
    return kb;
}

/// exp_fast's last step at run time: e^x from the reduction, kb (red.shifted's bits) and the
/// bits and tail of table entry kb mod N (exp_fast reads the entry; srl::Population reads it
/// for all its lanes at once).
template <class F, class U>
SRL_ALWAYS_INLINE F exp_from_entry(const exp_reduction<F>& red, U kb, U bits, F tail) noexcept {
    using T = typename exp_limits<F>::table;
    using B = bits_of<F>;
    const U sb = static_cast<U>(bits + static_cast<U>(kb << (B::mantissa - T::log2_size)));
    F s{};
    std::memcpy(&s, &sb, sizeof s);
    return s + s * (tail + red.p);
}

/// |x| < exp_limits<F>::fast: e^x = s + s (tail[j] + p) with s = 2^e hi[j], k = N e + j.
/// At run time s is built from bits: table[j].bits (hi[j]'s bits minus j << (mantissa -
/// log2 N)) plus k << (mantissa - log2 N), one integer add that puts e into the exponent
/// field (the shift constant's high bits fall off the left end); in constant evaluation
/// s = hi[j] * 2^e, the same value. One final rounding dominates the error.
template <class F> SRL_ALWAYS_INLINE constexpr F exp_fast(F x) noexcept {
    using T = typename exp_limits<F>::table;
    using B = bits_of<F>;
    using U = typename B::uint;
    const exp_reduction<F> red = exp_reduce(x);
    if (constant_evaluated()) {
        const int k = static_cast<int>(red.kd);
        const int j = k & (T::size - 1);
        const F s = T::hi[j] * pow2<F>((k - j) / T::size);
        return s + s * (T::table[j].tail + red.p);
    }
    const U kb = exp_shifted_bits(red);
    const auto& entry = T::table[kb & static_cast<U>(T::size - 1)];
    return exp_from_entry(red, kb, entry.bits, entry.tail);
}

/// hi[j] = 2^(j/N) rounded: from hi[] in constant evaluation, from table[j].bits at run time.
template <class T, class F> constexpr F exp_table_hi(int j) noexcept {
    if (constant_evaluated()) return T::hi[j];
    using B = bits_of<F>;
    using U = typename B::uint;
    const U b = static_cast<U>(T::table[j].bits + (static_cast<U>(j) << (B::mantissa - T::log2_size)));
    F h{};
    std::memcpy(&h, &b, sizeof h);
    return h;
}

/// Everything else: NaN, +-inf, overflow, and the results near the ends of the range
/// (subnormal included), where 2^e is applied by scale2 (one more rounding only for
/// subnormal results: within 1 ulp of the subnormal grid).
template <class F> SRL_NOINLINE constexpr F exp_slow(F x) noexcept {
    using L = exp_limits<F>;
    using T = typename L::table;
    if (x != x) return x;                                   // NaN stays NaN
    if (x > L::overflow) return std::numeric_limits<F>::infinity();
    if (x < L::underflow) return F(0);
    const exp_reduction<F> red = exp_reduce(x);
    const int k = static_cast<int>(red.kd);
    const int j = k & (T::size - 1);
    const F hi = exp_table_hi<T, F>(j);
    return scale2(hi + hi * (T::table[j].tail + red.p), (k - j) / T::size);
}

/// |x| < fast, in one compare (false for NaN and +-inf; a rounding of x * x near the
/// bound only sends a value the fast path would also handle to the slow path): exp_fast(x)
/// is e^x, else exp_slow(x) is.
template <class F> SRL_ALWAYS_INLINE constexpr bool exp_in_fast_range(F x) noexcept {
    constexpr F fast2 = exp_limits<F>::fast * exp_limits<F>::fast;  // exact
    return x * x < fast2;
}

template <class F> SRL_SIZE_INLINE constexpr F exp(F x) noexcept {
    if (SRL_LIKELY(exp_in_fast_range(x))) return exp_fast(x);
    return exp_slow(x);
}

}  // namespace detail

/// e^x in double precision: table of 2^(j/128), degree-5 polynomial.
SRL_SIZE_INLINE constexpr double exp(double x) noexcept { return detail::exp(x); }

/// e^x in single precision (float operations only): table of 2^(j/32), degree-3 polynomial.
SRL_SIZE_INLINE constexpr float exp(float x) noexcept { return detail::exp(x); }

/// Natural logarithm in double precision. log(0) = -inf; negative or NaN input gives NaN.
constexpr double log(double x) noexcept {
    if (x != x || x < 0.0) return std::numeric_limits<double>::quiet_NaN();
    if (x == 0.0) return -std::numeric_limits<double>::infinity();
    if (x == std::numeric_limits<double>::infinity()) return x;
    constexpr double ln2_hi = 6.93147180369123816490e-01;
    constexpr double ln2_lo = 1.90821492927058770002e-10;
    int e = 0;
    double m = detail::split_exponent(x, e);
    if (m > 1.41421356237309504880) { m *= 0.5; ++e; }     // m in [sqrt(1/2), sqrt(2))
    const double f = m - 1.0;                               // exact (Sterbenz)
    const double s = f / (2.0 + f);
    const double z = s * s;
    // R = 2 z/3 + 2 z^2/5 + ... + 2 z^11/23   (2 atanh(s) = 2 s + s R)
    const double R = z * (2.0 / 3 + z * (2.0 / 5 + z * (2.0 / 7 + z * (2.0 / 9 + z * (2.0 / 11 + z * (2.0 / 13
                   + z * (2.0 / 15 + z * (2.0 / 17 + z * (2.0 / 19 + z * (2.0 / 21 + z * (2.0 / 23)))))))))));
    const double hfsq = 0.5 * f * f;
    const double ed = static_cast<double>(e);
    return ed * ln2_hi + (f - (hfsq - (s * (hfsq + R) + ed * ln2_lo)));
}

/// Natural logarithm in single precision.
constexpr float log(float x) noexcept {
    if (x != x || x < 0.0f) return std::numeric_limits<float>::quiet_NaN();
    if (x == 0.0f) return -std::numeric_limits<float>::infinity();
    if (x == std::numeric_limits<float>::infinity()) return x;
    constexpr float ln2_hi = 6.93145752e-01f;
    constexpr float ln2_lo = 1.42860677e-06f;
    int e = 0;
    float m = detail::split_exponent(x, e);
    if (m > 1.41421356f) { m *= 0.5f; ++e; }
    const float f = m - 1.0f;
    const float s = f / (2.0f + f);
    const float z = s * s;
    const float R = z * (2.0f / 3 + z * (2.0f / 5 + z * (2.0f / 7 + z * (2.0f / 9 + z * (2.0f / 11 + z * (2.0f / 13))))));
    const float hfsq = 0.5f * f * f;
    const float ef = static_cast<float>(e);
    return ef * ln2_hi + (f - (hfsq - (s * (hfsq + R) + ef * ln2_lo)));
}

/// Square root by Newton's method, for compile-time tables (the learners never
/// need a run-time square root). Within 1 ulp; not for hot paths.
constexpr double sqrt_newton(double x) noexcept {
    if (x != x || x < 0.0) return std::numeric_limits<double>::quiet_NaN();
    if (x == 0.0 || x == std::numeric_limits<double>::infinity()) return x;
    int e = 0;
    double m = detail::split_exponent(x, e);                 // x = m 2^e, m in [1,2)
    if (e % 2 != 0) { m *= 2.0; --e; }                       // m in [1,4), e even
    double g = 0.5 * (1.0 + m);                              // >= sqrt(m)
    for (int i = 0; i < 8; ++i) g = 0.5 * (g + m / g);
    return detail::scale2(g, e / 2);
}

template <class F> constexpr F abs(F x) noexcept { return x < F(0) ? -x : x; }

/// True for a finite value (not NaN, not +/-inf), without libm.
template <class F> constexpr bool is_finite(F x) noexcept { return (x - x) == F(0); }

}  // namespace srl::math
