// SPDX-License-Identifier: MIT
// The six learners of the paper as one template: S*RL (eqs. 3, 5) or REINFORCE SUN
// (eqs. 2, 4), with the noise on synapses, units or the network. Every equation of the
// learners is written once, here: act() is the forward pass (eq. 1), learn() is one
// trial's updates in the authors' order (docs/ALGORITHM.md, "One trial"). Where 16-bit fixed
// point computes differently (wider sums and weights, eq. 4 in 32 bits), an `if constexpr
// (narrow)` branch says so beside the plain form.
//
// Heap-free and statically sized: an Agent is plain arrays, sized by its template
// parameters. No exceptions, no RTTI, no I/O.
//
// Random draws, a documented contract (so a reference can be fed the same noise):
//   streams = srl::agent_streams(seed)
//   construction draws from streams.init, each value as lo + (hi - lo) * uniform01(next()):
//     v_ik for k = 0..H-1, i = 0..I-1 (bias i = In last), then w_kj for j = 0..J-1, k = 0..H-1,
//     then the sigma parameters s = 0..S-1;
//   then, and at the end of every successful learn(), it draws S standard normals
//   z_s from streams.noise, in index order, and sets eps_s = sigma_s * z_s, where
//     synapse: S = H*J, s = j*H + k;  unit: S = J, s = j;  network: S = 1, s = 0.
// Fixed point also rounds learn()'s updates stochastically, with offsets from a generator
// of its own (scalar_traits<T>::dither, seeded from the seed): the noise stream is the same.
// 16-bit fixed point keeps the output weights w_kj in a format with one more integer bit
// (q4_12: q5_11, weight_type) and draws them in that format.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <type_traits>

#include "detail/config.hpp"
#include "fixed.hpp"
#include "params.hpp"
#include "random.hpp"
#include "scalar.hpp"
#include "status.hpp"

namespace srl {

/// The update equations, as the three terms in which S*RL (eqs. 3, 5) differs from
/// REINFORCE SUN (eqs. 2, 4); any combination is a learner (docs/ALGORITHM.md, "Variants").
enum class Rule : std::uint8_t {
    reinforce = 0,  ///< eqs. 2, 4: dw = delta eps, sigma term (eps^2 - sigma^2) / sigma, gain 1
    weight_y = 1,   ///< (w) eq. 3's factor y_k in the weight update: dw = delta y_k eps
    sigma_abs = 2,  ///< (s) eq. 5's sigma term |eps| - c_s sigma instead of eq. 4's
    gain_y = 4,     ///< (g) the gain y* on the sigma update: y_k (synapse) or mean_k y_k
    srl = 7,        ///< eqs. 3, 5: all three
};
constexpr Rule operator|(Rule a, Rule b) noexcept {
    return static_cast<Rule>(static_cast<std::uint8_t>(static_cast<std::uint8_t>(a) | static_cast<std::uint8_t>(b)));
}
/// True when rule r has every term of `terms`.
constexpr bool has(Rule r, Rule terms) noexcept {
    return (static_cast<std::uint8_t>(r) & static_cast<std::uint8_t>(terms)) == static_cast<std::uint8_t>(terms);
}
/// Where eps and sigma live: one per synapse, per output unit, or one for the network; or a
/// hybrid schedule that starts at unit or network level and moves the noise to the synapses
/// after a given number of trials (the hybrid's switch trial), each synapse kj inheriting
/// sigma_j (or sigma).
enum class Noise : std::uint8_t { synapse, unit, network, unit_to_synapse, network_to_synapse };

/// A hybrid schedule's default switch trial (docs/ALGORITHM.md, "Hybrid schedules"; chosen by
/// `srl study hybrid`, docs/STUDIES.md).
inline constexpr std::uint64_t default_switch_at = 250;

namespace detail {
/// The switch trial, stored by the hybrid schedules only (empty, and so free, for the others).
template <bool Hybrid> struct switch_trial {
    constexpr explicit switch_trial(std::uint64_t) noexcept {}
    static constexpr std::uint64_t switch_at() noexcept { return 0; }
};
template <> struct switch_trial<true> {
    constexpr explicit switch_trial(std::uint64_t trial) noexcept : trial_(trial) {}
    constexpr std::uint64_t switch_at() const noexcept { return trial_; }
    std::uint64_t trial_;
};

/// N values of T, each set before it is read, held without being zeroed first: an array of
/// srl::fixed zeroes its elements on construction, stores the compiler does not remove (at -Os on
/// a Cortex-M0 a memset call, a byte loop there); fixed point keeps the raw integers instead.
template <class T, std::size_t N, bool = srl::fx::is_fixed<T>::value> struct Scratch {
    std::array<T, N> v;  // float, double: not zeroed
    SRL_ALWAYS_INLINE void set(std::size_t i, T x) noexcept { v[i] = x; }
    SRL_ALWAYS_INLINE T operator[](std::size_t i) const noexcept { return v[i]; }
};
template <class T, std::size_t N> struct Scratch<T, N, true> {
    std::array<typename T::rep, N> raw;
    SRL_ALWAYS_INLINE void set(std::size_t i, T x) noexcept { raw[i] = x.raw(); }
    SRL_ALWAYS_INLINE T operator[](std::size_t i) const noexcept { return T::from_raw(raw[i]); }
};
}  // namespace detail

template <class AgentType, std::size_t Lanes> class Population;  // population.hpp: many Agents in lockstep

template <class T, std::size_t In, std::size_t Hidden, std::size_t Out, Rule R, Noise N>
class Agent : private detail::switch_trial<N == Noise::unit_to_synapse || N == Noise::network_to_synapse> {
    using Schedule = detail::switch_trial<N == Noise::unit_to_synapse || N == Noise::network_to_synapse>;
    static_assert(static_cast<std::uint8_t>(R) <= static_cast<std::uint8_t>(Rule::srl),
                  "srl::Agent: Rule is a combination of Rule::weight_y, sigma_abs and gain_y");
    static_assert(In >= 1, "srl::Agent: In (state inputs, excluding the bias) must be at least 1");
    static_assert(Hidden >= 1, "srl::Agent: Hidden must be at least 1");
    static_assert(Out >= 1, "srl::Agent: Out must be at least 1");
    static_assert(scalar_traits<T>::is_specialized,
                  "srl::Agent<T>: T needs an srl::scalar_traits specialisation (float, double, srl::fixed)");
    using tr = scalar_traits<T>;
    using fmt = fx::layout<T>;
    /// 16-bit fixed point: the forward sums in a 32-bit accumulator with guard bits, the output
    /// weights with one more integer bit, eq. 4's bracket in 32 bits (fixed/mixed.hpp).
    static constexpr bool narrow = fmt::narrow;
    static_assert(In + 1 <= fmt::max_sum_terms && Hidden <= fmt::max_sum_terms,
                  "srl::Agent: I = In + 1 and Hidden must not exceed fx::layout<T>::max_sum_terms "
                  "(1024 for 16-bit fixed point: the forward sums' 32-bit accumulator)");
    using Range = detail::state_range<T>;
    static_assert(!Range::bounded || (In + 1 <= (std::size_t{1} << 20) && Hidden <= (std::size_t{1} << 20) &&
                                      Out <= (std::size_t{1} << 20) &&
                                      Hidden * (In + 1) + 2 * Out * Hidden <= (std::size_t{1} << 30)),
                  "srl::Agent: for float and double, In + 1, Hidden and Out must not exceed 2^20, and the "
                  "weights and sigmas together 2^30 (the bound of the learned values' range assumes it)");
    template <class, std::size_t> friend class Population;  // runs these equations lane by lane

public:
    using scalar_type = T;
    /// The type of the output weights w_kj: T, except for 16-bit fixed point, which keeps them
    /// with one more integer bit (q4_12: q5_11).
    using weight_type = typename fmt::weight;
    /// The forward sums' type: T, or for 16-bit fixed point a 32-bit accumulator with guard
    /// bits (q4_12: Q.16).
    using accumulator_type = typename fmt::accumulator;
    using state_type = std::array<T, In>;
    using action_type = std::array<T, Out>;
    /// The rounding offsets' generator of the updates (fixed point; empty for floating types).
    using Dither = typename tr::dither;

