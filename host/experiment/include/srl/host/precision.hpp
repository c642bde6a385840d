// SPDX-License-Identifier: MIT
// The precision study (srl study precision, docs/STUDIES.md "Precision"): how many bits a
// stochastic synapse needs. Every learner of the registry runs on the replication's grid (the
// same data sets, runs, data and agent seeds as srl replicate) in double, and again with its
// synapse quantities v, w, sigma and eps stored in few-bit fixed formats (quantize.hpp):
// 8 to 16 total bits by default, the integer bits of each quantity the fewest that hold the
// largest |value| the double runs reach on that data set (times a margin), the rest fraction.
//
// Two passes. The double pass (one task per data set and run) gives the reference and the
// ranges; the quantized pass (one task per format, data set and run) needs the ranges of all
// the runs of its data set. Every task is a part file (the replication's envelope), keyed by a
// hash of what decides its numbers, so a study resumes, and shards (--shard I/N slices the
// quantized pass; every shard computes the whole double pass, a tenth of the work at nine
// formats) combine by loading each other's parts (--from).
#pragma once

#include <srl/host/experiment.hpp>
#include <srl/host/quantize.hpp>
#include <srl/learners.hpp>

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace srl::host {

/// What decides a precision study's numbers.
struct PrecisionConfig {
    std::size_t runs = 50;
    std::size_t trials = 20000;
    std::uint64_t seed = 1;
    std::vector<int> bits{8, 9, 10, 11, 12, 13, 14, 15, 16};  ///< total bits of the formats, ascending
    double margin = 1.0;  ///< integer bits hold margin x the measured largest |value|
    /// Per quantity (v, w, sigma, eps): integer bits given instead of measured (-1: measured).
    std::array<int, quantity_count> int_bits{-1, -1, -1, -1};
};
inline constexpr int min_total_bits = 4, max_total_bits = 32;
/// bits 0 stands for double (the reference) in tasks, parts and results.
inline constexpr int double_bits = 0;
/// "double", or "b<bits>" with two digits ("b08"): part file names and labels.
std::string format_label(int bits);

/// One learner's run.
struct PrecisionLearner {
    std::array<WindowStats, window_count> windows{};
    std::array<double, quantity_count> max_abs{};        ///< the largest |value| stored over the run
    QuantizeCounts counts{};                             ///< saturations and eps cut to 16 sigma
    std::array<std::uint64_t, quantity_count> rounded{};  ///< values rounded (0 in double)
    std::uint32_t sigma_zero = 0;                        ///< sigmas exactly 0 at the end of the run
    std::uint32_t sigmas = 0;                            ///< sigmas of the learner (S)
};
struct PrecisionResult {
    DataSetId dataset{};
    std::size_t run = 0;
    int bits = double_bits;
    std::size_t trials = 0;
    std::array<PrecisionLearner, learner_count> learners{};  ///< indexed as srl::learners
};

/// The formats of every learner on one data set, for one total.
using Splits = std::array<Split, learner_count>;
/// The largest |value| per learner and quantity over the double runs of one data set.
using Ranges = std::array<std::array<double, quantity_count>, learner_count>;
/// The ranges of the double runs (one data set).
Ranges ranges_of(const std::vector<const PrecisionResult*>& double_runs);
/// Per learner and quantity: the integer bits integer_bits_for(range, config.margin), or
/// config.int_bits where given, at most bits - 1; the rest of the `bits` after the sign are
/// fraction bits.
Splits splits_for(const Ranges& ranges, int bits, const PrecisionConfig& config);

// ---- tasks and part files
struct PrecisionTask {
    int bits;  ///< double_bits for the double pass
    DataSetId dataset;
    std::size_t run;
};

/// Runs every learner on each task's run of its data set, the runs of a learner in the lanes of
/// one srl::Population (each lane bit for bit the single Agent of its run, rounded and restored
/// after every trial as that Agent would be): in double when the tasks' format is double_bits
/// (splits[k] null), else with the learners' quantities of task k stored in *splits[k]. The
/// tasks: 1 to population_lanes, all of one format and network shape (precision_batches). The
/// results in the order of the tasks; nullopt with `error` on a failure (a learner refusing a
/// step or a quantized state), naming the task, learner and trial.
std::optional<std::vector<PrecisionResult>> run_precision_tasks(const PrecisionConfig& config,
                                                               const std::vector<PrecisionTask>& tasks,
                                                               const std::vector<const Splits*>& splits,
                                                               std::string* error);
/// run_precision_tasks for one run of a data set.
std::optional<PrecisionResult> run_precision_task(const PrecisionConfig& config, DataSetId dataset, std::size_t run,
                                                  int bits, const Splits* splits, std::string* error);
/// The tasks `todo` (indices into `tasks`) in batches for run_precision_tasks: of one format
/// and network shape (both arms), at most population_lanes each, in the order given within each
/// (the replication's batches, per format).
std::vector<std::vector<std::size_t>> precision_batches(const std::vector<PrecisionTask>& tasks,
                                                       const std::vector<std::size_t>& todo);
/// The quantized pass in canonical order: format (as given), then data set, then run.
std::vector<PrecisionTask> precision_grid(const std::vector<int>& bits, std::size_t runs);
/// <format>-<arm>-<shape>-run<k>.part, e.g. b08-puma-3x3-run4.part, double-puma-3x3-run4.part.
std::string precision_part_name(int bits, DataSetId dataset, std::size_t run);
/// Identifies what decides a part's numbers: trials, seed, the learners, the version, the
/// source hash, the format and (quantized) every learner's split on that data set.
std::uint64_t precision_hash(const PrecisionConfig& config, int bits, const Splits* splits);
std::uint64_t precision_part_size() noexcept;
std::string encode_precision_part(std::uint64_t hash, const PrecisionResult& result);
struct PrecisionPartRead {
    std::optional<PrecisionResult> result;
    PartState state = PartState::missing;
    std::string error;
};
/// Reads and verifies a part (size, magic, hash, header, checksum) and that it holds `task`
/// over `trials` trials.
PrecisionPartRead read_precision_part(const std::string& path, std::uint64_t hash, const PrecisionTask& task,
                                      std::size_t trials);

// ---- the outputs (results in any order; written sorted)
/// runs.csv: one row per data set, learner, format (double first, then ascending bits) and run.
bool write_precision_runs_csv(const std::string& path, const std::vector<const PrecisionResult*>& results,
                              std::string* error);
/// splits.csv: per data set and learner the measured ranges, and per format every quantity's
/// integer and fraction bits.
bool write_precision_splits_csv(const std::string& path, const std::vector<DataSetId>& datasets,
                                const std::vector<Ranges>& ranges, const PrecisionConfig& config, std::string* error);

}  // namespace srl::host
