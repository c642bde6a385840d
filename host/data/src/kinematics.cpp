// SPDX-License-Identifier: MIT
#include <srl/host/kinematics.hpp>

#include <cmath>

namespace srl::host {
namespace {

// cos t and sin t; for t = 0 (the Stanford 3x3 and 6x3 sets' wrist joints) without the library's
// call, the same numbers: cos(+-0) = 1, sin(+-0) = +-0.
double cos_of(double t) noexcept { return t == 0.0 ? 1.0 : std::cos(t); }
double sin_of(double t) noexcept { return t == 0.0 ? t : std::sin(t); }

}  // namespace

Eigen::Matrix4d tp(double t, double d) {
    const double c = cos_of(t), s = sin_of(t);
    Eigen::Matrix4d m;
    m << c, 0, s, 0,
         s, 0, -c, 0,
         0, 1, 0, d,
         0, 0, 0, 1;
    return m;
}

Eigen::Matrix4d tn(double t, double d) {
    const double c = cos_of(t), s = sin_of(t);
    Eigen::Matrix4d m;
    m << c, 0, -s, 0,
         s, 0, c, 0,
         0, -1, 0, d,
         0, 0, 0, 1;
    return m;
}

Eigen::Matrix4d rz(double t, double a) {
    const double c = cos_of(t), s = sin_of(t);
    Eigen::Matrix4d m;
    m << c, -s, 0, a * c,
         s, c, 0, a * s,
         0, 0, 1, 0,
         0, 0, 0, 1;
    return m;
}

Eigen::Matrix4d puma_chain(const Joints& q, int frames) {
    Eigen::Matrix4d a = Eigen::Matrix4d::Identity();
    if (frames >= 1) a = tp(q[0], 0.0);
    if (frames >= 2) a = a * rz(q[1], 0.5);
    if (frames >= 3) a = a * tn(q[2], 0.0);
    if (frames >= 4) a = a * tp(q[3], 0.5);  // the 0.5 forearm
    if (frames >= 5) a = a * tn(q[4], 0.0);
    if (frames >= 6) a = a * rz(q[5], 0.0);
    return a;
}

Eigen::Matrix4d stanford_chain(const Joints& q, int frames) {
    // T3 = I; T4 carries the prismatic extension d3 = q[2].
    Eigen::Matrix4d a = tp(q[0], 0.0) * tn(q[1], 0.5);
    if (frames >= 4) a = a * tp(q[3], q[2]);
    if (frames >= 5) a = a * tn(q[4], 0.0);
    if (frames >= 6) a = a * rz(q[5], 0.0);
    return a;
}

Eigen::Matrix4d forward(Arm arm, const Joints& q) {
    return arm == Arm::puma ? puma_chain(q, 6) : stanford_chain(q);
}

Pose pose_of(const Eigen::Matrix4d& a) {
    Pose p{};
    p.x = a(0, 3);
    p.y = a(1, 3);
    p.z = a(2, 3);
    p.roll = std::atan2(a(0, 1), a(0, 0));
    p.pitch = std::atan2(-a(0, 2), a(0, 0) * std::cos(p.roll) + a(0, 1) * std::sin(p.roll));
    p.yaw = std::atan2(a(1, 2), a(2, 2));
    return p;
}

}  // namespace srl::host
