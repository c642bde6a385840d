// SPDX-License-Identifier: MIT
// The quantized-storage model of the precision study (docs/STUDIES.md, "Precision"): the
// learned synapse quantities of an Agent<double> stored in few-bit signed fixed formats.
// After construction and after every learn(), the state is read with snapshot(), every v
// (hidden weights), w (output weights) and sigma is rounded to its own format Q(i).(f) with
// saturation and stochastic rounding, the current trial's eps is derived again from the
// rounded sigma, and the state is loaded back with restore() (which validates it). The
// arithmetic of act() and learn() stays that of double: a model of narrow synapse memory
// with exact arithmetic, not of a fixed-point datapath (the core's q16_16 and q4_12 are that).
//
// Rounding is stochastic, x -> floor(x 2^f + u) 2^-f with u uniform on [0, 1), so that the
// expected stored value is x: round to nearest would lose every update smaller than half an
// ulp (most of them, at 8 to 12 bits), and the core's own fixed point rounds its updates the
// same way (fixed/rounding.hpp). The offsets u come from a generator of the quantizer's own
// (SplitMix64, seeded from the run's agent seed on a stream of its own), so the Agent's noise
// stream, and with it every z, is the one of the double run.
#pragma once

#include <srl/random.hpp>

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>

namespace srl::host {

/// A signed fixed format Q(i).(f) of i + f + 1 bits (the sign, i integer bits, f fraction
/// bits): the values k 2^-f for integers k in [-2^(i+f), 2^(i+f) - 1], i.e. [-2^i, 2^i - 2^-f].
/// Made by make(i, f), which computes the constants the quantizer uses.
struct QFormat {
    int int_bits = 0;    ///< i >= 0
    int frac_bits = 0;   ///< f >= 0; i + f <= 62
    double scale = 1;    ///< 2^f
    double ulp = 1;      ///< 2^-f
    double max = 0;      ///< 2^i - 2^-f
    double lowest = -1;  ///< -2^i
    static QFormat make(int i, int f) noexcept {
        QFormat q;
        q.int_bits = i;
        q.frac_bits = f;
        q.scale = std::ldexp(1.0, f);
        q.ulp = std::ldexp(1.0, -f);
        q.max = std::ldexp(static_cast<double>((std::int64_t{1} << (i + f)) - 1), -f);
        q.lowest = -std::ldexp(1.0, i);
        return q;
    }
    int total_bits() const noexcept { return int_bits + frac_bits + 1; }
};

/// The format of `total` bits whose integer bits are `int_bits` (at most total - 1: the rest
/// of the word, after the sign, is fraction).
inline QFormat format_with(int total, int int_bits) noexcept {
    const int i = int_bits < total - 1 ? int_bits : total - 1;
    return QFormat::make(i, total - 1 - i);
}

/// The fewest integer bits i >= 0 whose range holds `max_abs` times `margin`: the smallest i
/// with margin max_abs < 2^i (a value at the maximum saturates by less than one ulp at most).
inline int integer_bits_for(double max_abs, double margin) noexcept {
    const double x = max_abs * margin;
    int i = 0;
    while (i < 62 && !(x < std::ldexp(1.0, i))) ++i;
    return i;
}

/// Stochastic rounding to a QFormat with saturation, with offsets from its own generator.
class Quantizer {
public:
    /// Seeded from the run's agent seed, on a stream of its own (the seed xor a constant).
    explicit Quantizer(std::uint64_t seed) noexcept : rng_(seed ^ 0x9A7B5C3D1E2F4051ULL) {}

