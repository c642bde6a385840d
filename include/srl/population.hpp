// SPDX-License-Identifier: MIT
// srl::Population<AgentType, Lanes>: Lanes learners of one type in lockstep, each lane bit for
// bit the Agent of its seed fed the same states and rewards (its actions, statuses and learned
// state), computed lane-contiguously so that a compiler can run the lanes in vector registers.
//
// Every quantity is stored as [element][lane] (one value of each lane side by side), and every
// loop runs over the elements in the Agent's order with the lanes innermost, without control
// flow: each lane sums and updates in exactly the Agent's order, with the Agent's own
// per-element functions (hidden_term, output_term, back_term, sigma_step, the scalar's mul_add,
// dot, logistic), and a lane that must not change is kept by a select, not a branch. The rare
// slow paths (the ziggurat's wedge and tail, e^x outside its fast range, the exact range check)
// run for the lanes that need them, one by one, with the scalar functions themselves or (the
// wedge test) their operations (detail/lanes.hpp).
//
// Per-lane refusals are the Agent's: a lane with a bad state, a bad reward or no pending action
// changes nothing in that lane, reports it in status(lane), and the other lanes proceed; a lane
// (float, double) whose update would leave the range of the learned values saturates them, as
// the Agent does.
//
// Heap-free and statically sized, no exceptions, no RTTI, no I/O. Host code that wants the wide
// vector units compiles its calls of act() and learn() for them (host/simd: AVX2, AVX-512 with
// run-time dispatch); the results are the same bits on every instruction set.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <type_traits>

#include "agent.hpp"
#include "detail/config.hpp"
#include "detail/lanes.hpp"
#include "params.hpp"
#include "scalar.hpp"
#include "status.hpp"

