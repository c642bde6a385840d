// SPDX-License-Identifier: MIT
// Lane-wise kernels of srl::Population: the same operation for every lane of a lane-contiguous
// array (one value of each lane side by side), written as loops over the lanes without control
// flow so that a compiler can run them in vector registers. Each kernel gives, lane by lane, the
// bits of the scalar function it stands for (named beside it); where that function has a rare
// slow path, the kernel runs its fast path for every lane at once and then the slow path for
// the lanes that need it, one by one: the very same function, except the ziggurat's wedge test,
// which standard_normals makes with the slow path's own operations (it must follow any change
// of ziggurat::detail::standard_normal_slow; the Population's tests compare every lane with
// its Agent). One function for both cost the firmware's slow path 40 bytes of stack and 80 of
// flash on the Cortex-M4F, and 8 instructions per trial on the RV32IMAFC.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <cstring>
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

static_assert(sizeof(ziggurat::FastEntry) == 8 && offsetof(ziggurat::FastEntry, ws) == 4,
              "srl::detail::lanes: ziggurat::FastEntry read as one 64-bit word");
/// Where the first 4 bytes of a 64-bit word read from memory lie in it (ziggurat::FastEntry's k,
/// ExpColumns<float>::Pair's bits): its low half, or (big-endian) its high half.
#if defined(__BYTE_ORDER__) && defined(__ORDER_BIG_ENDIAN__) && __BYTE_ORDER__ == __ORDER_BIG_ENDIAN__
inline constexpr unsigned first_half_shift = 32;
#else
inline constexpr unsigned first_half_shift = 0;
#endif

/// One step of the ziggurat's fast path for every lane, at position p of the lanes' streams of
/// words (p < 32): each generator steps once, from `before` into g (which may be `before`
/// itself); value[l] is the deviate when the word fell inside its layer's rectangle
/// (ziggurat::standard_normal<F>'s test), and bit p of missed[l] is set when it did not.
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
        std::uint32_t k = 0;
        F ws = 0;
        if constexpr (std::is_same_v<F, float>) {
            // float: the threshold and the abscissa side by side (ziggurat::FastEntry), one 64-bit gather
            std::uint64_t entry = 0;
            std::memcpy(&entry, &ziggurat::fast_table_float.e[static_cast<std::int32_t>(u & 0x1FFU)], sizeof entry);
            k = static_cast<std::uint32_t>(entry >> first_half_shift);
            const auto ws_bits = static_cast<std::uint32_t>(entry >> (32U - first_half_shift));
            std::memcpy(&ws, &ws_bits, sizeof ws);
        } else {
            k = ziggurat::thresholds.k[static_cast<std::int32_t>(u & 0xFFU)];
            ws = ziggurat::float_tables<F>.ws[static_cast<std::int32_t>(u & 0x1FFU)];
        }
        const std::uint32_t miss = m < k ? 0U : 1U;
        value[l] = static_cast<F>(m) * ws;
        word[l] = u;
        missed[l] |= miss << p;
    }
}

// The ziggurat's 256 thresholds by AVX-512 permutes instead of a gather (GCC on x86: its vector
// extensions; the table in 16 registers, eight two-register permutes and a select by the index's
// top three bits), where host code has said that it runs the lanes' kernels compiled for
// AVX-512 (srl::host::simd::run sets wide_lookups there). A look-up is a look-up: the same
// values as thresholds.k[i]. Elsewhere (other compilers and targets, the other instruction sets)
// the threshold is read as before, by a gather or a load per lane.
#if defined(__GNUC__) && !defined(__clang__) && (defined(__x86_64__) || defined(__i386__))
#define SRL_LANES_WIDE_LOOKUPS 1
/// True while host code runs the lanes' kernels compiled for AVX-512 on this thread.
inline thread_local bool wide_lookups = false;