    /// x rounded to `f`: below f.lowest or above f.max it saturates there (and `saturated` is
    /// incremented); otherwise x 2^f = k + r (k an integer, 0 <= r < 1) becomes k + 1 with
    /// probability r and k otherwise (r against u, 53 random bits), so values on the grid are
    /// kept exactly and the expectation is x (to within 2^-53 ulp). NaN gives 0 (the double Agent keeps its state
    /// finite, so it never occurs).
    double operator()(double x, const QFormat& f, std::uint64_t& saturated) noexcept {
        const double u = static_cast<double>(rng_.next() >> 11) * 0x1p-53;  // [0, 1), drawn for every value
        if (!(x == x)) return 0.0;
        if (x > f.max) {
            ++saturated;
            return f.max;
        }
        if (x < f.lowest) {
            ++saturated;
            return f.lowest;
        }
        const double scaled = x * f.scale;     // exact: a power of two
        const double k = std::floor(scaled);
        const double r = scaled - k;           // in [0, 1], within 2^-53 of the exact fraction
        const double q = u < r ? k + 1.0 : k;  // at most 2^(i+f) - 1: x <= max
        return q * f.ulp;                      // exact
    }

private:
    SplitMix64 rng_;
};

/// The synapse quantities the study stores in few bits, in the order of every output.
enum class Quantity : std::size_t { v = 0, w = 1, sigma = 2, eps = 3 };
inline constexpr std::size_t quantity_count = 4;
inline constexpr const char* quantity_names[quantity_count] = {"v", "w", "sigma", "eps"};

/// One format per quantity (v, w, sigma, eps), all of the same total bits.
using Split = std::array<QFormat, quantity_count>;

/// What the quantization did over a run.
struct QuantizeCounts {
    std::array<std::uint64_t, quantity_count> saturated{};  ///< values clamped at their format's bounds
    std::uint64_t eps_bounded = 0;  ///< eps values cut to 16 sigma after rounding (see derive_eps)
};

/// The current trial's eps for the rounded sigma: z = eps / sigma is the Agent's standard
/// normal draw, and the new eps is sigma_q z rounded to `f` (stochastically, saturating), then
/// cut to the largest multiple of f's ulp within 16 sigma_q, so that |eps| <= 16 sigma holds
/// as restore() requires (it can be exceeded only where f's ulp is above 7.8 sigma_q, the
/// samplers' |z| being below 8.21). eps = 0 where sigma_q or sigma is 0.
inline double derive_eps(double eps, double sigma, double sigma_q, const QFormat& f, Quantizer& q,
                         QuantizeCounts& counts) noexcept {
    if (!(sigma > 0.0) || !(sigma_q > 0.0)) return 0.0;
    const double z = eps / sigma;
    double e = q(sigma_q * z, f, counts.saturated[static_cast<std::size_t>(Quantity::eps)]);
    const double bound = std::floor(16.0 * sigma_q * f.scale) * f.ulp;
    if (std::fabs(e) > bound) {
        e = std::copysign(bound, e);
        ++counts.eps_bounded;
    }
    return e;
}

/// Rounds a Snapshot of an Agent<double> to `split` in place: every v (index order), then
/// every w, then for each sigma index s: sigma_s, then eps_s from it (derive_eps). r_hat, the
/// generators and the trial count are left as they are.
template <class Snapshot>
void quantize_snapshot(Snapshot& st, const Split& split, Quantizer& q, QuantizeCounts& counts) noexcept {
    constexpr auto iv = static_cast<std::size_t>(Quantity::v);
    constexpr auto iw = static_cast<std::size_t>(Quantity::w);
    constexpr auto is = static_cast<std::size_t>(Quantity::sigma);
    constexpr auto ie = static_cast<std::size_t>(Quantity::eps);
    for (double& x : st.v) x = q(x, split[iv], counts.saturated[iv]);
    for (double& x : st.w) x = q(x, split[iw], counts.saturated[iw]);
    for (std::size_t s = 0; s < st.sigma.size(); ++s) {
        const double sigma = st.sigma[s];
        const double sigma_q = q(sigma, split[is], counts.saturated[is]);  // sigma >= 0: so is sigma_q
        st.eps[s] = derive_eps(st.eps[s], sigma, sigma_q, split[ie], q, counts);
        st.sigma[s] = sigma_q;
    }
}

/// The largest |value| of each quantity in a Snapshot, folded into `max_abs`.
template <class Snapshot>
void observe_ranges(const Snapshot& st, std::array<double, quantity_count>& max_abs) noexcept {
    auto fold = [](double& m, const auto& values) {
        for (const double x : values) m = std::fabs(x) > m ? std::fabs(x) : m;
    };
    fold(max_abs[static_cast<std::size_t>(Quantity::v)], st.v);
    fold(max_abs[static_cast<std::size_t>(Quantity::w)], st.w);
    fold(max_abs[static_cast<std::size_t>(Quantity::sigma)], st.sigma);
    fold(max_abs[static_cast<std::size_t>(Quantity::eps)], st.eps);
}

}  // namespace srl::host