    static constexpr Rule rule = R;
    static constexpr Noise noise_level = N;
    static constexpr std::size_t inputs = In;         ///< n, state inputs
    static constexpr std::size_t fan_in = In + 1;     ///< I = n + 1: the bias input +1 is last
    static constexpr std::size_t hidden = Hidden;     ///< H
    static constexpr std::size_t outputs = Out;       ///< J
    /// A hybrid schedule (Noise::unit_to_synapse, network_to_synapse).
    static constexpr bool hybrid = N == Noise::unit_to_synapse || N == Noise::network_to_synapse;
    /// The noise level of the first trials: N, or a hybrid's level before its switch.
    static constexpr Noise first_level =
        N == Noise::unit_to_synapse ? Noise::unit : (N == Noise::network_to_synapse ? Noise::network : N);
    /// The number of sigma parameters at level L (synapse, unit or network).
    static constexpr std::size_t count_at(Noise L) noexcept {
        return L == Noise::synapse ? Hidden * Out : (L == Noise::unit ? Out : 1);
    }
    /// S, the sigma parameters stored: a hybrid stores the synapses' H*J from the start.
    static constexpr std::size_t sigma_count = hybrid ? Hidden * Out : count_at(N);  ///< S

    Agent(const Params<T>& params, std::uint64_t seed) noexcept : Agent(params, seed, default_switch_at, 0) {}
    /// A hybrid schedule that moves its noise to the synapses after `switch_at` trials.
    template <bool Hybrid = hybrid, std::enable_if_t<Hybrid, int> = 0>
    Agent(const Params<T>& params, std::uint64_t seed, std::uint64_t switch_at) noexcept
        : Agent(params, seed, switch_at, 0) {}

    /// The trial at which a hybrid schedule moves its noise to the synapses (0 for the others).
    std::uint64_t switch_at() const noexcept { return Schedule::switch_at(); }

private:
    Agent(const Params<T>& params, std::uint64_t seed, std::uint64_t switch_at, int) noexcept
        : Schedule(switch_at), params_(params), status_(params.validate()) {
        AgentStreams streams = agent_streams(seed);
        noise_rng_ = streams.noise;
        dither_ = Dither::from_seed(seed);
        if (status_ != Status::ok) return;  // every array stays zero; act/learn refuse
        for (T& value : v_[0]) value = draw_initial(streams.init, params_.weight_min, params_.weight_max);
        for (W& value : w_[0]) value = draw_initial(streams.init, to_weight(params_.weight_min), to_weight(params_.weight_max));
        for (std::size_t s = 0; s < count_at(first_level); ++s)  // a hybrid: its first level's sigmas
            sigma_[0][s] = draw_initial(streams.init, params_.sigma_min, params_.sigma_max);
        if constexpr (hybrid) {
            if (Schedule::switch_at() == 0) {  // synapse level from trial 0
                spread_sigma();
                draw_noise<Noise::synapse>();
                return;
            }
        }
        draw_noise<first_level>();  // trial 0's noise
    }

public:
    /// The noise level of the current trial: N, or for a hybrid its first level until
    /// trials() reaches switch_at() and synapse level from then on.
    Noise level() const noexcept {
        if constexpr (hybrid) {
            return at_synapses() ? Noise::synapse : first_level;
        } else {
            return N;
        }
    }

    /// The forward pass with this trial's noise (eq. 1). On a bad state (NaN,
    /// infinite or outside [0,1]) nothing changes, status() says why, and the
    /// previous action is returned.
    const action_type& act(const state_type& state) noexcept {
        forward_now(state);
        return o_;
    }

    /// As act(state), reporting through the return value; `action` receives the
    /// action only on success.
    Status act(const state_type& state, action_type& action) noexcept {
        const Status s = forward_now(state);
        if (s == Status::ok) {
            if constexpr (narrow) {
                // element by element: a copy of 16-bit elements is a memcpy call at -Os on a Cortex-M0
                SRL_UNROLL for (std::size_t j = 0; j < Out; ++j) action[j] = o_[j];
            } else {
                action = o_;
            }
        }
        return s;
    }