/// k[l] = ziggurat::thresholds.k[words[l] & 0xFF] for l < N, 16 lanes at a time by permutes
/// (the rest one by one). Inlined only into code compiled for AVX-512.
template <std::size_t N>
__attribute__((target("avx512f"))) inline void thresholds_by_permutes(const std::array<std::uint32_t, N>& words,
                                                                      std::array<std::uint32_t, N>& k) noexcept {
    typedef std::uint32_t V __attribute__((vector_size(64)));
    typedef std::int32_t M __attribute__((vector_size(64)));
    V t[16];
    for (std::size_t q = 0; q < 16; ++q) std::memcpy(&t[q], ziggurat::thresholds.k + 16 * q, sizeof(V));
    for (std::size_t c = 0; c < N / 16 * 16; c += 16) {
        V w;
        std::memcpy(&w, words.data() + c, sizeof w);
        const V low = w & 31U;  // the entry within a pair of registers
        V r[8];
        for (std::size_t q = 0; q < 8; ++q) r[q] = __builtin_shuffle(t[2 * q], t[2 * q + 1], low);
        const M b5 = reinterpret_cast<M>(w & 32U) != 0;
        const M b6 = reinterpret_cast<M>(w & 64U) != 0;
        const M b7 = reinterpret_cast<M>(w & 128U) != 0;
        const V a0 = b5 ? r[1] : r[0];
        const V a1 = b5 ? r[3] : r[2];
        const V a2 = b5 ? r[5] : r[4];
        const V a3 = b5 ? r[7] : r[6];
        const V c0 = b6 ? a1 : a0;
        const V c1 = b6 ? a3 : a2;
        const V result = b7 ? c1 : c0;
        std::memcpy(k.data() + c, &result, sizeof result);
    }
    if constexpr (N % 16 != 0) {
        for (std::size_t c = N / 16 * 16; c < N; ++c) k[c] = ziggurat::thresholds.k[words[c] & 0xFFU];
    }
}
#else
#define SRL_LANES_WIDE_LOOKUPS 0
#endif

/// wide_lookups where there is such a flag, else false.
SRL_ALWAYS_INLINE bool wide_lookup_now() noexcept {
#if SRL_LANES_WIDE_LOOKUPS
    return wide_lookups;
#else
    return false;
#endif
}

/// normal_fast with the thresholds looked up by thresholds_by_permutes (double: its abscissa
/// table is too large for registers and stays a gather).
template <class F, std::size_t Lanes>
SRL_ALWAYS_INLINE void normal_fast_wide(const Generators<Lanes>& before, Generators<Lanes>& g, std::size_t p,
                                        Lane<std::uint32_t, Lanes>& word, Lane<F, Lanes>& value,
                                        Lane<std::uint32_t, Lanes>& missed) noexcept {
#if SRL_LANES_WIDE_LOOKUPS
    SRL_LANE_LOOP for (std::size_t l = 0; l < Lanes; ++l) {
        std::uint32_t s0 = before.s0[l];
        std::uint32_t s1 = before.s1[l];
        std::uint32_t s2 = before.s2[l];
        std::uint32_t s3 = before.s3[l];
        word[l] = Xoshiro128ss::next(s0, s1, s2, s3);
        g.s0[l] = s0;
        g.s1[l] = s1;
        g.s2[l] = s2;
        g.s3[l] = s3;
    }
    Lane<std::uint32_t, Lanes> k;
    thresholds_by_permutes<Lanes>(word, k);
    SRL_LANE_LOOP for (std::size_t l = 0; l < Lanes; ++l) {
        const std::uint32_t u = word[l];
        const std::uint32_t m = u >> 9;
        const std::uint32_t miss = m < k[l] ? 0U : 1U;
        value[l] = static_cast<F>(m) * ziggurat::float_tables<F>.ws[static_cast<std::int32_t>(u & 0x1FFU)];
        missed[l] |= miss << p;
    }
#else
    normal_fast<F, Lanes>(before, g, p, word, value, missed);
#endif
}

/// The words standard_normals records beyond the Count that a lane whose words all hit takes:
/// a lane that missed reads on into them before it needs the scalar sampler.
inline constexpr std::size_t spare_words = 3;

