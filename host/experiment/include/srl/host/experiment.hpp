// SPDX-License-Identifier: MIT
// The paper's experiment: every learner x every data set x R runs (docs/REPLICATION.md).
// One task is one (data set, run): its data is generated once and every learner runs on
// it, so the learners are compared on identical data and identical initial weights (a
// paired design). The learners, data sets and scalar types are the registry's:
// <srl/learners.def> (the paper's six, the default), <srl/host/extra_learners.def> (the rule
// variants and hybrid schedules, for --learners and the studies), <srl/host/datasets.def>
// and <srl/host/scalars.def>.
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

// ---- the learners
/// A learner of extra_learners.def: a rule variant v-<n>-<w><s><g> or a hybrid schedule.
struct ExtraLearner {
    const char* slug;  ///< "v-s-1a1", "hybrid-u2s": CSV columns, command-line values
    const char* name;  ///< tables and figures
    Rule rule;
    Noise noise;
};
namespace detail {
/// The Rule of a variant's letters: w y|1, s a|q, g y|1 (docs/ALGORITHM.md, "Variants").
constexpr Rule variant_rule(char w, char s, char g) noexcept {
    return static_cast<Rule>((w == 'y' ? 1 : 0) | (s == 'a' ? 2 : 0) | (g == 'y' ? 4 : 0));
}
constexpr bool variant_letters(char n, char w, char s, char g) noexcept {
    return (n == 's' || n == 'u' || n == 'n') && (w == 'y' || w == '1') && (s == 'a' || s == 'q') &&
           (g == 'y' || g == '1');
}
constexpr Noise variant_noise(char n) noexcept {
    return n == 's' ? Noise::synapse : (n == 'u' ? Noise::unit : Noise::network);
}
}  // namespace detail

