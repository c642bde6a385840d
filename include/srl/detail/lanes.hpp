// SPDX-License-Identifier: MIT
// Lane-wise kernels of srl::Population: the same operation for every lane of a lane-contiguous
// array (one value of each lane side by side), written as loops over the lanes without control
// flow so that a compiler can run them in vector registers. Each kernel gives, lane by lane, the
// bits of the scalar function it stands for (named beside it); where that function has a rare
// slow path, the kernel runs its fast path for every lane at once and then the slow path, the
// very same function, for the lanes that need it, one by one.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <type_traits>

#include "config.hpp"
#include "../math.hpp"
#include "../random.hpp"
#include "../scalar.hpp"
#include "../ziggurat.hpp"

// SRL_LANE_LOOP before a loop over the lanes, SRL_LANE_LOOP_OR(x) before one that also ORs into
// the unsigned x: `#pragma omp simd` where the build asks for it (-fopenmp-simd
// -DSRL_OPENMP_SIMD=1, as host/simd does), which keeps GCC from unrolling these short loops
// completely before its vectoriser sees them (at -O3 it does so for up to 16 iterations, and
// then vectorises the straight-line code only in part) and states that the lanes do not depend
// on each other. Elsewhere nothing: the same code, compiled as the compiler sees fit.
#if defined(SRL_OPENMP_SIMD) && SRL_OPENMP_SIMD
#define SRL_PRAGMA_(text) _Pragma(#text)
#define SRL_LANE_LOOP SRL_PRAGMA_(omp simd)
#define SRL_LANE_LOOP_OR(x) SRL_PRAGMA_(omp simd reduction(| : x))
#else
#define SRL_LANE_LOOP
#define SRL_LANE_LOOP_OR(x)
#endif

