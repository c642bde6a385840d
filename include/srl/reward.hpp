// SPDX-License-Identifier: MIT
// The environment's reward (eq. 6).
#pragma once

#include <array>
#include <cstddef>

#include "scalar.hpp"

namespace srl {

/// eq. 6: r = 1 - (1/J) sum_j |t_j - o_j|, in [0,1] for targets and actions in [0,1].
/// (A NaN or out-of-range target gives a reward that Agent::learn rejects.)
template <class T, std::size_t J>
T reward(const std::array<T, J>& target, const std::array<T, J>& action) noexcept {
    static_assert(J >= 1, "srl::reward: at least one output");
    using tr = scalar_traits<T>;
    constexpr T one = tr::from_double(1.0);
    // from the first term rather than 0 + it: the same sum (a zero, the only term 0 + t could change,
    // at most changes sign, and 1 - sum / J is the same then)
    T sum = abs(target[0] - action[0]);
    SRL_UNROLL for (std::size_t j = 1; j < J; ++j) sum += abs(target[j] - action[j]);
    return one - tr::div_count(sum, J);
}

}  // namespace srl
