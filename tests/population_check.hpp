// SPDX-License-Identifier: MIT
// The check shared by test_population.cpp and test_population_simd.cpp: a Population<A, Lanes>
// against Lanes single Agents (the independent truth: one Agent per lane, with the lane's seed
// and the lane's inputs), trial by trial. Every lane gets its own seed, its own states and
// targets, and some lanes now and then a bad state (NaN, infinite, outside [0,1]) or a bad
// reward (NaN, outside [0,1]); each trial compares every lane's action bits, act() and learn()
// statuses and learn()'s summary, and at the end every lane's snapshot, byte for byte.
#pragma once

#include <srl/population.hpp>
#include <srl/reward.hpp>
#include <srl/srl.hpp>

#include <catch2/catch.hpp>

#include <array>
#include <cstdint>
#include <cstring>
#include <limits>
#include <memory>
#include <string>
#include <vector>

namespace srl_test {

template <class T> bool same_bits(const T& a, const T& b) { return std::memcmp(&a, &b, sizeof(T)) == 0; }

/// What a lane is fed in one trial, from a generator of the test's own (not the learners').
struct Feed {
    srl::Xoshiro128ss g;
    explicit Feed(std::uint64_t seed) : g(seed) {}
    double unit() { return static_cast<double>(g.next() >> 8) / 16777216.0; }  // [0, 1)
    bool one_in(std::uint32_t n) { return g.next() % n == 0U; }
};

/// A bad value of T for a state or a reward: NaN, +inf, -0.25 or 1.5 (fixed point: the last two).
template <class T> T bad_value(Feed& f) {
    using tr = srl::scalar_traits<T>;
    const std::uint32_t pick = f.g.next() % 4U;
    if constexpr (tr::has_non_finite) {
        if (pick == 0U) return std::numeric_limits<T>::quiet_NaN();
        if (pick == 1U) return std::numeric_limits<T>::infinity();
    }
    return tr::from_double(pick % 2U == 0U ? -0.25 : 1.5);
}

/// The feeds of Lanes lanes: lane l's from seed base + l.
inline std::vector<Feed> feeds(std::size_t lanes, std::uint64_t base) {
    std::vector<Feed> f;
    for (std::size_t l = 0; l < lanes; ++l) f.emplace_back(base + l);
    return f;
}

/// Options of one run.
struct RunOptions {
    int trials = 20000;
    std::uint32_t bad_state_one_in = 0;   ///< per lane and trial (0: never); only in lanes 1, 2 mod 3
    std::uint32_t bad_reward_one_in = 0;  ///< the same for rewards
    std::uint64_t switch_at = srl::default_switch_at;  ///< hybrids
    int* mixed_trials = nullptr;  ///< hybrids: counts the trials with lanes on both sides of the switch
};

/// The Population and its Agents, side by side.
template <class A, std::size_t Lanes> struct Pair {
    using T = typename A::scalar_type;
    using P = srl::Population<A, Lanes>;
    std::unique_ptr<P> pop;
    std::vector<A> agents;

    Pair(const srl::Params<T>& params, const std::array<std::uint64_t, Lanes>& seeds, std::uint64_t switch_at) {
        if constexpr (A::hybrid) {
            pop = std::make_unique<P>(params, seeds, switch_at);
            for (std::uint64_t s : seeds) agents.emplace_back(params, s, switch_at);
        } else {
            (void)switch_at;
            pop = std::make_unique<P>(params, seeds);
            for (std::uint64_t s : seeds) agents.emplace_back(params, s);
        }
    }
};

/// Lanes seeds, different per lane and per combination.
template <std::size_t Lanes> std::array<std::uint64_t, Lanes> lane_seeds(std::uint64_t base) {
    std::array<std::uint64_t, Lanes> s{};
    for (std::size_t l = 0; l < Lanes; ++l) s[l] = base * 1000003U + 7919U * l + 1U;
    return s;
}

/// A difference found: reported once, by one function (Catch2's macros expand to much code,
/// which every instantiation of the templates below would otherwise carry).
inline bool report(const std::string& difference) {
    if (difference.empty()) return true;
    FAIL_CHECK(difference);
    return false;
}

inline std::string status_text(srl::Status s) { return std::to_string(static_cast<int>(s)); }

/// One trial of every lane, compared; false (reported) at the first difference. `step` does act,
/// reward and learn on the Population (through host/simd or directly).
template <class A, std::size_t Lanes, class Step>
bool trial(Pair<A, Lanes>& p, std::vector<Feed>& feed, const RunOptions& opt, int t, Step&& step, int& refusals) {
    using T = typename A::scalar_type;
    using tr = srl::scalar_traits<T>;
    std::array<typename A::state_type, Lanes> states{};
    std::array<typename A::action_type, Lanes> targets{};
    std::array<bool, Lanes> bad_reward{};
    std::array<T, Lanes> spoiled{};
    if (opt.mixed_trials != nullptr) {
        bool before = false, after = false;
        for (std::size_t l = 0; l < Lanes; ++l) (p.pop->trials(l) >= opt.switch_at ? after : before) = true;
        if (before && after) ++*opt.mixed_trials;
    }
    for (std::size_t l = 0; l < Lanes; ++l) {
        Feed& f = feed[l];
        for (auto& x : states[l]) x = tr::from_double(f.unit());
        for (auto& y : targets[l]) y = tr::from_double(f.unit());
        const bool may_spoil = l % 3 != 0;  // lanes 0, 3, 6, ... always get good inputs
        if (may_spoil && opt.bad_state_one_in != 0 && f.one_in(opt.bad_state_one_in)) {
            states[l][f.g.next() % states[l].size()] = bad_value<T>(f);
        }
        bad_reward[l] = may_spoil && opt.bad_reward_one_in != 0 && f.one_in(opt.bad_reward_one_in);
        spoiled[l] = bad_value<T>(f);
    }
    // the Agents
    std::array<typename A::action_type, Lanes> actions{};
    std::array<srl::Status, Lanes> act_status{}, learn_status{};
    std::array<T, Lanes> rewards{};
    for (std::size_t l = 0; l < Lanes; ++l) {
        actions[l] = p.agents[l].act(states[l]);
        act_status[l] = p.agents[l].status();
        rewards[l] = bad_reward[l] ? spoiled[l] : srl::reward(targets[l], actions[l]);
        learn_status[l] = p.agents[l].learn(rewards[l]);
        if (learn_status[l] != srl::Status::ok) ++refusals;
    }
    srl::Status summary = srl::Status::ok;
    for (std::size_t l = 0; l < Lanes && summary == srl::Status::ok; ++l) summary = learn_status[l];
    // the Population
    std::array<srl::Status, Lanes> pop_act_status{};
    srl::Status pop_summary = srl::Status::ok;
    bool actions_equal = true;
    step(*p.pop, states, rewards, pop_act_status, pop_summary, actions_equal, actions);
    std::string difference;
    for (std::size_t l = 0; l < Lanes && difference.empty(); ++l) {
        if (!actions_equal || pop_act_status[l] != act_status[l] || p.pop->status(l) != learn_status[l]) {
            difference = "trial " + std::to_string(t) + ", lane " + std::to_string(l) + " of " + std::to_string(Lanes) +
                         ": act status " + status_text(act_status[l]) + " / " + status_text(pop_act_status[l]) +
                         ", learn status " + status_text(learn_status[l]) + " / " + status_text(p.pop->status(l)) +
                         (actions_equal ? "" : ", actions differ");
        }
    }
    if (difference.empty() && pop_summary != summary) {
        difference = "trial " + std::to_string(t) + ": learn() returned " + status_text(pop_summary) + ", expected " +
                     status_text(summary);
    }
    return report(difference);
}

/// The plain step: act, compare the actions, learn.
struct DirectStep {
    template <class P, class States, class Rewards, class Statuses, class Actions>
    void operator()(P& pop, const States& states, const Rewards& rewards, Statuses& act_status, srl::Status& summary,
                    bool& actions_equal, const Actions& expected) const {
        const auto& o = pop.act(states);
        for (std::size_t l = 0; l < P::lanes; ++l) act_status[l] = pop.status(l);
        actions_equal = same_bits(o, expected);
        summary = pop.learn(rewards);
    }
};

/// Every lane's snapshot equals its Agent's, byte for byte.
template <class A, std::size_t Lanes> bool check_snapshots(const Pair<A, Lanes>& p, const char* when) {
    for (std::size_t l = 0; l < Lanes; ++l) {
        if (!same_bits(p.pop->lane_snapshot(l), p.agents[l].snapshot())) {
            return report(std::string(when) + ": lane " + std::to_string(l) + " of " + std::to_string(Lanes) +
                          ": the snapshot differs from its Agent's");
        }
    }
    return true;
}

/// The whole comparison for one combination. Returns the number of refused learn() calls.
template <class A, std::size_t Lanes, class Step = DirectStep>
int run_pair(std::uint64_t seed_base, const RunOptions& opt, Step step = Step{}) {
    using T = typename A::scalar_type;
    Pair<A, Lanes> p(srl::Params<T>{}, lane_seeds<Lanes>(seed_base), opt.switch_at);
    for (std::size_t l = 0; l < Lanes; ++l) {
        if (p.pop->status(l) != p.agents[l].status()) report("the construction's status differs in lane " + std::to_string(l));
    }
    check_snapshots(p, "after construction");
    std::vector<Feed> feed = feeds(Lanes, seed_base * 31U);
    int refusals = 0;
    for (int t = 0; t < opt.trials; ++t) {
        if (!trial(p, feed, opt, t, step, refusals)) break;
    }
    check_snapshots(p, "at the end");
    return refusals;
}

}  // namespace srl_test