/// z[first + s][l], s < Count (Count + spare_words at most 64): the next Count standard normals
/// of lane l's generator, as Count calls of ziggurat::standard_normal<F> give them, for every
/// lane; g ends where those calls leave each generator.
///
/// The fast path runs for all lanes at once, position by position along each lane's stream of
/// words (Count + spare_words of them), recording each position's word, its fast path value,
/// where words missed their rectangle, and the generators after the last words. A lane whose
/// first Count words all hit (most lanes: about 1 word in 70 misses) has the fast path's values
/// as its deviates. A lane that missed is then read by itself as the slow path
/// (ziggurat::detail::standard_normal_slow) reads its stream. Each of its missed words first
/// gets the slow path's wedge test, y = f[i] + U (f[i+1] - f[i]) < e^(-x^2/2) with U from the
/// next word, all of them without a branch between them; then, from the first miss: a hit is a
/// draw (its fast path value), a miss whose wedge test accepts is a draw and takes the next word
/// too, one that rejects takes two words and gives none (the slow path starts again with the
/// word after). So draw s is the value of word s + shift(s), and the lane moves its draws to
/// their places. A miss in the base strip (the tail) or at the last recorded word
/// (its U not recorded) calls the slow path itself, with that word and the generator after it;
/// the draws whose words lie beyond the recorded ones are ziggurat::standard_normal<F> itself.
/// So no lane's slow path holds up the vector code of the other lanes.
template <class F, std::size_t Lanes, std::size_t Count, std::size_t N>
void standard_normals(Generators<Lanes>& g, std::array<Lane<F, Lanes>, N>& z, std::size_t first) noexcept {
    static_assert(vector_floating<F>, "srl::detail::lanes::standard_normals: float or double");
    static_assert(Lanes <= 64, "srl::detail::lanes::standard_normals: at most 64 lanes (a bit each)");
    constexpr std::size_t P = Count + spare_words;  // the recorded words of each lane
    static_assert(Count >= 1 && P <= 64 && Count <= N, "srl::detail::lanes::standard_normals: 1 to 60 draws");
    using Bits = std::conditional_t<(Lanes <= 32), std::uint32_t, std::uint64_t>;
    using t = ziggurat::detail::LayerRead<F>;
    const Generators<Lanes> start = g;
    std::array<Generators<Lanes>, spare_words + 1> ends;  // ends[e]: each generator after Count + e words
    std::array<Lane<std::uint32_t, Lanes>, P> words;
    std::array<Lane<F, Lanes>, spare_words> spare;  // the values of the words beyond the first Count
    Lane<std::uint32_t, Lanes> low, high;  // bit p of low[l], p - 32 of high[l]: lane l's word p missed
    low.fill(0U);
    high.fill(0U);
    auto misses_of = [&](std::size_t l) noexcept { return low[l] | static_cast<std::uint64_t>(high[l]) << 32; };
    Lane<F, Lanes>* const out = z.data() + first;
    auto fast = [&](auto step) noexcept {
        for (std::size_t p = 0; p < P; ++p) {
            Lane<F, Lanes>& value = p < Count ? out[p] : spare[p - Count];
            if (p < 32) {
                step(p, words[p], value, low);
            } else {
                step(p - 32, words[p], value, high);
            }
            if (p + 1 >= Count) ends[p + 1 - Count] = g;
        }
    };
    constexpr bool wide = SRL_LANES_WIDE_LOOKUPS && std::is_same_v<F, double> && Lanes >= 16;
    if (wide && wide_lookup_now()) {
        fast([&](std::size_t bit, Lane<std::uint32_t, Lanes>& word, Lane<F, Lanes>& value, Lane<std::uint32_t, Lanes>& missed) {
            normal_fast_wide<F, Lanes>(g, g, bit, word, value, missed);
        });
    } else {
        fast([&](std::size_t bit, Lane<std::uint32_t, Lanes>& word, Lane<F, Lanes>& value, Lane<std::uint32_t, Lanes>& missed) {
            normal_fast<F, Lanes>(g, g, bit, word, value, missed);
        });
    }
    g = ends[0];
    constexpr std::uint64_t counted = Count == 64 ? ~std::uint64_t{0} : (std::uint64_t{1} << Count) - 1U;
    Bits walk = 0;  // the lanes with a miss among their first Count words
    for (std::size_t l = 0; l < Lanes; ++l) {
        const std::uint64_t miss = misses_of(l);
        walk |= static_cast<Bits>(static_cast<Bits>((miss & counted) != 0U) << l);
    }
    if (SRL_LIKELY(walk == 0U)) return;
    auto value_at = [&](std::size_t p, std::size_t l) noexcept { return p < Count ? out[p][l] : spare[p - Count][l]; };
    constexpr std::uint64_t last = std::uint64_t{1} << (P - 1);
    // Each lane that missed: the wedge test of every missed word but the last (which has no
    // recorded U), without a branch between them; then its stream read from its first miss, and
    // its draws moved to their places, by itself (on every instruction set: a vector pass of
    // selects moving all lanes' draws at once measured slower, docs/design/2026-12-22-population.md)
    std::array<std::uint64_t, Lanes> accepts, specials;
    for (Bits w = walk; w != 0U; w &= static_cast<Bits>(w - 1U)) {
        const auto l = static_cast<std::size_t>(lowest_bit(w));
        const std::uint64_t miss = misses_of(l);
        std::uint64_t accept = 0U;
        std::uint64_t special = last;  // where the slow path itself takes over (if the lane gets there)
        for (std::uint64_t b = miss & ~last; b != 0U; b &= b - 1U) {
            const auto p = static_cast<unsigned>(lowest_bit(b));
            const std::uint32_t i = words[p][l] & 0xFFU;
            const F uniform = static_cast<F>((words[p + 1][l] >> 8) + 1U) * F(1.0 / 16777216.0);  // ziggurat::uniform_open01
            const F x = value_at(p, l);  // the slow path's x: the fast path's value of this word
            const F y = t::f(i) + uniform * (t::f(i + 1U) - t::f(i));
            const std::uint64_t bit = std::uint64_t{1} << p;
            accept |= y < math::exp(F(-0.5) * x * x) ? bit : 0U;
            special |= i == 0U ? bit : 0U;
        }
        accepts[l] = accept;
        specials[l] = special;
    }
    // each lane that missed, by itself: its column is as the fast path left it (a second loop:
    // the wedge tests of every lane first measured faster than both steps in one loop per lane)
    for (Bits w = walk; w != 0U; w &= static_cast<Bits>(w - 1U)) {
        const auto l = static_cast<std::size_t>(lowest_bit(w));
        const std::uint64_t miss = misses_of(l);
        const std::uint64_t accept = accepts[l];
        const std::uint64_t special = specials[l];
        // the lane's stream from its first miss: s the draw, p the word (s <= p); at the top of
        // the loop, word p is a miss and s < Count
        std::size_t p = static_cast<std::size_t>(lowest_bit(miss));
        std::size_t s = p;
        Xoshiro128ss gl = start.get(l);
        for (;;) {
            const std::uint64_t bit = std::uint64_t{1} << p;
            if ((special & bit) != 0U) {
                // the slow path from word p, with the generator after it
                if (p + 1 >= Count) {
                    gl = ends[p + 1 - Count].get(l);
                } else {
                    for (std::size_t q = 0; q <= p; ++q) gl.next();
                }
                const ziggurat::detail::NormalDraw<F> d = ziggurat::detail::standard_normal_slow<F>(gl, words[p][l]);
                out[s++][l] = d.value;
                gl = d.g;
                break;
            }
            out[s][l] = value_at(p, l);  // kept if the wedge test accepts (else overwritten)
            s += (accept & bit) != 0U ? 1U : 0U;
            p += 2;  // the miss and its U (p + 2 <= P: not the last)
            // the run of hits from word p up to the next miss, the last recorded word or draw Count
            const std::uint64_t ahead = miss >> p;  // p <= P < 64
            const std::size_t run = ahead != 0U ? static_cast<std::size_t>(lowest_bit(ahead)) : P - p;
            const std::size_t need = Count - s;
            const std::size_t take = run < need ? run : need;
            for (std::size_t k = 0; k < take; ++k, ++p, ++s) out[s][l] = value_at(p, l);
            if (s == Count) {  // p >= Count words taken
                gl = ends[p - Count].get(l);
                break;
            }
            if (p == P) {  // the recorded words are used up: the scalar sampler from here
                gl = ends[spare_words].get(l);
                break;
            }
        }
        for (; s < Count; ++s) out[s][l] = ziggurat::standard_normal<F>(gl);  // words beyond the recorded ones
        g.set(l, gl);
    }
}

