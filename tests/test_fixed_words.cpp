// SPDX-License-Identifier: MIT
// The word-level integer paths of srl::fixed (detail/fixed_int.hpp) against the plain 64-bit
// computations they replace: the 32 x 32 -> 64-bit products from 16-bit halves that a
// Cortex-M0 build uses (SRL_NO_LONG_MULTIPLY), the rounding and narrowing on words, the
// 32-bit saturating add and subtract, the division by a dimension in 16-bit digits, and the
// sampler's one-rounding fast path. Every comparison is for bit-for-bit equality. (The host
// build uses the native 64-bit paths; this file calls the word functions directly, and CMake
// also builds test_fixed and test_fixed_math with SRL_NO_LONG_MULTIPLY=1 to run the whole suite
// on the words.)
#include <srl/fixed.hpp>
#include <srl/fixed/ziggurat.hpp>

#include <catch2/catch.hpp>

#include "test_size.hpp"

#include <cstdint>
#include <limits>
#include <vector>

namespace {

namespace fx = srl::detail::fx;

// Edge values of a 32-bit word, and their neighbours.
std::vector<std::int32_t> edge_values() {
    std::vector<std::int32_t> v;
    const std::int64_t bases[] = {0,          1,          0x7FFF,     0x8000,      0xFFFF,     0x10000,
                                  0x7FFFFFFF, 0x40000000, 0x12345678, 0x00FF00FF,  0x7FFF0000, 0x80000000LL,
                                  0xFFFF8000, 0x55555555, 0x0000FFFE, 0x00010001};
    for (std::int64_t b : bases) {
        for (std::int64_t d = -2; d <= 2; ++d) {
            for (std::int64_t s : {1, -1}) {
                const std::int64_t x = s * (b + d);
                if (x >= std::numeric_limits<std::int32_t>::lowest() && x <= std::numeric_limits<std::int32_t>::max()) {
                    v.push_back(static_cast<std::int32_t>(x));
                }
            }
        }
    }
    v.push_back(std::numeric_limits<std::int32_t>::lowest());
    v.push_back(std::numeric_limits<std::int32_t>::max());
    return v;
}

// Deterministic 32-bit words (xoshiro128**), with a spread of magnitudes.
struct Words {
    srl::Xoshiro128ss g{std::uint64_t{20261213}};
    std::int32_t next() {
        const std::uint32_t u = g.next();
        const int shift = static_cast<int>(g.next() & 31U);
        return fx::wrap_to<std::int32_t>(static_cast<std::uint32_t>(u >> shift) | (u & 0x80000000U));
    }
};

std::int64_t words_value(fx::Words64 p) {
    return static_cast<std::int64_t>(fx::wrap_to<std::int32_t>(p.hi)) * 4294967296LL + static_cast<std::int64_t>(p.lo);
}

template <class O, class R, int F> void check_mul_shr(std::int32_t a, std::int32_t b) {
    const std::int64_t p = static_cast<std::int64_t>(a) * b;
    const std::int32_t want = fx::narrow<O, std::int32_t>(fx::shr_round<R>(p, F));
    const std::int32_t got = fx::mul_shr_words<O, R, F>(a, b);
    if (got != want) {
        INFO("a = " << a << ", b = " << b << ", F = " << F);
        CHECK(got == want);
    }
}

template <class O, class R> void check_mul_shr_all(std::int32_t a, std::int32_t b) {
    check_mul_shr<O, R, 1>(a, b);
    check_mul_shr<O, R, 8>(a, b);
    check_mul_shr<O, R, 12>(a, b);
    check_mul_shr<O, R, 16>(a, b);
    check_mul_shr<O, R, 24>(a, b);
    check_mul_shr<O, R, 31>(a, b);
    check_mul_shr<O, R, 32>(a, b);
}

void check_pair(std::int32_t a, std::int32_t b) {
    const std::int64_t p = static_cast<std::int64_t>(a) * b;
    if (words_value(fx::mul_words(a, b)) != p) {
        INFO("a = " << a << ", b = " << b);
        CHECK(words_value(fx::mul_words(a, b)) == p);
    }
    const auto ua = static_cast<std::uint32_t>(a);
    const auto ub = static_cast<std::uint32_t>(b);
    const fx::Words64 u = fx::umul_words(ua, ub);
    const std::uint64_t up = static_cast<std::uint64_t>(ua) * ub;
    if (((static_cast<std::uint64_t>(u.hi) << 32) | u.lo) != up) {
        INFO("ua = " << ua << ", ub = " << ub);
        CHECK(((static_cast<std::uint64_t>(u.hi) << 32) | u.lo) == up);
    }
    check_mul_shr_all<srl::saturate, srl::nearest>(a, b);
    check_mul_shr_all<srl::saturate, srl::truncate>(a, b);
    check_mul_shr_all<srl::wrap, srl::nearest>(a, b);
    check_mul_shr_all<srl::wrap, srl::truncate>(a, b);
    const std::int64_t s = static_cast<std::int64_t>(a) + b;
    const std::int64_t d = static_cast<std::int64_t>(a) - b;
    const bool sums_ok = fx::add32<srl::saturate>(a, b) == fx::narrow<srl::saturate, std::int32_t>(s) &&
                         fx::add32<srl::wrap>(a, b) == fx::narrow<srl::wrap, std::int32_t>(s) &&
                         fx::sub32<srl::saturate>(a, b) == fx::narrow<srl::saturate, std::int32_t>(d) &&
                         fx::sub32<srl::wrap>(a, b) == fx::narrow<srl::wrap, std::int32_t>(d);
    if (!sums_ok) {
        INFO("a = " << a << ", b = " << b);
        CHECK(sums_ok);
    }
}

}  // namespace

