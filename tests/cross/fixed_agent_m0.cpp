// SPDX-License-Identifier: MIT
// Cross-check translation unit (tests/cross/check_arm.cmake, check_riscv.cmake): the six
// learners in srl::q16_16 and srl::q4_12, compiled for a Cortex-M0 (no FPU, soft-float ABI)
// and for RV32IMAC. The object must reference no soft-float helper and no libm function:
// act() and learn() (and construction, the reward and the sampler) are integer code; so are a
// srl::Population's.
#include <srl/fixed.hpp>
#include <srl/population.hpp>
#include <srl/srl.hpp>

#include <array>
#include <cstdint>

// Every member of the Agent for every rule and noise level (so of every learner of
// <srl/learners.def>), for both formats and the paper's shapes (<srl/host/datasets.def>).
#define SRL_INSTANTIATE(T, In, H, J)                                                  \
    template class srl::Agent<T, In, H, J, srl::Rule::srl, srl::Noise::synapse>;       \
    template class srl::Agent<T, In, H, J, srl::Rule::srl, srl::Noise::unit>;          \
    template class srl::Agent<T, In, H, J, srl::Rule::srl, srl::Noise::network>;       \
    template class srl::Agent<T, In, H, J, srl::Rule::reinforce, srl::Noise::synapse>; \
    template class srl::Agent<T, In, H, J, srl::Rule::reinforce, srl::Noise::unit>;    \
    template class srl::Agent<T, In, H, J, srl::Rule::reinforce, srl::Noise::network>;

#define SRL_SHAPE(in, hidden, out) SRL_INSTANTIATE(srl::q16_16, in, hidden, out)
#include <srl/host/datasets.def>
#define SRL_SHAPE(in, hidden, out) SRL_INSTANTIATE(srl::q4_12, in, hidden, out)
#include <srl/host/datasets.def>

namespace {
template <class T> T run_trials(std::uint64_t seed, const std::array<T, 6>& x, const std::array<T, 3>& target) {
    srl::SSRL<T, 6, 7, 3> a(srl::Params<T>{}, seed);
    T last{};
    for (int t = 0; t < 10; ++t) {
        last = srl::reward(target, a.act(x));
        (void)a.learn(last);
    }
    return last;
}
}  // namespace

// Used through extern "C" so the compiler keeps the code of the non-member templates too.
extern "C" std::int32_t srl_m0_q16_16(std::uint32_t seed, const std::int32_t* raw) {
    std::array<srl::q16_16, 6> x{};
    std::array<srl::q16_16, 3> t{};
    for (int i = 0; i < 6; ++i) x[static_cast<unsigned>(i)] = srl::q16_16::from_raw(raw[i]);
    for (int i = 0; i < 3; ++i) t[static_cast<unsigned>(i)] = srl::q16_16::from_raw(raw[6 + i]);
    return run_trials(seed, x, t).raw();
}
extern "C" std::int16_t srl_m0_q4_12(std::uint32_t seed, const std::int16_t* raw) {
    std::array<srl::q4_12, 6> x{};
    std::array<srl::q4_12, 3> t{};
    for (int i = 0; i < 6; ++i) x[static_cast<unsigned>(i)] = srl::q4_12::from_raw(raw[i]);
    for (int i = 0; i < 3; ++i) t[static_cast<unsigned>(i)] = srl::q4_12::from_raw(raw[6 + i]);
    return run_trials(seed, x, t).raw();
}
// A Population of both formats: its act(), learn() and snapshots are integer code as well.
template <class T> T run_population(std::uint32_t seed, const std::array<T, 6>& x, const std::array<T, 3>& target) {
    srl::Population<srl::SNRL<T, 6, 7, 3>, 4> pop(srl::Params<T>{}, {seed, seed + 1U, seed + 2U, seed + 3U});
    std::array<std::array<T, 6>, 4> states{x, x, x, x};
    std::array<T, 4> rewards{};
    for (int t = 0; t < 10; ++t) {
        const auto& actions = pop.act(states);
        for (std::size_t l = 0; l < 4; ++l) rewards[l] = srl::reward(target, actions[l]);
        (void)pop.learn(rewards);
    }
    (void)pop.restore(1, pop.lane_snapshot(0));
    return rewards[0];
}
extern "C" std::int32_t srl_m0_population_q16_16(std::uint32_t seed, const std::int32_t* raw) {
    std::array<srl::q16_16, 6> x{};
    std::array<srl::q16_16, 3> t{};
    for (int i = 0; i < 6; ++i) x[static_cast<unsigned>(i)] = srl::q16_16::from_raw(raw[i]);
    for (int i = 0; i < 3; ++i) t[static_cast<unsigned>(i)] = srl::q16_16::from_raw(raw[6 + i]);
    return run_population(seed, x, t).raw();
}
extern "C" std::int16_t srl_m0_population_q4_12(std::uint32_t seed, const std::int16_t* raw) {
    std::array<srl::q4_12, 6> x{};
    std::array<srl::q4_12, 3> t{};
    for (int i = 0; i < 6; ++i) x[static_cast<unsigned>(i)] = srl::q4_12::from_raw(raw[i]);
    for (int i = 0; i < 3; ++i) t[static_cast<unsigned>(i)] = srl::q4_12::from_raw(raw[6 + i]);
    return run_population(seed, x, t).raw();
}