namespace srl {

template <class AgentType, std::size_t Lanes> class Population {
    using A = AgentType;
    static_assert(Lanes >= 1, "srl::Population: at least one lane");

public:
    using agent_type = A;
    using scalar_type = typename A::scalar_type;
    using weight_type = typename A::weight_type;
    using state_type = typename A::state_type;
    using action_type = typename A::action_type;
    /// A lane's learned state: lane_snapshot(lane), loadable into a single Agent by restore().
    using Snapshot = typename A::Snapshot;
    static constexpr std::size_t lanes = Lanes;
    static constexpr bool hybrid = A::hybrid;

private:
    using T = scalar_type;
    using W = weight_type;
    using Sum = typename A::accumulator_type;
    using Dither = typename A::Dither;
    using tr = scalar_traits<T>;
    static constexpr std::size_t In = A::inputs;
    static constexpr std::size_t I = A::fan_in;
    static constexpr std::size_t H = A::hidden;
    static constexpr std::size_t J = A::outputs;
    static constexpr std::size_t S = A::sigma_count;
    static constexpr Rule R = A::rule;
    static constexpr Noise N = A::noise_level;
    static constexpr Noise first_level = A::first_level;
    static constexpr bool guarded = A::guarded;
    template <class V> using Lane = detail::lanes::Lane<V, Lanes>;
    /// A lane's flag, 0 or 1, as wide as T: a select on T then needs no conversion in vector code.
    using Mask = detail::lanes::mask_for<T>;
    using Generators = detail::lanes::Generators<Lanes>;
    using Marks = typename A::Marks;
    static constexpr T zero() noexcept { return A::zero(); }
    static constexpr T one() noexcept { return A::one(); }

public:
    /// Lane l is Agent(params, seeds[l]).
    Population(const Params<T>& params, const std::array<std::uint64_t, Lanes>& seeds) noexcept
        : Population(params, seeds, default_switch_at, 0) {}
    /// A hybrid schedule: lane l is Agent(params, seeds[l], switch_at).
    template <bool Hybrid = hybrid, std::enable_if_t<Hybrid, int> = 0>
    Population(const Params<T>& params, const std::array<std::uint64_t, Lanes>& seeds, std::uint64_t switch_at) noexcept
        : Population(params, seeds, switch_at, 0) {}

private:
    Population(const Params<T>& params, const std::array<std::uint64_t, Lanes>& seeds, std::uint64_t switch_at, int) noexcept
        : params_(params), switch_at_(hybrid ? switch_at : 0) {
        for (Lane<T>& x : x_) x.fill(zero());
        x_[In].fill(one());  // the bias input, last (act() sets the others)
        for (std::size_t l = 0; l < Lanes; ++l) {
            const A agent = make_agent(seeds[l]);  // the Agent's own construction: its draws, its status
            load(l, agent.snapshot());
            status_[l] = agent.status();
        }
        params_ok_ = status_[0] != Status::invalid_params;
    }

public:
    /// The forward pass of every lane (eq. 1) with its trial's noise: lane l as
    /// Agent::act(states[l]). A lane whose state is bad (NaN, infinite or outside [0,1]) changes
    /// nothing, keeps its previous action and reports invalid_state in status(lane).
    const std::array<action_type, Lanes>& act(const std::array<state_type, Lanes>& states) noexcept {
        if (!params_ok_) {
            status_.fill(Status::invalid_params);
            return actions_;
        }
        std::array<Lane<T>, In> x;  // the states, lane-contiguous
        for (std::size_t l = 0; l < Lanes; ++l) {
            for (std::size_t i = 0; i < In; ++i) x[i][l] = states[l][i];
        }
        Lane<Mask> ok;
        ok.fill(1U);
        for (std::size_t i = 0; i < In; ++i) {
            SRL_LANE_LOOP for (std::size_t l = 0; l < Lanes; ++l) ok[l] &= in_unit(x[i][l]);
        }
        const bool all = all_of(ok);  // the common case: no lane keeps its old state
        for (std::size_t i = 0; i < In; ++i) {
            if (all) {
                x_[i] = x[i];
            } else {
                SRL_LANE_LOOP for (std::size_t l = 0; l < Lanes; ++l) x_[i][l] = ok[l] != 0U ? x[i][l] : x_[i][l];
            }
        }
        if constexpr (hybrid) {
            Lane<Mask> before, after;
            const Noise level = split_by_level(ok, before, after);
            if (level != Noise::synapse) forward<first_level>(before);
            if (level != first_level) forward<Noise::synapse>(after);
        } else {
            forward<N>(ok);
        }
        SRL_LANE_LOOP for (std::size_t l = 0; l < Lanes; ++l) {
            pending_[l] |= ok[l];
            status_[l] = ok[l] != 0U ? Status::ok : Status::invalid_state;
        }
        return actions_;
    }

    /// One trial's updates of every lane for its reward, then its next trial's noise: lane l as
    /// Agent::learn(rewards[l]). A lane with a bad reward or without a pending act() changes
    /// nothing and reports why in status(lane); the others proceed. A lane whose update would
    /// take a learned value out of its range saturates, as the Agent does (status ok). Returns ok when every lane is ok, else the status of
    /// the first lane that is not.
    Status learn(const std::array<T, Lanes>& rewards) noexcept {
        if (!params_ok_) {
            status_.fill(Status::invalid_params);
            return Status::invalid_params;
        }
        Lane<Mask> valid;
        Lane<T> reward;  // a refused lane learns nothing: it computes with its r_hat, then keeps its state
        SRL_LANE_LOOP for (std::size_t l = 0; l < Lanes; ++l) {
            const Mask good = in_unit(rewards[l]);
            valid[l] = pending_[l] & good;
            status_[l] = pending_[l] != 0U ? (good != 0U ? Status::ok : Status::invalid_reward) : Status::no_action;
            reward[l] = valid[l] != 0U ? rewards[l] : r_hat_[l];
        }
        if (any_of(valid)) {
            if constexpr (hybrid) {
                Lane<Mask> before, after;
                const Noise level = split_by_level(valid, before, after);
                if (level != Noise::synapse) learn_at<first_level>(before, reward);
                if (level != first_level) learn_at<Noise::synapse>(after, reward);
            } else {
                learn_at<N>(valid, reward);
            }
        }
        for (std::size_t l = 0; l < Lanes; ++l) {
            if (status_[l] != Status::ok) return status_[l];
        }
        return Status::ok;
    }

    /// Lane l's status: of the construction or of its last act(), learn() or restore(); for a
    /// lane >= Lanes, no_action.
    Status status(std::size_t lane) const noexcept { return lane < Lanes ? status_[lane] : Status::no_action; }

    /// The actions of every lane from their last successful act().
    const std::array<action_type, Lanes>& actions() const noexcept { return actions_; }

    /// Lane l's learned state, as Agent::snapshot() of the lane's Agent would give it (a lane >=
    /// Lanes: a zero Snapshot, which restore() refuses). Agent::restore() loads it.
    Snapshot lane_snapshot(std::size_t lane) const noexcept {
        Snapshot st{};
        if (lane >= Lanes) return st;
        gather(bank_, lane, st.w, st.v, st.sigma);
        for (std::size_t s = 0; s < S; ++s) st.eps[s] = eps_[s][lane];
        st.r_hat = r_hat_[lane];
        const Xoshiro128ss g = rng_.get(lane);
        for (unsigned i = 0; i < 4; ++i) st.rng[i] = g.state(i);
        st.dither = dither_[lane].state();
        st.trials = trials_[lane];
        return st;
    }

    /// Replaces lane l's learned state as Agent::restore() does (the same checks: a snapshot it
    /// refuses changes nothing and gives invalid_snapshot; invalid_params if the Params are bad;
    /// a lane >= Lanes: invalid_snapshot). Any pending act() of the lane is cancelled.
    Status restore(std::size_t lane, const Snapshot& st) noexcept {
        if (lane >= Lanes) return Status::invalid_snapshot;
        const Status s = A::admits(st, params_ok_, switch_at_);  // Agent::restore's checks, without an Agent
        if (s == Status::ok) {
            load(lane, st);
            pending_[lane] = 0U;
        }
        return status_[lane] = s;
    }

    /// The trial at which a hybrid schedule moves its noise to the synapses (0 for the others).
    std::uint64_t switch_at() const noexcept { return switch_at_; }
    /// Lane l's successful learn() calls (0 for a lane >= Lanes).
    std::uint64_t trials(std::size_t lane) const noexcept { return lane < Lanes ? trials_[lane] : 0; }
    /// True after a successful act() of lane l that learn() has not consumed yet.
    bool pending(std::size_t lane) const noexcept { return lane < Lanes && pending_[lane] != 0U; }
    /// Lane l's r_hat (zero for a lane >= Lanes).
    T expected_reward(std::size_t lane) const noexcept { return lane < Lanes ? r_hat_[lane] : zero(); }
    const Params<T>& params() const noexcept { return params_; }

private:
    A make_agent(std::uint64_t seed) const noexcept {
        if constexpr (hybrid) {
            return A(params_, seed, switch_at_);
        } else {
            return A(params_, seed);
        }
    }

    void load(std::size_t l, const Snapshot& st) noexcept {
        scatter(bank_, l, st.w, st.v, st.sigma);
        for (std::size_t s = 0; s < S; ++s) eps_[s][l] = st.eps[s];
        r_hat_[l] = st.r_hat;
        rng_.set(l, Xoshiro128ss::from_state(st.rng[0], st.rng[1], st.rng[2], st.rng[3]));
        dither_[l] = Dither::from_state(st.dither);
        trials_[l] = st.trials;
    }

    /// A hybrid's lanes of `m` before their switch (`before`) and after it (`after`). Returns
    /// the level to run all of m at when they share one (the common case: the lanes are at the
    /// same trial unless one refused a learn()), else Noise::unit_to_synapse: run both.
    Noise split_by_level(const Lane<Mask>& m, Lane<Mask>& before, Lane<Mask>& after) const noexcept {
        bool any_before = false;
        bool any_after = false;
        for (std::size_t l = 0; l < Lanes; ++l) {
            const Mask at_synapses = flag(trials_[l] >= switch_at_);
            before[l] = m[l] & flip(at_synapses);
            after[l] = m[l] & at_synapses;
            any_before = any_before || before[l] != 0U;
            any_after = any_after || after[l] != 0U;
        }
        if (any_before && any_after) return Noise::unit_to_synapse;
        return any_after ? Noise::synapse : first_level;
    }

    /// Agent::forward at level L for the lanes of `m` (the others keep their y and action).
    template <Noise L> void forward(const Lane<Mask>& m) noexcept {
        const bool all = all_of(m);  // the common case: no lane keeps its old y and action
        const auto& v = v_[bank_];
        const auto& w = w_[bank_];
        const T lambda = params_.lambda;
        // hidden layer: net_k = (sum_i v_ik x_i) / I, y_k = logistic(lambda net_k)
        for (std::size_t k = 0; k < H; ++k) {
            Lane<Sum> sum;
            sum.fill(A::sum_start());
            for (std::size_t i = 0; i < I; ++i) {
                SRL_LANE_LOOP for (std::size_t l = 0; l < Lanes; ++l) sum[l] += A::hidden_term(x_[i][l], v[k * I + i][l]);
            }
            Lane<T> z, y;
            SRL_LANE_LOOP for (std::size_t l = 0; l < Lanes; ++l) z[l] = lambda * A::narrow_mean(sum[l], I);
            detail::lanes::logistic<T, Lanes>(z, y);
            SRL_LANE_LOOP for (std::size_t l = 0; l < Lanes; ++l) y_[k][l] = all || m[l] != 0U ? y[l] : y_[k][l];
        }
        // eq. 1: net_j = (sum_k y_k (w_kj + eps_*)) / H, o_j = logistic(lambda net_j)
        for (std::size_t j = 0; j < J; ++j) {
            Lane<Sum> sum;
            sum.fill(A::sum_start());
            for (std::size_t k = 0; k < H; ++k) {
                const auto& eps = eps_[A::template sigma_index_at<L>(j, k)];
                SRL_LANE_LOOP for (std::size_t l = 0; l < Lanes; ++l) sum[l] += A::output_term(y_[k][l], w[j * H + k][l], eps[l]);
            }
            Lane<T> z, o;
            SRL_LANE_LOOP for (std::size_t l = 0; l < Lanes; ++l) z[l] = lambda * A::narrow_mean(sum[l], H);
            detail::lanes::logistic<T, Lanes>(z, o);
            SRL_LANE_LOOP for (std::size_t l = 0; l < Lanes; ++l) actions_[l][j] = all || m[l] != 0U ? o[l] : actions_[l][j];
        }
    }

    /// Agent::learn_at<L> for the lanes of `m` (valid lanes at level L), with reward[l].
    template <Noise L> void learn_at(const Lane<Mask>& m, const Lane<T>& reward) noexcept {
        // Every lane computes; the new v, w, sigma go to the other bank, which becomes current.
        // A lane that must keep its values (not in m, or refused by the range check) gets its
        // old ones back by a select over the bank (only when there is such a lane).
        const unsigned cur = bank_;
        const unsigned nxt = bank_ ^ 1U;
        const auto& w = w_[cur];
        const auto& v = v_[cur];
        const auto& sigma = sigma_[cur];
        auto& w_next = w_[nxt];
        auto& v_next = v_[nxt];
        auto& sigma_next = sigma_[nxt];
        const T eta_w = params_.eta_w;
        const T eta_v = params_.eta_v;
        const T c_sigma = params_.c_sigma;
        Lane<Dither> dither = dither_;  // committed at the end, in the lanes that learned
        Lane<Marks> marks;
        for (Marks& mk : marks) mk = A::start_marks();

        Lane<T> delta;  // r_hat from before this trial
        SRL_LANE_LOOP for (std::size_t l = 0; l < Lanes; ++l) delta[l] = reward[l] - r_hat_[l];

        // One pass over the synapses kj, with the OLD w_kj (Agent::learn_at):
        //   dw_kj = delta y_k eps_* (weight_y) or delta eps_*;  back_k = sum_j dw_kj w_kj;  w_kj += eta_w dw_kj
        std::array<Lane<T>, H> delta_y;
        for (std::size_t k = 0; k < H; ++k) {
            SRL_LANE_LOOP for (std::size_t l = 0; l < Lanes; ++l) delta_y[k][l] = has(R, Rule::weight_y) ? mul_unit(y_[k][l], delta[l]) : delta[l];
        }
        std::array<Lane<T>, H> back{};
        for (std::size_t j = 0; j < J; ++j) {
            for (std::size_t k = 0; k < H; ++k) {
                const std::size_t s = j * H + k;
                const auto& eps = eps_[A::template sigma_index_at<L>(j, k)];
                SRL_LANE_LOOP for (std::size_t l = 0; l < Lanes; ++l) {
                    const T dw = delta_y[k][l] * eps[l];
                    back[k][l] += A::back_term(dw, w[s][l]);
                    w_next[s][l] = tr::mul_add(w[s][l], eta_w, dw, dither[l]);
                    A::mark(marks[l], w_next[s][l]);
                }
            }
        }
        // dv_ik = back_k y_k (1 - y_k) x_i;  v_ik += eta_v dv_ik
        for (std::size_t k = 0; k < H; ++k) {
            SRL_LANE_LOOP for (std::size_t l = 0; l < Lanes; ++l) back[k][l] = mul_unit(A::minus_nonneg(one(), y_[k][l]), mul_unit(y_[k][l], back[k][l]));
        }
        for (std::size_t k = 0; k < H; ++k) {
            for (std::size_t i = 0; i < I; ++i) {
                const std::size_t e = k * I + i;
                SRL_LANE_LOOP for (std::size_t l = 0; l < Lanes; ++l) {
                    v_next[e][l] = tr::mul_add(v[e][l], eta_v, mul_unit(x_[i][l], back[k][l]), dither[l]);
                    A::mark(marks[l], v_next[e][l]);
                }
            }
        }
        // sigma: eq. 5 (sigma_abs) or eq. 4, with the gain eta_s delta y* (gain_y) or eta_s delta
        Lane<T> eta_delta;
        SRL_LANE_LOOP for (std::size_t l = 0; l < Lanes; ++l) eta_delta[l] = tr::mul(params_.eta_sigma, delta[l], dither[l]);
        constexpr std::size_t rows = L == Noise::synapse ? J : A::count_at(L);  // s = row * cols + col
        constexpr std::size_t cols = L == Noise::synapse ? H : 1;
        std::array<Lane<T>, cols> eta_delta_y;
        if constexpr (has(R, Rule::gain_y)) {
            if constexpr (L == Noise::synapse) {
                for (std::size_t col = 0; col < cols; ++col) {
                    SRL_LANE_LOOP for (std::size_t l = 0; l < Lanes; ++l) eta_delta_y[col][l] = mul_unit(y_[col][l], eta_delta[l]);
                }
            } else {
                Lane<Sum> y_sum{};
                for (std::size_t k = 0; k < H; ++k) {
                    SRL_LANE_LOOP for (std::size_t l = 0; l < Lanes; ++l) y_sum[l] += A::widen(y_[k][l]);
                }
                SRL_LANE_LOOP for (std::size_t l = 0; l < Lanes; ++l) eta_delta_y[0][l] = mul_unit(A::narrow_mean(y_sum[l], H), eta_delta[l]);
            }
        }
        for (std::size_t row = 0; row < rows; ++row) {
            for (std::size_t col = 0; col < cols; ++col) {
                const std::size_t s = row * cols + col;
                // the gain by reference to its lane's element: a local copy bound to sigma_step's
                // reference parameter would be a per-lane temporary in memory, which in some
                // instantiations kept GCC from vectorising this loop
                const Lane<T>& gains = gain_lanes(eta_delta_y[col], eta_delta);
                SRL_LANE_LOOP for (std::size_t l = 0; l < Lanes; ++l) {
                    const T updated = A::sigma_step(sigma[s][l], eps_[s][l], gains[l], c_sigma, dither[l]);
                    sigma_next[s][l] = updated < zero() ? zero() : updated;  // sigma >= 0, no upper clamp
                    A::mark(marks[l], sigma_next[s][l]);
                }
            }
        }
        // a hybrid before its switch: the synapses' other sigmas stay (zero) in the new bank
        for (std::size_t s = rows * cols; s < S; ++s) sigma_next[s] = sigma[s];

        // which lanes learned: m; (float, double) a lane whose new values leave the range
        // saturates them, as the Agent does; only a lane its saturation cannot mend (a type
        // without the range) is refused
        Lane<Mask> learned = m;
        if constexpr (guarded) {
            for (std::size_t l = 0; l < Lanes; ++l) {
                if (m[l] != 0U && !A::Check::within(marks[l], [&] { return exact_sum_of_squares(nxt, l); }) &&
                    !saturate(l, nxt, cur)) {
                    learned[l] = 0U;
                    status_[l] = Status::non_finite_update;
                }
            }
        }
        if (!all_of(learned)) keep_unless(learned, nxt, cur);
        bank_ = nxt;

        // the next trial's noise, from the new sigma
        if constexpr (hybrid && L != Noise::synapse) {
            Lane<Mask> switching, staying;
            for (std::size_t l = 0; l < Lanes; ++l) {
                switching[l] = learned[l] & flag(trials_[l] + 1 >= switch_at_);  // the next trial is at synapse level
                staying[l] = learned[l] & flip(switching[l]);
            }
            if (any_of(switching)) {
                spread_sigma(switching);
                draw_noise<Noise::synapse>(switching);
            }
            if (any_of(staying)) draw_noise<L>(staying);
        } else {
            draw_noise<L>(learned);
        }
        // footnote 5: r_hat = d r + (1 - d) r_hat
        const T discount = params_.discount;
        const T keep = A::one_minus(discount);
        SRL_LANE_LOOP for (std::size_t l = 0; l < Lanes; ++l) {
            const T r_hat = tr::dot(discount, reward[l], keep, r_hat_[l], dither[l]);
            r_hat_[l] = learned[l] != 0U ? r_hat : r_hat_[l];
            dither_[l] = learned[l] != 0U ? dither[l] : dither_[l];
            pending_[l] &= flip(m[l]);  // a lane of m that the range check refused no longer has its action either
            trials_[l] += learned[l];
        }
    }

    /// Rule::gain_y: the gains eta_s delta y*; otherwise eta_s delta.
    static const Lane<T>& gain_lanes(const Lane<T>& with_y, const Lane<T>& without) noexcept {
        if constexpr (has(R, Rule::gain_y)) {
            (void)without;
            return with_y;
        } else {
            (void)with_y;
            return without;
        }
    }

    static constexpr Mask flag(bool b) noexcept { return b ? Mask{1} : Mask{0}; }
    static constexpr Mask flip(Mask m) noexcept { return static_cast<Mask>(m ^ 1U); }
    /// 1 when 0 <= x <= 1 (so not for NaN), as the Agent checks states and rewards; both
    /// comparisons made (a second one made only on the first's result would be a branch).
    static constexpr Mask in_unit(T x) noexcept { return static_cast<Mask>(flag(x >= zero()) & flag(x <= one())); }
    static bool all_of(const Lane<Mask>& m) noexcept {
        Mask all = 1U;
        for (std::size_t l = 0; l < Lanes; ++l) all &= m[l];
        return all != 0U;
    }
    static bool any_of(const Lane<Mask>& m) noexcept {
        Mask any = 0U;
        for (std::size_t l = 0; l < Lanes; ++l) any |= m[l];
        return any != 0U;
    }

    /// Bank `to` takes bank `from`'s v, w and sigma in the lanes where keep[l] is false.
    void keep_unless(const Lane<Mask>& keep, unsigned to, unsigned from) noexcept {
        for (std::size_t e = 0; e < v_[to].size(); ++e) {
            SRL_LANE_LOOP for (std::size_t l = 0; l < Lanes; ++l) v_[to][e][l] = keep[l] != 0U ? v_[to][e][l] : v_[from][e][l];
        }
        for (std::size_t e = 0; e < w_[to].size(); ++e) {
            SRL_LANE_LOOP for (std::size_t l = 0; l < Lanes; ++l) w_[to][e][l] = keep[l] != 0U ? w_[to][e][l] : w_[from][e][l];
        }
        for (std::size_t s = 0; s < S; ++s) {
            SRL_LANE_LOOP for (std::size_t l = 0; l < Lanes; ++l) sigma_[to][s][l] = keep[l] != 0U ? sigma_[to][s][l] : sigma_[from][s][l];
        }
    }

    /// Lane l's w, v and sigma in bank b, into arrays of the Agent's layout (a Snapshot's).
    void gather(unsigned b, std::size_t l, std::array<W, J * H>& w, std::array<T, H * I>& v,
                std::array<T, S>& sigma) const noexcept {
        for (std::size_t e = 0; e < w.size(); ++e) w[e] = w_[b][e][l];
        for (std::size_t e = 0; e < v.size(); ++e) v[e] = v_[b][e][l];
        for (std::size_t s = 0; s < S; ++s) sigma[s] = sigma_[b][s][l];
    }
    /// gather's inverse: the arrays into lane l of bank b.
    void scatter(unsigned b, std::size_t l, const std::array<W, J * H>& w, const std::array<T, H * I>& v,
                 const std::array<T, S>& sigma) noexcept {
        for (std::size_t e = 0; e < w.size(); ++e) w_[b][e][l] = w[e];
        for (std::size_t e = 0; e < v.size(); ++e) v_[b][e][l] = v[e];
        for (std::size_t s = 0; s < S; ++s) sigma_[b][s][l] = sigma[s];
    }

    /// The range check's exact accumulator of lane l in bank b (Agent::sum_of_squares on the
    /// lane's values, gathered).
    T exact_sum_of_squares(unsigned b, std::size_t l) const noexcept {
        std::array<W, J * H> w;
        std::array<T, H * I> v;
        std::array<T, S> sigma;
        gather(b, l, w, v, sigma);
        return A::sum_of_squares(w.data(), v.data(), sigma.data());
    }

    /// Agent::saturate for lane l, whose new values are in bank `to` and old ones in bank
    /// `from`: the lane's values gathered, saturated by the Agent's own function, put back.
    SRL_NOINLINE bool saturate(std::size_t l, unsigned to, unsigned from) noexcept {
        std::array<W, J * H> w;
        std::array<T, H * I> v;
        std::array<T, S> sigma, old_sigma;
        gather(to, l, w, v, sigma);
        for (std::size_t s = 0; s < S; ++s) old_sigma[s] = sigma_[from][s][l];
        if (!A::saturate_values_of(w.data(), v.data(), sigma.data(), old_sigma.data())) return false;
        scatter(to, l, w, v, sigma);
        return true;
    }

    /// Agent::spread_sigma in the lanes of m: every synapse kj inherits sigma_j (unit) or sigma
    /// (network), from the last synapse down.
    void spread_sigma(const Lane<Mask>& m) noexcept {
        auto& sigma = sigma_[bank_];
        for (std::size_t j = J; j-- > 0;) {
            const std::size_t from = A::template sigma_index_at<first_level>(j, 0);
            for (std::size_t k = H; k-- > 0;) {
                SRL_LANE_LOOP for (std::size_t l = 0; l < Lanes; ++l) sigma[j * H + k][l] = m[l] != 0U ? sigma[from][l] : sigma[j * H + k][l];
            }
        }
    }

    /// Agent::draw_noise<L> in the lanes of m: eps_s = sigma_s z_s, s in index order, z from
    /// each lane's noise stream.
    template <Noise L> void draw_noise(const Lane<Mask>& m) noexcept {
        const auto& sigma = sigma_[bank_];
        if constexpr (detail::lanes::vector_floating<T>) {
            constexpr std::size_t count = A::count_at(L);
            Generators g = rng_;  // a local copy: every lane draws, the lanes of m keep theirs
            std::array<Lane<T>, count> z;
            detail::lanes::standard_normals<T, Lanes, count>(g, z);
            const bool all = all_of(m);  // the common case: no lane keeps its old eps
            for (std::size_t s = 0; s < count; ++s) {
                if (all) {
                    SRL_LANE_LOOP for (std::size_t l = 0; l < Lanes; ++l) eps_[s][l] = sigma[s][l] * z[s][l];
                } else {
                    SRL_LANE_LOOP for (std::size_t l = 0; l < Lanes; ++l) eps_[s][l] = m[l] != 0U ? sigma[s][l] * z[s][l] : eps_[s][l];
                }
            }
            if (all) {
                rng_ = g;
            } else {
                rng_.take(g, m);
            }
        } else {
            // other scalars (fixed point): the scalar's own sampler, lane by lane
            for (std::size_t l = 0; l < Lanes; ++l) {
                if (m[l] == 0U) continue;
                Xoshiro128ss g = rng_.get(l);
                for (std::size_t s = 0; s < A::count_at(L); ++s) eps_[s][l] = sigma[s][l] * tr::standard_normal(g);
                rng_.set(l, g);
            }
        }
    }

    Params<T> params_;
    std::uint64_t switch_at_;
    bool params_ok_ = true;
    unsigned bank_ = 0;  // the bank that holds the current v, w, sigma
    alignas(64) std::array<std::array<Lane<T>, H * I>, 2> v_{};     // v_[bank][k*I + i][lane]
    alignas(64) std::array<std::array<Lane<W>, J * H>, 2> w_{};     // w_[bank][j*H + k][lane]
    alignas(64) std::array<std::array<Lane<T>, S>, 2> sigma_{};     // sigma_[bank][s][lane]
    alignas(64) std::array<Lane<T>, S> eps_{};                      // eps_[s][lane]
    alignas(64) std::array<Lane<T>, I> x_{};                        // the last state, bias last
    alignas(64) std::array<Lane<T>, H> y_{};
    alignas(64) Lane<T> r_hat_{};
    alignas(64) Generators rng_{};                                  // the noise streams
    Lane<Dither> dither_{};                                         // fixed point's rounding offsets
    Lane<std::uint64_t> trials_{};
    Lane<Mask> pending_{};                                          // 1: an act() that learn() has not consumed
    Lane<Status> status_{};
    std::array<action_type, Lanes> actions_{};                      // o_j of each lane
};

}  // namespace srl
