// SPDX-License-Identifier: MIT
// What the Agent and the checkpoint functions report instead of throwing. New values are
// appended, so a value's number (printed by the firmware traces) never changes.
#pragma once

#include <cstdint>

namespace srl {

enum class Status : std::uint8_t {
    ok = 0,
    invalid_state,      ///< act(): a state value is NaN, infinite or outside [0,1]; nothing changed
    invalid_reward,     ///< learn(): the reward is NaN, infinite or outside [0,1]; nothing changed
    no_action,          ///< learn(): no successful act() since the last learn(); nothing changed
    invalid_params,     ///< the Agent was built from Params that fail Params::validate()
    non_finite_update,  ///< learn(): an update would not have been finite, for a scalar type of one's own with inf and NaN (float and double saturate instead, refusing only a NaN weight, which no accepted state gives; fixed point saturates); nothing changed
    invalid_snapshot,   ///< restore(): a value is non-finite or out of range; nothing changed
    invalid_checkpoint,       ///< checkpoint bytes: wrong size or magic, bad CRC, truncated, or a value out of range; nothing changed
    incompatible_checkpoint,  ///< checkpoint bytes: intact, but another learner, shape or scalar, or a newer format; nothing changed
};

constexpr const char* to_string(Status s) noexcept {
    switch (s) {
        case Status::ok: return "ok";
        case Status::invalid_state: return "invalid state: a value is NaN, infinite or outside [0,1]";
        case Status::invalid_reward: return "invalid reward: NaN, infinite or outside [0,1]";
        case Status::no_action: return "no action: learn() needs a successful act() first";
        case Status::invalid_params: return "invalid parameters (see Params::validate)";
        case Status::non_finite_update: return "update rejected: it would take a learned value out of its finite range";
        case Status::invalid_snapshot: return "invalid snapshot: a value is non-finite or out of range";
        case Status::invalid_checkpoint:
            return "invalid checkpoint: wrong size or magic, bad CRC, truncated, or a value out of range";
        case Status::incompatible_checkpoint:
            return "incompatible checkpoint: another learner, shape or scalar, or a newer format";
    }
    return "unknown status";
}

}  // namespace srl
