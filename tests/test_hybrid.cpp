// SPDX-License-Identifier: MIT
// The hybrid schedules (Noise::unit_to_synapse, network_to_synapse): the same numbers as the
// unit- or network-level learner until the switch; at the switch every synapse inherits its
// unit's (or the network's) sigma and synapse-level noise is drawn from the same stream; after
// it, the same numbers as the synapse-level learner started from the hybrid's state.
#include <srl/srl.hpp>

#include <catch2/catch.hpp>

#include <array>
#include <cstdint>

#include "test_size.hpp"

namespace {

using srl::Noise;
using srl::Rule;

constexpr std::size_t In = 3, H = 4, J = 2;

template <class T> T unit_value(srl::Xoshiro128ss& g) {
    return srl::scalar_traits<T>::from_double(static_cast<double>(g.next() >> 8) * (1.0 / 16777216.0));
}

template <class T> bool same(T a, T b) {
    if constexpr (srl::fx::is_fixed<T>::value) {
        return a.raw() == b.raw();
    } else {
        return a == b;  // bit-identical for finite values (no -0 can arise in these trials)
    }
}

// One trial for every agent in `agents`, on the same input and target; the reward of each.
template <class T, class A> T trial(A& a, const std::array<T, In>& x, const std::array<T, J>& t) {
    const auto& o = a.act(x);
    REQUIRE(a.status() == srl::Status::ok);
    const T r = srl::reward(t, o);
    REQUIRE(a.learn(r) == srl::Status::ok);
    return r;
}

template <class T, Rule R, Noise Hybrid, Noise First> void check_schedule(std::uint64_t seed, std::uint64_t switch_at) {
    using HybridAgent = srl::Agent<T, In, H, J, R, Hybrid>;
    using FirstAgent = srl::Agent<T, In, H, J, R, First>;
    using SynapseAgent = srl::Agent<T, In, H, J, R, Noise::synapse>;
    STATIC_REQUIRE(HybridAgent::hybrid);
    STATIC_REQUIRE(HybridAgent::first_level == First);
    STATIC_REQUIRE(HybridAgent::sigma_count == H * J);
    INFO(srl::scalar_traits<T>::name << " switch_at " << switch_at);

    srl::Params<T> p{};
    HybridAgent hybrid(p, seed, switch_at);
    REQUIRE(hybrid.switch_at() == switch_at);
    FirstAgent first(p, seed);
    REQUIRE(hybrid.status() == srl::Status::ok);
    srl::Xoshiro128ss inputs(seed ^ 0xabcdefULL);
    auto draw = [&] {
        std::array<T, In> x{};
        std::array<T, J> t{};
        for (auto& v : x) v = unit_value<T>(inputs);
        for (auto& v : t) v = unit_value<T>(inputs);
        return std::make_pair(x, t);
    };

    // until the switch: the first level's learner, number for number
    srl::Xoshiro128ss before_switch = srl::agent_streams(seed).noise;  // the stream the switch draws from
    for (std::uint64_t n = 0; n < switch_at; ++n) {
        if (n + 1 == switch_at) {
            const auto sn = hybrid.snapshot();
            before_switch = srl::Xoshiro128ss::from_state(sn.rng[0], sn.rng[1], sn.rng[2], sn.rng[3]);
        }
        REQUIRE(hybrid.level() == First);
        for (std::size_t j = 0; j < J; ++j)
            for (std::size_t k = 0; k < H; ++k) {
                REQUIRE(same(hybrid.sigma(j, k), first.sigma(j, k)));
                REQUIRE(same(hybrid.eps(j, k), first.eps(j, k)));
            }
        const auto [x, t] = draw();
        const T rh = trial<T>(hybrid, x, t);
        const T rf = trial<T>(first, x, t);
        REQUIRE(same(rh, rf));
        for (std::size_t j = 0; j < J; ++j) REQUIRE(same(hybrid.action()[j], first.action()[j]));
        REQUIRE(same(hybrid.expected_reward(), first.expected_reward()));
    }
    // at the switch: each synapse kj holds its unit's (or the network's) sigma, and this trial's
    // eps are the next H*J normals of the noise stream times those sigmas
    REQUIRE(hybrid.level() == Noise::synapse);
    REQUIRE(hybrid.trials() == switch_at);
    const auto st = hybrid.snapshot();
    const auto fs = first.snapshot();
    for (std::size_t j = 0; j < J; ++j)
        for (std::size_t k = 0; k < H; ++k) {
            const T inherited = fs.sigma[FirstAgent::sigma_index(j, k)];
            REQUIRE(same(hybrid.sigma(j, k), inherited));
            REQUIRE(same(st.sigma[j * H + k], inherited));
        }
    for (std::size_t q = 0; q < H * J; ++q) {  // the draw contract: S = H*J normals, in index order
        const T z = srl::scalar_traits<T>::standard_normal(before_switch);
        REQUIRE(same(st.eps[q], st.sigma[q] * z));
    }
    // after the switch: the synapse-level learner, started from the hybrid's state
    SynapseAgent synapse(p, seed + 1);
    typename SynapseAgent::Snapshot ss{};
    ss.v = st.v;
    ss.w = st.w;
    ss.sigma = st.sigma;
    ss.eps = st.eps;
    ss.r_hat = st.r_hat;
    ss.rng = st.rng;
    ss.dither = st.dither;
    ss.trials = st.trials;
    REQUIRE(synapse.restore(ss) == srl::Status::ok);
    const int after = srl_test::sized(300, 60);
    for (int n = 0; n < after; ++n) {
        REQUIRE(hybrid.level() == Noise::synapse);
        const auto [x, t] = draw();
        const T rh = trial<T>(hybrid, x, t);
        const T rs = trial<T>(synapse, x, t);
        REQUIRE(same(rh, rs));
        for (std::size_t j = 0; j < J; ++j)
            for (std::size_t k = 0; k < H; ++k) {
                REQUIRE(same(hybrid.sigma(j, k), synapse.sigma(j, k)));
                REQUIRE(same(hybrid.eps(j, k), synapse.eps(j, k)));
                REQUIRE(same(hybrid.output_weight(j, k), synapse.output_weight(j, k)));
            }
    }
}

template <class T> void check_all(std::uint64_t seed) {
    for (std::uint64_t switch_at : {std::uint64_t{0}, std::uint64_t{1}, std::uint64_t{37}, std::uint64_t{250}}) {
        check_schedule<T, Rule::srl, Noise::unit_to_synapse, Noise::unit>(seed, switch_at);
        check_schedule<T, Rule::srl, Noise::network_to_synapse, Noise::network>(seed + 1, switch_at);
        check_schedule<T, Rule::reinforce, Noise::unit_to_synapse, Noise::unit>(seed + 2, switch_at);
        check_schedule<T, Rule::reinforce, Noise::network_to_synapse, Noise::network>(seed + 3, switch_at);
    }
}

// A hybrid past its switch, restored to a snapshot from before it, learns at its first level
// again; its second bank (float, double) once held synapse-level sigmas. They must not come
// back: the synapse sigmas stay zero until the switch, so its own snapshot still restores,
// and it goes on as an agent restored from that snapshot when it was fresh does.
template <class T, Rule R, Noise Hybrid> void check_restore_before_switch(std::uint64_t seed) {
    using A = srl::Agent<T, In, H, J, R, Hybrid>;
    constexpr std::uint64_t switch_at = 20;
    const srl::Params<T> p{};
    A a(p, seed, switch_at);
    srl::Xoshiro128ss inputs(seed);
    const auto step = [&inputs](A& agent) {
        std::array<T, In> x{};
        std::array<T, J> t{};
        for (auto& v : x) v = unit_value<T>(inputs);
        for (auto& v : t) v = unit_value<T>(inputs);
        return trial<T>(agent, x, t);
    };
    typename A::Snapshot early{};
    for (int n = 0; n < 40; ++n) {
        if (n == 5) early = a.snapshot();
        step(a);
    }
    REQUIRE(a.level() == Noise::synapse);
    REQUIRE(a.restore(early) == srl::Status::ok);
    A fresh(p, seed + 1, switch_at);
    REQUIRE(fresh.restore(early) == srl::Status::ok);
    const srl::Xoshiro128ss saved = inputs;
    for (int n = 0; n < 11; ++n) step(a);  // odd: the last learn() wrote into the second bank
    inputs = saved;
    for (int n = 0; n < 11; ++n) step(fresh);
    const typename A::Snapshot st = a.snapshot();
    for (std::size_t s = A::count_at(A::first_level); s < A::sigma_count; ++s) CHECK(same(st.sigma[s], T{}));
    A check(p, seed, switch_at);
    CHECK(check.restore(st) == srl::Status::ok);
    const typename A::Snapshot fs = fresh.snapshot();
    for (std::size_t s = 0; s < A::sigma_count; ++s) CHECK(same(st.sigma[s], fs.sigma[s]));
    for (std::size_t e = 0; e < st.w.size(); ++e) CHECK(same(st.w[e], fs.w[e]));
}

}  // namespace

