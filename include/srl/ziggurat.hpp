// SPDX-License-Identifier: MIT
// The Gaussian sampler: Marsaglia & Tsang's ziggurat (2000) with 256 layers,
// with Doornik's (2005) fix of drawing the layer index, the sign and the
// magnitude from disjoint bits of one 32-bit word (8 + 1 + 23 bits).
//
// The layer tables are computed at compile time from R and V with srl::math
// (portable IEEE operations), so every compiler and target gets the same
// tables; the fixed-point sampler (srl/fixed/ziggurat.hpp) converts the same tables to
// integers at compile time.
#pragma once

#include <cstddef>
#include <cstdint>

#include "math.hpp"
#include "random.hpp"

namespace srl {
namespace ziggurat {

inline constexpr std::size_t layers = 256;
inline constexpr int magnitude_bits = 23;
/// x_1: where the tail of the half-normal begins (solves the 256-layer closure).
inline constexpr double r = 3.6541528853610088;
/// The area of each layer under f(x) = exp(-x^2/2).
inline constexpr double v = 4.92867323399e-3;

struct Tables {
    double x[layers + 1];        // x[0] = v / f(r) (base strip as a rectangle), x[1] = r, ..., x[256] = 0
    double f[layers + 1];        // f[i] = exp(-x[i]^2 / 2), f[256] = 1
    std::uint32_t k[layers];     // accept magnitude m (23 bits) in layer i at once when m < k[i]
};

constexpr Tables make_tables() noexcept {
    Tables t{};
    const double fr = math::exp(-0.5 * r * r);
    t.x[0] = v / fr;
    t.x[1] = r;
    t.f[0] = fr;
    t.f[1] = fr;
    for (std::size_t i = 1; i + 1 < layers; ++i) {
        t.x[i + 1] = math::sqrt_newton(-2.0 * math::log(t.f[i] + v / t.x[i]));
        t.f[i + 1] = math::exp(-0.5 * t.x[i + 1] * t.x[i + 1]);
    }
    t.x[layers] = 0.0;
    t.f[layers] = 1.0;
    constexpr double scale = static_cast<double>(std::uint32_t{1} << magnitude_bits);
    for (std::size_t i = 0; i < layers; ++i) {
        t.k[i] = static_cast<std::uint32_t>(scale * (t.x[i + 1] / t.x[i]));
    }
    return t;
}

/// The full tables, for compile-time use (the fast paths read the small copies below).
inline constexpr Tables tables = make_tables();

/// The acceptance thresholds alone, so the run-time image holds no double table.
struct Thresholds {
    std::uint32_t k[layers];
    constexpr Thresholds() noexcept : k{} {
        for (std::size_t i = 0; i < layers; ++i) k[i] = tables.k[i];
    }
};
inline constexpr Thresholds thresholds{};

/// Per-floating-type copies of the tables the sampler reads.
template <class F> struct FloatTables {
    F ws[2 * layers];   // ws[s * 256 + i] = (1 - 2 s) x[i] / 2^23: magnitude m -> signed abscissa
    F f[layers + 1];
    constexpr FloatTables() noexcept : ws{}, f{} {
        constexpr double inv_scale = 1.0 / static_cast<double>(std::uint32_t{1} << magnitude_bits);
        for (std::size_t i = 0; i < layers; ++i) {
            ws[i] = static_cast<F>(tables.x[i] * inv_scale);
            ws[layers + i] = -ws[i];
        }
        for (std::size_t i = 0; i <= layers; ++i) f[i] = static_cast<F>(tables.f[i]);
    }
};
template <class F> inline constexpr FloatTables<F> float_tables{};

/// float's fast path reads this table instead: for each 9-bit index u & 0x1FF of a word u (the
/// layer i = u & 0xFF and the sign bit 8), the layer's acceptance threshold thresholds.k[i] and
/// the signed abscissa float_tables<float>.ws[u & 0x1FF] side by side, so that one address serves
/// both loads (one instruction less per draw on a Cortex-M4F; double keeps the two tables); and
/// the densities f[i] alone for the slow path.
struct FastEntry {
    std::uint32_t k;
    float ws;
};
struct FastTableFloat {
    FastEntry e[2 * layers];
    float f[layers + 1];
    constexpr FastTableFloat() noexcept : e{}, f{} {
        for (std::size_t j = 0; j < 2 * layers; ++j) e[j] = {thresholds.k[j & (layers - 1)], float_tables<float>.ws[j]};
        for (std::size_t i = 0; i <= layers; ++i) f[i] = float_tables<float>.f[i];
    }
};
inline constexpr FastTableFloat fast_table_float{};

namespace detail {
/// The threshold and the signed abscissa of a word's index j = u & 0x1FF, and the density f[i].
template <class F> struct LayerRead {
    static constexpr const FloatTables<F>& t = float_tables<F>;
    SRL_ALWAYS_INLINE static std::uint32_t k(std::uint32_t j) noexcept { return thresholds.k[j & 0xFFU]; }
    SRL_ALWAYS_INLINE static F ws(std::uint32_t j) noexcept { return t.ws[j]; }
    SRL_ALWAYS_INLINE static F f(std::uint32_t i) noexcept { return t.f[i]; }
};
template <> struct LayerRead<float> {
    SRL_ALWAYS_INLINE static std::uint32_t k(std::uint32_t j) noexcept { return fast_table_float.e[j].k; }
    SRL_ALWAYS_INLINE static float ws(std::uint32_t j) noexcept { return fast_table_float.e[j].ws; }
    SRL_ALWAYS_INLINE static float f(std::uint32_t i) noexcept { return fast_table_float.f[i]; }
};
}  // namespace detail

/// Uniform on (0, 1] with 24 bits, exact in float and double.
template <class F> constexpr F uniform_open01(Xoshiro128ss& g) noexcept {
    return static_cast<F>((g.next() >> 8) + 1U) * F(1.0 / 16777216.0);
}

namespace detail {

/// What the slow path hands back: the deviate and the generator's new state.
template <class F> struct NormalDraw {
    F value;
    Xoshiro128ss g;
};

/// The rest of a draw whose first word u missed the rectangle of its layer: the wedge
/// test, the tail (Marsaglia 1964) in the base strip, and on rejection the whole
/// algorithm again with fresh words. Out of line, with the generator by value in and
/// out, so that its state never needs an address in the caller (it stays in
/// registers on the fast path).
template <class F> SRL_NOINLINE NormalDraw<F> standard_normal_slow(Xoshiro128ss g, std::uint32_t u) noexcept {
    using t = LayerRead<F>;
    constexpr F tail_start = static_cast<F>(r);
    for (;;) {
        const std::uint32_t i = u & 0xFFU;
        const std::uint32_t m = u >> 9;
        const F x = static_cast<F>(m) * t::ws(u & 0x1FFU);   // signed by bit 8
        if (m < t::k(u & 0x1FFU)) return {x, g};
        if (i == 0U) {
            F a = F(0);
            F b = F(0);
            do {
                a = -math::log(uniform_open01<F>(g)) / tail_start;
                b = -math::log(uniform_open01<F>(g));
            } while (b + b < a * a);
            return {(u & 0x100U) != 0U ? -(tail_start + a) : tail_start + a, g};
        }
        const F y = t::f(i) + uniform_open01<F>(g) * (t::f(i + 1) - t::f(i));
        if (y < math::exp(F(-0.5) * x * x)) return {x, g};
        u = g.next();
    }
}

}  // namespace detail

/// A standard normal deviate in float or double. Same bits for the same generator
/// state on every IEEE-754 platform. Inlined into the caller: the fast path (~98.5% of
/// draws) is one 32-bit draw, a threshold load and compare, a conversion and one
/// multiply by a signed table entry (the sign bit is the 9th bit of the table index:
/// m * (-w) = -(m * w) exactly, no branch and no multiply by +-1). The wedge and the
/// tail are the out-of-line rest (detail::standard_normal_slow). Always inlined, also
/// at -Os: a call would take the generator's address and keep its state in memory.
template <class F> SRL_ALWAYS_INLINE F standard_normal(Xoshiro128ss& g) noexcept {
    static_assert(sizeof(F) == 4 || sizeof(F) == 8, "floating-point sampler: float or double");
    const std::uint32_t u = g.next();
    const std::uint32_t m = u >> 9;
    using t = detail::LayerRead<F>;  // thresholds.k[u & 0xFF], float_tables<F>.ws[u & 0x1FF]
    if (SRL_LIKELY(m < t::k(u & 0x1FFU))) return static_cast<F>(m) * t::ws(u & 0x1FFU);
    const detail::NormalDraw<F> d = detail::standard_normal_slow<F>(g, u);
    g = d.g;
    return d.value;
}

}  // namespace ziggurat
}  // namespace srl
