// SPDX-License-Identifier: MIT
// The replication's result files, written from a complete, grid-ordered set of tasks.
#include <srl/host/experiment.hpp>

#include <charconv>
#include <string>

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

bool write_curves_csv(const std::string& path, const std::vector<std::string>& learners,
                      const std::vector<TaskResult>& results, std::size_t runs, std::size_t trials, std::string* error) {
    const std::size_t learner_count = learners.size();
    std::string out = "arm,shape,trial";
    for (const std::string& l : learners) out += "," + l;
    for (const std::string& l : learners) out += "," + l + "_ma100";
    out += "\n";
    out.reserve(out.size() + dataset_count * trials * (20 + learner_count * 22));
    for (const DataSetId d : all_datasets()) {
        const auto tasks = of_dataset(results, d);
        if (tasks.size() != runs) {
            if (error) *error = "internal: incomplete grid for curves";
            return false;
        }
        // mean over runs per trial, from exact integer sums
        std::vector<double> mean(learner_count * trials);
        for (std::size_t l = 0; l < learner_count; ++l)
            for (std::size_t t = 0; t < trials; ++t) {
                std::uint64_t sum = 0;
                for (const TaskResult* task : tasks) sum += task->learners[l].rewards[t];
                mean[l * trials + t] = static_cast<double>(sum) / reward_quantum / static_cast<double>(runs);
            }
        const std::string prefix = std::string(to_string(d.arm)) + "," + std::string(to_string(d.shape)) + ",";
        for (std::size_t t = 0; t < trials; ++t) {
            out += prefix + std::to_string(t);
            for (std::size_t l = 0; l < learner_count; ++l) append_fixed8(out, mean[l * trials + t]);
            for (std::size_t l = 0; l < learner_count; ++l) {
                // trailing 100-trial moving average, summed afresh so no rounding drifts in
                double s = 0;
                const std::size_t from = t >= 99 ? t - 99 : 0;
                for (std::size_t u = from; u <= t; ++u) s += mean[l * trials + u];
                append_fixed8(out, s / static_cast<double>(t - from + 1));
            }
            out += "\n";
        }
    }
    return write_file_atomic(path, out, error);
}

bool write_run_curves_csv(const std::string& path, const std::vector<std::string>& learners,
                          const std::vector<TaskResult>& results, std::size_t runs, std::size_t trials,
                          std::string* error) {
    const std::size_t learner_count = learners.size();
    const std::size_t bins = (trials + run_curve_bin - 1) / run_curve_bin;
    std::string out = "arm,shape,learner,run";
    for (std::size_t b = 0; b < bins; ++b) out += ",t" + std::to_string(b * run_curve_bin);
    out += "\n";
    out.reserve(out.size() + dataset_count * learner_count * runs * (bins * 11 + 24));
    for (const DataSetId d : all_datasets()) {
        const auto tasks = of_dataset(results, d);
        if (tasks.size() != runs) {
            if (error) *error = "internal: incomplete grid for run curves";
            return false;
        }
        const std::string prefix = std::string(to_string(d.arm)) + "," + std::string(to_string(d.shape)) + ",";
        for (std::size_t l = 0; l < learner_count; ++l) {
            for (const TaskResult* task : tasks) {
                out += prefix + learners[l] + "," + std::to_string(task->run);
                const std::vector<std::uint32_t>& r = task->learners[l].rewards;
                for (std::size_t b = 0; b < bins; ++b) {
                    // exact integer sum over the bin, as for curves.csv
                    const std::size_t from = b * run_curve_bin;
                    const std::size_t to = from + run_curve_bin < trials ? from + run_curve_bin : trials;
                    std::uint64_t sum = 0;
                    for (std::size_t t = from; t < to; ++t) sum += r[t];
                    append_fixed8(out, static_cast<double>(sum) / reward_quantum / static_cast<double>(to - from));
                }
                out += "\n";
            }
        }
    }
    return write_file_atomic(path, out, error);
}

}  // namespace srl::host