TEST_CASE("hybrid: the default switch trial, and no cost to the other learners", "[hybrid]") {
    srl::HybridU2S<double, In, H, J> a(srl::Params<double>{}, 1);
    CHECK(a.switch_at() == srl::default_switch_at);
    CHECK(a.level() == Noise::unit);
    STATIC_REQUIRE(sizeof(srl::SURL<float, In, H, J>) < sizeof(srl::HybridU2S<float, In, H, J>));
    CHECK(srl::SURL<float, In, H, J>(srl::Params<float>{}, 1).switch_at() == 0);
}

TEST_CASE("hybrid: the first level's learner until the switch, the synapse level's after it", "[hybrid]") {
    check_all<double>(11);
    check_all<float>(21);
    check_all<srl::q16_16>(31);
    check_all<srl::q4_12>(41);
}

TEST_CASE("hybrid: a checkpoint records the schedule and continues across the switch", "[hybrid][checkpoint]") {
    using A = srl::HybridN2S<float, In, H, J>;
    A a(srl::Params<float>{}, 5, 20);
    srl::Xoshiro128ss inputs(99);
    auto run = [&](A& agent, int n) {
        for (int t = 0; t < n; ++t) {
            std::array<float, In> x{};
            std::array<float, J> tg{};
            for (auto& v : x) v = unit_value<float>(inputs);
            for (auto& v : tg) v = unit_value<float>(inputs);
            (void)trial<float>(agent, x, tg);
        }
    };
    run(a, 10);  // before the switch
    std::array<std::uint8_t, srl::checkpoint_size<A>> bytes{};
    REQUIRE(srl::save_checkpoint(a, bytes.data(), bytes.size()) == srl::Status::ok);
    CHECK(bytes[13] == 0x12U);  // network level, a hybrid that moves to the synapses
    std::uint64_t trial_field = 0;
    for (int i = 7; i >= 0; --i) trial_field = (trial_field << 8) | bytes[16 + static_cast<std::size_t>(i)];
    CHECK(trial_field == 20U);
    A other_schedule(srl::Params<float>{}, 5, 30);
    CHECK(srl::load_checkpoint(other_schedule, bytes.data(), bytes.size()) == srl::Status::incompatible_checkpoint);
    A resumed(srl::Params<float>{}, 6, 20);
    REQUIRE(srl::load_checkpoint(resumed, bytes.data(), bytes.size()) == srl::Status::ok);
    const srl::Xoshiro128ss saved_inputs = inputs;
    run(a, 30);  // across the switch
    inputs = saved_inputs;
    run(resumed, 30);
    REQUIRE(a.level() == Noise::synapse);
    for (std::size_t j = 0; j < J; ++j) {
        CHECK(a.action()[j] == resumed.action()[j]);
        for (std::size_t k = 0; k < H; ++k) CHECK(a.sigma(j, k) == resumed.sigma(j, k));
    }
}

