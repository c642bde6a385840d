// SPDX-License-Identifier: MIT
// srl::math against the host's libm (glibc's exp and log are correctly rounded
// in all but rare cases), as ulp distances over dense sweeps.
#include <srl/math.hpp>
#include <srl/scalar.hpp>

#include <catch2/catch.hpp>

#include "test_size.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

namespace {

std::int64_t ordered(double x) {
    std::int64_t i;
    std::memcpy(&i, &x, sizeof i);
    return i < 0 ? std::numeric_limits<std::int64_t>::min() - i : i;
}
std::int32_t ordered(float x) {
    std::int32_t i;
    std::memcpy(&i, &x, sizeof i);
    return i < 0 ? std::numeric_limits<std::int32_t>::min() - i : i;
}
template <class F> long long ulps(F a, F b) {
    const long long d = static_cast<long long>(ordered(a)) - static_cast<long long>(ordered(b));
    return d < 0 ? -d : d;
}

template <class F, class Ours, class Ref>
long long max_ulps(F lo, F hi, int steps, Ours ours, Ref ref) {
    long long worst = 0;
    for (int i = 0; i <= steps; ++i) {
        const F x = lo + (hi - lo) * static_cast<F>(i) / static_cast<F>(steps);
        worst = std::max(worst, ulps(ours(x), ref(x)));
    }
    return worst;
}

TEST_CASE("exp(double) is within 1 ulp of libm over the finite range", "[math]") {
    auto ours = [](double x) { return srl::math::exp(x); };
    auto ref = [](double x) { return std::exp(x); };
    CHECK(max_ulps(-20.0, 20.0, 400000, ours, ref) <= 1);
    CHECK(max_ulps(-708.0, 709.0, 200000, ours, ref) <= 1);
    CHECK(max_ulps(-1e-6, 1e-6, 10000, ours, ref) <= 1);
    // subnormal results: within 1 ulp of the subnormal grid
    CHECK(max_ulps(-745.0, -709.0, 10000, ours, ref) <= 1);
}

TEST_CASE("exp(float) is within 1 ulp of libm", "[math]") {
    auto ours = [](float x) { return srl::math::exp(x); };
    auto ref = [](float x) { return std::exp(x); };
    CHECK(max_ulps(-20.0f, 20.0f, 400000, ours, ref) <= 1);
    CHECK(max_ulps(-87.0f, 88.0f, 200000, ours, ref) <= 1);
}

TEST_CASE("log is within 1 ulp of libm", "[math]") {
    auto ours = [](double x) { return srl::math::log(x); };
    auto ref = [](double x) { return std::log(x); };
    CHECK(max_ulps(1e-7, 1.0, 400000, ours, ref) <= 1);
    CHECK(max_ulps(0.5, 2.0, 200000, ours, ref) <= 1);
    CHECK(max_ulps(1.0, 1e300, 200000, ours, ref) <= 1);
    auto oursf = [](float x) { return srl::math::log(x); };
    auto reff = [](float x) { return std::log(x); };
    CHECK(max_ulps(1e-7f, 1.0f, 400000, oursf, reff) <= 1);
    CHECK(max_ulps(0.5f, 2.0f, 200000, oursf, reff) <= 1);
}

TEST_CASE("exp is correctly rounded in at least 99% of cases", "[math]") {
    // Truth: long double expl (64-bit significand) rounded to double; its own error
    // can only matter within 2^-11 ulp of a rounding midpoint.
    long long differ = 0;
    const int n = 200000;
    for (int i = 0; i < n; ++i) {
        const double x = -30.0 + 60.0 * (i + 0.5) / n;
        if (srl::math::exp(x) != static_cast<double>(std::exp(static_cast<long double>(x)))) ++differ;
    }
    const double fraction = static_cast<double>(differ) / n;
    INFO("exp(double) differs from the correctly rounded value in " << 100 * fraction << "% of cases");
    CHECK(fraction < 0.01);
    long long differ_f = 0;
    for (int i = 0; i < n; ++i) {
        const float x = -30.0f + 60.0f * static_cast<float>(i) / static_cast<float>(n);
        if (srl::math::exp(x) != static_cast<float>(std::exp(static_cast<double>(x)))) ++differ_f;
    }
    const double fraction_f = static_cast<double>(differ_f) / n;
    INFO("exp(float) differs from the correctly rounded value in " << 100 * fraction_f << "% of cases");
    CHECK(fraction_f < 0.01);
}

TEST_CASE("exp is within 1 ulp where the fast and the slow path meet, and near the ends", "[math]") {
    // fast path for |x| < 708 (double) and 87 (float); the slow path applies 2^e in two
    // steps (overflow side) or rounds once more onto the subnormal grid
    auto ours = [](double x) { return srl::math::exp(x); };
    auto ref = [](double x) { return std::exp(x); };
    CHECK(max_ulps(707.9, 708.1, 20000, ours, ref) <= 1);
    CHECK(max_ulps(-708.1, -707.9, 20000, ours, ref) <= 1);
    CHECK(max_ulps(709.0, 709.78, 20000, ours, ref) <= 1);
    CHECK(max_ulps(-745.13, -740.0, 20000, ours, ref) <= 1);
    auto oursf = [](float x) { return srl::math::exp(x); };
    auto reff = [](float x) { return std::exp(x); };
    CHECK(max_ulps(86.9f, 87.1f, 20000, oursf, reff) <= 1);
    CHECK(max_ulps(-87.1f, -86.9f, 20000, oursf, reff) <= 1);
    CHECK(max_ulps(87.0f, 88.72f, 20000, oursf, reff) <= 1);
    CHECK(max_ulps(-103.97f, -87.0f, 200000, oursf, reff) <= 1);  // subnormal results
    CHECK(max_ulps(-1e-6f, 1e-6f, 10000, oursf, reff) <= 1);
}

TEST_CASE("exp(float) is within 1 ulp of libm for every float in [-16, 16)", "[math]") {
    // the range the logistic sees in practice; every 61st bit pattern (about 1.8e7 floats:
    // every binade, every table index, both signs; reduced: every 997th, about 1.1e6)
    long long worst = 0;
    long long n = 0, differ = 0;
    const std::uint32_t step = srl_test::sized(61U, 997U);
    for (std::uint32_t u = 0; u < 0xFFFFFFFFU - step; u += step) {
        float x;
        std::memcpy(&x, &u, sizeof x);
        if (!(x > -16.0f && x < 16.0f)) continue;
        const float a = srl::math::exp(x);
        const float b = static_cast<float>(std::exp(static_cast<double>(x)));  // correctly rounded but for double rounding
        const long long d = ulps(a, b);
        worst = std::max(worst, d);
        differ += d != 0;
        ++n;
    }
    INFO(n << " floats, " << differ << " differ from the rounded double exp");
    CHECK(worst <= 1);
    CHECK(static_cast<double>(differ) < 0.01 * static_cast<double>(n));
}

TEST_CASE("special values of exp(float)", "[math]") {
    using lim = std::numeric_limits<float>;
    CHECK(srl::math::exp(0.0f) == 1.0f);
    CHECK(srl::math::exp(-0.0f) == 1.0f);
    CHECK(std::isnan(srl::math::exp(lim::quiet_NaN())));
    CHECK(srl::math::exp(lim::infinity()) == lim::infinity());
    CHECK(srl::math::exp(-lim::infinity()) == 0.0f);
    CHECK(srl::math::exp(lim::max()) == lim::infinity());
    CHECK(srl::math::exp(-lim::max()) == 0.0f);
    CHECK(srl::math::exp(88.72f) == std::exp(88.72f));                   // largest results: finite
    CHECK(srl::math::exp(88.73f) == lim::infinity());
    CHECK(srl::math::exp(-103.9f) > 0.0f);                                // subnormal, not flushed
    CHECK(srl::math::exp(-103.9f) < lim::min());
    CHECK(srl::math::exp(lim::denorm_min()) == 1.0f);
    using dlim = std::numeric_limits<double>;
    CHECK(srl::math::exp(-0.0) == 1.0);
    CHECK(srl::math::exp(dlim::max()) == dlim::infinity());
    CHECK(srl::math::exp(-dlim::max()) == 0.0);
    CHECK(srl::math::exp(709.78) == std::exp(709.78));
    CHECK(srl::math::exp(709.79) == dlim::infinity());
    CHECK(srl::math::exp(-745.0) == std::exp(-745.0));                   // the smallest subnormal
    CHECK(srl::math::exp(-740.0) < dlim::min());
    CHECK(srl::math::exp(dlim::denorm_min()) == 1.0);
}

TEST_CASE("in_unit_interval_bits(float) is x >= 0 && x <= 1 for every kind of float", "[math]") {
    // the act() and learn() input check of Cortex-M4F/M7 builds, on the host: a sweep of bit
    // patterns over the whole 32-bit range, and every pattern near the ends of [0, 1]
    long checked = 0;
    long inside = 0;
    auto same = [&](std::uint32_t u) {
        float x = 0.0f;
        std::memcpy(&x, &u, sizeof x);
        const bool want = x >= 0.0f && x <= 1.0f;
        ++checked;
        inside += want ? 1 : 0;
        if (srl::detail::in_unit_interval_bits(x) != want) {
            INFO("bits = " << u);
            CHECK(srl::detail::in_unit_interval_bits(x) == want);
        }
    };
    for (std::uint64_t u = 0; u <= 0xFFFFFFFFULL; u += 4093) same(static_cast<std::uint32_t>(u));
    for (std::uint32_t base : {0x00000000U, 0x3F800000U, 0x80000000U, 0x7F800000U, 0xFF800000U, 0x7FC00000U, 0xFFC00000U}) {
        for (std::uint32_t d = 0; d < 4096; ++d) {
            same(base + d);
            same(base - d);
        }
    }
    CHECK(checked > 1000000);
    CHECK(inside > 100000);  // the sweep reaches both verdicts
    CHECK(srl::detail::in_unit_interval_bits(0.0f));
    CHECK(srl::detail::in_unit_interval_bits(-0.0f));
    CHECK(srl::detail::in_unit_interval_bits(1.0f));
    CHECK_FALSE(srl::detail::in_unit_interval_bits(std::nextafter(1.0f, 2.0f)));
    CHECK_FALSE(srl::detail::in_unit_interval_bits(-std::numeric_limits<float>::denorm_min()));
    CHECK_FALSE(srl::detail::in_unit_interval_bits(std::numeric_limits<float>::quiet_NaN()));
    CHECK_FALSE(srl::detail::in_unit_interval_bits(std::numeric_limits<float>::infinity()));
}

TEST_CASE("all_finite finds inf and NaN anywhere", "[math]") {
    double a[37];
    for (int i = 0; i < 37; ++i) a[i] = (i - 18) * 1e300;
    CHECK(srl::all_finite(a, 37));
    for (double bad : {std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(),
                       std::numeric_limits<double>::quiet_NaN()}) {
        for (int pos : {0, 17, 36}) {
            const double keep = a[pos];
            a[pos] = bad;
            CHECK_FALSE(srl::all_finite(a, 37));
            a[pos] = keep;
        }
    }
    float f[5] = {std::numeric_limits<float>::max(), -std::numeric_limits<float>::max(),
                  std::numeric_limits<float>::denorm_min(), 0.0f, -0.0f};
    CHECK(srl::all_finite(f, 5));
    f[3] = std::numeric_limits<float>::infinity();
    CHECK_FALSE(srl::all_finite(f, 5));
}

TEST_CASE("special values of exp and log", "[math]") {
    using lim = std::numeric_limits<double>;
    CHECK(srl::math::exp(0.0) == 1.0);
    CHECK(srl::math::exp(1000.0) == lim::infinity());
    CHECK(srl::math::exp(-1000.0) == 0.0);
    CHECK(std::isnan(srl::math::exp(lim::quiet_NaN())));
    CHECK(srl::math::exp(-lim::infinity()) == 0.0);
    CHECK(srl::math::exp(lim::infinity()) == lim::infinity());
    CHECK(srl::math::log(1.0) == 0.0);
    CHECK(srl::math::log(0.0) == -lim::infinity());
    CHECK(std::isnan(srl::math::log(-1.0)));
    CHECK(srl::math::log(lim::denorm_min()) == Approx(std::log(lim::denorm_min())).epsilon(1e-15));
    CHECK(srl::math::exp(100.0f) == std::numeric_limits<float>::infinity());
    CHECK(srl::math::exp(-200.0f) == 0.0f);
    CHECK(srl::math::is_finite(1.0));
    CHECK_FALSE(srl::math::is_finite(lim::infinity()));
    CHECK_FALSE(srl::math::is_finite(lim::quiet_NaN()));
}

TEST_CASE("compile-time and run-time evaluation give the same bits", "[math]") {
    constexpr double e1 = srl::math::exp(0.7);
    constexpr double l1 = srl::math::log(0.3);
    constexpr float e2 = srl::math::exp(-3.25f);
    constexpr double s1 = srl::math::sqrt_newton(2.0);
    volatile double x1 = 0.7, x2 = 0.3;
    volatile float x3 = -3.25f;
    CHECK(e1 == srl::math::exp(static_cast<double>(x1)));
    CHECK(l1 == srl::math::log(static_cast<double>(x2)));
    CHECK(e2 == srl::math::exp(static_cast<float>(x3)));
    // more points, on both paths and on every table index's neighbourhood
    constexpr double xs[] = {-744.5, -720.3, -707.99, -20.25, -1.0e-3, 1.0e-300, 0.34657359, 3.0, 708.5, 709.5};
    constexpr double cs[] = {srl::math::exp(xs[0]), srl::math::exp(xs[1]), srl::math::exp(xs[2]), srl::math::exp(xs[3]),
                             srl::math::exp(xs[4]), srl::math::exp(xs[5]), srl::math::exp(xs[6]), srl::math::exp(xs[7]),
                             srl::math::exp(xs[8]), srl::math::exp(xs[9])};
    for (int i = 0; i < 10; ++i) {
        volatile double v = xs[i];
        CHECK(cs[i] == srl::math::exp(static_cast<double>(v)));
    }
    constexpr float fxs[] = {-103.5f, -90.25f, -86.99f, -5.125f, 1.0e-30f, 0.5f, 87.5f, 88.5f};
    constexpr float fcs[] = {srl::math::exp(fxs[0]), srl::math::exp(fxs[1]), srl::math::exp(fxs[2]), srl::math::exp(fxs[3]),
                             srl::math::exp(fxs[4]), srl::math::exp(fxs[5]), srl::math::exp(fxs[6]), srl::math::exp(fxs[7])};
    for (int i = 0; i < 8; ++i) {
        volatile float v = fxs[i];
        CHECK(fcs[i] == srl::math::exp(static_cast<float>(v)));
    }
    CHECK(ulps(s1, std::sqrt(2.0)) <= 1);
    CHECK(ulps(srl::math::sqrt_newton(1e-300), std::sqrt(1e-300)) <= 1);
    CHECK(ulps(srl::math::sqrt_newton(12345.678), std::sqrt(12345.678)) <= 1);
}

}  // namespace
