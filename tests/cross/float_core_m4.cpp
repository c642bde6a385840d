// SPDX-License-Identifier: MIT
// Compile-only check (tests/cross/check_arm.cmake): the floating-point core, the Agent
// for every rule and noise level (every learner) in float, and a srl::Population, builds for a
// Cortex-M4 without exceptions or RTTI.
#include <srl/population.hpp>
#include <srl/srl.hpp>

#define SRL_INSTANTIATE(T, In, H, J)                                                  \
    template class srl::Agent<T, In, H, J, srl::Rule::srl, srl::Noise::synapse>;       \
    template class srl::Agent<T, In, H, J, srl::Rule::srl, srl::Noise::unit>;          \
    template class srl::Agent<T, In, H, J, srl::Rule::srl, srl::Noise::network>;       \
    template class srl::Agent<T, In, H, J, srl::Rule::reinforce, srl::Noise::synapse>; \
    template class srl::Agent<T, In, H, J, srl::Rule::reinforce, srl::Noise::unit>;    \
    template class srl::Agent<T, In, H, J, srl::Rule::reinforce, srl::Noise::network>;

// The paper's shapes (<srl/host/datasets.def>).
#define SRL_SHAPE(in, hidden, out) SRL_INSTANTIATE(float, in, hidden, out)
#include <srl/host/datasets.def>

extern "C" float srl_m4_reward(const float* x, const float* t) {
    srl::SSRL<float, 3, 20, 3> a(srl::Params<float>{}, 1U);
    const std::array<float, 3> s{x[0], x[1], x[2]};
    const std::array<float, 3> target{t[0], t[1], t[2]};
    const float r = srl::reward(target, a.act(s));
    (void)a.learn(r);
    return r;
}

extern "C" float srl_m4_population(const float* x, const float* t) {
    srl::Population<srl::SSRL<float, 6, 7, 3>, 4> pop(srl::Params<float>{}, {1U, 2U, 3U, 4U});
    const std::array<float, 6> s{x[0], x[1], x[2], x[3], x[4], x[5]};
    const std::array<float, 3> target{t[0], t[1], t[2]};
    const auto& actions = pop.act({s, s, s, s});
    std::array<float, 4> r{};
    for (std::size_t l = 0; l < 4; ++l) r[l] = srl::reward(target, actions[l]);
    (void)pop.learn(r);
    (void)pop.restore(2, pop.lane_snapshot(1));
    return r[0];
}