    /// One trial's updates for the reward of the last act(), then the next
    /// trial's noise. A bad reward (NaN, infinite, outside [0,1]) or a learn()
    /// without act() changes nothing. An update that would take the learned values out of
    /// their range (validate()) saturates: for float and double every new v, w and sigma
    /// beyond +-B is set to +-B (docs/RELIABILITY.md, "Saturation"), and the status is ok;
    /// fixed point saturates at its format's limits. Only a scalar type of one's own with inf
    /// and NaN refuses a non-finite update (non_finite_update, nothing changed).
    Status learn(T reward) noexcept {
        if constexpr (hybrid) {
            return at_synapses() ? learn_at<Noise::synapse>(reward) : learn_at<first_level>(reward);
        } else {
            return learn_at<N>(reward);
        }
    }

private:
    /// learn() with the noise at level L (synapse, unit or network).
    template <Noise L> Status learn_at(T reward) noexcept {
        if (!params_ok()) return status_ = Status::invalid_params;
        if (!pending_) return status_ = Status::no_action;
        if (!detail::in_unit_interval(reward)) return status_ = Status::invalid_reward;

        const T delta = reward - r_hat_;  // r_hat from before this trial

        // Floating types write the new v, w, sigma into the other bank and switch to it only
        // when the new values are inside the range of the learned values (their sum of squares
        // below the limit: the marks are accumulated as the values are stored); fixed point
        // saturates, so it has one bank and updates in place (each value is read before it is
        // overwritten).
        const unsigned next = guarded ? bank_ ^ 1U : 0U;
        const W* const w = w_[bank()].data();
        const T* const v = v_[bank()].data();
        const T* const sigma = sigma_[bank()].data();
        W* const w_next = w_[next].data();
        T* const v_next = v_[next].data();
        T* const sigma_next = sigma_[next].data();
        Marks marks = start_marks();
        const T eta_w = params_.eta_w;  // locals: a store to a T array cannot then force a reload
        const T eta_v = params_.eta_v;
        const T c_sigma = params_.c_sigma;

        // One pass over the synapses kj, with the OLD w_kj:
        //   eq. 3 (weight_y): dw_kj = delta y_k eps_*;  eq. 2: dw_kj = delta eps_*
        //   backprop: back_k = sum_j dw_kj w_kj (each sum in j order)
        //   w_kj += eta_w dw_kj
        // delta y_k (weight_y) or delta, formed once per k; y_k in [0, 1] (a logistic output), so
        // mul_unit: the product delta y_k without a saturation test, which could not fire
        detail::Scratch<T, Hidden> delta_y;
        for (std::size_t k = 0; k < Hidden; ++k) delta_y.set(k, has(R, Rule::weight_y) ? mul_unit(y_[k], delta) : delta);
        Buffer<Hidden> back{};
        for (std::size_t j = 0; j < Out; ++j) {
            SRL_UNROLL for (std::size_t k = 0; k < Hidden; ++k) {
                const std::size_t s = j * Hidden + k;
                const T dw = delta_y[k] * eps_[sigma_index_at<L>(j, k)];
                back[k] += back_term(dw, w[s]);
                w_next[s] = tr::mul_add(w[s], eta_w, dw, dither_);
                if constexpr (!marks_pass) mark(marks, w_next[s]);
            }
        }
        // dv_ik = back_k y_k (1 - y_k) x_i (no lambda, no 1/H: as the authors' code);  v_ik += eta_v dv_ik
        for (std::size_t k = 0; k < Hidden; ++k) back[k] = mul_unit(minus_nonneg(one(), y_[k]), mul_unit(y_[k], back[k]));
        const Buffer<fan_in> x = x_;  // a local: a store to v cannot then force a reload of x
        for (std::size_t k = 0; k < Hidden; ++k) {
            SRL_UNROLL for (std::size_t i = 0; i < fan_in; ++i) {
                v_next[k * fan_in + i] = tr::mul_add(v[k * fan_in + i], eta_v, mul_unit(x[i], back[k]), dither_);
                if constexpr (!marks_pass) mark(marks, v_next[k * fan_in + i]);
            }
        }
        // sigma updates from this trial's eps and the sigma it was drawn from, only where
        // sigma > 0. That gate (footnote 6) needs no branch: where a sigma is 0 its eps is 0
        // too (eps = sigma z, and restore() refuses anything else), so both updates below
        // add exactly 0 there and the sigma stays 0; only eq. 4's divisor must avoid 0.
        const T eta_delta = tr::mul(params_.eta_sigma, delta, dither_);
        T y_mean = zero();
        if constexpr (has(R, Rule::gain_y) && L != Noise::synapse) {
            Sum y_sum{};
            for (std::size_t k = 0; k < Hidden; ++k) y_sum += widen(y_[k]);
            y_mean = narrow_mean(y_sum, Hidden);
        }
        constexpr std::size_t rows = L == Noise::synapse ? Out : count_at(L);  // s = row * cols + col
        constexpr std::size_t cols = L == Noise::synapse ? Hidden : 1;
        detail::Scratch<T, cols> eta_delta_y;  // gain_y: eta_s delta y*, y* = y_k (synapse) or mean_k y_k
        if constexpr (has(R, Rule::gain_y)) {
            for (std::size_t col = 0; col < cols; ++col) eta_delta_y.set(col, mul_unit(L == Noise::synapse ? y_[col] : y_mean, eta_delta));
        }
        for (std::size_t row = 0; row < rows; ++row) {
            SRL_UNROLL for (std::size_t col = 0; col < cols; ++col) {
                const std::size_t s = row * cols + col;
                const T sigma_s = sigma[s];
                const T eps = eps_[s];
                T updated;
                if constexpr (has(R, Rule::gain_y)) {
                    updated = sigma_step(sigma_s, eps, eta_delta_y[col], c_sigma, dither_);
                } else {
                    updated = sigma_step(sigma_s, eps, eta_delta, c_sigma, dither_);
                }
                sigma_next[s] = updated < zero() ? zero() : updated;  // sigma >= 0, no upper clamp
                if constexpr (!marks_pass) mark(marks, sigma_next[s]);
            }
        }
        if constexpr (marks_pass) {
            for (std::size_t e = 0; e < Out * Hidden; ++e) mark(marks, w_next[e]);
            for (std::size_t e = 0; e < Hidden * fan_in; ++e) mark(marks, v_next[e]);
            for (std::size_t e = 0; e < sigma_count; ++e) mark(marks, sigma_next[e]);
        }
        if constexpr (guarded) {
            // outside the range: float and double saturate the new values (the slow path); a
            // NaN weight, which no accepted state gives, or a type without the range refuses, the
            // old bank untouched: nothing changed
            if (!Check::within(marks, [&] { return sum_of_squares(w_next, v_next, sigma_next); }) && !saturate(next)) {
                pending_ = false;
                return status_ = Status::non_finite_update;
            }
            bank_ = next;
        }
        // the next trial's noise, from the new sigma: |eps| < 2^4 sigma, inside the range
        if constexpr (hybrid && L != Noise::synapse) {
            if (trials_ + 1 >= switch_at()) {  // the switch: the next trial is at synapse level
                spread_sigma();
                draw_noise<Noise::synapse>();
            } else {
                draw_noise<L>();
            }
        } else {
            draw_noise<L>();
        }
        // footnote 5: r_hat = d r + (1 - d) r_hat
        r_hat_ = tr::dot(params_.discount, reward, one_minus(params_.discount), r_hat_, dither_);
        pending_ = false;
        ++trials_;
        return status_ = Status::ok;
    }

public:

