// SPDX-License-Identifier: MIT
// Integer primitives behind srl::fixed: the wide intermediate type, floor and
// rounding shifts and divisions, and narrowing with saturation or wrap-around.
// Every function is constexpr and free of undefined behaviour on every input it
// documents: no signed overflow, no left shift of a negative value (undefined in
// C++17), no division by zero. A right shift of a negative value (implementation-
// defined in C++17) is done only under GCC and Clang, which define it as the
// arithmetic shift (shr_floor); other compilers get a portable form.
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>
#include <type_traits>

#include "../detail/config.hpp"

namespace srl {

// ------------------------------------------------------------ policy tags
/// Overflow policy: out-of-range results clamp to lowest() / max().
struct saturate {};
/// Overflow policy: out-of-range results wrap modulo 2^bits (two's complement).
struct wrap {};
/// Rounding policy: round to nearest, ties toward +infinity (add half an ulp, then floor).
struct nearest {};
/// Rounding policy: drop the bits below the last place (floor, toward -infinity,
/// which is what truncating a two's-complement bit pattern does).
struct truncate {};

namespace detail::fx {

template <class Rep> struct wide_of {
    static_assert(sizeof(Rep) <= 4, "srl::fixed: no portable intermediate wider than 64 bits");
};
/// 8- and 16-bit representations compute in 32 bits (native on every Cortex-M), 32-bit ones in 64.
template <class Rep>
using wide_t = std::conditional_t<(sizeof(Rep) <= 2), std::int32_t, std::int64_t>;

template <class I> SRL_ALWAYS_INLINE constexpr I pow2(int s) noexcept { return static_cast<I>(I{1} << s); }

/// floor(x / 2^s) for 0 <= s < bits(I), any x (the shifted value is never negative).
template <class I> SRL_ALWAYS_INLINE constexpr I shr_floor(I x, int s) noexcept {
    static_assert(std::is_integral_v<I> && std::is_signed_v<I>, "shr_floor: a signed integer");
#if defined(__GNUC__) || defined(__clang__)
    // GCC and Clang define >> of a negative value as the arithmetic shift, floor(x / 2^s)
    // (as C++20 does): one instruction, and no branch for the optimiser to thread.
    return static_cast<I>(x >> s);
#else
    if (x >= 0) return static_cast<I>(x >> s);
    const I m = static_cast<I>(-(x + 1));  // >= 0, no overflow even for the lowest value
    return static_cast<I>(-static_cast<I>(m >> s) - 1);
#endif
}

/// Bit s of x's two's-complement pattern (the unsigned conversion is well defined).
template <class I> SRL_ALWAYS_INLINE constexpr bool bit(I x, int s) noexcept {
    using U = std::make_unsigned_t<I>;
    return ((static_cast<U>(x) >> s) & U{1}) != U{0};
}

/// x / 2^s rounded by the policy, 0 <= s < bits(I). nearest: floor + bit s-1 (ties up),
/// which cannot overflow.
template <class Rounding, class I> SRL_ALWAYS_INLINE constexpr I shr_round(I x, int s) noexcept {
    if (s == 0) return x;
    if constexpr (std::is_same_v<Rounding, nearest>) {
        if (s == 1) {
            using U = std::make_unsigned_t<I>;
            return static_cast<I>(shr_floor(x, 1) + static_cast<I>(static_cast<U>(x) & U{1}));  // + bit 0
        }
        // floor(x / 2^s) + bit s-1 = floor((h + 1) / 2) with h = floor(x / 2^(s-1)), whose low bit
        // is bit s-1: three instructions (shift, add 1, shift), no constant to build; h + 1 cannot
        // overflow for s >= 2.
        return shr_floor(static_cast<I>(shr_floor(x, s - 1) + 1), 1);
    } else {
        return shr_floor(x, s);
    }
}

/// Unsigned x / 2^s rounded to nearest (ties up), 0 <= s < bits(U).
template <class U> SRL_ALWAYS_INLINE constexpr U ushr_round(U x, int s) noexcept {
    static_assert(std::is_unsigned_v<U>, "ushr_round: an unsigned integer");
    if (s == 0) return x;
    if (s == 1) return static_cast<U>((x >> 1) + (x & U{1}));
    return static_cast<U>(static_cast<U>((x >> (s - 1)) + 1U) >> 1);  // as shr_round: (h + 1) / 2
}

/// n / d rounded by the policy, for d > 0 and any n (no overflow: |q| <= |n|).
template <class Rounding, class I> constexpr I div_round(I n, I d) noexcept {
    I q = static_cast<I>(n / d);
    I r = static_cast<I>(n % d);  // same sign as n, |r| < d
    if (r < 0) {
        q = static_cast<I>(q - 1);
        r = static_cast<I>(r + d);  // floor division: 0 <= r < d
    }
    if constexpr (std::is_same_v<Rounding, nearest>) {
        if (r >= static_cast<I>(d - r)) q = static_cast<I>(q + 1);  // r / d >= 1/2
    }
    return q;
}

/// The low bits of a wide value as Rep (two's complement), without an
/// implementation-defined out-of-range conversion.
template <class Rep, class W> SRL_ALWAYS_INLINE constexpr Rep wrap_to(W x) noexcept {
    using U = std::make_unsigned_t<Rep>;
    using UW = std::make_unsigned_t<W>;
    const U u = static_cast<U>(static_cast<UW>(x));  // modulo 2^bits: well defined
    constexpr U umax = static_cast<U>(std::numeric_limits<Rep>::max());
    if (u <= umax) return static_cast<Rep>(u);
    // u in [2^(bits-1), 2^bits): the negative value u - 2^bits
    const Rep above = static_cast<Rep>(static_cast<U>(u - umax - U{1}));  // in [0, max]
    return static_cast<Rep>(above + std::numeric_limits<Rep>::lowest());
}

/// Clamps a wide value into Rep. The common case, x in range, is one test: x equals its
/// own low bits (compilers emit a sign-extension and a compare: Cortex-M0 sxth, cmp, bne).
template <class Rep, class W> SRL_ALWAYS_INLINE constexpr Rep saturate_to(W x) noexcept {
    const Rep low = wrap_to<Rep>(x);
    if (SRL_LIKELY(static_cast<W>(low) == x)) return low;  // in range: exact
    return x < 0 ? std::numeric_limits<Rep>::lowest() : std::numeric_limits<Rep>::max();
}

/// Narrows a wide value into Rep by the overflow policy.
template <class Overflow, class Rep, class W> SRL_ALWAYS_INLINE constexpr Rep narrow(W x) noexcept {
    if constexpr (std::is_same_v<Overflow, saturate>) {
        return saturate_to<Rep>(x);
    } else {
        return wrap_to<Rep>(x);
    }
}

// ------------------------------------------------------------ 32-bit sums without a 64-bit intermediate
/// a + b and a - b for 32-bit values by the overflow policy, in 32-bit arithmetic: the same
/// result as narrow<Overflow>(int64 a +- b), without the 64-bit add and compare (which a
/// Cortex-M0 does in two words). Overflow iff the operands' signs make it possible and the
/// wrapped result's sign differs: the saturated value then has a's sign.
template <class Overflow>
SRL_ALWAYS_INLINE constexpr std::int32_t add32(std::int32_t a, std::int32_t b) noexcept {
    const auto ua = static_cast<std::uint32_t>(a);
    const auto ub = static_cast<std::uint32_t>(b);
    const auto r = static_cast<std::uint32_t>(ua + ub);
    if constexpr (std::is_same_v<Overflow, saturate>) {
        if (SRL_UNLIKELY((((ua ^ r) & (ub ^ r)) >> 31) != 0U)) {
            return a < 0 ? std::numeric_limits<std::int32_t>::lowest() : std::numeric_limits<std::int32_t>::max();
        }
    }
    return wrap_to<std::int32_t>(r);
}
template <class Overflow>
SRL_ALWAYS_INLINE constexpr std::int32_t sub32(std::int32_t a, std::int32_t b) noexcept {
    const auto ua = static_cast<std::uint32_t>(a);
    const auto ub = static_cast<std::uint32_t>(b);
    const auto r = static_cast<std::uint32_t>(ua - ub);
    if constexpr (std::is_same_v<Overflow, saturate>) {
        if (SRL_UNLIKELY((((ua ^ ub) & (ua ^ r)) >> 31) != 0U)) {
            return a < 0 ? std::numeric_limits<std::int32_t>::lowest() : std::numeric_limits<std::int32_t>::max();
        }
    }
    return wrap_to<std::int32_t>(r);
}

// ------------------------------------------------------------ 64-bit products from 32-bit words
// For targets without a 32 x 32 -> 64-bit multiply (SRL_NO_LONG_MULTIPLY): the product
// from four 16 x 16 -> 32-bit products, each exact in 32 bits, and word adds with carry.

/// A 64-bit two's-complement value as its two 32-bit words.
struct Words64 {
    std::uint32_t hi;
    std::uint32_t lo;
};

/// x + c * 2^16 (mod 2^64) for a signed 32-bit c: c 2^16 = floor(c / 2^16) 2^32 + (c mod 2^16) 2^16.
SRL_ALWAYS_INLINE constexpr Words64 add_shl16(Words64 x, std::int32_t c) noexcept {
    const std::uint32_t t = static_cast<std::uint32_t>(static_cast<std::uint32_t>(c) << 16);
    const std::uint32_t lo = static_cast<std::uint32_t>(x.lo + t);
    const std::uint32_t carry = lo < t ? 1U : 0U;
    return Words64{static_cast<std::uint32_t>(x.hi + static_cast<std::uint32_t>(shr_floor(c, 16)) + carry), lo};
}

/// x + c (mod 2^64) for an unsigned 32-bit c.
SRL_ALWAYS_INLINE constexpr Words64 add_words(Words64 x, std::uint32_t c) noexcept {
    const std::uint32_t lo = static_cast<std::uint32_t>(x.lo + c);
    return Words64{static_cast<std::uint32_t>(x.hi + (lo < c ? 1U : 0U)), lo};
}

/// a b exactly (signed), as words: a = ah 2^16 + al with ah = floor(a / 2^16), al in [0, 2^16);
/// ah bh, ah bl and al bh fit int32 (|.| <= 2^31 - 2^15), al bl fits uint32.
SRL_ALWAYS_INLINE constexpr Words64 mul_words(std::int32_t a, std::int32_t b) noexcept {
    const std::uint32_t al = static_cast<std::uint32_t>(a) & 0xFFFFU;
    const std::uint32_t bl = static_cast<std::uint32_t>(b) & 0xFFFFU;
    const std::int32_t ah = shr_floor(a, 16);
    const std::int32_t bh = shr_floor(b, 16);
    Words64 p{static_cast<std::uint32_t>(ah * bh), static_cast<std::uint32_t>(al * bl)};
    p = add_shl16(p, static_cast<std::int32_t>(ah * static_cast<std::int32_t>(bl)));
    return add_shl16(p, static_cast<std::int32_t>(static_cast<std::int32_t>(al) * bh));
}

/// a b exactly (unsigned), as words.
SRL_ALWAYS_INLINE constexpr Words64 umul_words(std::uint32_t a, std::uint32_t b) noexcept {
    const std::uint32_t al = a & 0xFFFFU;
    const std::uint32_t bl = b & 0xFFFFU;
    const std::uint32_t ah = a >> 16;
    const std::uint32_t bh = b >> 16;
    Words64 p{static_cast<std::uint32_t>(ah * bh), static_cast<std::uint32_t>(al * bl)};
    const std::uint32_t c1 = static_cast<std::uint32_t>(ah * bl);  // < 2^32
    const std::uint32_t c2 = static_cast<std::uint32_t>(al * bh);
    p = add_words(p, static_cast<std::uint32_t>(c1 << 16));
    p.hi = static_cast<std::uint32_t>(p.hi + (c1 >> 16));
    p = add_words(p, static_cast<std::uint32_t>(c2 << 16));
    p.hi = static_cast<std::uint32_t>(p.hi + (c2 >> 16));
    return p;
}

/// The 64-bit product of two 32-bit values, exact, without a 64-bit multiply where the
/// target has none (SRL_NO_LONG_MULTIPLY), the native one elsewhere.
SRL_ALWAYS_INLINE constexpr std::int64_t mul_wide(std::int32_t a, std::int32_t b) noexcept {
#if SRL_NO_LONG_MULTIPLY
    const Words64 p = mul_words(a, b);
    // hi 2^32 + lo, hi as signed: no out-of-range conversion, no shift of a negative value
    return static_cast<std::int64_t>(static_cast<std::int64_t>(wrap_to<std::int32_t>(p.hi)) * 4294967296LL) +
           static_cast<std::int64_t>(p.lo);
#else
    return static_cast<std::int64_t>(static_cast<std::int64_t>(a) * b);
#endif
}
SRL_ALWAYS_INLINE constexpr std::uint64_t umul_wide(std::uint32_t a, std::uint32_t b) noexcept {
#if SRL_NO_LONG_MULTIPLY
    const Words64 p = umul_words(a, b);
    return static_cast<std::uint64_t>((static_cast<std::uint64_t>(p.hi) << 32) | p.lo);
#else
    return static_cast<std::uint64_t>(static_cast<std::uint64_t>(a) * b);
#endif
}

/// a b / 2^F for 32-bit raw values, 0 < F <= 32, rounded by the policy and narrowed to 32 bits
/// by the overflow policy, on words: the same result as the 64-bit computation
/// narrow<Overflow>(shr_round<Rounding>(a b, F)), bit for bit.
template <class Overflow, class Rounding, int F>
SRL_ALWAYS_INLINE constexpr std::int32_t mul_shr_words(std::int32_t a, std::int32_t b) noexcept {
    static_assert(F > 0 && F <= 32, "mul_shr_words: 0 < F <= 32");
    Words64 p = mul_words(a, b);
    if constexpr (std::is_same_v<Rounding, nearest>) {
        p = add_words(p, std::uint32_t{1} << (F - 1));  // floor(p / 2^F) + bit F-1 = floor((p + 2^(F-1)) / 2^F)
    }
    if constexpr (F == 32) {
        return wrap_to<std::int32_t>(p.hi);  // floor(p / 2^32): |a b| <= 2^62, so it always fits
    } else {
    // the low word of floor(p / 2^F)
    const auto q = static_cast<std::uint32_t>(static_cast<std::uint32_t>(p.hi << (32 - F)) | (p.lo >> F));
    if constexpr (std::is_same_v<Overflow, wrap>) {
        return wrap_to<std::int32_t>(q);
    } else {
        // floor(p / 2^F) fits int32 iff p < 2^(31+F) in magnitude, i.e. floor(hi / 2^(F-1)) is 0 or -1:
        // hi (signed) fits F bits.
        const std::int32_t h = wrap_to<std::int32_t>(p.hi);
        bool fits = false;
        if constexpr (F == 16) {
            fits = static_cast<std::int32_t>(wrap_to<std::int16_t>(h)) == h;
        } else if constexpr (F == 8) {
            fits = static_cast<std::int32_t>(wrap_to<std::int8_t>(h)) == h;
        } else {
            fits = static_cast<std::uint32_t>(p.hi + (std::uint32_t{1} << (F - 1))) < (std::uint32_t{1} << F);
        }
        if (SRL_LIKELY(fits)) return wrap_to<std::int32_t>(q);
        return h < 0 ? std::numeric_limits<std::int32_t>::lowest() : std::numeric_limits<std::int32_t>::max();
    }
    }
}

/// Whether mul_shr32_digits<Rounding>(a, r) is exact for every 32-bit a: with r = rh 2^16 + rl
/// (16-bit digits), its sum u (below) stays inside int32 when 2^15 rl + (2^16 - 1) rh + 2^15 <= 2^31
/// (2^15 rl bounds |ah rl|, (2^16 - 1) rh bounds al rh, rl - 1 + 2^15 the carry and the rounding).
/// True for the reciprocals of the learners' dimensions (2^32 / 7: rl = 18725, rh = 9362).
SRL_ALWAYS_INLINE constexpr bool mul_shr32_digits_fit(std::uint32_t r) noexcept {
    const std::uint64_t rl = r & 0xFFFFU;
    const std::uint64_t rh = r >> 16;
    return r < (std::uint32_t{1} << 31) &&
           (rl << 15) + 0xFFFFU * rh + (std::uint64_t{1} << 15) <= (std::uint64_t{1} << 31);
}

/// floor((a r + 2^31) / 2^32) (Rounding nearest) or floor(a r / 2^32) (truncate) for a 32-bit a and
/// 0 <= r < 2^31 with mul_shr32_digits_fit(r): mul_shr_words<Overflow, Rounding, 32>(a, r) bit for
/// bit, without a 64-bit sum. With a = ah 2^16 + al and r = rh 2^16 + rl (ah = floor(a / 2^16),
/// al, rl in [0, 2^16)): a r + h 2^31 = ah rh 2^32 + u 2^16 + t, where
/// u = ah rl + al rh + floor(al rl / 2^16) + h 2^15 and t = al rl mod 2^16 < 2^16, so the quotient
/// is ah rh + floor(u / 2^16) exactly (t never carries into it). Four 16 x 16-bit products, no
/// carry tests.
template <class Rounding>
SRL_ALWAYS_INLINE constexpr std::int32_t mul_shr32_digits(std::int32_t a, std::uint32_t r) noexcept {
    const std::int32_t ah = shr_floor(a, 16);                                  // [-2^15, 2^15)
    const auto al = static_cast<std::int32_t>(static_cast<std::uint32_t>(a) & 0xFFFFU);
    const auto rh = static_cast<std::int32_t>(r >> 16);                        // < 2^15
    const auto rl = static_cast<std::int32_t>(r & 0xFFFFU);
    const auto low = static_cast<std::uint32_t>(static_cast<std::uint32_t>(al) * static_cast<std::uint32_t>(rl));
    const std::int32_t half = std::is_same_v<Rounding, nearest> ? (std::int32_t{1} << 15) : 0;
    const auto u = static_cast<std::int32_t>(ah * rl + al * rh + static_cast<std::int32_t>(low >> 16) + half);
    return static_cast<std::int32_t>(ah * rh + shr_floor(u, 16));
}

/// mul_shr_words out of line: srl::fixed's 32-bit operator* on targets without a long multiply.
/// Inline, its ~40 instructions at every product of an unrolled learner cost more flash than a
/// Cortex-M0 part of 32 KiB holds; as a call it costs a few more instructions per product
/// (docs/FOOTPRINT.md measures both).
template <class Overflow, class Rounding, int F>
SRL_NOINLINE constexpr std::int32_t mul_shr_words_call(std::int32_t a, std::int32_t b) noexcept {
    return mul_shr_words<Overflow, Rounding, F>(a, b);
}
}  // namespace detail::fx
}  // namespace srl