/// standard_normals for z[0 .. Count), in groups of at most 56 draws.
template <class F, std::size_t Lanes, std::size_t Count>
void standard_normals(Generators<Lanes>& g, std::array<Lane<F, Lanes>, Count>& z) noexcept {
    constexpr std::size_t group = 56;
    if constexpr (Count >= group) {
        for (std::size_t first = 0; first + group <= Count; first += group) standard_normals<F, Lanes, group>(g, z, first);
    }
    if constexpr (Count % group != 0) standard_normals<F, Lanes, Count % group>(g, z, Count - Count % group);
}

/// exp_fast's table as two columns (its entries' bits, their tails), so that a vector gather
/// reads each, and (float) as pairs of both, so that one 64-bit gather reads an entry: the same
/// values as math::detail::exp_limits<F>::table.
template <class F> struct ExpColumns {
    using table = typename math::detail::exp_limits<F>::table;
    using U = typename math::detail::bits_of<F>::uint;
    struct Pair {
        U bits;
        F tail;
    };
    U bits[table::size];
    F tail[table::size];
    Pair pair[table::size];
    constexpr ExpColumns() noexcept : bits{}, tail{}, pair{} {
        for (int j = 0; j < table::size; ++j) {
            bits[j] = table::table[j].bits;
            tail[j] = table::table[j].tail;
            pair[j] = {bits[j], tail[j]};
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
    if constexpr (std::is_same_v<F, float>) {
        static_assert(sizeof(typename C::Pair) == 8 && offsetof(typename C::Pair, tail) == 4, "a pair in 64 bits");
        std::uint64_t entry = 0;
        std::memcpy(&entry, &exp_columns<F>.pair[j], sizeof entry);
        const auto bits = static_cast<std::uint32_t>(entry >> first_half_shift);
        const auto tail_bits = static_cast<std::uint32_t>(entry >> (32U - first_half_shift));
        F tail = 0;
        std::memcpy(&tail, &tail_bits, sizeof tail);
        return math::detail::exp_from_entry(red, kb, bits, tail);
    } else {
        return math::detail::exp_from_entry(red, kb, exp_columns<F>.bits[j], exp_columns<F>.tail[j]);
    }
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
