// How a scalar type plugs into the learners: one traits class per type
// (float and double here; srl::fixed<...> in fixed_traits.hpp).
//
// A specialisation provides, all noexcept:
//   is_specialized, has_non_finite, name
//   constexpr T from_double(double)   compile-time constants only (Params defaults)
//   constexpr double to_double(T)     inspection on the host
//   constexpr T zero(), one()
//   T from_ratio(int32 num, int32 den) num / den (den > 0)
//   T div_count(T x, size_t n)        x / n for a dimension n >= 1
//   T div(T a, T b)                   a / b, called only with b > 0
//   T mul_unit(T u, T b)             u b for u in [0, 1] (cannot overflow)
//   T abs(T), T logistic(T z) = 1 / (1 + e^-z), bool is_finite(T)
//   bool all_finite(const T*, size_t)  (used only when has_non_finite)
//   finite_mark, add_finite_mark(finite_mark&, T), marks_finite(finite_mark)
//                                     the same check fused into loops (only when has_non_finite)
//   T round_to_hundredths(T)          the authors' 2-decimal rounding of initial values
//   T uniform01(uint32 bits)          [0, 1) from 32 random bits
//   accumulator, widen(T), narrow_div_count(accumulator, n), max_sum_terms
//                                     the forward pass's sums (and mean_k y_k) are kept in
//                                     `accumulator`, then divided by the dimension and narrowed
//                                     (floating types: T itself; narrow 16-bit fixed: 32 bits);
//                                     a sum has at most max_sum_terms terms
//   accumulator widen_product(u, b)   u b, u in [0, 1], as a term of the hidden sums
//   T standard_normal(Xoshiro128ss&)  N(0, 1)
//   weight                            the type of the output weights w_kj (T, or for 16-bit
//                                     fixed point a format with one more integer bit)
//   weight to_weight(T)               a T as a weight (the Params' weight bounds)
//   accumulator widen_synapse(y, w, eps)  y (w + eps) as a term of the output sums
//   T mul_weight(a, w)                a w (the backpropagated sum)
// The updates of learn() (fixed point rounds them stochastically, fixed_rounding.hpp):
//   dither                             the offsets' generator: from_seed(u64), from_state(u32),
//                                      state(), an empty struct for floating types
//   T mul(a, b, dither&)               a b
//   T add_mul(x, a, b, dither&)        x + a b (the v and eq. 5 sigma updates)
//   weight add_mul_weight(w, a, b, dither&)  w + a b (the w update)
//   T reinforce_sigma(sigma, eps, eta_delta, divisor, d&)
//                                      sigma + eta_delta (eps^2 - sigma^2) / divisor (eq. 4; divisor is
//                                      sigma, or 1 where sigma = 0 and so eps = 0)
//   T mix(d, a, b, dither&)            d a + (1 - d) b (footnote 5's r_hat)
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