    /// The hidden layer's term x_i v_ik of a forward sum. Public for `srl accuracy`.
    SRL_ALWAYS_INLINE static accumulator_type hidden_term(const T& x, const T& v) noexcept {
        if constexpr (narrow) {
            return fx::mul_floor<accumulator_type>(x, v);  // exact product, floored to Q.(F + G)
        } else {
            return x * v;
        }
    }
    /// eq. 1's term y_k (w_kj + eps_*) of a forward sum. Public for `srl accuracy`.
    SRL_ALWAYS_INLINE static accumulator_type output_term(const T& y, const weight_type& w, const T& eps) noexcept {
        if constexpr (narrow) {
            // w + eps exact in 32 bits (no saturation before the product), the exact product floored to Q.(F + G)
            return fx::mul_floor<accumulator_type>(y, fx::add_exact<typename fmt::wide>(w, eps));
        } else {
            return y * (w + eps);
        }
    }

    /// backpropagation's term dw_kj w_kj of back_k, with the old w_kj. Public for srl::Population.
    SRL_ALWAYS_INLINE static T back_term(const T& dw, const weight_type& w) noexcept {
        if constexpr (narrow) {
            return fx::mul_round<T>(dw, w);  // dw (Q.F) times w (Q.F-1), rounded to T
        } else {
            return dw * w;
        }
    }

    /// The new sigma before the clamp at 0, for the gain g = eta_s delta y* (gain_y) or eta_s delta.
    SRL_ALWAYS_INLINE static T sigma_step(const T& sigma, const T& eps, const T& g, const T& c_sigma, Dither& dither) noexcept {
        if constexpr (has(R, Rule::sigma_abs)) {
            // eq. 5: sigma += eta_s delta y* (|eps| - c_s sigma), y* = y_k (synapse) or mean_k y_k (1 without gain_y)
            return tr::mul_add(sigma, g, minus_nonneg(abs(eps), c_sigma * sigma), dither);
        } else {
            // eq. 4: sigma += eta_s delta (eps^2 - sigma^2) / sigma (divided by 1 where sigma is 0), times y* under gain_y
            return reinforce_sigma(sigma, eps, g, dither);
        }
    }

    /// eq. 4's new sigma, sigma + eta_delta (eps^2 - sigma^2) / sigma, before the clamp at 0
    /// (eta_delta = eta_s delta, times y* under Rule::gain_y; where sigma = 0, and so eps = 0, the divisor is 1 and the step
    /// 0). Floating types evaluate it as written. Fixed point evaluates the same value as
    /// sigma + eta_delta (eps z - sigma) with z = eps / sigma, without the squares of small
    /// values (which keep no bits for a sigma of a few ulp) and the division that amplifies
    /// their rounding; 16-bit formats form the bracket in 32 bits, since eps z = sigma z^2
    /// leaves the format once sigma nears its top. Public for the tests and `srl accuracy`.
    static T reinforce_sigma(T sigma, T eps, T eta_delta, Dither& dither) noexcept {
        const T divisor = sigma > zero() ? sigma : one();
        if constexpr (tr::has_non_finite) {
            return sigma + eta_delta * (eps * eps - sigma * sigma) / divisor;
        } else if constexpr (narrow) {
            using Rep = typename T::rep;
            constexpr int F = T::frac_bits;
            static_assert(F <= std::numeric_limits<Rep>::digits - 2, "eq. 4: the bounds below need 3 integer bits");
            using Wide = typename fmt::wide;  // T's fraction bits in 32 bits
            const T z = eps / divisor;
            // eps z exact in 32 bits (|.| <= 2^30), rounded to Q.F: |bracket| <= 2^(30 - F) + 2^15 raw units
            const Wide bracket = fx::mul_round<Wide>(eps, z) - fx::convert<Wide>(sigma);
            const std::uint32_t bits = dither.next();
            const std::int32_t ed = eta_delta.raw();
            if (SRL_LIKELY(static_cast<std::uint32_t>(ed + (1 << F)) <= (2U << F))) {
                // |eta_delta| <= 1 (the defaults: eta_s = 1/2, |delta| <= 1): |ed bracket| <= 2^30 + 2^(15 + F),
                // plus the offset's < 2^F: below 2^31 for every F <= 13
                const auto p = static_cast<std::int32_t>(ed * bracket.raw());
                const auto step = detail::fx::shr_stochastic<F>(p, bits);
                return T::from_raw(detail::fx::narrow<typename T::overflow_policy, Rep>(static_cast<std::int32_t>(sigma.raw() + step)));
            }
            // |eta_s delta| above 1 (an eta_s above 1): the product in 64 bits (on words where there
            // is no long multiply)
            const std::int64_t p = detail::fx::mul_wide(ed, bracket.raw());
            const std::int64_t step = detail::fx::shr_stochastic<F>(p, bits);
            return T::from_raw(detail::fx::narrow<typename T::overflow_policy, Rep>(static_cast<std::int64_t>(sigma.raw() + step)));
        } else {
            return tr::mul_add(sigma, eta_delta, eps * (eps / divisor) - sigma, dither);
        }
    }

