// SPDX-License-Identifier: MIT
// srl::Population compiled for each instruction set of host/simd (baseline SSE2, AVX2,
// AVX-512: the paths that srl::host::simd::run dispatches to), each lane against its single
// Agent (population_check.hpp): the same bits on every path. A path this CPU lacks is reported
// and not run (the others still are).
#include <srl/host/simd.hpp>

#include <initializer_list>

#include "population_check.hpp"
#include "test_size.hpp"

namespace {

using srl::host::simd::Isa;

/// act and learn of the Population inside srl::host::simd::run(isa, ...): compiled for isa.
struct SimdStep {
    Isa isa;
    template <class P, class States, class Rewards, class Statuses, class Actions>
    void operator()(P& pop, const States& states, const Rewards& rewards, Statuses& act_status, srl::Status& summary,
                    bool& actions_equal, const Actions& expected) const {
        srl::host::simd::run(isa, [&] {
            const auto& o = pop.act(states);
            for (std::size_t l = 0; l < P::lanes; ++l) act_status[l] = pop.status(l);
            actions_equal = srl_test::same_bits(o, expected);
            summary = pop.learn(rewards);
        });
    }
};

srl_test::RunOptions options(int trials) {
    srl_test::RunOptions o;
    o.trials = trials;
    o.bad_state_one_in = 500;
    o.bad_reward_one_in = 400;
    return o;
}

template <class A, std::size_t Lanes> void on_every_isa(std::uint64_t seed, srl_test::RunOptions o) {
    for (Isa isa : {Isa::baseline, Isa::avx2, Isa::avx512}) {
        if (!srl::host::simd::supported(isa)) {
            WARN(srl::host::simd::name(isa) << ": not supported by this CPU, not run");
            continue;
        }
        INFO(srl::host::simd::name(isa) << ", " << srl::scalar_traits<typename A::scalar_type>::name << ", " << Lanes
                                        << " lanes");
        srl_test::run_pair<A, Lanes>(seed, o, SimdStep{isa});
    }
}

TEST_CASE("SSRL 6x7x6 double and float on every instruction set: each lane is its Agent", "[population][simd]") {
    const int trials = srl_test::sized(20000, 2000);
    on_every_isa<srl::SSRL<double, 6, 7, 6>, 8>(1, options(trials));
    on_every_isa<srl::SSRL<float, 6, 7, 6>, 16>(2, options(trials));
    // double in 16 lanes: on AVX-512 the ziggurat's thresholds come from permutes, not a gather
    on_every_isa<srl::SSRL<double, 6, 7, 6>, 16>(7, options(trials));
}

TEST_CASE("fixed point, odd lane counts and hybrids on every instruction set: each lane is its Agent", "[population][simd]") {
    const int trials = srl_test::sized(5000, 1000);
    on_every_isa<srl::ReinforceU<srl::q4_12, 2, 3, 2>, 8>(3, options(trials));
    on_every_isa<srl::ReinforceS<double, 2, 3, 2>, 3>(5, options(trials));
    srl_test::RunOptions h = options(trials);
    h.bad_state_one_in = 40;  // lanes on both sides of the switch
    h.bad_reward_one_in = 30;
    h.switch_at = 300;
    int mixed = 0;
    h.mixed_trials = &mixed;
    on_every_isa<srl::HybridN2S<float, 2, 3, 2>, 5>(6, h);
    CHECK(mixed > 0);
}

TEST_CASE("SRL_SIMD selects a set the CPU supports; run() calls the function once", "[population][simd]") {
    const Isa isa = srl::host::simd::selected();  // the test runs without SRL_SIMD, or with a supported one
    CHECK(srl::host::simd::supported(isa));
    int calls = 0;
    srl::host::simd::run([&] { ++calls; });
    CHECK(calls == 1);
}

}  // namespace