// compile time, too
static_assert(fx::mul_shr_words<srl::saturate, srl::nearest, 16>(65536 * 3, 65536 / 2) == 65536 * 3 / 2);
static_assert(fx::mul_shr_words<srl::saturate, srl::nearest, 16>(0x7FFFFFFF, 0x7FFFFFFF) == 0x7FFFFFFF);
static_assert(fx::add32<srl::saturate>(0x7FFFFFFF, 1) == 0x7FFFFFFF);
static_assert(fx::sub32<srl::saturate>(0, std::numeric_limits<std::int32_t>::lowest()) == 0x7FFFFFFF);
static_assert(fx::saturate_to<std::int16_t>(std::int32_t{40000}) == 32767);
static_assert(fx::saturate_to<std::int16_t>(std::int32_t{-40000}) == -32768);

TEST_CASE("fixed words: 64-bit products, rounding, narrowing and 32-bit sums equal the int64 computation",
          "[fixed][words]") {
    const std::vector<std::int32_t> edges = edge_values();
    for (std::int32_t a : edges) {
        for (std::int32_t b : edges) check_pair(a, b);
    }
    Words w;
    for (int n = 0; n < 200000; ++n) check_pair(w.next(), w.next());
}

TEST_CASE("fixed words: the division by a dimension in 16-bit digits equals the 64-bit product", "[fixed][words]") {
    // div_count's reciprocals round(2^32 / n) of the dimensions, and r = 0x55555555 (n = 3), the
    // largest that fits; a 64-bit product rounded (nearest) or floored, shifted by 32
    std::vector<std::uint64_t> dims;
    for (std::uint64_t n = 3; n <= 70; ++n) dims.push_back(n);
    for (std::uint64_t n : {100ULL, 112ULL, 1000ULL, 1024ULL, 16384ULL, 65535ULL, 65536ULL, 1000003ULL}) dims.push_back(n);
    const std::vector<std::int32_t> edges = edge_values();
    Words w;
    for (std::uint64_t n : dims) {
        const auto r = static_cast<std::uint32_t>(srl::qmath::reciprocal<std::uint64_t>(n, 32));
        INFO("n = " << n << ", r = " << r);
        REQUIRE(fx::mul_shr32_digits_fit(r));
        auto check = [r](std::int32_t a) {
            const std::int64_t p = static_cast<std::int64_t>(a) * static_cast<std::int64_t>(r);
            const auto nearest = static_cast<std::int32_t>((p + (std::int64_t{1} << 31)) >> 32);
            const auto floor = static_cast<std::int32_t>(p >> 32);
            if (fx::mul_shr32_digits<srl::nearest>(a, r) != nearest || fx::mul_shr32_digits<srl::truncate>(a, r) != floor) {
                INFO("a = " << a);
                CHECK(fx::mul_shr32_digits<srl::nearest>(a, r) == nearest);
                CHECK(fx::mul_shr32_digits<srl::truncate>(a, r) == floor);
            }
        };
        for (std::int32_t a : edges) check(a);
        for (int k = 0; k < 2000; ++k) check(w.next());
    }
    CHECK(fx::mul_shr32_digits_fit(0x55555555U));
    CHECK_FALSE(fx::mul_shr32_digits_fit(0x7FFFFFFFU));  // rl = 2^16 - 1, rh = 2^15 - 1: the sum could leave int32
    CHECK_FALSE(fx::mul_shr32_digits_fit(0x80000000U));  // n = 2 (r = 2^31): div_count's other path
}