    // ------------------------------------------------------------ inspection
    // Out-of-range indices return zero (never an out-of-bounds read).

    /// v_ik, the weight from input i to hidden unit k; i == In is the bias weight.
    T hidden_weight(std::size_t k, std::size_t i) const noexcept {
        return k < Hidden && i < fan_in ? v_[bank_][k * fan_in + i] : zero();
    }
    /// w_kj, the mean weight of the synapse from hidden unit k to output j.
    weight_type output_weight(std::size_t j, std::size_t k) const noexcept {
        return j < Out && k < Hidden ? w_[bank_][j * Hidden + k] : weight_type{};
    }
    /// The sigma that governs synapse kj (sigma_kj, sigma_j or sigma).
    T sigma(std::size_t j, std::size_t k) const noexcept {
        return j < Out && k < Hidden ? sigma_[bank_][index_now(j, k)] : zero();
    }
    /// The eps on synapse kj for the current trial.
    T eps(std::size_t j, std::size_t k) const noexcept {
        return j < Out && k < Hidden ? eps_[index_now(j, k)] : zero();
    }
    /// y_k from the last act().
    T hidden_output(std::size_t k) const noexcept { return k < Hidden ? y_[k] : zero(); }
    /// o_j from the last act().
    const action_type& action() const noexcept { return o_; }
    /// r_hat, the expected reward (0 at the start).
    T expected_reward() const noexcept { return r_hat_; }
    /// Status of the construction or of the last act()/learn().
    Status status() const noexcept { return status_; }
    /// True after a successful act() that learn() has not consumed yet.
    bool pending() const noexcept { return pending_; }
    /// Number of successful learn() calls.
    std::uint64_t trials() const noexcept { return trials_; }
    const Params<T>& params() const noexcept { return params_; }

    // ------------------------------------------------------------ checkpoints
    /// Everything that evolves, as plain arrays in the documented layout:
    /// v[k*I + i], w[j*H + k], sigma[s], eps[s] (this trial's noise), the expected
    /// reward, the noise generator, (fixed point) the rounding dither and the trial count.
    /// Load it to resume, or to start two implementations from the same point;
    /// <srl/checkpoint.hpp> turns it into bytes with a header and a CRC for storage.
    struct Snapshot {
        std::array<T, Hidden * (In + 1)> v{};
        std::array<weight_type, Out * Hidden> w{};
        std::array<T, sigma_count> sigma{};
        std::array<T, sigma_count> eps{};
        T r_hat{};
        std::array<std::uint32_t, 4> rng{};
        std::uint32_t dither = 0;  ///< fixed point: the stochastic-rounding generator (floating types: 0)
        std::uint64_t trials = 0;  ///< successful learn() calls (trials())
    };

    Snapshot snapshot() const noexcept {
        Snapshot st;
        st.v = v_[bank_];
        st.w = w_[bank_];
        st.sigma = sigma_[bank_];
        st.eps = eps_;
        st.r_hat = r_hat_;
        for (unsigned i = 0; i < 4; ++i) st.rng[i] = noise_rng_.state(i);
        st.dither = dither_.state();
        st.trials = trials_;
        return st;
    }

    /// ok when restore() would accept `st`: it lies in the range of the learned values
    /// (docs/RELIABILITY.md). For float and double the squares of every w, v and sigma, added in
    /// T to -2^(2 K) in that order, must leave it negative (the norm of the values below 2^K,
    /// K = 48 for float and 496 for double; a value that is not finite fails it); for every type
    /// every sigma >= 0, |eps| <= 16 sigma (what a draw gives: the samplers' |z| is below 8.21)
    /// and r_hat in [0, 1]. Else invalid_snapshot. From any state it accepts, with valid Params
    /// and valid inputs, act() gives finite actions and learn() returns ok and keeps the state
    /// inside the range (saturating where an update would leave it).
    static Status validate(const Snapshot& st) noexcept {
        if constexpr (Range::bounded) {
            if (!(sum_of_squares(st.w.data(), st.v.data(), st.sigma.data()) < zero())) {
                return Status::invalid_snapshot;
            }
        } else if constexpr (guarded) {
            if (!all_finite(st.v.data(), st.v.size()) || !all_finite(st.w.data(), st.w.size()) ||
                !all_finite(st.sigma.data(), st.sigma.size())) {
                return Status::invalid_snapshot;
            }
        }
        if (!(st.r_hat >= zero() && st.r_hat <= one())) return Status::invalid_snapshot;
        for (std::size_t s = 0; s < sigma_count; ++s) {
            if (!(st.sigma[s] >= zero()) || !noise_within(st.sigma[s], st.eps[s])) return Status::invalid_snapshot;
        }
        return Status::ok;
    }

    /// Replaces the learned state. Rejected (invalid_snapshot, nothing changed) when
    /// validate(st) is not ok. Any pending act() is cancelled.
    Status restore(const Snapshot& st) noexcept {
        if (const Status s = admits(st, params_ok(), switch_at()); s != Status::ok) return status_ = s;
        v_[bank_] = st.v;
        w_[bank_] = st.w;
        sigma_[bank_] = st.sigma;
        if constexpr (hybrid && guarded) {
            // before the switch learn() writes only the first level's sigmas into the other bank,
            // so the rest of it must be the snapshot's (0) too, not a later trial's synapse sigmas
            sigma_[bank_ ^ 1U] = st.sigma;
        }
        eps_ = st.eps;
        r_hat_ = st.r_hat;
        noise_rng_ = Xoshiro128ss::from_state(st.rng[0], st.rng[1], st.rng[2], st.rng[3]);
        dither_ = Dither::from_state(st.dither);
        trials_ = st.trials;
        pending_ = false;
        return status_ = Status::ok;
    }

