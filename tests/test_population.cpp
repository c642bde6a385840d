// SPDX-License-Identifier: MIT
// srl::Population against single Agents: every lane bit for bit the Agent of its seed fed the
// lane's states and rewards (population_check.hpp): the paper's largest network, every
// combination of the rule's terms, the hybrid schedules with lanes on both sides of their
// switch, the range saturation of float and double, snapshots and restores, and invalid Params
// (the six learners in the four scalars with 1, 3, 8 and 16 lanes: test_population_grid.cpp). Built with the baseline instruction set (the host's default
// build); test_population_simd.cpp runs the same check on every instruction set of host/simd.
#include <srl/learners.hpp>

#include <cmath>

#include "population_check.hpp"
#include "test_size.hpp"

namespace {

using srl::Noise;
using srl::Rule;
using srl_test::run_pair;
using srl_test::RunOptions;

RunOptions spoiling(int trials) {
    RunOptions o;
    o.trials = trials;
    o.bad_state_one_in = 500;
    o.bad_reward_one_in = 400;
    return o;
}

/// Learner A with Lanes lanes, its spoiled inputs refused lane by lane.
template <class A, std::size_t Lanes> void learner_case(std::uint64_t seed) {
    INFO(srl::scalar_traits<typename A::scalar_type>::name << ", " << Lanes << " lanes");
    const int refused = run_pair<A, Lanes>(seed, spoiling(srl_test::sized(20000, 2000)));
    if constexpr (Lanes > 1) CHECK(refused > 0);  // lane 0 of 1 is never spoiled
}

// The six learners in the four scalars with 1, 3, 8 and 16 lanes, 20,000 trials: the release
// build runs the whole grid in test_population_grid.cpp (one program per scalar). Under the
// sanitizers (SRL_TEST_POPULATION_SANITIZED, set by tests/CMakeLists.txt) each learner runs
// here instead, in one of the scalars (learner i in scalar i mod 4) with one lane count, and
// each of the other cases below in part: the code paths once more, at a fraction of the
// instantiations (and of their compile time).
#if defined(SRL_TEST_POPULATION_SANITIZED)
template <srl::LearnerId L, std::size_t Lanes> void sanitized_case(std::uint64_t seed) {
    constexpr std::size_t only = static_cast<std::size_t>(L) % 4;
    if constexpr (only == 0) learner_case<srl::AgentOf<L, double, 2, 3, 2>, Lanes>(seed);
    if constexpr (only == 1) learner_case<srl::AgentOf<L, float, 2, 3, 2>, Lanes>(seed + 1);
    if constexpr (only == 2) learner_case<srl::AgentOf<L, srl::q16_16, 2, 3, 2>, Lanes>(seed + 2);
    if constexpr (only == 3) learner_case<srl::AgentOf<L, srl::q4_12, 2, 3, 2>, Lanes>(seed + 3);
}

TEST_CASE("SSRL: each lane is its Agent", "[population]") { sanitized_case<srl::LearnerId::SSRL, 1>(100); }
TEST_CASE("SURL: each lane is its Agent", "[population]") { sanitized_case<srl::LearnerId::SURL, 3>(200); }
TEST_CASE("SNRL: each lane is its Agent", "[population]") { sanitized_case<srl::LearnerId::SNRL, 8>(300); }
TEST_CASE("REINFORCE S: each lane is its Agent", "[population]") { sanitized_case<srl::LearnerId::ReinforceS, 16>(400); }
TEST_CASE("REINFORCE U: each lane is its Agent", "[population]") { sanitized_case<srl::LearnerId::ReinforceU, 3>(500); }
TEST_CASE("REINFORCE N: each lane is its Agent", "[population]") { sanitized_case<srl::LearnerId::ReinforceN, 8>(600); }
#endif

TEST_CASE("SSRL 6x7x6, the paper's largest network: each lane is its Agent", "[population]") {
    const RunOptions o = spoiling(srl_test::sized(20000, 1000));
    run_pair<srl::SSRL<float, 6, 7, 6>, 16>(701, o);
#if !defined(SRL_TEST_POPULATION_SANITIZED)
    run_pair<srl::SSRL<double, 6, 7, 6>, 8>(700, o);
    run_pair<srl::SSRL<srl::q4_12, 6, 7, 6>, 3>(703, o);
#endif
}

// The other combinations of the rule's terms (the six learners have none or all three), each at
// one noise level and in one scalar.
TEST_CASE("every combination of the rule's terms: each lane is its Agent", "[population]") {
    const RunOptions o = spoiling(srl_test::sized(3000, 500));
    run_pair<srl::Agent<double, 2, 3, 2, Rule::weight_y | Rule::gain_y, Noise::unit>, 3>(840, o);
    run_pair<srl::Agent<float, 2, 3, 2, Rule::sigma_abs | Rule::gain_y, Noise::synapse>, 3>(850, o);
#if !defined(SRL_TEST_POPULATION_SANITIZED)
    run_pair<srl::Agent<double, 2, 3, 2, Rule::weight_y, Noise::synapse>, 3>(800, o);
    run_pair<srl::Agent<float, 2, 3, 2, Rule::sigma_abs, Noise::unit>, 3>(810, o);
    run_pair<srl::Agent<srl::q4_12, 2, 3, 2, Rule::gain_y, Noise::network>, 3>(820, o);
    run_pair<srl::Agent<srl::q16_16, 2, 3, 2, Rule::weight_y | Rule::sigma_abs, Noise::synapse>, 3>(830, o);
#endif
}

template <class A, std::size_t Lanes> void hybrid_case(std::uint64_t seed, std::uint64_t switch_at, int trials) {
    // the spoiled inputs hold some lanes back, so that lanes stand on both sides of the switch
    RunOptions o;
    o.trials = trials;
    o.bad_state_one_in = 40;
    o.bad_reward_one_in = 30;
    o.switch_at = switch_at;
    int mixed = 0;
    o.mixed_trials = &mixed;
    INFO(srl::scalar_traits<typename A::scalar_type>::name << ", switch at " << switch_at);
    run_pair<A, Lanes>(seed, o);
    if (switch_at > 0) CHECK(mixed > 0);
}

TEST_CASE("hybrid schedules, lanes before and after their switch: each lane is its Agent", "[population][hybrid]") {
    const int trials = srl_test::sized(3000, 600);
    hybrid_case<srl::HybridU2S<double, 2, 3, 2>, 8>(900, 300, trials);
    hybrid_case<srl::ReinforceN2S<srl::q4_12, 2, 3, 2>, 8>(903, 350, trials);
#if !defined(SRL_TEST_POPULATION_SANITIZED)
    hybrid_case<srl::HybridN2S<float, 2, 3, 2>, 5>(901, 250, trials);
    hybrid_case<srl::ReinforceU2S<srl::q16_16, 2, 3, 2>, 3>(902, 200, trials);
#endif
    hybrid_case<srl::HybridU2S<double, 2, 3, 2>, 8>(904, 0, srl_test::sized(1000, 200));  // synapse level from trial 0
}

TEST_CASE("hybrid: a lane restored to a snapshot from before its switch, after it, is its Agent", "[population][hybrid]") {
    using A = srl::HybridN2S<double, 2, 3, 2>;
    constexpr std::size_t Lanes = 3;
    srl_test::Pair<A, Lanes> pair(srl::Params<double>{}, srl_test::lane_seeds<Lanes>(950), 20);
    std::vector<srl_test::Feed> feed = srl_test::feeds(Lanes, 950);
    int refusals = 0;
    A::Snapshot early{};
    for (int t = 0; t < 40; ++t) {
        if (t == 5) early = pair.agents[1].snapshot();
        REQUIRE(srl_test::trial(pair, feed, RunOptions{}, t, srl_test::DirectStep{}, refusals));
    }
    REQUIRE(pair.pop->restore(1, early) == srl::Status::ok);
    REQUIRE(pair.agents[1].restore(early) == srl::Status::ok);
    for (int t = 40; t < 51; ++t) REQUIRE(srl_test::trial(pair, feed, RunOptions{}, t, srl_test::DirectStep{}, refusals));
    CHECK(srl_test::check_snapshots(pair, "11 trials after the restore"));
    CHECK(A::validate(pair.pop->lane_snapshot(1)) == srl::Status::ok);
    // before the switch a synapse-level sigma that is not 0 is refused, as the Agent refuses it
    // (validate() alone takes it), and the lane is left as it was; after the switch it is taken
    A::Snapshot live_sigma = early;
    live_sigma.sigma[A::count_at(A::first_level)] = 0.25;
    const A::Snapshot lane_before = pair.pop->lane_snapshot(2);
    CHECK(A::validate(live_sigma) == srl::Status::ok);
    CHECK(pair.agents[2].restore(live_sigma) == srl::Status::invalid_snapshot);
    CHECK(pair.pop->restore(2, live_sigma) == srl::Status::invalid_snapshot);
    CHECK(srl_test::same_bits(pair.pop->lane_snapshot(2), lane_before));
    A::Snapshot late = live_sigma;
    late.trials = 20;
    CHECK(pair.agents[2].restore(late) == srl::Status::ok);
    CHECK(pair.pop->restore(2, late) == srl::Status::ok);
    CHECK(srl_test::check_snapshots(pair, "after a restore past the switch"));
}

/// The saturation bound as docs/RELIABILITY.md states it: B = 2^(K - floor((ceil(log2 N) + 3) / 2)),
/// N the number of v, w and sigma, K = 48 (float) or 496 (double).
template <class A> typename A::scalar_type saturation_bound() {
    using F = typename A::scalar_type;
    const std::size_t n = A::hidden * A::fan_in + A::outputs * A::hidden + A::sigma_count;
    int c = 0;
    while ((std::size_t{1} << c) < n) ++c;
    return std::ldexp(F(1), (std::is_same_v<F, float> ? 48 : 496) - (c + 3) / 2);
}

/// How many of lane l's learned values are at +-B.
template <class P> int at_bound(const P& pop, std::size_t l, typename P::scalar_type b) {
    const auto st = pop.lane_snapshot(l);
    int n = 0;
    for (auto x : st.v) n += std::fabs(x) == b ? 1 : 0;
    for (auto x : st.w) n += std::fabs(x) == b ? 1 : 0;
    for (auto x : st.sigma) n += x == b ? 1 : 0;
    return n;
}

/// From values whose norm is a quarter of the range's bound, with learning rates large enough
/// that updates soon carry the even lanes past it (as test_agent.cpp's check_growth): those
/// lanes saturate, as their Agents do, and every lane learns every trial.
template <class A, std::size_t Lanes> void range_case(std::uint64_t seed) {
    using F = typename A::scalar_type;
    srl::Params<F> p;
    p.eta_w = F(64);
    p.eta_v = F(64);
    p.eta_sigma = F(8);
    srl_test::Pair<A, Lanes> pair(p, srl_test::lane_seeds<Lanes>(seed), 0);
    const double n = static_cast<double>(A::hidden * A::fan_in + A::outputs * A::hidden + A::sigma_count);
    const F x = static_cast<F>(std::ldexp(1.0, srl::detail::state_range<F>::value_log2) * 0.25 / std::sqrt(n));
    for (std::size_t l = 0; l < Lanes; l += 2) {  // the even lanes near the range's edge, the odd ones not
        auto st = pair.agents[l].snapshot();
        for (std::size_t i = 0; i < st.v.size(); ++i) st.v[i] = i % 2 == 0 ? x : -x;
        for (std::size_t i = 0; i < st.w.size(); ++i) st.w[i] = i % 3 == 0 ? -x : x;
        for (std::size_t s = 0; s < A::sigma_count; ++s) {
            st.sigma[s] = x;
            st.eps[s] = (s % 2 == 0 ? 8 : -8) * x;
        }
        REQUIRE(pair.agents[l].restore(st) == srl::Status::ok);
        REQUIRE(pair.pop->restore(l, st) == srl::Status::ok);
    }
    srl_test::check_snapshots(pair, "after the restores");
    std::vector<srl_test::Feed> feed = srl_test::feeds(Lanes, seed);
    int refusals = 0;
    int saturated_trials = 0;  // trials after which an even lane holds a value at +-B
    const F b = saturation_bound<A>();
    const int trials = srl_test::sized(300, 60);
    for (int t = 0; t < trials; ++t) {
        if (!srl_test::trial(pair, feed, RunOptions{}, t, srl_test::DirectStep{}, refusals)) break;
        saturated_trials += at_bound(*pair.pop, 0, b) > 0 ? 1 : 0;
    }
    srl_test::check_snapshots(pair, "at the end");
    CHECK(refusals == 0);
    CHECK(saturated_trials > 0);
    CHECK(at_bound(*pair.pop, 1, b) == 0);  // an odd lane stays far inside
    for (std::size_t l = 0; l < Lanes; ++l) CHECK(pair.pop->trials(l) == static_cast<std::uint64_t>(trials));
}

TEST_CASE("float and double: an update that would leave the range saturates in its lane only", "[population][range]") {
    range_case<srl::SNRL<float, 3, 4, 3>, 3>(1003);
#if !defined(SRL_TEST_POPULATION_SANITIZED)
    range_case<srl::ReinforceS<double, 3, 4, 3>, 4>(1000);
#endif
}

TEST_CASE("a lane's snapshot loads into an Agent, and an Agent's into a lane; bad ones are refused", "[population][snapshot]") {
    using A = srl::SSRL<double, 2, 3, 2>;
    constexpr std::size_t Lanes = 3;
    srl_test::Pair<A, Lanes> pair(srl::Params<double>{}, srl_test::lane_seeds<Lanes>(1100), 0);
    std::vector<srl_test::Feed> feed = srl_test::feeds(Lanes, 1100);
    int refusals = 0;
    for (int t = 0; t < 200; ++t) REQUIRE(srl_test::trial(pair, feed, RunOptions{}, t, srl_test::DirectStep{}, refusals));

    // lane 1's state into a fresh Agent (another seed): it continues as lane 1 does
    A loaded(srl::Params<double>{}, 12345);
    REQUIRE(loaded.restore(pair.pop->lane_snapshot(1)) == srl::Status::ok);
    pair.agents[1] = loaded;
    // lane 2 takes lane 0's Agent's state; its Agent too
    const A::Snapshot zero_state = pair.agents[0].snapshot();
    REQUIRE(pair.pop->restore(2, zero_state) == srl::Status::ok);
    REQUIRE(pair.agents[2].restore(zero_state) == srl::Status::ok);
    srl_test::check_snapshots(pair, "after the restores");
    for (int t = 200; t < 400; ++t) REQUIRE(srl_test::trial(pair, feed, RunOptions{}, t, srl_test::DirectStep{}, refusals));
    srl_test::check_snapshots(pair, "200 trials after the restores");

    // a snapshot the Agent refuses changes nothing in the lane
    A::Snapshot bad = pair.pop->lane_snapshot(0);
    bad.sigma[0] = -1.0;
    const A::Snapshot before = pair.pop->lane_snapshot(0);
    CHECK(A::validate(bad) == srl::Status::invalid_snapshot);
    CHECK(pair.pop->restore(0, bad) == srl::Status::invalid_snapshot);
    CHECK(pair.pop->status(0) == srl::Status::invalid_snapshot);
    CHECK(srl_test::same_bits(pair.pop->lane_snapshot(0), before));
    // lanes that do not exist
    CHECK(pair.pop->restore(Lanes, before) == srl::Status::invalid_snapshot);
    CHECK(pair.pop->status(Lanes) == srl::Status::no_action);
    CHECK(A::validate(pair.pop->lane_snapshot(Lanes)) == srl::Status::ok);  // a zero state
    CHECK(pair.pop->trials(Lanes) == 0U);
    CHECK(!pair.pop->pending(Lanes));
}

TEST_CASE("learn() without act(), and a refused act(): no_action in those lanes, as in the Agent", "[population]") {
    using A = srl::ReinforceU<float, 2, 3, 2>;
    constexpr std::size_t Lanes = 4;
    srl_test::Pair<A, Lanes> pair(srl::Params<float>{}, srl_test::lane_seeds<Lanes>(1200), 0);
    std::array<float, Lanes> rewards{0.5f, 0.5f, 0.5f, 0.5f};
    CHECK(pair.pop->learn(rewards) == srl::Status::no_action);
    for (std::size_t l = 0; l < Lanes; ++l) {
        CHECK(pair.agents[l].learn(0.5f) == srl::Status::no_action);
        CHECK(pair.pop->status(l) == srl::Status::no_action);
        CHECK(!pair.pop->pending(l));
    }
    std::array<A::state_type, Lanes> states{};
    for (auto& s : states) s = {0.25f, 0.75f};
    states[2][1] = 2.0f;  // lane 2's act() is refused: it has no action to learn from
    pair.pop->act(states);
    for (std::size_t l = 0; l < Lanes; ++l) {
        pair.agents[l].act(states[l]);
        CHECK(pair.pop->status(l) == pair.agents[l].status());
        CHECK(pair.pop->pending(l) == pair.agents[l].pending());
    }
    CHECK(pair.pop->status(2) == srl::Status::invalid_state);
    rewards[1] = -0.5f;  // lane 1's reward is refused: it keeps its action
    CHECK(pair.pop->learn(rewards) == srl::Status::invalid_reward);
    for (std::size_t l = 0; l < Lanes; ++l) {
        CHECK(pair.agents[l].learn(rewards[l]) == pair.pop->status(l));
        CHECK(pair.pop->pending(l) == pair.agents[l].pending());
    }
    CHECK(pair.pop->status(2) == srl::Status::no_action);
    CHECK(pair.pop->pending(1));
    srl_test::check_snapshots(pair, "after the refusals");
}

TEST_CASE("invalid Params: every lane reports invalid_params, as the Agent does", "[population]") {
    using A = srl::SSRL<double, 2, 3, 2>;
    constexpr std::size_t Lanes = 3;
    srl::Params<double> p;
    p.lambda = -1.0;
    srl_test::Pair<A, Lanes> pair(p, srl_test::lane_seeds<Lanes>(1300), 0);
    std::array<A::state_type, Lanes> states{};
    const auto& o = pair.pop->act(states);
    CHECK(pair.pop->learn({0.5, 0.5, 0.5}) == srl::Status::invalid_params);
    for (std::size_t l = 0; l < Lanes; ++l) {
        CHECK(srl_test::same_bits(o[l], pair.agents[l].act(states[l])));
        CHECK(pair.agents[l].learn(0.5) == srl::Status::invalid_params);
        CHECK(pair.pop->status(l) == srl::Status::invalid_params);
        CHECK(pair.pop->restore(l, pair.agents[l].snapshot()) == srl::Status::invalid_params);
    }
    srl_test::check_snapshots(pair, "with invalid Params");
}

}  // namespace
