// SPDX-License-Identifier: MIT
// srl::scalar_traits for srl::fixed: makes Agent<srl::fixed<...>, ...> a learner
// whose act() and learn() execute no floating-point operation (checked on a
// Cortex-M0 build by tests/cross/check_arm.cmake).
//
// has_non_finite = false: a fixed-point value is always finite, so the Agent
// updates in place; saturating arithmetic (the default policy) keeps every
// weight and sigma inside [lowest(), max()] instead of overflowing.
// from_double/to_double are for compile-time constants and host inspection only.
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>
#include <type_traits>

#include "int.hpp"
#include "fixed.hpp"
#include "math.hpp"
#include "rounding.hpp"
#include "ziggurat.hpp"
#include "../random.hpp"
#include "../scalar.hpp"
#include "mixed.hpp"

namespace srl {
namespace detail::fx {

struct NameBuffer {
    char text[32];
};
/// "q<int bits>_<frac bits>", then "_wrap" / "_trunc" for the non-default policies.
constexpr NameBuffer make_fixed_name(int int_bits, int frac_bits, bool wraps, bool truncates) noexcept {
    NameBuffer b{};
    int n = 0;
    auto put = [&b, &n](char c) { b.text[n++] = c; };
    auto number = [&put](int v) {
        if (v >= 10) put(static_cast<char>('0' + v / 10));
        put(static_cast<char>('0' + v % 10));
    };
    auto word = [&put](const char* w) {
        for (; *w != '\0'; ++w) put(*w);
    };
    put('q');
    number(int_bits);
    put('_');
    number(frac_bits);
    if (wraps) word("_wrap");
    if (truncates) word("_trunc");
    b.text[n] = '\0';
    return b;
}
template <int IntBits, int FracBits, bool Wraps, bool Truncates>
inline constexpr NameBuffer fixed_name = make_fixed_name(IntBits, FracBits, Wraps, Truncates);

}  // namespace detail::fx

template <class Rep, int F, class O, class R> struct scalar_traits<fixed<Rep, F, O, R>> {
    using T = fixed<Rep, F, O, R>;
    static_assert(F >= 1, "srl::scalar_traits<fixed>: the learners need at least one fraction bit");
    static_assert(T::int_bits >= 3,
                  "srl::scalar_traits<fixed>: the learners need values up to 2 (lambda, the initial weight "
                  "bound): at least 3 integer bits with the sign");

    static constexpr bool is_specialized = true;
    static constexpr const char* name =
        detail::fx::fixed_name<T::int_bits, F, std::is_same_v<O, wrap>, std::is_same_v<R, truncate>>.text;
    /// Always finite: the Agent updates in place, and saturating arithmetic (the default
    /// policy) keeps every value inside [lowest(), max()] instead of overflowing.
    static constexpr bool has_non_finite = false;

    /// For compile-time constants (Params defaults): rounded by the policy, saturating.
    static constexpr T from_double(double x) noexcept { return T(x); }
    /// For inspection on the host: exact.
    static constexpr double to_double(T x) noexcept { return static_cast<double>(x); }
    static constexpr bool is_finite(T) noexcept { return true; }
    SRL_SIZE_INLINE static constexpr T logistic(T z) noexcept { return srl::logistic(z); }
    /// [0, 1) from the top F bits of a random word (the floating-point traits use the top
    /// 24: for F <= 24 this is their value rounded down to T).
    static constexpr T uniform01(std::uint32_t bits) noexcept {
        return T::from_raw(static_cast<Rep>(bits >> (32 - F)));
    }
    /// N(0, 1) by the integer ziggurat (fixed/ziggurat.hpp).
    SRL_ALWAYS_INLINE static T standard_normal(Xoshiro128ss& g) noexcept { return ziggurat::standard_normal_fixed<T>(g); }

    /// The value rounded to the nearest multiple of 1/100 (ties away from zero, as the
    /// floating-point traits do), then to the nearest value of T. Integer arithmetic only.
    static constexpr T round_to_hundredths(T x) noexcept {
        using W = detail::fx::wide_t<Rep>;
        using UW = std::make_unsigned_t<W>;  // |x| 100 < 2^(digits + 7) and h 2^F + 50 < 2^(digits + 8) fit
        const bool negative = x.raw() < 0;
        const auto r = static_cast<W>(x.raw());
        const auto mag = static_cast<UW>(negative ? static_cast<UW>(UW{0} - static_cast<UW>(r)) : static_cast<UW>(r));
        const UW h = detail::fx::ushr_round(static_cast<UW>(mag * 100U), F);                  // hundredths, half up on |x|
        const auto back = static_cast<UW>((static_cast<UW>(h * (UW{1} << F)) + 50U) / 100U);  // nearest value of T
        const auto s = static_cast<W>(back);                                                  // <= 2^digits + 1
        return T::from_raw(detail::fx::saturate_to<Rep>(static_cast<W>(negative ? -s : s)));
    }
    /// x / n by the constant reciprocal of n (fixed/math.hpp).
    SRL_ALWAYS_INLINE static constexpr T div_count(T x, std::size_t n) noexcept { return srl::div_count(x, n); }

    /// The updates round stochastically (fixed/rounding.hpp; docs/FIXED_POINT.md, "Learning
    /// parity"): one dither draw per call.
    using dither = DitherLcg;
    SRL_ALWAYS_INLINE static constexpr T mul(T a, T b, dither& g) noexcept { return mul_stochastic(a, b, g.next()); }
    /// x + a b; x is T or a format with fewer fraction bits (the 16-bit formats' weights).
    template <class X>
    SRL_ALWAYS_INLINE static constexpr X mul_add(X x, T a, T b, dither& g) noexcept { return add_mul_stochastic(x, a, b, g.next()); }
    /// a b + c d, both products exact, one rounding.
    SRL_ALWAYS_INLINE static constexpr T dot(T a, T b, T c, T d, dither& g) noexcept { return dot_stochastic(a, b, c, d, g.next()); }
};

}  // namespace srl