    /// restore()'s verdict on st for an Agent whose Params are good (good_params) and, a hybrid,
    /// that switches at trial switch_trial: invalid_params, else invalid_snapshot when validate()
    /// refuses st or (a hybrid) a snapshot from before the switch has a sigma or eps of the
    /// synapse level that is not 0, else ok. srl::Population checks its lanes' snapshots by it.
    static Status admits(const Snapshot& st, bool good_params, std::uint64_t switch_trial) noexcept {
        if (!good_params) return Status::invalid_params;
        if (validate(st) != Status::ok) return Status::invalid_snapshot;
        if constexpr (hybrid) {
            if (st.trials < switch_trial) {  // before the switch only the first level's sigmas live
                for (std::size_t s = count_at(first_level); s < sigma_count; ++s) {
                    if (!(st.sigma[s] == zero()) || !(st.eps[s] == zero())) return Status::invalid_snapshot;
                }
            }
        } else {
            (void)switch_trial;
        }
        return Status::ok;
    }

    /// Index s of the sigma parameter behind synapse kj (see the draw-order contract above).
    /// A hybrid's index depends on the trial: sigma(j, k) and eps(j, k) read it.
    static constexpr std::size_t sigma_index(std::size_t j, std::size_t k) noexcept {
        static_assert(!hybrid, "srl::Agent::sigma_index: a hybrid's index depends on the trial (use sigma(j, k), eps(j, k))");
        return sigma_index_at<N>(j, k);
    }
    /// Index s of the sigma parameter behind synapse kj at noise level L.
    template <Noise L> static constexpr std::size_t sigma_index_at(std::size_t j, std::size_t k) noexcept {
        if constexpr (L == Noise::synapse) {
            return j * Hidden + k;
        } else if constexpr (L == Noise::unit) {
            (void)k;
            return j;
        } else {
            (void)j;
            (void)k;
            return 0;
        }
    }

private:
    static constexpr bool guarded = tr::has_non_finite;   // floating types: check every update
    static constexpr std::size_t banks = guarded ? 2 : 1;  // ... so they keep the old values in a second bank
    static constexpr T zero() noexcept { return T{}; }
    static constexpr T one_value = tr::from_double(1.0);  // a compile-time constant on every target
    static constexpr T one() noexcept { return one_value; }
    using Sum = accumulator_type;  // the forward sums and the sum behind mean_k y_k
    using W = weight_type;
    template <std::size_t Size> using Buffer = std::array<T, Size>;
    template <std::size_t Size> using Banked = std::array<Buffer<Size>, banks>;
    using FiniteMarks = detail::finite_marks<T>;
    struct NoMarks {};
    /// The number of learned values under the range check: v, w and sigma.
    static constexpr std::size_t value_count = Hidden * (In + 1) + Out * Hidden + sigma_count;
    using Marks = std::conditional_t<guarded, typename FiniteMarks::marks, NoMarks>;
    /// A type with inf and NaN but no documented range: finiteness only.
    struct FiniteOnly {
        using marks = typename FiniteMarks::marks;
        static constexpr marks start() noexcept { return marks{}; }
        static void add(marks& m, T x) noexcept { FiniteMarks::add(m, x); }
        template <class Exact> static bool within(marks m, Exact&&) noexcept { return FiniteMarks::finite(m); }
    };
    using Check = std::conditional_t<Range::bounded, detail::norm_marks<T, value_count>, FiniteOnly>;

    /// The range check's marks in a pass of their own over the new values, after the update
    /// loops, instead of value by value inside them: on the host (SRL_HOST_MARKS_PASS), where the
    /// marks are an OR of one term per value (integral Marks: the same marks in any order; not the
    /// FPU's running sum of squares). The pass vectorises and the update loops lose their chain of
    /// integer operations; firmware keeps the fused form (its instruction counts).
    static constexpr bool marks_pass = SRL_HOST_MARKS_PASS && guarded && std::is_integral_v<Marks>;

    static constexpr Marks start_marks() noexcept {
        if constexpr (guarded) {
            return Check::start();
        } else {
            return Marks{};
        }
    }

    template <class V> static void mark(Marks& marks, V value) noexcept {
        if constexpr (guarded) {
            Check::add(marks, value);
        } else {
            (void)marks;
            (void)value;
        }
    }

    /// The range check's accumulator: -2^(2 K) plus the squares of w, v and sigma, in that order
    /// (detail::state_range); the values are in range when it is negative.
    SRL_NOINLINE static T sum_of_squares(const W* w, const T* v, const T* sigma) noexcept {
        if constexpr (Range::bounded) {
            T acc = detail::sum_of_squares(Range::norm_start, w, Out * Hidden);
            acc = detail::sum_of_squares(acc, v, Hidden * (In + 1));
            return detail::sum_of_squares(acc, sigma, sigma_count);
        } else {  // no norm bound (fixed point saturates): never called, but explicit instantiations compile it
            (void)w;
            (void)v;
            (void)sigma;
            return zero();
        }
    }

