// SPDX-License-Identifier: MIT
// How a scalar type plugs into the learners. The equations are written once, in
// agent.hpp, with T's arithmetic operators; a type T adds these members of
// scalar_traits<T> (all static and noexcept), and nothing else:
//
//   is_specialized, name                 true; a short name ("float", "q4_12")
//   has_non_finite                       T has inf/NaN: the Agent checks every update
//                                        (float, double: saturates it at the range of the
//                                        learned values; other types: keeps the old values
//                                        when one is not finite)
//   T from_double(double)                constexpr, for compile-time constants (Params)
//   double to_double(T)                  exact where T allows; inspection on the host
//   bool is_finite(T)
//   T logistic(T z)                      1 / (1 + e^-z)
//   T uniform01(uint32 bits)             [0, 1) from 32 random bits
//   T standard_normal(Xoshiro128ss&)     N(0, 1)
//   T round_to_hundredths(T)             the authors' 2-decimal rounding of initial values
//   T div_count(T x, size_t n)           x / n for a dimension n >= 1
//   dither                               the generator of the updates' rounding offsets:
//                                        from_seed(u64), from_state(u32), state(); an empty
//                                        struct for types that round to nearest
//   T mul(a, b, dither&)                 a b                 } with the rounding T uses for
//   X mul_add(X x, T a, T b, dither&)    x + a b (X: T, or   } the learned values (fixed
//                                        the weight type)    } point: stochastic)
//   T dot(a, b, c, d, dither&)           a b + c d           }
//
// Besides the members: the operators + - * / (binary and unary), comparisons, T{} == 0, and
// abs(T) found by argument-dependent lookup; mul_unit(u, b) (u in [0, 1]) may be overloaded
// where the bound lets a type skip work (it defaults to u * b).
// float and double are defined here; srl::fixed in fixed/traits.hpp.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <type_traits>

#include "math.hpp"
#include "random.hpp"
#include "ziggurat.hpp"

