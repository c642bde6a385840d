// SPDX-License-Identifier: MIT
// Forward kinematics of the simplified PUMA-like and Stanford-like arms (DATASETS.md):
// links of 1/2 unit, zero-length spherical wrist, 4x4 homogeneous transforms.
#pragma once

#include <srl/host/arm.hpp>

#include <Eigen/Core>

#include <array>

namespace srl::host {

// The true pi (the authors' constant has a typo near the 7th digit).
inline constexpr double pi = 3.14159265358979323846264338327950288;
// Stanford arm: the prismatic elbow d3 ranges over [0, MAX_D], MAX_D = sqrt(0.75).
inline constexpr double max_d = 0.86602540378443864676372317075293618;

// t1..t6; for the Stanford arm element 2 is the prismatic extension d3.
using Joints = std::array<double, 6>;

struct Pose {
    double x, y, z, roll, pitch, yaw;
};

// The three transform shapes of DATASETS.md (c = cos t, s = sin t).
Eigen::Matrix4d tp(double t, double d);  // [c 0 s 0; s 0 -c 0; 0 1 0 d; 0 0 0 1]
Eigen::Matrix4d tn(double t, double d);  // [c 0 -s 0; s 0 c 0; 0 -1 0 d; 0 0 0 1]
Eigen::Matrix4d rz(double t, double a);  // [c -s 0 a*c; s c 0 a*s; 0 0 1 0; 0 0 0 1]

// T1 * T2 * ... * T_frames of the PUMA-like arm (frames in 0..6; 0 gives the identity).
Eigen::Matrix4d puma_chain(const Joints& q, int frames = 6);
// T1 * ... * T_frames of the Stanford-like arm (T3 = I, T4 = Tp(t4, d3); frames in 2..6, so
// frames 3 and 2 are the same product).
Eigen::Matrix4d stanford_chain(const Joints& q, int frames = 6);
// The full chain of either arm.
Eigen::Matrix4d forward(Arm arm, const Joints& q);

// x = A(0,3), y = A(1,3), z = A(2,3), roll = atan2(A01, A00),
// pitch = atan2(-A02, A00 cos(roll) + A01 sin(roll)), yaw = atan2(A12, A22).
Pose pose_of(const Eigen::Matrix4d& a);

}  // namespace srl::host
