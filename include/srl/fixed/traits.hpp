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
    static constexpr bool has_non_finite = false;
    static constexpr const char* name =
        detail::fx::fixed_name<T::int_bits, F, std::is_same_v<O, wrap>, std::is_same_v<R, truncate>>.text;

    /// For compile-time constants (Params defaults): rounded by the policy, saturating.
    static constexpr T from_double(double x) noexcept { return T(x); }
    /// For inspection on the host: exact.
    static constexpr double to_double(T x) noexcept { return static_cast<double>(x); }
    static constexpr T zero() noexcept { return T{}; }
    static constexpr T one() noexcept { return T(1); }

    /// num / den rounded by the policy, saturating; den <= 0 does not trap (den == 0
    /// saturates by the sign of num).
    static constexpr T from_ratio(std::int32_t num, std::int32_t den) noexcept {
        if (den == 0) {
            return num > 0 ? std::numeric_limits<T>::max() : (num < 0 ? std::numeric_limits<T>::lowest() : T{});
        }
        auto n = static_cast<std::int64_t>(static_cast<std::int64_t>(num) * (std::int64_t{1} << F));  // |n| <= 2^62
        auto d = static_cast<std::int64_t>(den);
        if (d < 0) {
            n = -n;
            d = -d;
        }
        return T::from_raw(detail::fx::narrow<O, Rep>(detail::fx::div_round<R>(n, d)));
    }
    /// x / n by the constant reciprocal of n (fixed_math.hpp).
    SRL_ALWAYS_INLINE static constexpr T div_count(T x, std::size_t n) noexcept { return srl::div_count(x, n); }
    /// a / b rounded by the policy; b == 0 saturates by the sign of a (never traps).
    static constexpr T div(T a, T b) noexcept { return a / b; }
    SRL_ALWAYS_INLINE static constexpr T abs(T x) noexcept { return srl::abs(x); }
    static constexpr T logistic(T z) noexcept { return srl::logistic(z); }
    static constexpr bool is_finite(T) noexcept { return true; }
    static constexpr bool all_finite(const T*, std::size_t) noexcept { return true; }

    /// The value rounded to the nearest multiple of 1/100 (ties away from zero, as the
    /// floating-point traits do), then to the nearest value of T. Integer arithmetic only.
    static constexpr T round_to_hundredths(T x) noexcept {
        using W = typename T::wide;
        using UW = std::make_unsigned_t<W>;  // |x| 100 < 2^(digits + 7) and h 2^F + 50 < 2^(digits + 8) fit
        const bool negative = x.raw() < 0;
        const auto r = static_cast<W>(x.raw());
        const auto mag = static_cast<UW>(negative ? static_cast<UW>(UW{0} - static_cast<UW>(r)) : static_cast<UW>(r));
        const UW h = detail::fx::ushr_round(static_cast<UW>(mag * 100U), F);                  // hundredths, half up on |x|
        const auto back = static_cast<UW>((static_cast<UW>(h * (UW{1} << F)) + 50U) / 100U);  // nearest value of T
        const auto s = static_cast<W>(back);                                                  // <= 2^digits + 1
        return T::from_raw(detail::fx::saturate_to<Rep>(static_cast<W>(negative ? -s : s)));
    }
    /// [0, 1) from the top F bits of a random word (the floating-point traits use the top
    /// 24: for F <= 24 this is their value rounded down to T).
    static constexpr T uniform01(std::uint32_t bits) noexcept {
        return T::from_raw(static_cast<Rep>(bits >> (32 - F)));
    }
    /// N(0, 1) by the integer ziggurat (fixed_ziggurat.hpp).
    SRL_ALWAYS_INLINE static T standard_normal(Xoshiro128ss& g) noexcept { return ziggurat::standard_normal_fixed<T>(g); }

    // ------------------------------------------------ the forward pass's sums
    /// The sums before the division by I or H (and the sum behind mean_k y_k) run in the
    /// accumulator: for 16-bit formats a 32-bit raw value with `sum_guard_bits` more fraction
    /// bits (q4_12: Q.16), so that sums of up to ~40 (3x3, H = 20) do not clamp at the 16-bit
    /// range before the division brings them back, and each term is its exact product floored
    /// to Q.(F + G) (one shift) rather than rounded to T (three); 32-bit formats keep T.
    static constexpr int sum_guard_bits = sizeof(Rep) < 4 ? (F < 4 ? F : 4) : 0;
    using accumulator = std::conditional_t<(sizeof(Rep) < 4), fixed<std::int32_t, F + sum_guard_bits, wrap, R>, T>;
    /// The accumulator wraps (a 32-bit add, no overflow test): sums of at most this many terms
    /// cannot leave 32 bits. A 16-bit output term y (2 w + eps) is at most 3 2^(15 + G) < 2^20.6 in
    /// raw units, a hidden term x v at most 2^(15 + G) (for any F); the Agent static_asserts I and
    /// H against it (1024 terms: at most 3 2^29).
    static constexpr std::size_t max_sum_terms = sizeof(Rep) < 4 ? 1024U : ~std::size_t{0};
    SRL_ALWAYS_INLINE static constexpr accumulator widen(T x) noexcept {
        if constexpr (std::is_same_v<accumulator, T>) {
            return x;
        } else {
            return accumulator::from_raw(static_cast<std::int32_t>(static_cast<std::int32_t>(x.raw()) * (1 << sum_guard_bits)));
        }
    }
    /// sum / n (the constant reciprocal of n), rounded by the policy, then saturated into T.
    /// 16-bit formats: the sum's raw value divided by n 2^G is the quotient's raw value in T,
    /// so one division by the constant n 2^G (div_count's reciprocal) drops the guard bits too.
    SRL_ALWAYS_INLINE static constexpr T narrow_div_count(accumulator sum, std::size_t n) noexcept {
        if constexpr (std::is_same_v<accumulator, T>) {
            return srl::div_count(sum, n);
        } else {
            const std::size_t scaled = n << sum_guard_bits;
            return T::from_raw(detail::fx::saturate_to<Rep>(srl::div_count(sum, scaled).raw()));
        }
    }
    /// u b for u in [0, 1] (an input x_i, a logistic output y_k, 1 - y_k): |u b| <= |b| and u b
    /// has b's sign, so the rounded product always fits and needs no saturation test. The same
    /// value as u * b (for 16-bit formats rounding to nearest: the product in 32 bits, rounded,
    /// stored; other formats use operator*).
    SRL_ALWAYS_INLINE static constexpr T mul_unit(T u, T b) noexcept {
        if constexpr (sizeof(Rep) <= 2 && F > 0 && std::is_same_v<R, nearest>) {
            const auto p = static_cast<std::int32_t>(static_cast<std::int32_t>(u.raw()) * static_cast<std::int32_t>(b.raw()));
            return T::from_raw(static_cast<Rep>(detail::fx::shr_round<nearest>(p, F)));
        } else {
            return u * b;
        }
    }
    /// u b for u in [0, 1] as a term of the hidden sums: 16-bit formats floor the exact 32-bit
    /// product to the accumulator's Q.(F + G) (|error| < 2^-(F+G), one shift); others u * b.
    SRL_ALWAYS_INLINE static constexpr accumulator widen_product(T u, T b) noexcept {
        if constexpr (std::is_same_v<accumulator, T>) {
            return u * b;
        } else {
            const auto p = static_cast<std::int32_t>(static_cast<std::int32_t>(u.raw()) * static_cast<std::int32_t>(b.raw()));
            return accumulator::from_raw(detail::fx::shr_floor(p, F - sum_guard_bits));
        }
    }

    // ------------------------------------------------ the output weights
    /// The type of the output weights w_kj. The forward pass divides the output sums by H, so
    /// w grows with H: the learners drive |w| to 21 on the 3x3 data (H = 20) and to 10 on the
    /// 6x ones (H = 7; docs/FIXED_POINT.md, "Ranges"), beyond a 16-bit format's +-8. So 16-bit
    /// formats keep w with one integer bit more (q4_12: q5_11, +-16, ulp 2^-11); the other
    /// values keep T. 32-bit formats (q16_16 holds 32768) use T.
    static constexpr int weight_shift = (sizeof(Rep) < 4 && F >= 2) ? 1 : 0;
    using weight = fixed<Rep, F - weight_shift, O, R>;
    /// A value of T as a weight, rounded by the policy, saturating (the Params' weight bounds).
    static constexpr weight to_weight(T x) noexcept {
        if constexpr (weight_shift == 0) {
            return weight::from_raw(x.raw());
        } else {
            using W = typename T::wide;
            return weight::from_raw(static_cast<Rep>(detail::fx::shr_round<R>(static_cast<W>(x.raw()), weight_shift)));
        }
    }
    /// y (w + eps), a term of the output sums, in the accumulator: for 16-bit formats w + eps
    /// is formed exactly in 32 bits (w 2^s + eps, so it does not saturate before the product)
    /// and the exact product floored to Q.(F + G).
    SRL_ALWAYS_INLINE static constexpr accumulator widen_synapse(T y, weight w, T eps) noexcept {
        if constexpr (std::is_same_v<accumulator, T>) {
            static_assert(weight_shift == 0, "scalar_traits<fixed>: a shifted weight needs the 32-bit accumulator");
            return y * (T::from_raw(w.raw()) + eps);
        } else {
            // |s| <= 3 2^15, |y s| <= 2^F 3 2^15 <= 3 2^28 (F <= 13 for a 16-bit Agent)
            const auto s = static_cast<std::int32_t>(static_cast<std::int32_t>(w.raw()) * (1 << weight_shift) + eps.raw());
            const auto p = static_cast<std::int32_t>(static_cast<std::int32_t>(y.raw()) * s);
            return accumulator::from_raw(detail::fx::shr_floor(p, F - sum_guard_bits));
        }
    }
    /// a w (backpropagation's sum_j dw_kj w_kj), rounded by the policy, narrowed into T by the
    /// overflow policy.
    SRL_ALWAYS_INLINE static constexpr T mul_weight(T a, weight w) noexcept {
        if constexpr (weight_shift == 0) {
            return a * T::from_raw(w.raw());
        } else {
            using W = typename T::wide;
            const W p = static_cast<W>(static_cast<W>(a.raw()) * static_cast<W>(w.raw()));  // Q.(2F - s)
            return T::from_raw(detail::fx::narrow<O, Rep>(detail::fx::shr_round<R>(p, F - weight_shift)));
        }
    }

    // ------------------------------------------------ the updates: stochastic rounding
    // (fixed_rounding.hpp; docs/FIXED_POINT.md, "Learning parity"). One dither draw per call.
    using dither = DitherLcg;
    SRL_ALWAYS_INLINE static constexpr T mul(T a, T b, dither& g) noexcept { return mul_stochastic(a, b, g.next()); }
    SRL_ALWAYS_INLINE static constexpr T add_mul(T x, T a, T b, dither& g) noexcept { return add_mul_stochastic(x, a, b, g.next()); }
    /// x + a b for an output weight x: the exact product (Q.2F) stochastically rounded to the
    /// weight's Q.(F - s), the sum saturated once.
    SRL_ALWAYS_INLINE static constexpr weight add_mul_weight(weight x, T a, T b, dither& g) noexcept {
        if constexpr (weight_shift == 0) {
            return weight::from_raw(add_mul_stochastic(T::from_raw(x.raw()), a, b, g.next()).raw());
        } else {
            using W = typename T::wide;
            const W p = static_cast<W>(static_cast<W>(a.raw()) * static_cast<W>(b.raw()));  // |p| <= 2^30
            const W step = detail::fx::shr_stochastic<F + weight_shift>(p, g.next());
            return weight::from_raw(detail::fx::narrow<O, Rep>(static_cast<W>(static_cast<W>(x.raw()) + step)));
        }
    }
    /// eq. 4 as sigma + eta_delta (eps (eps / divisor) - sigma): for divisor = sigma the same value
    /// as eta_delta (eps^2 - sigma^2) / sigma, but without the squares of small values (which keep
    /// no bits for a sigma of a few ulp) and the division that amplifies their rounding; where
    /// sigma = 0 (so eps = 0, divisor 1) it adds exactly 0. For 16-bit formats the bracket
    /// eps z - sigma (z = eps / divisor) is formed in 32 bits: eps z = sigma z^2 reaches 8 for
    /// |z| > 1 once sigma is near 8, and clamping it there held the REINFORCE sigmas down
    /// (Stanford 3x3, REINFORCE S, last 1k: -3.8 pp against double).
    SRL_ALWAYS_INLINE static constexpr T reinforce_sigma(T sigma, T eps, T eta_delta, T divisor, dither& g) noexcept {
        const T z = eps / divisor;
        if constexpr (sizeof(Rep) < 4) {
            static_assert(F <= std::numeric_limits<Rep>::digits - 2, "reinforce_sigma: the bounds below need 3 integer bits");
            // eps z exact in 32 bits (|.| <= 2^30), rounded to Q.F: |t| <= 2^(30 - F) + 2^15
            const auto ez = static_cast<std::int32_t>(static_cast<std::int32_t>(eps.raw()) * static_cast<std::int32_t>(z.raw()));
            const auto t = static_cast<std::int32_t>(detail::fx::shr_round<R>(ez, F) - sigma.raw());
            const std::uint32_t bits = g.next();
            const std::int32_t ed = eta_delta.raw();
            if (SRL_LIKELY(static_cast<std::uint32_t>(ed + (1 << F)) <= (2U << F))) {
                // |eta_delta| <= 1 (the defaults: eta_s = 1/2, |delta| <= 1): |ed t| <= 2^30 + 2^(15 + F),
                // plus the offset's < 2^F: below 2^31 for every F <= 13
                const auto p = static_cast<std::int32_t>(ed * t);
                const auto step = detail::fx::shr_stochastic<F>(p, bits);
                return T::from_raw(detail::fx::narrow<O, Rep>(static_cast<std::int32_t>(sigma.raw() + step)));
            }
            // |eta_s delta| above 1 (an eta_s above 1): the product in 64 bits (on words where there
            // is no long multiply)
            const std::int64_t p = detail::fx::mul_wide(ed, t);
            const std::int64_t step = detail::fx::shr_stochastic<F>(p, bits);
            return T::from_raw(detail::fx::narrow<O, Rep>(static_cast<std::int64_t>(sigma.raw() + step)));
        } else {
            return add_mul_stochastic(sigma, eta_delta, eps * z - sigma, g.next());
        }
    }
    SRL_ALWAYS_INLINE static constexpr T mix(T d, T a, T b, dither& g) noexcept { return mix_stochastic(d, a, b, g.next()); }
};

}  // namespace srl
