// SPDX-License-Identifier: MIT
#include <srl/host/dataset.hpp>

#include <cmath>
#include <utility>
#include <vector>

namespace srl::host {
namespace {

constexpr double two_pi = 2.0 * pi;

// splitmix64's output function of x + golden gamma: a bijection of the 64-bit integers.
constexpr std::uint64_t mix64(std::uint64_t x) noexcept {
    std::uint64_t z = x + 0x9e3779b97f4a7c15ULL;
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
}

// xoshiro256** (Blackman & Vigna), seeded from splitmix64: the same sequence everywhere.
class Xoshiro256 {
public:
    explicit Xoshiro256(std::uint64_t seed) noexcept {
        std::uint64_t x = seed;
        for (std::uint64_t& w : s_) {
            w = mix64(x);
            x += 0x9e3779b97f4a7c15ULL;
        }
    }
    std::uint64_t next() noexcept {
        const std::uint64_t result = rotl(s_[1] * 5, 7) * 9;
        const std::uint64_t t = s_[1] << 17;
        s_[2] ^= s_[0];
        s_[3] ^= s_[1];
        s_[1] ^= s_[2];
        s_[0] ^= s_[3];
        s_[2] ^= t;
        s_[3] = rotl(s_[3], 45);
        return result;
    }
    // Uniform on [0, 1): the top 53 bits times 2^-53.
    double uniform() noexcept { return static_cast<double>(next() >> 11) * 0x1.0p-53; }

private:
    static constexpr std::uint64_t rotl(std::uint64_t x, int k) noexcept {
        return (x << k) | (x >> (64 - k));
    }
    std::uint64_t s_[4]{};
};

// The 3x3 sets' dataset_frame as far as its position goes: both chains without their last two
// frames, tn(t5, 0) and rz(t6, 0), which have no translation. Their product keeps the position
// column exactly (x * 1 plus three products with 0 is x, but for the sign of a zero), and
// scale_pose adds 1 to every coordinate, so the data's bits are those of the full chain.
Eigen::Matrix4d position_frame(Arm arm, const Joints& q) {
    if (arm == Arm::puma) return puma_chain(q, 4);
    Joints r = q;
    r[3] = 0.0;  // the 3x3 set's t4, as dataset_frame has it
    return stanford_chain(r, 4);
}

}  // namespace

Range joint_range(Arm arm, std::size_t joint, bool second_half) {
    // DATASETS.md, "Joint ranges: the dynamic change".
    if (arm == Arm::puma) {
        switch (joint) {
            case 0: return second_half ? Range{pi, 3 * pi / 2} : Range{0, pi / 2};
            case 1: return second_half ? Range{-pi / 4, 0} : Range{0, pi / 4};
            case 2: return second_half ? Range{-3 * pi / 4, -pi / 2} : Range{-pi / 2, -pi / 4};
            default: return second_half ? Range{-pi / 4, 0} : Range{0, pi / 4};
        }
    }
    switch (joint) {
        case 0: return second_half ? Range{pi, 3 * pi / 2} : Range{0, pi / 2};
        case 1: return second_half ? Range{3 * pi / 4, 5 * pi / 4} : Range{-pi / 4, pi / 4};
        case 2: return second_half ? Range{max_d / 2, max_d} : Range{0, max_d / 2};
        case 3: return second_half ? Range{0, pi / 4} : Range{-pi / 4, 0};
        default: return second_half ? Range{-pi / 4, 0} : Range{0, pi / 4};
    }
}

std::array<double, 6> scale_pose(Arm arm, const Pose& p) {
    double yaw = p.yaw / two_pi + 0.75;
    if (yaw > 1.0) yaw -= 1.0;
    return {(p.x + 1) / 2,
            (p.y + 1) / 2,
            arm == Arm::puma ? (p.z + 1) / 2 : (p.z + 1) / 2 + 0.1,
            p.roll / two_pi + 0.5,
            p.pitch / pi + 0.5,
            yaw};
}

double scale_joint(Arm arm, std::size_t joint, double v) {
    switch (joint) {
        case 0: return v / two_pi + 0.125;
        case 1: return arm == Arm::puma ? v / pi + 0.5 : v / two_pi + 0.25;
        case 2: return arm == Arm::puma ? v / pi + 1.0 : v / max_d;
        default: return v / pi + 0.5;
    }
}

double unscale_joint(Arm arm, std::size_t joint, double s) {
    switch (joint) {
        case 0: return (s - 0.125) * two_pi;
        case 1: return arm == Arm::puma ? (s - 0.5) * pi : (s - 0.25) * two_pi;
        case 2: return arm == Arm::puma ? (s - 1.0) * pi : s * max_d;
        default: return (s - 0.5) * pi;
    }
}

Eigen::Matrix4d dataset_frame(Arm arm, Shape shape, const Joints& q) {
    if (arm == Arm::puma) {
        return puma_chain(q, shape == Shape::s6x3 ? 3 : 6);
    }
    if (shape == Shape::s6x6) return stanford_chain(q);
    Joints r = q;
    r[3] = r[4] = r[5] = 0.0;
    return stanford_chain(r);
}

std::uint64_t stream_seed(std::uint64_t seed, Arm arm, Shape shape, std::size_t run) noexcept {
    // Each step is a bijection of the previous hash XOR a small tag, so different
    // (arm, shape, run) give different stream seeds for the same seed.
    std::uint64_t h = mix64(seed);
    h = mix64(h ^ (std::uint64_t{0xa100} + static_cast<std::uint64_t>(arm)));
    h = mix64(h ^ (std::uint64_t{0x5300} + static_cast<std::uint64_t>(shape)));
    h = mix64(h ^ static_cast<std::uint64_t>(run));
    return h;
}

Dataset generate(Arm arm, Shape shape, std::size_t trials, std::uint64_t seed, std::size_t run) {
    Xoshiro256 rng(stream_seed(seed, arm, shape, run));
    const std::size_t half = trials / 2;
    const std::size_t n_in = input_count(shape);
    const std::size_t n_out = target_count(shape);
    // every value is written once, in order: reserved, not zero-filled first
    std::vector<double> values;
    values.reserve(trials * (n_in + n_out));

    Range ranges[2][6];
    for (std::size_t j = 0; j < 6; ++j) {
        ranges[0][j] = joint_range(arm, j, false);
        ranges[1][j] = joint_range(arm, j, true);
    }

    for (std::size_t i = 0; i < trials; ++i) {
        const Range* r = ranges[i >= half ? 1 : 0];
        Joints q{};
        // All six joints are always drawn, in order, so every shape consumes the stream alike.
        for (std::size_t j = 0; j < 6; ++j) {
            q[j] = r[j].lo + (r[j].hi - r[j].lo) * rng.uniform();
        }
        // 3x3 sets use the position only: skip the (costly) angles and the last two frames.
        const Eigen::Matrix4d a = n_in == 3 ? position_frame(arm, q) : dataset_frame(arm, shape, q);
        const Pose pose = n_in == 3 ? Pose{a(0, 3), a(1, 3), a(2, 3), 0.0, 0.0, 0.0} : pose_of(a);
        const std::array<double, 6> in = scale_pose(arm, pose);
        for (std::size_t c = 0; c < n_in; ++c) values.push_back(in[c]);
        for (std::size_t c = 0; c < n_out; ++c) values.push_back(scale_joint(arm, c, q[c]));
    }
    return Dataset(arm, shape, std::move(values));
}

}  // namespace srl::host
