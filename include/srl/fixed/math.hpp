// SPDX-License-Identifier: MIT
// Integer-only math for srl::fixed: what the learners need (abs, logistic,
// division by a dimension, the guarded division of the REINFORCE sigma update)
// and the integer exp/log kernels behind the fixed-point Gaussian sampler.
// No floating-point operation runs at run time: the tables are computed at
// compile time in double (srl::math, constexpr) and stored as integers.
//
// Their error bounds are published in one table, srl/fixed/bounds.hpp (logistic, div_count,
// abs, the exp/log kernels), asserted by tests/test_fixed_math.cpp against the host's libm
// and measured by `srl accuracy` (docs/FIXED_POINT.md, "Error bounds").
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>

#include "int.hpp"
#include "fixed.hpp"
#include "../math.hpp"

namespace srl {

// ====================================================================== raw kernels
/// Integer kernels on raw values in stated Q formats (Q.n: value = raw / 2^n).
namespace qmath {

/// round(x * c / 2^s) for x < 2^48, c < 2^32, 24 <= s < 64, without a 128-bit product
/// (|error| <= 1 unit of the result).
constexpr std::uint64_t mul_shr(std::uint64_t x, std::uint32_t c, int s) noexcept {
    // x >> 24 < 2^24: both factors fit 32 bits (umul_wide: no __aeabi_lmul on a Cortex-M0)
    const std::uint64_t hi = srl::detail::fx::umul_wide(static_cast<std::uint32_t>(x >> 24), c);        // < 2^56
    const std::uint64_t lo = srl::detail::fx::umul_wide(static_cast<std::uint32_t>(x & 0xFFFFFFU), c);  // < 2^56
    return srl::detail::fx::ushr_round(hi + srl::detail::fx::ushr_round(lo, 24), s - 24);
}

namespace detail {
constexpr std::uint64_t round_pos(double x) noexcept {  // compile-time only: x >= 0
    const auto t = static_cast<std::uint64_t>(x);
    return x - static_cast<double>(t) >= 0.5 ? t + 1U : t;
}
constexpr std::int64_t round_signed(double x) noexcept {
    return x < 0.0 ? -static_cast<std::int64_t>(round_pos(-x)) : static_cast<std::int64_t>(round_pos(x));
}
inline constexpr double ln2 = 0.693147180559945309417232121458176568;
inline constexpr double log2e = 1.442695040888963407359924681001892137;

/// c_k = (-ln 2)^k / k! in Q.31, k = 0..11: 2^-f = sum_k c_k f^k (truncation < 1.3e-11 on [0,1)).
struct Exp2NegCoefficients {
    static constexpr int degree = 11;
    std::int64_t c[degree + 1];
    constexpr Exp2NegCoefficients() noexcept : c{} {
        double term = 1.0;
        for (int k = 0; k <= degree; ++k) {
            c[k] = round_signed(term * 2147483648.0);
            term *= -ln2 / static_cast<double>(k + 1);
        }
    }
};
inline constexpr Exp2NegCoefficients exp2_neg_coefficients{};
}  // namespace detail

inline constexpr std::uint32_t log2e_q31 = static_cast<std::uint32_t>(detail::round_pos(detail::log2e * 2147483648.0));
inline constexpr std::uint32_t ln2_q31 = static_cast<std::uint32_t>(detail::round_pos(detail::ln2 * 2147483648.0));

/// round(e^-t * 2^31) for t = t_q28 / 2^28 in [0, 16): 2^-(n + f) with n integer,
/// 2^-f by a degree-11 polynomial in Q.31.
constexpr std::uint32_t exp_neg_q31(std::uint32_t t_q28) noexcept {
    const std::uint64_t e = srl::detail::fx::umul_wide(t_q28, log2e_q31);   // t log2(e) in Q.59, < 2^64
    const auto n = static_cast<int>(e >> 59);                               // <= 23
    const auto f = static_cast<std::int64_t>((e >> 28) & 0x7FFFFFFFU);      // fraction, Q.31
    const auto& c = detail::exp2_neg_coefficients.c;
    std::int64_t p = c[detail::Exp2NegCoefficients::degree];
    for (int k = detail::Exp2NegCoefficients::degree - 1; k >= 0; --k) {
        // |p| < 2^31 here (|p_k| < ln 2 2^31 for k >= 1), f < 2^31: a 32 x 32 -> 64 product
        // (round(f p / 2^31) fits 32 bits: on words, without a 64-bit multiply or shift, where
        // the target has no long multiply)
        const std::int32_t p32 = srl::detail::fx::wrap_to<std::int32_t>(p);
        if (SRL_NO_LONG_MULTIPLY && p == p32) {
            p = c[k] + srl::detail::fx::mul_shr_words<saturate, nearest, 31>(static_cast<std::int32_t>(f), p32);
        } else {
            p = c[k] + srl::detail::fx::shr_round<nearest>(static_cast<std::int64_t>(f * p), 31);  // |f p| < 2^62
        }
    }
    // p = 2^-f in Q.31, in (2^30, 2^31]
    return static_cast<std::uint32_t>(srl::detail::fx::ushr_round(static_cast<std::uint64_t>(p), n));
}

/// round(-ln(u / 2^24) * 2^28) for u in [1, 2^24] (0 for u outside): the value is at most
/// 24 ln 2 = 16.64, so the result is below 2^33. log2 by repeated squaring (30 bits),
/// then times ln 2.
constexpr std::uint64_t neg_log_q28(std::uint32_t u) noexcept {
    if (u == 0U || u > (std::uint32_t{1} << 24)) return 0U;
    int e = 0;
    while ((u >> (e + 1)) != 0U) ++e;                                   // u = 2^e m, m in [1, 2)
    std::uint64_t m = static_cast<std::uint64_t>(u) << (31 - e);        // m in Q.31: [2^31, 2^32)
    std::uint64_t frac = 0;                                             // log2(m) in Q.30
    for (int b = 0; b < 30; ++b) {
        m = srl::detail::fx::ushr_round(m * m, 31);                     // m^2 in [1, 4), < 2^33
        frac <<= 1;
        if (m >= (std::uint64_t{1} << 32)) {
            m >>= 1;                                                    // back to [1, 2)
            frac |= 1U;
        }
    }
    const std::uint64_t lg = (static_cast<std::uint64_t>(e) << 30) + frac;  // log2(u) in Q.30
    const std::uint64_t neg_lg = (std::uint64_t{24} << 30) - lg;           // -log2(u / 2^24) >= 0, < 2^35
    return mul_shr(neg_lg, ln2_q31, 33);                                   // Q.30 * Q.31 -> Q.28
}

namespace detail {
/// sigma(z) - 1/2 in Q.17 at z = k / 64, k = 0..768 (z in [0, 12]): 1.5 KiB of flash.
struct LogisticTable {
    static constexpr int step_log2 = 6;               // 64 entries per unit of z
    static constexpr std::uint32_t size = 12U * 64U + 1U;
    std::uint16_t s[size];
    constexpr LogisticTable() noexcept : s{} {
        for (std::uint32_t k = 0; k < size; ++k) {
            const double z = static_cast<double>(k) / 64.0;
            const double sig = 1.0 / (1.0 + srl::math::exp(-z));
            s[k] = static_cast<std::uint16_t>(round_pos((sig - 0.5) * 131072.0));  // sigma(12) - 1/2 < 65536 / 2^17
        }
    }
};
inline constexpr LogisticTable logistic_table{};
}  // namespace detail

/// sigma(z) - 1/2 in Q.29 for z = p / 2^18 in [0, 12) (p < 12 * 2^18): linear
/// interpolation in the table; 32-bit arithmetic only.
SRL_SIZE_INLINE constexpr std::uint32_t logistic_half_q29(std::uint32_t p) noexcept {
    const std::uint32_t i = p >> 12;
    const std::uint32_t fr = p & 0xFFFU;
    const std::uint32_t a = detail::logistic_table.s[i];
    const std::uint32_t b = detail::logistic_table.s[i + 1U];       // >= a: the table is monotone
    return (a << 12) + (b - a) * fr;                                 // < 2^28 + 2^21
}

/// round(2^k / n) for n >= 2 and k < bits(U) (0 for n = 0), in the unsigned type U.
template <class U> SRL_ALWAYS_INLINE constexpr U reciprocal(std::size_t n, int k) noexcept {
    if (n == 0U) return 0U;
    if (n > (static_cast<std::size_t>(std::numeric_limits<U>::max()) >> 1)) return 0U;  // 2^k / n < 1/2
    const auto nn = static_cast<U>(n);
    return static_cast<U>((static_cast<U>(U{1} << k) + nn / 2U) / nn);
}

}  // namespace qmath

// ====================================================================== on srl::fixed

/// |x|. Under saturate abs(lowest()) is max(); under wrap it stays lowest().
template <class Rep, int F, class O, class R>
SRL_ALWAYS_INLINE constexpr fixed<Rep, F, O, R> abs(fixed<Rep, F, O, R> x) noexcept {
    return x.raw() < 0 ? -x : x;
}

/// u b for u in [0, 1] (an input x_i, a logistic output y_k, 1 - y_k): |u b| <= |b| and u b
/// has b's sign, so the rounded product always fits and needs no saturation test. The same
/// value as u * b (16-bit formats rounding to nearest: the product in 32 bits, rounded, stored;
/// other formats use operator*).
template <class Rep, int F, class O, class R>
SRL_ALWAYS_INLINE constexpr fixed<Rep, F, O, R> mul_unit(fixed<Rep, F, O, R> u, fixed<Rep, F, O, R> b) noexcept {
    using T = fixed<Rep, F, O, R>;
    if constexpr (sizeof(Rep) <= 2 && F > 0 && std::is_same_v<R, nearest>) {
        const auto p = static_cast<std::int32_t>(static_cast<std::int32_t>(u.raw()) * static_cast<std::int32_t>(b.raw()));
        return T::from_raw(static_cast<Rep>(detail::fx::shr_round<nearest>(p, F)));
    } else {
        return u * b;
    }
}

/// x / n for a count n (a layer's size): a multiplication by the reciprocal
/// round(2^(digits+1) / n), rounded by the type's policy; |error| < 0.75 ulp under
/// nearest. With n constant (the Agent's dimensions) the reciprocal folds at
/// compile time. n == 0 does not trap: it behaves as x / 0 (saturates).
template <class Rep, int F, class O, class R>
SRL_ALWAYS_INLINE constexpr fixed<Rep, F, O, R> div_count(fixed<Rep, F, O, R> x, std::size_t n) noexcept {
    using T = fixed<Rep, F, O, R>;
    using W = detail::fx::wide_t<Rep>;
    using UW = std::make_unsigned_t<W>;
    if (n == 1U) return x;
    if (n == 0U) return x / T{};
    constexpr int k = std::numeric_limits<Rep>::digits + 1;            // 32 for int32_t, 16 for int16_t
    const auto r = static_cast<W>(qmath::reciprocal<UW>(n, k));        // <= 2^digits
    if constexpr (sizeof(Rep) == 4 && SRL_NO_LONG_MULTIPLY) {
        // no 64-bit multiply instruction: on words (r < 2^31 for n >= 3; n == 2 is r = 2^31), in
        // 16-bit digits without carries where r allows it (it folds for a constant n)
        if (n != 2U) {
            if (detail::fx::mul_shr32_digits_fit(static_cast<std::uint32_t>(r))) {
                return T::from_raw(detail::fx::mul_shr32_digits<R>(x.raw(), static_cast<std::uint32_t>(r)));
            }
            return T::from_raw(detail::fx::mul_shr_words<O, R, k>(x.raw(), static_cast<std::int32_t>(r)));
        }
    }
    const auto p = static_cast<W>(static_cast<W>(x.raw()) * r);        // |p| <= 2^(2 digits)
    return T::from_raw(detail::fx::narrow<O, Rep>(detail::fx::shr_round<R>(p, k)));
}

/// The logistic function 1 / (1 + e^-z), for any z, rounded to nearest:
/// sigma(|z|) from a 769-entry table with linear interpolation (step 1/64 on [0, 12],
/// 1 beyond), sigma(-z) = 1 - sigma(z). 32-bit integer arithmetic only.
template <class Rep, int F, class O, class R>
SRL_SIZE_INLINE constexpr fixed<Rep, F, O, R> logistic(fixed<Rep, F, O, R> z) noexcept {
    static_assert(F >= 1, "srl::logistic(fixed): needs at least one fraction bit (sigma(0) = 1/2)");
    using T = fixed<Rep, F, O, R>;
    using W = detail::fx::wide_t<Rep>;  // 32 bits for 16-bit formats
    using U = std::uint32_t;
    const bool negative = z.raw() < 0;
    const auto zr = static_cast<W>(z.raw());
    const U a = negative ? static_cast<U>(U{0} - static_cast<U>(zr)) : static_cast<U>(zr);  // |z| 2^F, exact
    constexpr std::uint64_t limit = std::uint64_t{12} << F;                  // |z| >= 12: sigma = 0 or 1
    constexpr W half = static_cast<W>(W{1} << (F - 1));
    W h = half;                                                               // sigma(|z|) - 1/2, Q.F
    bool in_table = true;                                                     // formats below 12 never saturate
    if constexpr (limit <= std::numeric_limits<U>::max()) in_table = a < static_cast<U>(limit);
    if (in_table) {
        U p = 0;                                                              // |z| in Q.18, < 12 2^18
        if constexpr (F <= 18) {
            p = static_cast<U>(a << (18 - F));
        } else {
            p = static_cast<U>(a >> (F - 18));
        }
        const U v = qmath::logistic_half_q29(p);
        if constexpr (F <= 29) {
            h = static_cast<W>(detail::fx::ushr_round(v, 29 - F));           // < 2^(F-1)
        } else {
            h = static_cast<W>(v << (F - 29));                                // < 2^30
        }
    }
    return T::from_raw(detail::fx::saturate_to<Rep>(static_cast<W>(negative ? half - h : half + h)));
}

}  // namespace srl