    /// learn()'s slow path (float and double), called only when the new values in bank `next`
    /// are not all inside the range (their sum of squares reached the bound, or one overflowed
    /// to inf): every new w, v and sigma beyond +-B is set to +-B, the values within it are
    /// left as the equations gave them, and the state is inside the range again (N values within
    /// +-B: detail::norm_marks::saturation, B = 2^(K - floor((ceil(log2 N) + 3) / 2)), N the
    /// number of v, w and sigma). The next noise is then drawn from the clamped sigma, so
    /// |eps| <= 16 sigma as ever. True when the bank may become current.
    ///
    /// Can a new value be NaN? From a state validate() accepts, with valid Params (every rate
    /// finite, c_s >= 0), |delta| <= 1 and every y and x in [0, 1]: each old |w|, |v| and sigma
    /// is below 2^K and |eps| below 2^(K + 4), so
    ///  - dw = delta y_k eps is below 2^(K + 4) and backpropagation's sum_j dw w below
    ///    2^(2 K + 24): finite. eta_w dw and eta_v x back (a finite rate times a finite value)
    ///    are finite or +-inf, never 0 x inf; added to a finite w or v they give a finite
    ///    value or +-inf, never inf - inf. So no w or v is NaN.
    ///  - eq. 4: eps^2 - sigma^2 is finite, eta_s delta (y*) finite, their product finite or
    ///    +-inf, divided by sigma > 0 (or 1) and added to sigma: finite or +-inf.
    ///  - eq. 5: c_s sigma overflows to inf when c_s is huge (above 2^80 for float, 2^528 for
    ///    double), and then g (|eps| - c_s sigma) = g x (-inf) is NaN exactly when the gain
    ///    g = eta_s delta (y*) is 0 (delta = 0 whenever the reward equals r_hat; or y* = 0; or
    ///    the product underflows).
    ///    The equation's value is then the old sigma exactly: g = 0 multiplies the finite real
    ///    |eps| - c_s sigma. So a NaN sigma is replaced by the old sigma (then bounded as the
    ///    others).
    /// A NaN w or v cannot arise, but would be refused (false), so the state never holds one.
    /// A scalar type of one's own with inf and NaN has no documented range: it refuses.
    SRL_NOINLINE bool saturate(unsigned next) noexcept {
        return saturate_values_of(w_[next].data(), v_[next].data(), sigma_[next].data(), sigma_[bank_].data());
    }
    /// saturate() on the new values w, v, sigma (the Agent's layout) with the old sigmas
    /// old_sigma; srl::Population calls it on a lane's values.
    SRL_ALWAYS_INLINE static bool saturate_values_of(W* w, T* v, T* sigma, const T* old_sigma) noexcept {
        if constexpr (Range::bounded) {
            constexpr T bound = Check::saturation;
            for (std::size_t s = 0; s < sigma_count; ++s) {
                if (!(sigma[s] == sigma[s])) sigma[s] = old_sigma[s];  // eq. 5's 0 x inf: the step is 0
            }
            // sigma >= 0 already (the update clamps it at 0): bounded as the weights
            return detail::saturate_values(w, Out * Hidden, bound) && detail::saturate_values(v, Hidden * (In + 1), bound) &&
                   detail::saturate_values(sigma, sigma_count, bound);
        } else {
            (void)w;
            (void)v;
            (void)sigma;
            (void)old_sigma;
            return false;
        }
    }

    bool params_ok() const noexcept { return status_ != Status::invalid_params; }
    /// bank_, known to be 0 at compile time for a type with one bank (fixed point).
    unsigned bank() const noexcept { return guarded ? bank_ : 0U; }

    /// The forward sums' start: 0, or -0 for float and double, which leaves any first term t as it
    /// is (-0 + t = t for every t; +0 + t is +0 for t = -0), so that the first product is a multiply
    /// rather than a multiply-add. The sums differ only when every term is a zero (-0 instead of
    /// +0), and the logistic is the same there: e^(+0) and e^(-0) are both exactly 1 (math::exp's
    /// reduction gives r = +0 for both).
    static constexpr Sum sum_start() noexcept {
        if constexpr (std::is_floating_point_v<Sum>) {
            return -Sum{};
        } else {
            return Sum{};
        }
    }

    // T as a term of a sum, and a sum of n terms divided by n back in T.
    SRL_ALWAYS_INLINE static Sum widen(T x) noexcept {
        if constexpr (narrow) {
            return fx::convert<Sum>(x);  // exact: the guard bits are zero
        } else {
            return x;
        }
    }
    SRL_ALWAYS_INLINE static T narrow_mean(Sum sum, std::size_t n) noexcept {
        if constexpr (narrow) {
            return fx::div_count_narrow<T>(sum, n);
        } else {
            return tr::div_count(sum, n);
        }
    }
    /// 1 - u for the discount u in [0, 1]. Fixed point subtracts in the wide type and narrows once:
    /// on a Cortex-M0 that costs fewer instructions than T's 32-bit overflow-tested operator-.
    SRL_ALWAYS_INLINE static T one_minus(T u) noexcept {
        if constexpr (fx::is_fixed<T>::value) {
            using Wd = detail::fx::wide_t<typename T::rep>;
            const auto r = static_cast<Wd>(static_cast<Wd>(one().raw()) - static_cast<Wd>(u.raw()));
            return T::from_raw(detail::fx::narrow<typename T::overflow_policy, typename T::rep>(r));
        } else {
            return one() - u;
        }
    }
    /// a - b for a, b >= 0 (eq. 5's |eps| and c_s sigma), which cannot overflow: fixed point
    /// subtracts the raw words with no overflow test (modulo 2^bits, so never undefined).
    SRL_ALWAYS_INLINE static T minus_nonneg(T a, T b) noexcept {
        if constexpr (fx::is_fixed<T>::value) {
            using Rep = typename T::rep;
            using U = std::make_unsigned_t<Rep>;
            return T::from_raw(static_cast<Rep>(static_cast<U>(static_cast<U>(a.raw()) - static_cast<U>(b.raw()))));
        } else {
            return a - b;
        }
    }
    static W to_weight(T x) noexcept {
        if constexpr (narrow) {
            return fx::convert<W>(x);  // rounded by the policy
        } else {
            return x;
        }
    }

    bool at_synapses() const noexcept { return trials_ >= switch_at(); }  // a hybrid past its switch
    std::size_t index_now(std::size_t j, std::size_t k) const noexcept {
        if constexpr (hybrid) {
            return at_synapses() ? sigma_index_at<Noise::synapse>(j, k) : sigma_index_at<first_level>(j, k);
        } else {
            return sigma_index_at<N>(j, k);
        }
    }
    /// A hybrid's switch: every synapse kj inherits sigma_j (unit) or sigma (network). In
    /// place, from the last synapse down, so that no sigma is overwritten before it is read.
    void spread_sigma() noexcept {
        T* const sigma = sigma_[bank()].data();
        for (std::size_t j = Out; j-- > 0;) {
            const T inherited = sigma[sigma_index_at<first_level>(j, 0)];
            for (std::size_t k = Hidden; k-- > 0;) sigma[j * Hidden + k] = inherited;
        }
    }