namespace detail {

template <class F> struct floating_traits {
    static constexpr bool is_specialized = true;
    static constexpr bool has_non_finite = true;
    static constexpr F from_double(double x) noexcept { return static_cast<F>(x); }
    static constexpr double to_double(F x) noexcept { return static_cast<double>(x); }
    static constexpr F zero() noexcept { return F(0); }
    static constexpr F one() noexcept { return F(1); }
    static constexpr F from_ratio(std::int32_t num, std::int32_t den) noexcept {
        return static_cast<F>(num) / static_cast<F>(den);
    }
    static constexpr F div_count(F x, std::size_t n) noexcept { return x / static_cast<F>(n); }
    static constexpr F div(F a, F b) noexcept { return a / b; }
    /// u b for u in [0, 1]; fixed point uses the bound to skip its saturation test.
    static constexpr F mul_unit(F u, F b) noexcept { return u * b; }
    /// |x|: one instruction (vabs, andpd) where the compiler has the builtin; math::abs
    /// (a compare and a negation) elsewhere. They differ only on -0, which both map to a zero.
    static constexpr F abs(F x) noexcept {
#if defined(__GNUC__) || defined(__clang__)
        if constexpr (sizeof(F) == 4) {
            return __builtin_fabsf(x);
        } else {
            return __builtin_fabs(x);
        }
#else
        return math::abs(x);
#endif
    }
    static constexpr F logistic(F z) noexcept { return F(1) / (F(1) + math::exp(-z)); }
    static constexpr bool is_finite(F x) noexcept { return math::is_finite(x); }
    /// The finiteness check, fused into the Agent's update loops: start from
    /// finite_mark{}, add_finite_mark(marks, x) for every value, then ask marks_finite
    /// once. Two exact implementations, chosen for the target:
    ///  - bits (default): an exponent of all ones marks inf and NaN, and adding one unit
    ///    of the exponent's lowest bit to (bits & exponent mask) carries into the sign
    ///    position exactly then; the carries are ORed (and, add, or: vectorisable).
    ///  - a scalar hardware FPU without vector unit (Cortex-M4F/M7): marks += x * 0, which
    ///    adds a zero exactly when x is finite and NaN otherwise (0 * inf and 0 * NaN are
    ///    NaN, and NaN sticks): one multiply-accumulate (vmla, not fused: -ffp-contract=off
    ///    changes nothing here) instead of a move to the integer side and three integer ones.
    static constexpr bool fpu_marks =
#if defined(__ARM_FP) && !defined(__ARM_NEON) && !defined(__aarch64__)
        (__ARM_FP & (sizeof(F) == 4 ? 4 : 8)) != 0;
#else
        false;
#endif
    using finite_mark = std::conditional_t<fpu_marks, F, typename math::detail::bits_of<F>::uint>;
    static void add_finite_mark(finite_mark& marks, F x) noexcept {
        if constexpr (fpu_marks) {
            marks = marks + x * F(0);
        } else {
            using B = math::detail::bits_of<F>;
            using U = finite_mark;
            constexpr int width = static_cast<int>(sizeof(F) * 8);
            constexpr U exponent = static_cast<U>(static_cast<U>((U{1} << (width - 1 - B::mantissa)) - 1U) << B::mantissa);
            constexpr U unit = static_cast<U>(U{1} << B::mantissa);
            U u = 0;
            std::memcpy(&u, &x, sizeof u);
            marks |= static_cast<U>((u & exponent) + unit);
        }
    }
    static constexpr bool marks_finite(finite_mark marks) noexcept {
        if constexpr (fpu_marks) {
            return marks == F(0);
        } else {
            return (marks >> (sizeof(F) * 8 - 1)) == 0U;
        }
    }
    /// All of p[0..n) finite.
    static bool all_finite(const F* p, std::size_t n) noexcept {
        finite_mark marks{};
        for (std::size_t i = 0; i < n; ++i) add_finite_mark(marks, p[i]);
        return marks_finite(marks);
    }
    static constexpr F round_to_hundredths(F x) noexcept {
        return static_cast<F>(math::detail::round_to_int(x * F(100))) / F(100);
    }
    static constexpr F uniform01(std::uint32_t bits) noexcept {
        return static_cast<F>(bits >> 8) * F(1.0 / 16777216.0);  // 24 bits: exact in float and double
    }
    SRL_ALWAYS_INLINE static F standard_normal(Xoshiro128ss& g) noexcept { return ziggurat::standard_normal<F>(g); }
    using accumulator = F;
    static constexpr std::size_t max_sum_terms = ~std::size_t{0};
    static constexpr F widen(F x) noexcept { return x; }
    static constexpr F widen_product(F u, F b) noexcept { return u * b; }
    static constexpr F narrow_div_count(F sum, std::size_t n) noexcept { return sum / static_cast<F>(n); }
    using weight = F;
    static constexpr F to_weight(F x) noexcept { return x; }
    static constexpr F mul_weight(F a, F w) noexcept { return a * w; }
    // The update hooks (see the list above): plain IEEE arithmetic, exactly the expressions
    // the Agent used before the hooks existed, so float and double results are unchanged.
    struct dither {
        static constexpr dither from_seed(std::uint64_t) noexcept { return {}; }
        static constexpr dither from_state(std::uint32_t) noexcept { return {}; }
        static constexpr std::uint32_t state() noexcept { return 0U; }
    };
    static constexpr F mul(F a, F b, dither&) noexcept { return a * b; }
    static constexpr F add_mul(F x, F a, F b, dither&) noexcept { return x + a * b; }
    static constexpr F add_mul_weight(F x, F a, F b, dither&) noexcept { return x + a * b; }
    static constexpr F reinforce_sigma(F sigma, F eps, F eta_delta, F divisor, dither&) noexcept {
        return sigma + div(eta_delta * (eps * eps - sigma * sigma), divisor);
    }
    static constexpr F mix(F d, F a, F b, dither&) noexcept { return d * a + (F(1) - d) * b; }
    static constexpr F widen_synapse(F y, F w, F eps) noexcept { return y * (w + eps); }
};

}  // namespace detail

template <> struct scalar_traits<float> : detail::floating_traits<float> {
    static constexpr const char* name = "float";
};
template <> struct scalar_traits<double> : detail::floating_traits<double> {
    static constexpr const char* name = "double";
};

}  // namespace srl
