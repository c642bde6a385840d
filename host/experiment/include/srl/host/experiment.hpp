// SPDX-License-Identifier: MIT
// The paper's experiment: every learner x every data set x R runs (docs/REPLICATION.md).
// One task is one (data set, run): its data is generated once and every learner runs on
// it, so the learners are compared on identical data and identical initial weights (a
// paired design). The learners, data sets and scalar types are the registry's:
// <srl/learners.def>, <srl/host/datasets.def> and <srl/host/scalars.def>.
#pragma once

#include <srl/host/arm.hpp>
#include <srl/host/files.hpp>
#include <srl/learners.hpp>

#include <array>
#include <cstddef>
#include <cstdint>
#include <iterator>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace srl::host {

/// The scalar types of scalars.def, by name, in its order.
std::vector<std::string> scalar_names();
bool is_scalar(std::string_view name) noexcept;

/// The data sets in output order: every arm (major) with every shape.
struct DataSetId {
    Arm arm;
    Shape shape;
};
inline constexpr std::size_t dataset_count = std::size(all_arms) * std::size(all_shapes);
std::array<DataSetId, dataset_count> all_datasets() noexcept;

/// What is the same for every task of one replication.
struct ExperimentConfig {
    std::size_t trials = 20000;
    std::uint64_t seed = 1;
    std::string scalar = "double";
};
/// Identifies the content of a task's results: trials, seed, scalar, the learners, the version
/// and the source hash.
std::uint64_t config_hash(const ExperimentConfig& config);
/// A hash of the source files that decide a task's numbers (the core, the data sets, the
/// experiment), computed when this library was built: 16 hex digits.
std::string source_hash();

/// The three windows of Table 1: entire run, last 1,000 before the change, last 1,000.
/// For T trials: [0, T), [T/2 - w, T/2), [T - w, T) with w = min(1000, T/2).
enum Window { entire = 0, pre = 1, post = 2 };
inline constexpr std::size_t window_count = 3;
struct WindowBounds {
    std::size_t begin, end;
};
WindowBounds window_bounds(Window w, std::size_t trials) noexcept;

struct WindowStats {
    double mean = 0;
    double sd = 0;  // sample standard deviation (n - 1)
};

/// Rewards are kept per trial quantised to 32 bits, round(r * (2^32 - 1)): integer
/// sums make the curves' averages identical whatever the order of accumulation
/// (threads, shards), at a resolution of 2.3e-10.
inline constexpr double reward_quantum = 4294967295.0;

struct LearnerResult {
    std::array<WindowStats, window_count> windows{};
    std::vector<std::uint32_t> rewards;  // quantised, one per trial
};

struct TaskResult {
    DataSetId dataset{};
    std::size_t run = 0;
    std::array<LearnerResult, learner_count> learners{};  // indexed as srl::learners
};

/// The agents' seed of run `run` of a data set: derived from the data stream of this (data set,
/// run), the same for every learner (and every study of the same seed).
std::uint64_t agent_seed(std::uint64_t seed, DataSetId dataset, std::size_t run) noexcept;

/// Runs every learner on run `run` of the data set. On a learner error
/// (a rejected step) returns nullopt and sets `error`.
std::optional<TaskResult> run_task(const ExperimentConfig& config, DataSetId dataset, std::size_t run,
                                   std::string* error);

/// The tasks of the grid in canonical order (data set major, then run), and the
/// deterministic shard slice: task t belongs to shard (t mod N).
struct TaskId {
    DataSetId dataset;
    std::size_t run;
};
std::vector<TaskId> grid(std::size_t runs);
std::vector<TaskId> shard_slice(const std::vector<TaskId>& all, std::size_t shard, std::size_t shards);

// ---- part files: one completed task, written atomically, verified on read
std::string part_name(DataSetId dataset, std::size_t run);  // <arm>-<shape>-run<k>.part
/// The exact size of a part of `trials` trials.
std::uint64_t part_size(std::size_t trials) noexcept;
/// A part's bytes; write_part writes them atomically (write_file_atomic).
std::string encode_part(std::uint64_t hash, const TaskResult& result);
bool write_part(const std::string& path, std::uint64_t hash, const TaskResult& result, std::string* error);

enum class PartState {
    ok,       // read and verified
    missing,  // no file of that name
    invalid,  // a file of the wrong size, corrupt, or from another configuration: compute it again
    blocked,  // something that is not a regular file (a folder) has the part's name: it cannot be written
};
struct PartRead {
    std::optional<TaskResult> result;  // when ok
    PartState state = PartState::missing;
    std::string error;  // "'PATH': <reason>" unless ok
};
/// Reads a part: its size is checked before anything is read, then its magic, header and
/// checksum, and that it holds this configuration (`hash`) and `trials` trials.
PartRead read_part(const std::string& path, std::uint64_t hash, std::size_t trials);

// ---- the outputs of a complete grid (results sorted in grid order); Table 1, the statistics
// and the figures are computed from them by host/experiment/report.py
bool write_runs_csv(const std::string& path, const std::vector<TaskResult>& results, std::string* error);
bool write_curves_csv(const std::string& path, const std::vector<TaskResult>& results, std::size_t runs,
                      std::size_t trials, std::string* error);
/// run_curves.csv: per data set, learner and run, the run's mean reward in consecutive bins of
/// run_curve_bin trials (the last bin holds the remainder); the input of the randomized ANOVA.
inline constexpr std::size_t run_curve_bin = 100;
bool write_run_curves_csv(const std::string& path, const std::vector<TaskResult>& results, std::size_t runs,
                          std::size_t trials, std::string* error);

}  // namespace srl::host