    SRL_ALWAYS_INLINE Status forward_now(const state_type& state) noexcept {
        if constexpr (hybrid) {
            return at_synapses() ? forward<Noise::synapse>(state) : forward<first_level>(state);
        } else {
            return forward<N>(state);
        }
    }
    template <Noise L> Status forward(const state_type& state) noexcept {
        if (!params_ok()) return status_ = Status::invalid_params;
        SRL_UNROLL for (std::size_t i = 0; i < In; ++i) {
            if (!detail::in_unit_interval(state[i])) return status_ = Status::invalid_state;
        }
        SRL_UNROLL for (std::size_t i = 0; i < In; ++i) x_[i] = state[i];
        x_[In] = one();  // the bias input, last
        const T* const v = v_[bank()].data();  // read once: a call on a slow path would force reloads
        const W* const w = w_[bank()].data();
        // hidden layer: net_k = (sum_i v_ik x_i) / I, y_k = logistic(lambda net_k)
        for (std::size_t k = 0; k < Hidden; ++k) {
            Sum sum = sum_start();
            SRL_UNROLL for (std::size_t i = 0; i < fan_in; ++i) {
                sum += hidden_term(x_[i], v[k * fan_in + i]);
            }
            y_[k] = tr::logistic(params_.lambda * narrow_mean(sum, fan_in));
        }
        // eq. 1: net_j = (sum_k y_k (w_kj + eps_*)) / H, o_j = logistic(lambda net_j)
        for (std::size_t j = 0; j < Out; ++j) {
            Sum sum = sum_start();
            SRL_UNROLL for (std::size_t k = 0; k < Hidden; ++k) {
                sum += output_term(y_[k], w[j * Hidden + k], eps_[sigma_index_at<L>(j, k)]);
            }
            o_[j] = tr::logistic(params_.lambda * narrow_mean(sum, Hidden));
        }
        pending_ = true;
        return status_ = Status::ok;
    }

    template <class V> V draw_initial(Xoshiro128ss& g, V lo, V hi) const noexcept {
        using vt = scalar_traits<V>;
        const V value = lo + (hi - lo) * vt::uniform01(g.next());
        return params_.round_init ? vt::round_to_hundredths(value) : value;
    }

    template <Noise L> void draw_noise() noexcept {
        Xoshiro128ss g = noise_rng_.copy();  // a local copy the compiler can keep in registers
        const T* const sigma = sigma_[bank()].data();
        // two draws per iteration (in index order): half the loop's own instructions
        constexpr std::size_t count = count_at(L);
        std::size_t s = 0;
        for (; s + 1 < count; s += 2) {
            eps_[s] = sigma[s] * tr::standard_normal(g);
            eps_[s + 1] = sigma[s + 1] * tr::standard_normal(g);
        }
        if (count % 2 != 0) eps_[count - 1] = sigma[count - 1] * tr::standard_normal(g);
        noise_rng_ = g;
    }

    /// |eps| <= 16 sigma: eps could have been drawn from sigma (both samplers give |z| < 8.21).
    static bool noise_within(T sigma, T eps) noexcept {
        if constexpr (fx::is_fixed<T>::value) {
            const auto e = static_cast<std::int64_t>(eps.raw());
            return (e < 0 ? -e : e) <= 16 * static_cast<std::int64_t>(sigma.raw());  // exact, no saturation
        } else {
            constexpr T sixteen = tr::from_double(16.0);
            return abs(eps) <= sigma * sixteen;  // 16 sigma exact: a power of two, sigma far below overflow
        }
    }

    Params<T> params_;
    Status status_;
    Xoshiro128ss noise_rng_{std::uint64_t{0}};
    Banked<Hidden * (In + 1)> v_{};       // v_[bank_][k*I + i]
    std::array<std::array<W, Out * Hidden>, banks> w_{};  // w_[bank_][j*H + k]
    Banked<sigma_count> sigma_{};
    Buffer<sigma_count> eps_{};
    Buffer<In + 1> x_{};                  // the last state, bias last
    Buffer<Hidden> y_{};
    action_type o_{};
    unsigned bank_ = 0;                   // the bank that holds the current v, w, sigma
    T r_hat_ = zero();
    std::uint64_t trials_ = 0;
    bool pending_ = false;
    Dither dither_{};                     // the offsets of stochastic rounding (fixed point; empty for floating)
};

// The six learners of the paper.
template <class T, std::size_t In, std::size_t H, std::size_t Out>
using SSRL = Agent<T, In, H, Out, Rule::srl, Noise::synapse>;
template <class T, std::size_t In, std::size_t H, std::size_t Out>
using SURL = Agent<T, In, H, Out, Rule::srl, Noise::unit>;
template <class T, std::size_t In, std::size_t H, std::size_t Out>
using SNRL = Agent<T, In, H, Out, Rule::srl, Noise::network>;
template <class T, std::size_t In, std::size_t H, std::size_t Out>
using ReinforceS = Agent<T, In, H, Out, Rule::reinforce, Noise::synapse>;
template <class T, std::size_t In, std::size_t H, std::size_t Out>
using ReinforceU = Agent<T, In, H, Out, Rule::reinforce, Noise::unit>;
template <class T, std::size_t In, std::size_t H, std::size_t Out>
using ReinforceN = Agent<T, In, H, Out, Rule::reinforce, Noise::network>;

// The hybrid schedules: unit- or network-level noise until the switch trial, then synapse
// level, with the S*RL equations (HybridU2S, HybridN2S) or REINFORCE SUN's.
template <class T, std::size_t In, std::size_t H, std::size_t Out>
using HybridU2S = Agent<T, In, H, Out, Rule::srl, Noise::unit_to_synapse>;
template <class T, std::size_t In, std::size_t H, std::size_t Out>
using HybridN2S = Agent<T, In, H, Out, Rule::srl, Noise::network_to_synapse>;
template <class T, std::size_t In, std::size_t H, std::size_t Out>
using ReinforceU2S = Agent<T, In, H, Out, Rule::reinforce, Noise::unit_to_synapse>;
template <class T, std::size_t In, std::size_t H, std::size_t Out>
using ReinforceN2S = Agent<T, In, H, Out, Rule::reinforce, Noise::network_to_synapse>;

}  // namespace srl