namespace srl::detail::lanes {

/// One value per lane.
template <class V, std::size_t Lanes> using Lane = std::array<V, Lanes>;

/// An unsigned integer as wide as T (1, 2, 4 or 8 bytes): a lane's flag beside T's values.
template <class T>
using mask_for = std::conditional_t<
    sizeof(T) == 1, std::uint8_t,
    std::conditional_t<sizeof(T) == 2, std::uint16_t, std::conditional_t<sizeof(T) == 4, std::uint32_t, std::uint64_t>>>;

/// The xoshiro128** generators of every lane, word by word: s0[l], s1[l], s2[l], s3[l] are
/// lane l's four state words (Xoshiro128ss::state(0..3)).
template <std::size_t Lanes> struct Generators {
    Lane<std::uint32_t, Lanes> s0, s1, s2, s3;  // no initialisers: the kernels' scratch copies are not cleared

    Xoshiro128ss get(std::size_t l) const noexcept { return Xoshiro128ss::from_state(s0[l], s1[l], s2[l], s3[l]); }
    void set(std::size_t l, const Xoshiro128ss& g) noexcept {
        s0[l] = g.state(0);
        s1[l] = g.state(1);
        s2[l] = g.state(2);
        s3[l] = g.state(3);
    }
    /// Takes `from`'s generators in the lanes where keep[l] is not 0.
    template <class M> void take(const Generators& from, const Lane<M, Lanes>& keep) noexcept {
        SRL_LANE_LOOP for (std::size_t l = 0; l < Lanes; ++l) {
            s0[l] = keep[l] != 0U ? from.s0[l] : s0[l];
            s1[l] = keep[l] != 0U ? from.s1[l] : s1[l];
            s2[l] = keep[l] != 0U ? from.s2[l] : s2[l];
            s3[l] = keep[l] != 0U ? from.s3[l] : s3[l];
        }
    }
};

/// The index of the lowest set bit of x != 0.
template <class U> SRL_ALWAYS_INLINE int lowest_bit(U x) noexcept {
#if defined(__GNUC__) || defined(__clang__)
    if constexpr (sizeof(U) <= sizeof(unsigned)) {
        return __builtin_ctz(static_cast<unsigned>(x));
    } else {
        return __builtin_ctzll(static_cast<unsigned long long>(x));
    }
#else
    int i = 0;
    while (((x >> i) & 1U) == 0U) ++i;
    return i;
#endif
}

/// A floating type whose scalar_traits sample with srl::ziggurat and compute the logistic from
/// srl::math::exp (float, double): the kernels below have a vector form for it.
template <class T> inline constexpr bool vector_floating = std::is_same_v<T, float> || std::is_same_v<T, double>;

/// One step of the ziggurat's fast path for every lane, at position p of the lanes' streams of
/// words (p < 32): each generator steps once, from `before` into g; value[l] is the deviate when the word fell inside
/// its layer's rectangle (ziggurat::standard_normal<F>'s test), and bit p of missed[l] is set
/// when it did not.
template <class F, std::size_t Lanes>
SRL_ALWAYS_INLINE void normal_fast(const Generators<Lanes>& before, Generators<Lanes>& g, std::size_t p,
                                   Lane<std::uint32_t, Lanes>& word, Lane<F, Lanes>& value,
                                   Lane<std::uint32_t, Lanes>& missed) noexcept {
    SRL_LANE_LOOP for (std::size_t l = 0; l < Lanes; ++l) {
        std::uint32_t s0 = before.s0[l];
        std::uint32_t s1 = before.s1[l];
        std::uint32_t s2 = before.s2[l];
        std::uint32_t s3 = before.s3[l];
        const std::uint32_t u = Xoshiro128ss::next(s0, s1, s2, s3);
        g.s0[l] = s0;
        g.s1[l] = s1;
        g.s2[l] = s2;
        g.s3[l] = s3;
        const std::uint32_t m = u >> 9;
        // the table indices as signed 32-bit values: what a vector gather takes
        const std::uint32_t miss = m < ziggurat::thresholds.k[static_cast<std::int32_t>(u & 0xFFU)] ? 0U : 1U;
        value[l] = static_cast<F>(m) * ziggurat::float_tables<F>.ws[static_cast<std::int32_t>(u & 0x1FFU)];
        word[l] = u;
        missed[l] |= miss << p;
    }
}

/// The number of trailing zero bits of x (32 for 0).
SRL_ALWAYS_INLINE unsigned trailing_zeros(std::uint32_t x) noexcept {
    if (x == 0U) return 32U;
#if defined(__GNUC__) || defined(__clang__)
    return static_cast<unsigned>(__builtin_ctz(x));
#else
    unsigned i = 0;
    while (((x >> i) & 1U) == 0U) ++i;
    return i;
#endif
}

/// z[first + s][l], s < Count (at most 32): the next Count standard normals of lane l's
/// generator, as Count calls of ziggurat::standard_normal<F> give them, for every lane; g ends
/// where those calls leave each generator.
///
/// The fast path runs for all lanes at once, position by position along each lane's stream of
/// words, recording each position's word, each generator after it and where words missed their
/// rectangle. A lane whose Count words all hit (most lanes: about 1 word in 70 misses) has the
/// fast path's values as its deviates. A lane that missed is then walked through by itself: at
/// a miss it calls the slow path, ziggurat::detail::standard_normal_slow, with that word and the
/// generator after it, which takes more words of the lane's stream; the draws that follow are
/// the fast path's values from where the slow path left the stream (found by its generator
/// among the recorded ones) up to the next miss, and the last draws, whose words lie beyond the
/// recorded ones, ziggurat::standard_normal<F> itself. So no lane's slow path holds up the
/// vector code of the other lanes.
template <class F, std::size_t Lanes, std::size_t Count, std::size_t N>
void standard_normals(Generators<Lanes>& g, std::array<Lane<F, Lanes>, N>& z, std::size_t first) noexcept {
    static_assert(vector_floating<F>, "srl::detail::lanes::standard_normals: float or double");
    static_assert(Lanes <= 64, "srl::detail::lanes::standard_normals: at most 64 lanes (a bit each)");
    static_assert(Count >= 1 && Count <= 32 && Count <= N, "srl::detail::lanes::standard_normals: 1 to 32 draws");
    using Bits = std::conditional_t<(Lanes <= 32), std::uint32_t, std::uint64_t>;
    std::array<Generators<Lanes>, Count> after;  // after[p]: each generator after position p's word
    std::array<Lane<std::uint32_t, Lanes>, Count> words;
    Lane<std::uint32_t, Lanes> missed;  // bit p of missed[l]: lane l's word p missed
    missed.fill(0U);
    Lane<F, Lanes>* const out = z.data() + first;
    normal_fast<F, Lanes>(g, after[0], 0, words[0], out[0], missed);
    for (std::size_t p = 1; p < Count; ++p) normal_fast<F, Lanes>(after[p - 1], after[p], p, words[p], out[p], missed);
    g = after[Count - 1];
    Bits walk = 0;  // the lanes with a miss
    for (std::size_t l = 0; l < Lanes; ++l) walk |= static_cast<Bits>(static_cast<Bits>(missed[l] != 0U) << l);
    while (SRL_UNLIKELY(walk != 0U)) {
        const auto l = static_cast<std::size_t>(lowest_bit(walk));
        walk &= static_cast<Bits>(walk - 1U);
        const std::uint32_t miss = missed[l];
        // draw s's word is at position p >= s, so out[s] is written only at or behind p; the
        // draws before the first miss are right already
        std::size_t p = trailing_zeros(miss);
        std::size_t s = p;
        Xoshiro128ss gl = after[p].get(l);
        for (;;) {
            // position p missed: the slow path from its word
            const ziggurat::detail::NormalDraw<F> d = ziggurat::detail::standard_normal_slow<F>(after[p].get(l), words[p][l]);
            out[s++][l] = d.value;
            gl = d.g;
            // the position after the one where the slow path left the stream (Count: not among
            // the next 8 recorded ones)
            std::size_t next = Count;
            for (std::size_t q = p + 1; q < Count && q <= p + 8; ++q) {
                const Generators<Lanes>& a = after[q];
                const bool here = a.s0[l] == gl.state(0) && a.s1[l] == gl.state(1) && a.s2[l] == gl.state(2) &&
                                  a.s3[l] == gl.state(3);
                next = here ? q + 1 : next;
            }
            if (next == Count) break;  // gl is past the recorded positions (or at their end)
            // the run of hits from position `next` up to the next miss or the last position
            p = next;
            const std::size_t stop = trailing_zeros(miss >> p) + p;
            const std::size_t end = stop < Count ? stop : Count;
            for (; p < end; ++p, ++s) out[s][l] = out[p][l];
            if (p == Count) {
                gl = after[Count - 1].get(l);
                break;
            }
        }
        for (; s < Count; ++s) out[s][l] = ziggurat::standard_normal<F>(gl);  // words beyond the recorded ones
        g.set(l, gl);
    }
}

/// standard_normals for z[0 .. Count), in groups of at most 8 draws: a lane's slow path then
/// moves at most 7 of its draws.
template <class F, std::size_t Lanes, std::size_t Count>
void standard_normals(Generators<Lanes>& g, std::array<Lane<F, Lanes>, Count>& z) noexcept {
    constexpr std::size_t group = 8;
    if constexpr (Count >= group) {
        for (std::size_t first = 0; first + group <= Count; first += group) standard_normals<F, Lanes, group>(g, z, first);
    }
    if constexpr (Count % group != 0) standard_normals<F, Lanes, Count % group>(g, z, Count - Count % group);
}

/// exp_fast's table as two columns (its entries' bits, their tails), so that a vector gather
/// reads each: the same values as math::detail::exp_limits<F>::table.
template <class F> struct ExpColumns {
    using table = typename math::detail::exp_limits<F>::table;
    using U = typename math::detail::bits_of<F>::uint;
    U bits[table::size];
    F tail[table::size];
    constexpr ExpColumns() noexcept : bits{}, tail{} {
        for (int j = 0; j < table::size; ++j) {
            bits[j] = table::table[j].bits;
            tail[j] = table::table[j].tail;
        }
    }
};
template <class F> inline constexpr ExpColumns<F> exp_columns{};

/// math::detail::exp_fast(x) at run time, its table read from exp_columns.
template <class F> SRL_ALWAYS_INLINE F exp_fast(F x) noexcept {
    using C = ExpColumns<F>;
    const math::detail::exp_reduction<F> red = math::detail::exp_reduce(x);
    const typename C::U kb = math::detail::exp_shifted_bits(red);
    const auto j = static_cast<std::int32_t>(kb & static_cast<typename C::U>(C::table::size - 1));  // a gather's index
    return math::detail::exp_from_entry(red, kb, exp_columns<F>.bits[j], exp_columns<F>.tail[j]);
}

/// y[l] = scalar_traits<T>::logistic(z[l]) for every lane. float and double: e^-z by
/// math::detail::exp_fast for all lanes (as math::exp computes it inside its fast range; outside
/// it exp_fast gives some value without undefined behaviour: its table index is masked), then
/// logistic_of_exp; the lanes outside the range again by math::detail::exp_slow, one by one.
/// Other types: the scalar function, lane by lane.
template <class T, std::size_t Lanes>
SRL_ALWAYS_INLINE void logistic(const Lane<T, Lanes>& z, Lane<T, Lanes>& y) noexcept {
    using tr = scalar_traits<T>;
    if constexpr (vector_floating<T>) {
        std::uint32_t any_slow = 0;
        SRL_LANE_LOOP_OR(any_slow) for (std::size_t l = 0; l < Lanes; ++l) {
            const T x = -z[l];
            any_slow |= math::detail::exp_in_fast_range(x) ? 0U : 1U;
            y[l] = tr::logistic_of_exp(exp_fast(x));
        }
        if (SRL_UNLIKELY(any_slow != 0U)) {
            for (std::size_t l = 0; l < Lanes; ++l) {
                const T x = -z[l];
                if (!math::detail::exp_in_fast_range(x)) y[l] = tr::logistic_of_exp(math::detail::exp_slow(x));
            }
        }
    } else {
        for (std::size_t l = 0; l < Lanes; ++l) y[l] = tr::logistic(z[l]);
    }
}

}  // namespace srl::detail::lanes