TEST_CASE("fixed words: saturate_to clamps every value of a wide sweep as the compare pair did", "[fixed][words]") {
    for (std::int64_t x = -70000; x <= 70000; ++x) {
        const auto x32 = static_cast<std::int32_t>(x);
        const std::int32_t want = x32 > 32767 ? 32767 : (x32 < -32768 ? -32768 : x32);
        if (fx::saturate_to<std::int16_t>(x32) != want) {
            INFO("x = " << x);
            CHECK(fx::saturate_to<std::int16_t>(x32) == want);
        }
    }
    const std::int64_t big[] = {std::numeric_limits<std::int64_t>::lowest(), -(std::int64_t{1} << 31) - 1,
                                -(std::int64_t{1} << 31), (std::int64_t{1} << 31) - 1, std::int64_t{1} << 31,
                                std::numeric_limits<std::int64_t>::max(), std::int64_t{1} << 32, -(std::int64_t{1} << 32)};
    for (std::int64_t x : big) {
        const std::int64_t want = x > 0x7FFFFFFF ? 0x7FFFFFFF : (x < -0x80000000LL ? -0x80000000LL : x);
        CHECK(fx::saturate_to<std::int32_t>(x) == want);
    }
}

// The fast path of standard_normal_fixed rounds m x[i] once; standard_normal_q28 rounds it to
// Q.28 and the caller to the format. Both for every layer, on every 61st magnitude of the
// fast range (reduced: every 997th) and its last 64; also fast_deviate_digits (the Cortex-M0's 32-bit form) for
// F <= 20. (An exhaustive sweep of all 2^31 (layer, m) pairs, q4_12 and q16_16, was run once
// in Release: no difference.)
template <int F> void check_one_rounding() {
    constexpr std::uint64_t half = (std::uint64_t{1} << 24) + (std::uint64_t{1} << (52 - F));
    std::uint64_t checked = 0;
    std::uint64_t bad = 0;
    const std::uint32_t step = srl_test::sized(61U, 997U);
    for (std::uint32_t i = 0; i < srl::ziggurat::layers; ++i) {
        const std::uint32_t k = srl::ziggurat::thresholds.k[i];
        const std::uint32_t x = srl::ziggurat::int_tables.x[i];
        auto one = [&](std::uint32_t m) {
            const std::uint64_t p = fx::umul_wide(m, x);
            const std::uint64_t once = (p + half) >> (53 - F);
            const std::uint64_t twice = fx::ushr_round(static_cast<std::uint64_t>(srl::ziggurat::layer_abscissa_q28(m, x)), 28 - F);
            ++checked;
            if (once != twice) ++bad;
            if constexpr (F <= 20) {
                if (srl::ziggurat::detail::fast_deviate_digits<F>(m, x) != twice) ++bad;  // the Cortex-M0 digits
            }
        };
        for (std::uint32_t m = 0; m < k; m += step) one(m);
        for (std::uint32_t m = k > 64U ? k - 64U : 0U; m < k; ++m) one(m);
    }
    INFO("F = " << F << ", " << checked << " magnitudes");
    CHECK(bad == 0U);
}

TEST_CASE("fixed words: the sampler's one rounding equals the two (q4_12, q16_16, F = 8, 27)", "[fixed][words][sampler]") {
    check_one_rounding<12>();
    check_one_rounding<16>();
    check_one_rounding<8>();
    check_one_rounding<27>();
}

TEST_CASE("fixed words: standard_normal_fixed is the rounded standard_normal_q28, same words", "[fixed][words][sampler]") {
    auto same = [](auto zero) {
        using T = decltype(zero);
        constexpr int F = T::frac_bits;
        constexpr auto max = static_cast<std::uint64_t>(std::numeric_limits<typename T::rep>::max());
        srl::Xoshiro128ss a(std::uint64_t{7});
        srl::Xoshiro128ss b(std::uint64_t{7});
        int bad = 0;
        const int draws = srl_test::sized(300000, 30000);
        for (int n = 0; n < draws; ++n) {
            const T z = srl::ziggurat::standard_normal_fixed<T>(a);
            const srl::ziggurat::NormalQ28 q = srl::ziggurat::standard_normal_q28(b);
            std::uint64_t mag = fx::ushr_round(static_cast<std::uint64_t>(q.magnitude), 28 - F);
            if (mag > max) mag = max;
            const auto raw = static_cast<typename T::rep>(mag);
            const T want = T::from_raw(q.negative ? static_cast<typename T::rep>(-raw) : raw);
            if (!(z == want) || a.state(0) != b.state(0)) ++bad;
        }
        CHECK(bad == 0);
    };
    same(srl::q4_12{});
    same(srl::q16_16{});
}
