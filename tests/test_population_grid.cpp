// SPDX-License-Identifier: MIT
// srl::Population against single Agents, the whole grid of one scalar: the six learners with 1,
// 3, 8 and 16 lanes, 20,000 trials each, every lane bit for bit the Agent of its seed fed the
// lane's states and rewards (population_check.hpp), with spoiled inputs refused lane by lane.
// Compiled once per scalar (SRL_TEST_GRID_SCALAR: 0 double, 1 float, 2 q16_16, 3 q4_12), so
// that the four programs build in parallel; test_population.cpp has the other cases.
#include <srl/learners.hpp>

#include "population_check.hpp"
#include "test_size.hpp"

#if !defined(SRL_TEST_GRID_SCALAR)
#error "test_population_grid.cpp: define SRL_TEST_GRID_SCALAR (0 double, 1 float, 2 q16_16, 3 q4_12)"
#endif

namespace {

#if SRL_TEST_GRID_SCALAR == 0
using T = double;
#elif SRL_TEST_GRID_SCALAR == 1
using T = float;
#elif SRL_TEST_GRID_SCALAR == 2
using T = srl::q16_16;
#else
using T = srl::q4_12;
#endif

/// Learner L in T with Lanes lanes (2x3x2), its spoiled inputs refused lane by lane.
template <srl::LearnerId L, std::size_t Lanes> void lanes_case(std::uint64_t seed) {
    INFO(srl::scalar_traits<T>::name << ", " << Lanes << " lanes");
    srl_test::RunOptions o;
    o.trials = 20000;
    o.bad_state_one_in = 500;
    o.bad_reward_one_in = 400;
    const int refused = srl_test::run_pair<srl::AgentOf<L, T, 2, 3, 2>, Lanes>(seed, o);
    if constexpr (Lanes > 1) CHECK(refused > 0);  // lane 0 is never spoiled, the others are
}

template <srl::LearnerId L> void learner_grid(std::uint64_t seed) {
    seed = seed * 10 + SRL_TEST_GRID_SCALAR;
    lanes_case<L, 1>(seed);
    lanes_case<L, 3>(seed + 1);
    lanes_case<L, 8>(seed + 2);
    lanes_case<L, 16>(seed + 3);
}

}  // namespace

TEST_CASE("SSRL, 1, 3, 8 and 16 lanes: each lane is its Agent", "[population][grid]") { learner_grid<srl::LearnerId::SSRL>(100); }
TEST_CASE("SURL, 1, 3, 8 and 16 lanes: each lane is its Agent", "[population][grid]") { learner_grid<srl::LearnerId::SURL>(200); }
TEST_CASE("SNRL, 1, 3, 8 and 16 lanes: each lane is its Agent", "[population][grid]") { learner_grid<srl::LearnerId::SNRL>(300); }
TEST_CASE("REINFORCE S, 1, 3, 8 and 16 lanes: each lane is its Agent", "[population][grid]") {
    learner_grid<srl::LearnerId::ReinforceS>(400);
}
TEST_CASE("REINFORCE U, 1, 3, 8 and 16 lanes: each lane is its Agent", "[population][grid]") {
    learner_grid<srl::LearnerId::ReinforceU>(500);
}
TEST_CASE("REINFORCE N, 1, 3, 8 and 16 lanes: each lane is its Agent", "[population][grid]") {
    learner_grid<srl::LearnerId::ReinforceN>(600);
}