inline constexpr ExtraLearner extra_learners[] = {
#define SRL_VARIANT(n, w, s, g)                                                               \
    {"v-" #n "-" #w #s #g, "v-" #n "-" #w #s #g, detail::variant_rule(#w[0], #s[0], #g[0]), \
     detail::variant_noise(#n[0])},
#define SRL_HYBRID(alias, slug, name) \
    {slug, name, ::srl::alias<float, 1, 1, 1>::rule, ::srl::alias<float, 1, 1, 1>::noise_level},
#include <srl/host/extra_learners.def>
};
inline constexpr std::size_t extra_learner_count = std::size(extra_learners);
#define SRL_VARIANT(n, w, s, g)                                           \
    static_assert(detail::variant_letters(#n[0], #w[0], #s[0], #g[0]) && \
                      sizeof(#n) == 2 && sizeof(#w) == 2 && sizeof(#s) == 2 && sizeof(#g) == 2, \
                  "extra_learners.def: SRL_VARIANT(" #n ", " #w ", " #s ", " #g "): n is s|u|n, w y|1, s a|q, g y|1");
#include <srl/host/extra_learners.def>

/// The index in srl::learners of the paper learner with rule r and noise n, or learner_count.
constexpr std::size_t paper_learner_of(Rule r, Noise n) noexcept {
    for (std::size_t l = 0; l < learner_count; ++l)
        if (learners[l].rule == r && learners[l].noise == n) return l;
    return learner_count;
}

/// Every learner the host runs, by id: the paper's six in learners.def's order (ids 0..5, the
/// default set), then extra_learners in its order.
inline constexpr std::size_t host_learner_count = learner_count + extra_learner_count;
struct HostLearner {
    const char* slug;
    const char* name;
    Rule rule;
    Noise noise;
    bool paper;                // one of the paper's six (learners.def)
    std::size_t same_as;       // a corner variant: the id of the paper learner it is; else its own id
    bool hybrid() const noexcept { return noise == Noise::unit_to_synapse || noise == Noise::network_to_synapse; }
};
HostLearner host_learner(std::size_t id) noexcept;
/// The id of the learner with this slug.
std::optional<std::size_t> find_host_learner(std::string_view slug) noexcept;
/// The scalar types learner `id` is built for, in scalars.def's order: every scalar for the
/// paper's six and the corners, SRL_EXTRA_LEARNER_SCALARS (default: double) for the others.
std::vector<std::string> learner_scalars(std::size_t id);
/// "ssrl, surl, ..., v-s-yay, ..., hybrid-u2s, ...": every slug, for --help and errors.
std::string learner_slugs();
/// "double": the scalars the extra learners that are not corners are built for.
std::string extra_learner_scalars();

/// One learner of a configuration: a host learner, for a hybrid schedule with its switch
/// trial, under the name its outputs carry: its slug, or for a hybrid given as slug@N that.
struct LearnerChoice {
    std::size_t id = 0;
    std::uint64_t switch_at = 0;  // hybrids: the switch trial (0: synapse level from the start)
    std::string label;
};
/// The paper's six: the default set.
std::vector<LearnerChoice> paper_learners();
bool is_paper_set(const std::vector<LearnerChoice>& learners) noexcept;
/// A comma-separated list of slugs (a hybrid optionally as slug@N, its own switch trial;
/// otherwise `switch_at`), each built for `scalar`, none twice. On error, `error` names the
/// entry and what is wrong with it, listing the valid names.
bool parse_learners(std::string_view list, std::uint64_t switch_at, std::string_view scalar,
                    std::vector<LearnerChoice>& out, std::string& error);
/// The configuration's learners as parse_learners reads them: labels joined by commas.
std::string learner_list(const std::vector<LearnerChoice>& learners);

/// What is the same for every task of one replication.
struct ExperimentConfig {
    std::size_t trials = 20000;
    std::uint64_t seed = 1;
    std::string scalar = "double";
    std::vector<LearnerChoice> learners = paper_learners();
};
/// The labels of the configuration's learners, in its order (the outputs' learner names).
std::vector<std::string> learner_labels(const ExperimentConfig& config);
/// Identifies the content of a task's results: trials, seed, scalar, the learners (with a
/// hybrid's switch trial), the version and the source hash.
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
    std::vector<LearnerResult> learners;  // in the order of the configuration's learners
};

class Dataset;
/// The runs of one learner computed together, in the lanes of one srl::Population (each lane bit
/// for bit the single Agent of its run): at most this many runs of one network shape per batch.
inline constexpr std::size_t population_lanes = 16;
/// Where a batch's lane was refused: its lane, trial and status.
struct LaneError {
    std::size_t lane = 0;
    std::size_t trial = 0;
    Status status = Status::ok;
};
/// A learner's trial loop over n <= population_lanes runs' data sets data[0..n) with the agents'
/// seeds seeds[0..n) (internal: run_learners.hpp); rewards[l] (rows() long) receives lane l's.
using LearnerRun = bool (*)(const Dataset* const* data, const std::uint64_t* seeds, std::size_t n,
                            std::uint64_t switch_at, std::vector<double>* rewards, LaneError* failed);

/// One task of the grid: run `run` of a data set.
struct TaskId {
    DataSetId dataset;
    std::size_t run;
};
/// The task's name in messages: "puma 3x3 run 4".
std::string task_name(const TaskId& task);

/// The agents' seed of run `run` of a data set: derived from the data stream of this (data set,
/// run), the same for every learner (and every study of the same seed).
std::uint64_t agent_seed(std::uint64_t seed, DataSetId dataset, std::size_t run) noexcept;

/// Runs the configuration's learners on the tasks (at most population_lanes, all of one network
/// shape: each learner's runs in lockstep, the results those of one Agent per run), in the order
/// given. On a learner error (a rejected step) returns nullopt and sets `error`, naming the run.
std::optional<std::vector<TaskResult>> run_tasks(const ExperimentConfig& config, const std::vector<TaskId>& tasks,
                                                 std::string* error);
/// run_tasks for one run.
std::optional<TaskResult> run_task(const ExperimentConfig& config, DataSetId dataset, std::size_t run,
                                   std::string* error);

/// The tasks of the grid in canonical order (data set major, then run), and the
/// deterministic shard slice: task t belongs to shard (t mod N).
std::vector<TaskId> grid(std::size_t runs);
/// The tasks `todo` (indices into `tasks`) in batches for run_tasks: indices of one network shape
/// (both arms), at most population_lanes each, in the order given within each shape.
std::vector<std::vector<std::size_t>> batches(const std::vector<TaskId>& tasks, const std::vector<std::size_t>& todo);
std::vector<TaskId> shard_slice(const std::vector<TaskId>& all, std::size_t shard, std::size_t shards);

// ---- part files: one completed task, written atomically, verified on read
std::string part_name(DataSetId dataset, std::size_t run);  // <arm>-<shape>-run<k>.part
/// The exact size of a part of `trials` trials and `learners` learners.
std::uint64_t part_size(std::size_t trials, std::size_t learners = learner_count) noexcept;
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
/// checksum, and that it holds this configuration (`hash`), `trials` trials and `learners` learners.
PartRead read_part(const std::string& path, std::uint64_t hash, std::size_t trials,
                   std::size_t learners = learner_count);

// ---- the outputs of a complete grid; Table 1, the statistics and the figures are computed
// from them by host/experiment/report.py (learner columns and rows named by `learners`, the
// labels of the results' learners, in their order)
/// runs.csv: every task's windows (results sorted in grid order; their rewards are not read).
bool write_runs_csv(const std::string& path, const std::vector<std::string>& learners,
                    const std::vector<TaskResult>& results, std::string* error);

/// run_curves.csv: per data set, learner and run, the run's mean reward in consecutive bins of
/// run_curve_bin trials (the last bin holds the remainder); the input of the randomized ANOVA.
inline constexpr std::size_t run_curve_bin = 100;

/// What curves.csv and run_curves.csv are made of, added task by task as the tasks complete, so
/// that no task's rewards need be kept: per data set, learner and trial the sum of the quantised
/// rewards over the runs, and per data set, learner, run and bin of run_curve_bin trials the
/// run's sum. Integer sums: the same whatever the order the tasks are added in.
class CurveSums {
public:
    CurveSums(std::size_t runs, std::size_t trials, std::size_t learners);
    /// Adds a task's rewards (each learner's `trials` of them); false, adding nothing, for a
    /// task already added, of a run out of range, or of other trial or learner counts.
    bool add(const TaskResult& task);
    /// Every run of every data set added.
    bool complete() const noexcept { return added_ == dataset_count * runs_; }
    std::size_t runs() const noexcept { return runs_; }
    std::size_t trials() const noexcept { return trials_; }
    std::size_t learners() const noexcept { return learners_; }
    /// Data set d (index into all_datasets()), learner l: the sum over runs of trial t's reward.
    std::uint64_t trial_sum(std::size_t d, std::size_t l, std::size_t t) const noexcept {
        return trial_sums_[(d * learners_ + l) * trials_ + t];
    }
    /// Run r's sum over bin b (trials [b * run_curve_bin, (b + 1) * run_curve_bin) and the rest).
    std::uint64_t bin_sum(std::size_t d, std::size_t l, std::size_t r, std::size_t b) const noexcept {
        return bin_sums_[((d * learners_ + l) * runs_ + r) * bins_ + b];
    }
    std::size_t bins() const noexcept { return bins_; }

private:
    std::size_t runs_, trials_, learners_, bins_;
    std::size_t added_ = 0;
    std::vector<bool> done_;                 // per data set and run; these three allocated by the first add
    std::vector<std::uint64_t> trial_sums_;  // data set, learner, trial
    std::vector<std::uint64_t> bin_sums_;    // data set, learner, run, bin
};

/// curves.csv: per data set and trial, each learner's mean reward over the runs and its
/// trailing 100-trial moving average. Fails unless `sums` is complete.
bool write_curves_csv(const std::string& path, const std::vector<std::string>& learners, const CurveSums& sums,
                      std::string* error);
bool write_run_curves_csv(const std::string& path, const std::vector<std::string>& learners, const CurveSums& sums,
                          std::string* error);

}  // namespace srl::host