namespace srl {

template <class T> struct scalar_traits {
    static constexpr bool is_specialized = false;
};

/// u b for u in [0, 1] (an input, a logistic output or its complement): u * b. A scalar type may
/// overload it where the bound saves work (16-bit fixed point: no saturation test).
template <class T> SRL_ALWAYS_INLINE constexpr T mul_unit(T u, T b) noexcept { return u * b; }

/// |x| for float and double: one instruction (vabs, andpd) where the compiler has the builtin;
/// math::abs elsewhere. They differ only on -0, which both map to a zero.
template <class F, std::enable_if_t<std::is_floating_point_v<F>, int> = 0>
SRL_ALWAYS_INLINE constexpr F abs(F x) noexcept {
#if defined(__GNUC__) || defined(__clang__)
    if constexpr (std::is_same_v<F, float>) {
        return __builtin_fabsf(x);
    } else if constexpr (std::is_same_v<F, double>) {
        return __builtin_fabs(x);
    } else {
        return math::abs(x);
    }
#else
    return math::abs(x);
#endif
}

namespace detail {

/// x >= 0 && x <= 1 for a float, on its bits: the values in [+0, 1] are exactly the bit patterns
/// from 0 to those of 1.0, and -0 (which compares equal to 0) is the sign bit alone; every other
/// pattern is negative, above 1, an infinity or a NaN.
SRL_ALWAYS_INLINE bool in_unit_interval_bits(float x) noexcept {
    std::uint32_t u = 0;
    std::memcpy(&u, &x, sizeof u);
    return u <= 0x3F800000U || u == 0x80000000U;
}

/// x >= 0 && x <= 1 (false for NaN), for a state input or a reward. float on a target with a
/// scalar FPU (Cortex-M4F/M7, as finite_marks below) tests the bits (in_unit_interval_bits): one
/// or two integer compares instead of two floating-point compares, each with a move of the flags.
template <class T> SRL_ALWAYS_INLINE bool in_unit_interval(const T& x) noexcept {
#if defined(__ARM_FP) && !defined(__ARM_NEON) && !defined(__aarch64__)
    if constexpr (std::is_same_v<T, float> && (__ARM_FP & 4) != 0) return in_unit_interval_bits(x);
#endif
    constexpr T one = scalar_traits<T>::from_double(1.0);
    return x >= T{} && x <= one;
}

/// The range in which the Agent keeps the learned values of a floating type, so that act()
/// and learn() stay finite (docs/RELIABILITY.md, "The range of the learned values"): the
/// squares of every w, v and sigma (in that order, each in index order) added in F to an
/// accumulator that starts at -2^(2 value_log2) (each square and each sum rounded to nearest)
/// leave it negative, that is the Euclidean norm of the learned values below 2^value_log2 to
/// within the rounding; every sigma >= 0 with |eps| <= 16 sigma; r_hat in [0, 1].
/// So |v|, |w|, sigma < 2^value_log2 and |eps| < 2^(value_log2 + 4). With 2^E the overflow
/// threshold (float 2^128, double 2^1024) and the dimensions In + 1, Hidden and Out at most
/// 2^20: the forward sums stay below 2^(value_log2 + 25), and a product of two values summed
/// over a dimension (backpropagation's dw w, eq. 4's eps^2) below 2^(2 value_log2 + 24), with
/// 2^8 to spare for the learning rates: value_log2 = (E - 32) / 2, float 48, double 496. A
/// standard normal of either sampler is below 8.21 in magnitude, so eps = sigma z keeps
/// |eps| <= 16 sigma. Types without inf and NaN (fixed point): bounded = false, the whole
/// format is the range.
template <class T, class = void> struct state_range {
    static constexpr bool bounded = false;
};
template <class F> struct state_range<F, std::enable_if_t<std::is_floating_point_v<F>>> {
    static constexpr bool bounded = true;
    static constexpr int overflow_log2 = math::detail::bits_of<F>::max_exp + 1;  ///< E: 2^E overflows
    static constexpr int max_dimension_log2 = 20;    ///< In + 1, Hidden, Out <= 2^20
    static constexpr int max_values_log2 = 30;       ///< v, w and sigma together at most 2^30 values
    static constexpr int value_log2 = (overflow_log2 - 32) / 2;                  ///< float 48, double 496
    static constexpr F norm_limit = math::detail::pow2<F>(2 * value_log2);       ///< the sum of squares below it
    static constexpr F norm_start = -norm_limit;                                 ///< the accumulator's start
    /// Params' initial bounds: within 2^(value_log2 - 16), so that 2^30 values drawn within
    /// them have a sum of squares below norm_limit / 4.
    static constexpr F initial_limit = math::detail::pow2<F>(value_log2 - 16);
};

/// x x accumulated as the range check does: acc + x x, the product and the sum each rounded.
template <class F> SRL_ALWAYS_INLINE constexpr F add_square(F acc, F x) noexcept { return acc + x * x; }

/// The squares of p[0..n), added to acc in index order (the range check's definition).
template <class F> constexpr F sum_of_squares(F acc, const F* p, std::size_t n) noexcept {
    for (std::size_t i = 0; i < n; ++i) acc = add_square(acc, p[i]);
    return acc;
}

/// The range check fused into the Agent's update loops: start from marks{}, add(marks, x) for
/// every value, then ask finite(marks) once. add<L>(marks, x) marks x unless it is finite with
/// |x| < 2^L (plain add: unless it is finite). Any type: a flag from is_finite.
template <class T, class = void> struct finite_marks {
    using marks = bool;  // true: a value was not finite
    static constexpr int no_limit = 0;
    template <int = no_limit> static constexpr void add(marks& m, T x) noexcept { m = m || !scalar_traits<T>::is_finite(x); }
    static constexpr bool finite(marks m) noexcept { return !m; }
};

/// float and double, two exact implementations chosen for the target:
///  - bits (default): the biased exponent field e of x is at least bias + L exactly when
///    |x| >= 2^L (inf and NaN have all ones), and adding (2^(exponent bits) - bias - L) units
///    of the exponent's lowest bit to (bits & exponent mask) carries into the sign position
///    exactly then; the carries are ORed (and, add, or: vectorisable). Plain add: L = E, the
///    constant is one unit, and only all ones carries.
///  - a scalar hardware FPU without vector unit (Cortex-M4F/M7): marks += (x * 2^(E - L)) * 0.
///    x * 2^(E - L) is exact, or infinite exactly when |x| >= 2^L (or x is inf or NaN), and
///    0 * inf and 0 * NaN are NaN, which sticks: a multiply and a multiply-accumulate instead of
///    a move to the integer side and three integer ones. Plain add: marks += x * 0.
template <class F> struct finite_marks<F, std::enable_if_t<std::is_floating_point_v<F>>> {
    static constexpr bool fpu =
#if defined(__ARM_FP) && !defined(__ARM_NEON) && !defined(__aarch64__)
        (__ARM_FP & (sizeof(F) == 4 ? 4 : 8)) != 0;
#else
        false;
#endif
    using B = math::detail::bits_of<F>;
    using marks = std::conditional_t<fpu, F, typename B::uint>;
    static constexpr int no_limit = B::max_exp + 1;  ///< E: 2^E overflows
    template <int L = no_limit> static void add(marks& m, F x) noexcept {
        static_assert(L >= 1 && L <= no_limit, "finite_marks::add<L>: 2^L must be a finite power of two above 1");
        if constexpr (fpu) {
            if constexpr (L == no_limit) {
                m = m + x * F(0);
            } else {
                constexpr F scale = math::detail::pow2<F>(no_limit - L);
                m = m + (x * scale) * F(0);
            }
        } else {
            using U = marks;
            constexpr int width = static_cast<int>(sizeof(F) * 8);
            constexpr U exponent = static_cast<U>(static_cast<U>((U{1} << (width - 1 - B::mantissa)) - 1U) << B::mantissa);
            constexpr U offset = static_cast<U>(static_cast<U>((U{1} << (width - 1 - B::mantissa)) - static_cast<U>(B::bias + L))
                                                << B::mantissa);
            U u = 0;
            std::memcpy(&u, &x, sizeof u);
            m |= static_cast<U>((u & exponent) + offset);
        }
    }
    static constexpr bool finite(marks m) noexcept {
        if constexpr (fpu) {
            return m == F(0);
        } else {
            return (m >> (sizeof(F) * 8 - 1)) == 0U;
        }
    }
};

/// The range check of the learned values fused into learn()'s update loops, for N values of
/// a floating type: start from start(), add(marks, x) for each new value (w, then v, then
/// sigma, each in index order), then ask within(marks, exact) once, exact() computing the
/// accumulator of state_range from the stored values. Two implementations of one definition:
///  - a scalar hardware FPU (Cortex-M4F/M7): the accumulator itself, one multiply-accumulate
///    per value (marks + x x, as the finiteness check's marks + x 0), then one compare with 0
///    (NaN compares false, inf is not below 0);
///  - elsewhere: the finiteness check's exponent carry with a lower threshold, 2^fast_log2, below
///    which N squares leave the accumulator below -2^(2 value_log2 - 1) (and, add, or per value:
///    vectorisable); only when a value is at or above it, exact() decides.
template <class F, std::size_t N> struct norm_marks {
    using R = state_range<F>;
    using M = finite_marks<F>;
    static constexpr bool fpu = M::fpu;
    using marks = typename M::marks;
    static constexpr int ceil_log2(std::size_t n) noexcept {
        int c = 0;
        while ((std::size_t{1} << c) < n) ++c;
        return c;
    }
    /// N values below 2^fast_log2 have a sum of squares below norm_limit / 2.
    static constexpr int fast_log2 = R::value_log2 - (ceil_log2(N) + 2) / 2;
    /// The saturation bound B = 2^saturation_log2 (docs/RELIABILITY.md, "Saturation"): N values
    /// within +-B are inside the range, whatever the rounding. N B^2 <= 2^(2 value_log2 - 2),
    /// since 2 floor((ceil(log2 N) + 3) / 2) >= ceil(log2 N) + 2; each rounded square is at most
    /// B^2 (a power of two, so exact, and rounding is monotone), and each rounded sum acc + s is
    /// at most acc + 2 s (the nearest float to acc + s is no farther from it than acc is); so
    /// the accumulator ends at most -2^(2 value_log2) + 2 N B^2 <= -norm_limit / 2 < 0.
    static constexpr int saturation_log2 = R::value_log2 - (ceil_log2(N) + 3) / 2;
    static constexpr F saturation = math::detail::pow2<F>(saturation_log2);
    static constexpr marks start() noexcept {
        if constexpr (fpu) {
            return R::norm_start;
        } else {
            return marks{};
        }
    }
    SRL_ALWAYS_INLINE static void add(marks& m, F x) noexcept {
        if constexpr (fpu) {
            m = add_square(m, x);
        } else {
            M::template add<fast_log2>(m, x);
        }
    }
    template <class Exact> static bool within(marks m, Exact&& exact) noexcept {
        if constexpr (fpu) {
            (void)exact;
            return m < F(0);
        } else {
            return M::finite(m) || exact() < F(0);
        }
    }
};

/// The Agent's saturation of the learned values (float and double): every p[i] beyond +-bound
/// set to +-bound, in index order; false, stopping there, at a NaN (which no bound makes a value
/// of). A function of its own, shared by every Agent of F: a slow path, kept out of learn().
template <class F> SRL_NOINLINE bool saturate_values(F* p, std::size_t n, F bound) noexcept {
    for (std::size_t i = 0; i < n; ++i) {
        const F x = p[i];
        if (!(x == x)) return false;
        if (x > bound) {
            p[i] = bound;
        } else if (x < -bound) {
            p[i] = -bound;
        }
    }
    return true;
}

/// The rounding offsets of a type that rounds to nearest: none.
struct no_dither {
    static constexpr no_dither from_seed(std::uint64_t) noexcept { return {}; }
    static constexpr no_dither from_state(std::uint32_t) noexcept { return {}; }
    static constexpr std::uint32_t state() noexcept { return 0U; }
};

template <class F> struct floating_traits {
    static constexpr bool is_specialized = true;
    static constexpr bool has_non_finite = true;
    static constexpr F from_double(double x) noexcept { return static_cast<F>(x); }
    static constexpr double to_double(F x) noexcept { return static_cast<double>(x); }
    static constexpr bool is_finite(F x) noexcept { return math::is_finite(x); }
    SRL_SIZE_INLINE static constexpr F logistic(F z) noexcept { return F(1) / (F(1) + math::exp(-z)); }
    /// logistic(z) from e = math::exp(-z), the same operation (srl::Population computes e^-z
    /// for all its lanes at once).
    SRL_ALWAYS_INLINE static constexpr F logistic_of_exp(F e) noexcept { return F(1) / (F(1) + e); }
    static constexpr F uniform01(std::uint32_t bits) noexcept {
        return static_cast<F>(bits >> 8) * F(1.0 / 16777216.0);  // 24 bits: exact in float and double
    }
    SRL_ALWAYS_INLINE static F standard_normal(Xoshiro128ss& g) noexcept { return ziggurat::standard_normal<F>(g); }
    static constexpr F round_to_hundredths(F x) noexcept {
        return static_cast<F>(math::detail::round_to_int(x * F(100))) / F(100);
    }
    static constexpr F div_count(F x, std::size_t n) noexcept { return x / static_cast<F>(n); }
    using dither = no_dither;
    static constexpr F mul(F a, F b, dither&) noexcept { return a * b; }
    static constexpr F mul_add(F x, F a, F b, dither&) noexcept { return x + a * b; }
    static constexpr F dot(F a, F b, F c, F d, dither&) noexcept { return a * b + c * d; }
};

}  // namespace detail

template <> struct scalar_traits<float> : detail::floating_traits<float> {
    static constexpr const char* name = "float";
};
template <> struct scalar_traits<double> : detail::floating_traits<double> {
    static constexpr const char* name = "double";
};

/// All of p[0..n) finite (always true for a type without inf and NaN).
template <class T> bool all_finite(const T* p, std::size_t n) noexcept {
    if constexpr (!scalar_traits<T>::has_non_finite) {
        (void)p;
        (void)n;
        return true;
    } else {
        using M = detail::finite_marks<T>;
        typename M::marks marks{};
        for (std::size_t i = 0; i < n; ++i) M::add(marks, p[i]);
        return M::finite(marks);
    }
}

}  // namespace srl
