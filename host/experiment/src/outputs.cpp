// SPDX-License-Identifier: MIT
// The replication's result files, written from a complete, grid-ordered set of tasks.
#include <srl/host/experiment.hpp>

#include <charconv>
#include <iterator>
#include <new>
#include <string>
#include <system_error>
#include <thread>
#include <utility>
#include <vector>

namespace srl::host {
namespace {

// ',' and v as printf's "%.8f" (fixed) or "%.17g" (general) writes it: std::to_chars with a
// precision is specified to give printf's characters, several times faster than snprintf on
// the curves' million values.
void append(std::string& out, double v, std::chars_format f, int precision) {
    char buf[400];  // %.8f of the largest double has 309 digits before the point
    buf[0] = ',';
    const std::to_chars_result r = std::to_chars(buf + 1, buf + sizeof buf, v, f, precision);
    out.append(buf, r.ptr);
}
void append_fixed8(std::string& out, double v) { append(out, v, std::chars_format::fixed, 8); }
void append_g17(std::string& out, double v) { append(out, v, std::chars_format::general, 17); }

// The tasks of one data set, in run order.
std::vector<const TaskResult*> of_dataset(const std::vector<TaskResult>& results, DataSetId d) {
    std::vector<const TaskResult*> out;
    for (const TaskResult& r : results)
        if (r.dataset.arm == d.arm && r.dataset.shape == d.shape) out.push_back(&r);
    return out;
}

}  // namespace

bool write_runs_csv(const std::string& path, const std::vector<std::string>& learners,
                    const std::vector<TaskResult>& results, std::string* error) {
    const std::size_t learner_count = learners.size();
    std::string out = "arm,shape,learner,run,mean_entire,sd_entire,mean_pre,sd_pre,mean_post,sd_post\n";
    for (const DataSetId d : all_datasets()) {
        const auto tasks = of_dataset(results, d);
        for (std::size_t l = 0; l < learner_count; ++l) {
            for (const TaskResult* t : tasks) {
                out += std::string(to_string(d.arm)) + "," + std::string(to_string(d.shape)) + "," +
                       learners[l] + "," + std::to_string(t->run);
                for (const WindowStats& w : t->learners[l].windows) {
                    append_g17(out, w.mean);
                    append_g17(out, w.sd);
                }
                out += "\n";
            }
        }
    }
    return write_file_atomic(path, out, error);
}

namespace {
// The index of a data set in all_datasets(): arm major, then shape.
std::size_t dataset_index(DataSetId d) noexcept {
    return static_cast<std::size_t>(d.arm) * std::size(all_shapes) + static_cast<std::size_t>(d.shape);
}
}  // namespace

CurveSums::CurveSums(std::size_t runs, std::size_t trials, std::size_t learners)
    : runs_{runs},
      trials_{trials},
      learners_{learners},
      bins_{(trials + run_curve_bin - 1) / run_curve_bin} {}

bool CurveSums::add(const TaskResult& task) {
    if (task.run >= runs_ || task.learners.size() != learners_) return false;
    for (const LearnerResult& l : task.learners)
        if (l.rewards.size() != trials_) return false;
    if (done_.empty()) {  // at the first task: a grid too large for memory fails at its first run
        std::vector<std::uint64_t> trial_sums(dataset_count * learners_ * trials_, 0);
        std::vector<std::uint64_t> bin_sums(dataset_count * learners_ * runs_ * bins_, 0);
        trial_sums_ = std::move(trial_sums);  // all three or none (an exception)
        bin_sums_ = std::move(bin_sums);
        done_.assign(dataset_count * runs_, false);
    }
    const std::size_t d = dataset_index(task.dataset);
    if (done_[d * runs_ + task.run]) return false;
    done_[d * runs_ + task.run] = true;
    ++added_;
    for (std::size_t l = 0; l < learners_; ++l) {
        const std::uint32_t* r = task.learners[l].rewards.data();
        std::uint64_t* sum = &trial_sums_[(d * learners_ + l) * trials_];
        for (std::size_t t = 0; t < trials_; ++t) sum[t] += r[t];
        std::uint64_t* bin = &bin_sums_[((d * learners_ + l) * runs_ + task.run) * bins_];
        for (std::size_t b = 0; b < bins_; ++b) {
            const std::size_t from = b * run_curve_bin;
            const std::size_t to = from + run_curve_bin < trials_ ? from + run_curve_bin : trials_;
            std::uint64_t s = 0;
            for (std::size_t t = from; t < to; ++t) s += r[t];
            bin[b] = s;
        }
    }
    return true;
}

bool write_curves_csv(const std::string& path, const std::vector<std::string>& learners, const CurveSums& sums,
                      std::string* error) {
    const std::size_t learner_count = learners.size();
    const std::size_t trials = sums.trials();
    if (!sums.complete() || sums.learners() != learner_count) {
        if (error) *error = "internal: incomplete grid for curves";
        return false;
    }
    std::string out = "arm,shape,trial";
    for (const std::string& l : learners) out += "," + l;
    for (const std::string& l : learners) out += "," + l + "_ma100";
    out += "\n";
    const std::size_t row_bytes = 20 + learner_count * 22;  // about: a row's length
    out.reserve(out.size() + dataset_count * trials * row_bytes);
    // one data set's rows
    const auto datasets = all_datasets();
    const auto block = [&](std::size_t d, std::string& text) {
        std::vector<double> mean(trials * learner_count);  // trial major: a trial's learners side by side
        std::vector<double> ma(learner_count);
        // mean over runs per trial, from exact integer sums
        for (std::size_t l = 0; l < learner_count; ++l)
            for (std::size_t t = 0; t < trials; ++t)
                mean[t * learner_count + l] =
                    static_cast<double>(sums.trial_sum(d, l, t)) / reward_quantum / static_cast<double>(sums.runs());
        const std::string prefix =
            std::string(to_string(datasets[d].arm)) + "," + std::string(to_string(datasets[d].shape)) + ",";
        for (std::size_t t = 0; t < trials; ++t) {
            text += prefix + std::to_string(t);
            for (std::size_t l = 0; l < learner_count; ++l) append_fixed8(text, mean[t * learner_count + l]);
            // trailing 100-trial moving average, summed afresh so no rounding drifts in: each
            // learner's sum adds the same values in the same order, the learners side by side
            const std::size_t from = t >= 99 ? t - 99 : 0;
            for (double& s : ma) s = 0;
            for (std::size_t u = from; u <= t; ++u) {
                const double* m = &mean[u * learner_count];
                for (std::size_t l = 0; l < learner_count; ++l) ma[l] += m[l];
            }
            for (std::size_t l = 0; l < learner_count; ++l)
                append_fixed8(text, ma[l] / static_cast<double>(t - from + 1));
            text += "\n";
        }
    };
    // the second half of the data sets formatted on a thread of its own (on this one if none starts)
    const std::size_t half = dataset_count / 2;
    std::string second;
    bool second_memory = false;
    const auto format_second = [&] {
        try {
            second.reserve((dataset_count - half) * trials * row_bytes);
            for (std::size_t d = half; d < dataset_count; ++d) block(d, second);
        } catch (const std::bad_alloc&) {
            second_memory = true;
        }
    };
    std::thread helper;
    try {
        helper = std::thread(format_second);
    } catch (const std::system_error&) {
    }
    try {
        for (std::size_t d = 0; d < half; ++d) block(d, out);
    } catch (...) {
        if (helper.joinable()) helper.join();
        throw;
    }
    if (helper.joinable()) {
        helper.join();
    } else {
        format_second();
    }
    if (second_memory) throw std::bad_alloc();
    out += second;
    return write_file_atomic(path, out, error);
}

bool write_run_curves_csv(const std::string& path, const std::vector<std::string>& learners, const CurveSums& sums,
                          std::string* error) {
    const std::size_t learner_count = learners.size();
    const std::size_t trials = sums.trials();
    const std::size_t runs = sums.runs();
    const std::size_t bins = sums.bins();
    if (!sums.complete() || sums.learners() != learner_count) {
        if (error) *error = "internal: incomplete grid for run curves";
        return false;
    }
    std::string out = "arm,shape,learner,run";
    for (std::size_t b = 0; b < bins; ++b) out += ",t" + std::to_string(b * run_curve_bin);
    out += "\n";
    out.reserve(out.size() + dataset_count * learner_count * runs * (bins * 11 + 24));
    const auto datasets = all_datasets();
    for (std::size_t d = 0; d < dataset_count; ++d) {
        const std::string prefix =
            std::string(to_string(datasets[d].arm)) + "," + std::string(to_string(datasets[d].shape)) + ",";
        for (std::size_t l = 0; l < learner_count; ++l) {
            for (std::size_t r = 0; r < runs; ++r) {
                out += prefix + learners[l] + "," + std::to_string(r);
                for (std::size_t b = 0; b < bins; ++b) {
                    // the bin's exact integer sum, as for curves.csv
                    const std::size_t from = b * run_curve_bin;
                    const std::size_t to = from + run_curve_bin < trials ? from + run_curve_bin : trials;
                    append_fixed8(out, static_cast<double>(sums.bin_sum(d, l, r, b)) / reward_quantum /
                                           static_cast<double>(to - from));
                }
                out += "\n";
            }
        }
    }
    return write_file_atomic(path, out, error);
}

}  // namespace srl::host
