// SPDX-License-Identifier: MIT
// The six inverse-kinematics data sets (pose in, joints out), scaled to [0, 1],
// with the dynamic change of joint ranges at the half (DATASETS.md).
#pragma once

#include <srl/host/arm.hpp>
#include <srl/host/kinematics.hpp>

#include <array>
#include <cassert>
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

namespace srl::host {

struct Range {
    double lo, hi;
};

// The range joint `joint` (0-based: 0 = t1 ... 5 = t6; Stanford 2 = d3) is drawn from in the
// first half (second_half = false) or the second half of a run.
Range joint_range(Arm arm, std::size_t joint, bool second_half);

// Scalings to [0, 1]. scale_pose returns x, y, z, roll, pitch, yaw scaled.
std::array<double, 6> scale_pose(Arm arm, const Pose& pose);
double scale_joint(Arm arm, std::size_t joint, double value);
double unscale_joint(Arm arm, std::size_t joint, double scaled);

// The transform whose pose a data set's inputs are made from (the table of DATASETS.md):
// 6x6 and 3x3 PUMA: the full chain; 6x3 PUMA: the chain cut after T3; Stanford 6x6: the full
// chain; Stanford 6x3 and 3x3: the full chain with t4 = t5 = t6 = 0.
Eigen::Matrix4d dataset_frame(Arm arm, Shape shape, const Joints& q);

// A data set: `rows` rows of (inputs..., targets...), contiguous and row-major.
class Dataset {
public:
    Dataset() = default;
    // `rows` rows of zeros.
    Dataset(Arm arm, Shape shape, std::size_t rows)
        : arm_{arm}, shape_{shape}, rows_{rows}, values_(rows * (input_count(shape) + target_count(shape)), 0.0) {}
    // The rows in `values` (rows * columns values, row-major), taken over without a copy.
    Dataset(Arm arm, Shape shape, std::vector<double>&& values) noexcept
        : arm_{arm}, shape_{shape}, rows_{values.size() / (input_count(shape) + target_count(shape))},
          values_(std::move(values)) {
        assert(values_.size() == rows_ * columns());
    }

    Arm arm() const noexcept { return arm_; }
    Shape shape() const noexcept { return shape_; }
    std::size_t rows() const noexcept { return rows_; }
    std::size_t inputs() const noexcept { return input_count(shape_); }
    std::size_t targets() const noexcept { return target_count(shape_); }
    std::size_t columns() const noexcept { return inputs() + targets(); }

    double input(std::size_t row, std::size_t c) const noexcept {
        assert(row < rows_ && c < inputs());
        return values_[row * columns() + c];
    }
    double target(std::size_t row, std::size_t c) const noexcept {
        assert(row < rows_ && c < targets());
        return values_[row * columns() + inputs() + c];
    }
    // The row's inputs (inputs() values), immediately followed by its targets.
    const double* input_row(std::size_t row) const noexcept {
        assert(row < rows_);
        return values_.data() + row * columns();
    }
    const double* target_row(std::size_t row) const noexcept { return input_row(row) + inputs(); }
    double* row_data(std::size_t row) noexcept {
        assert(row < rows_);
        return values_.data() + row * columns();
    }

    // All rows * columns() values.
    const std::vector<double>& values() const noexcept { return values_; }
    double* data() noexcept { return values_.data(); }
    const double* data() const noexcept { return values_.data(); }

    friend bool operator==(const Dataset& a, const Dataset& b) noexcept {
        return a.arm_ == b.arm_ && a.shape_ == b.shape_ && a.rows_ == b.rows_ && a.values_ == b.values_;
    }
    friend bool operator!=(const Dataset& a, const Dataset& b) noexcept { return !(a == b); }

private:
    Arm arm_ = Arm::puma;
    Shape shape_ = Shape::s3x3;
    std::size_t rows_ = 0;
    std::vector<double> values_;
};

// Run `run` of a data set: `trials` rows, trial index i >= trials / 2 drawn from the second
// ranges. Deterministic from (seed, arm, shape, run) alone, on every platform: each run has
// its own random stream, so any run can be regenerated without the others.
Dataset generate(Arm arm, Shape shape, std::size_t trials, std::uint64_t seed, std::size_t run);

// The 64-bit seed of run `run`'s stream (a splitmix64 hash of seed, arm, shape and run).
std::uint64_t stream_seed(std::uint64_t seed, Arm arm, Shape shape, std::size_t run) noexcept;

}  // namespace srl::host
