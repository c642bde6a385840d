// SPDX-License-Identifier: MIT
// Random bits for the core: SplitMix64 (seeding) and xoshiro128** (the stream).
// xoshiro128** uses 32-bit operations only, so the stream is the same on every
// platform, 8-bit to 64-bit; SplitMix64 expands a 64-bit seed into its state.
#pragma once

#include <cstdint>

#include "detail/config.hpp"

namespace srl {

/// SplitMix64 (Steele, Lea, Flood 2014): a 64-bit counter-based mixer, used to
/// turn one 64-bit seed into well-spread state words.
class SplitMix64 {
public:
    constexpr explicit SplitMix64(std::uint64_t seed) noexcept : state_(seed) {}

    constexpr std::uint64_t next() noexcept {
        state_ += 0x9E3779B97F4A7C15ULL;
        std::uint64_t z = state_;
        z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
        z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
        return z ^ (z >> 31);
    }

private:
    std::uint64_t state_;
};

/// xoshiro128** 1.1 (Blackman, Vigna 2018): 128-bit state, period 2^128 - 1,
/// 32-bit outputs, 32-bit operations only.
class Xoshiro128ss {
public:
    using result_type = std::uint32_t;

    /// Seeds the four state words from two SplitMix64 outputs.
    constexpr explicit Xoshiro128ss(SplitMix64& seeder) noexcept { seed_from(seeder); }

    /// Seeds from a 64-bit value through a fresh SplitMix64.
    constexpr explicit Xoshiro128ss(std::uint64_t seed) noexcept {
        SplitMix64 seeder(seed);
        seed_from(seeder);
    }

    static constexpr result_type min() noexcept { return 0U; }
    static constexpr result_type max() noexcept { return 0xFFFFFFFFU; }

    /// Always inlined (a dozen instructions), so a caller's local copy of the generator
    /// can keep its four state words in registers.
    SRL_ALWAYS_INLINE constexpr result_type next() noexcept {
        // the reference's steps (t = s1 << 9; s2 ^= s0; s3 ^= s1; s1 ^= s2; s0 ^= s3; s2 ^= t;
        // s3 = rotl(s3, 11)) with the intermediate words named: the new s2 is one exclusive or
        // with a shifted operand on Arm
        const std::uint32_t s1 = s_[1];
        const std::uint32_t result = rotl(s1 * 5U, 7) * 9U;
        const std::uint32_t a = s_[2] ^ s_[0];
        const std::uint32_t b = s_[3] ^ s1;
        s_[2] = a ^ (s1 << 9);
        s_[1] = s1 ^ a;
        s_[0] ^= b;
        s_[3] = rotl(b, 11);
        return result;
    }

    constexpr result_type operator()() noexcept { return next(); }

    /// A copy, made word by word: a plain copy of the object is a memcpy call at -Os on a
    /// Cortex-M0, where a caller wants the words in registers.
    SRL_ALWAYS_INLINE constexpr Xoshiro128ss copy() const noexcept { return Xoshiro128ss(Words{}, s_[0], s_[1], s_[2], s_[3]); }
    /// next() on four state words kept elsewhere: srl::Population keeps the same word of all
    /// its lanes' generators side by side and steps every lane at once.
    SRL_ALWAYS_INLINE static constexpr result_type next(std::uint32_t& s0, std::uint32_t& s1, std::uint32_t& s2,
                                                        std::uint32_t& s3) noexcept {
        Xoshiro128ss g(Words{}, s0, s1, s2, s3);
        const result_type result = g.next();
        s0 = g.s_[0];
        s1 = g.s_[1];
        s2 = g.s_[2];
        s3 = g.s_[3];
        return result;
    }

    /// The raw state, for tests and checkpoints.
    constexpr std::uint32_t state(unsigned i) const noexcept { return s_[i & 3U]; }

    /// Restores a checkpointed state (an all-zero state is replaced by the one a zero
    /// SplitMix64 output would give: it is never used).
    static constexpr Xoshiro128ss from_state(std::uint32_t s0, std::uint32_t s1, std::uint32_t s2,
                                             std::uint32_t s3) noexcept {
        Xoshiro128ss g(std::uint64_t{0});
        if ((s0 | s1 | s2 | s3) != 0U) {
            g.s_[0] = s0;
            g.s_[1] = s1;
            g.s_[2] = s2;
            g.s_[3] = s3;
        }
        return g;
    }

private:
    struct Words {};
    constexpr Xoshiro128ss(Words, std::uint32_t s0, std::uint32_t s1, std::uint32_t s2, std::uint32_t s3) noexcept
        : s_{s0, s1, s2, s3} {}
    static constexpr std::uint32_t rotl(std::uint32_t x, int k) noexcept {
        return (x << k) | (x >> (32 - k));
    }
    constexpr void seed_from(SplitMix64& seeder) noexcept {
        const std::uint64_t a = seeder.next();
        const std::uint64_t b = seeder.next();
        s_[0] = static_cast<std::uint32_t>(a);
        s_[1] = static_cast<std::uint32_t>(a >> 32);
        s_[2] = static_cast<std::uint32_t>(b);
        s_[3] = static_cast<std::uint32_t>(b >> 32);
        if ((s_[0] | s_[1] | s_[2] | s_[3]) == 0U) {
            s_[0] = 1U;  // the all-zero state is the one fixed point: never use it
        }
    }

    std::uint32_t s_[4] = {0U, 0U, 0U, 0U};
};

/// The two independent streams an Agent uses, derived from its seed:
/// `init` draws the initial weights and sigmas, `noise` draws the standard normals
/// behind every trial's eps. Exposed so a reference implementation can be fed
/// the very same noise (see Agent's documentation for the draw order).
struct AgentStreams {
    Xoshiro128ss init;
    Xoshiro128ss noise;
};

constexpr AgentStreams agent_streams(std::uint64_t seed) noexcept {
    SplitMix64 seeder(seed);
    Xoshiro128ss init(seeder);
    Xoshiro128ss noise(seeder);
    return AgentStreams{init, noise};
}

}  // namespace srl