TEST_CASE("hybrid: an agent past its switch that loads an earlier checkpoint continues as a fresh one", "[hybrid][checkpoint]") {
    // The agent past its switch holds synapse-level sigmas in both of its banks; a checkpoint
    // from before the switch must replace them all: every later snapshot restores (before the
    // switch only the first level's sigmas may be non-zero), and the trials equal a fresh
    // agent's from the same checkpoint bit for bit.
    using A = srl::HybridN2S<float, In, H, J>;
    A a(srl::Params<float>{}, 7, 20);
    srl::Xoshiro128ss inputs(5);
    auto step = [](A& agent, srl::Xoshiro128ss& g) {
        std::array<float, In> x{};
        std::array<float, J> tg{};
        for (auto& v : x) v = unit_value<float>(g);
        for (auto& v : tg) v = unit_value<float>(g);
        (void)trial<float>(agent, x, tg);
    };
    for (int t = 0; t < 10; ++t) step(a, inputs);
    std::array<std::uint8_t, srl::checkpoint_size<A>> bytes{};
    REQUIRE(srl::save_checkpoint(a, bytes.data(), bytes.size()) == srl::Status::ok);
    for (int t = 0; t < 30; ++t) step(a, inputs);
    REQUIRE(a.level() == Noise::synapse);
    A fresh(srl::Params<float>{}, 8, 20);
    REQUIRE(srl::load_checkpoint(a, bytes.data(), bytes.size()) == srl::Status::ok);
    REQUIRE(srl::load_checkpoint(fresh, bytes.data(), bytes.size()) == srl::Status::ok);
    srl::Xoshiro128ss g1(77), g2(77);
    for (int t = 0; t < 14; ++t) {  // trials 10..23: across the switch at 20
        step(a, g1);
        step(fresh, g2);
        const auto sa = a.snapshot();
        const auto sf = fresh.snapshot();
        INFO("trial " << sa.trials);
        CHECK(a.restore(sa) == srl::Status::ok);
        CHECK(sa.sigma == sf.sigma);
        CHECK(sa.w == sf.w);
        CHECK(sa.v == sf.v);
        CHECK(sa.eps == sf.eps);
        CHECK(a.action() == fresh.action());
    }
}

TEST_CASE("hybrid: restored to a snapshot from before its switch, after it, it learns on from that snapshot alone", "[hybrid]") {
    check_restore_before_switch<double, Rule::srl, Noise::unit_to_synapse>(70);
    check_restore_before_switch<float, Rule::reinforce, Noise::network_to_synapse>(71);
    check_restore_before_switch<srl::q16_16, Rule::srl, Noise::network_to_synapse>(72);
}
