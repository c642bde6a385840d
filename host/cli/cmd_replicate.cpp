// SPDX-License-Identifier: MIT
// `srl replicate` runs the paper's experiment grid; `srl merge` combines shards.
//
// Both end in the same finalize(): results are part files (one per data set and
// run, written atomically as each completes), so an interrupted run resumes
// from what is on disk, shards merge into byte-identical outputs, and the
// output never depends on the thread count. The output folder is locked while a
// command writes into it; manifest.json is removed first and written last, after
// the files it lists with their SHA-256, so it never vouches for older outputs.
#include "commands.hpp"
#include "grid.hpp"
#include "lock.hpp"
#include "options.hpp"
#include "run_common.hpp"

#include <srl/host/experiment.hpp>
#include <srl/host/files.hpp>
#include <srl/host/pool.hpp>
#include <srl/version.hpp>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <mutex>
#include <new>
#include <optional>
#include <string>
#include <system_error>
#include <thread>
#include <vector>

#ifndef SRL_GIT_REVISION
#define SRL_GIT_REVISION ""
#endif

namespace srl::cli {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;
using host::ExperimentConfig;
using host::TaskId;
using host::TaskResult;


// The report of an srl replicate folder.
constexpr ReportScript replicate_report{"report.py", "SRL_REPORT_SCRIPT", "the report (table1.md, stats.md, figures)",
                                        "runs.csv, curves.csv and manifest.json"};
// The report of an srl study folder: study.py <study> (ablation, hybrid).
constexpr ReportScript study_report{"study.py", "SRL_STUDY_SCRIPT", "the study's report (its .md, CSVs and figures)",
                                    "runs.csv, curves.csv and manifest.json"};

struct ReplicateOptions : GridOptions {
    std::string learners;  // --learners; empty: the paper's six
    std::uint64_t switch_at = srl::default_switch_at;
};

// The configuration; "learners" only when it is not the paper's six (the default), "switch_at"
// only when a hybrid schedule is among them (a hybrid named slug@N keeps its own N).
json config_json(const ExperimentConfig& c, std::size_t runs) {
    json j{{"trials", c.trials}, {"seed", c.seed}, {"scalar", c.scalar}, {"runs", runs}};
    if (!host::is_paper_set(c.learners)) {
        j["learners"] = host::learner_labels(c);
        for (const host::LearnerChoice& l : c.learners)
            if (host::host_learner(l.id).hybrid() && l.label.find('@') == std::string::npos) j["switch_at"] = l.switch_at;
    }
    return j;
}

// The report's files, for the closing line: " table1.md stats.md figure1-*.png ...".
std::string report_files(const std::string& study, bool report, bool figures) {
    if (!report) return "";
    if (!study.empty()) return " " + study + ".md " + study + "-*.csv" + (figures ? " " + study + "-*.png" : "");
    return figures ? " table1.md stats.md figure1-*.png figure2-*.png" : " table1.md stats.md";
}

// Writes runs.csv, curves.csv and run_curves.csv from a complete grid, then manifest.json (with their SHA-256),
// then the report (table1.md, stats.md, figures; or a study's), which reads the manifest.
// `results`: every task's windows (their rewards are in `sums`).
int finalize(const char* tool, const fs::path& out, const ExperimentConfig& config,
             const std::vector<TaskResult>& results, const host::CurveSums& sums, json manifest, bool report,
             bool figures, const std::string& study) {
    std::string error;
    const std::vector<std::string> labels = host::learner_labels(config);
    // each file read back for the manifest's SHA-256 by the thread that wrote it
    json described = json::object();
    const auto write_and_describe = [&](const char* name, const auto& write, json& entry, std::string& why) {
        if (!write((out / name).string(), &why)) return false;
        if (describe_output(out / name, entry, why)) return true;
        why = "reading back " + why;
        return false;
    };
    try {
        // curves.csv, the largest, on a thread of its own beside the other two
        std::string curves_error;
        json curves_entry;
        bool curves_ok = false;
        bool curves_memory = false;
        std::thread curves([&] {
            try {
                curves_ok = write_and_describe(
                    "curves.csv",
                    [&](const std::string& path, std::string* why) {
                        return host::write_curves_csv(path, labels, sums, why);
                    },
                    curves_entry, curves_error);
            } catch (const std::bad_alloc&) {
                curves_memory = true;
            }
        });
        bool ok = false;
        try {
            ok = write_and_describe(
                     "runs.csv",
                     [&](const std::string& path, std::string* why) {
                         return host::write_runs_csv(path, labels, results, why);
                     },
                     described["runs.csv"], error) &&
                 write_and_describe(
                     "run_curves.csv",
                     [&](const std::string& path, std::string* why) {
                         return host::write_run_curves_csv(path, labels, sums, why);
                     },
                     described["run_curves.csv"], error);
        } catch (...) {
            curves.join();
            throw;
        }
        curves.join();
        if (curves_memory) throw std::bad_alloc();
        if (!ok || !curves_ok) {
            std::cerr << tool << ": error: " << (ok ? curves_error : error) << '\n';
            return exit_failure;
        }
        described["curves.csv"] = std::move(curves_entry);
    } catch (const std::system_error& e) {  // no thread for curves.csv
        std::cerr << tool << ": error: cannot start a thread to write curves.csv: " << e.what() << '\n';
        return exit_failure;
    } catch (const std::bad_alloc&) {
        std::cerr << tool << ": error: out of memory writing runs.csv, curves.csv and run_curves.csv of " << results.size()
                  << " runs of " << config.trials << " trials\n";
        return exit_failure;
    }
    if (!write_manifest(tool, out, std::move(manifest), {"runs.csv", "curves.csv", "run_curves.csv"},
                        std::move(described)))
        return exit_failure;
    if (!report) return exit_ok;
    return study.empty() ? run_report(tool, replicate_report, out, figures)
                         : run_report(tool, study_report, out, figures, study);
}

// What load_parts found.
struct PartsFound {
    std::vector<std::size_t> missing;       // tasks with no usable part: to compute
    std::vector<std::string> invalid;       // why a part was not usable (corrupt, truncated, ...)
    std::vector<std::string> blocked;       // a part name taken by a folder or an unreadable file
};

// Adds a task's rewards to the curves' sums and drops them (the task keeps its windows): the
// grid's rewards are not all kept until the end. False for a task added before.
bool add_rewards(host::CurveSums& sums, TaskResult& task) {
    if (!sums.add(task)) return false;
    for (host::LearnerResult& l : task.learners) std::vector<std::uint32_t>().swap(l.rewards);
    return true;
}

// Loads the part of every task that has a valid one under `dirs`, its rewards into `sums`.
PartsFound load_parts(const std::vector<fs::path>& dirs, const std::vector<TaskId>& tasks, std::uint64_t hash,
                      std::size_t trials, std::size_t learners, std::vector<std::optional<TaskResult>>& results,
                      host::CurveSums& sums) {
    PartsFound found;
    for (std::size_t i = 0; i < tasks.size(); ++i) {
        for (const fs::path& d : dirs) {
            const fs::path p = d / "parts" / host::part_name(tasks[i].dataset, tasks[i].run);
            host::PartRead r = host::read_part(p.string(), hash, trials, learners);
            if (r.state == host::PartState::missing) continue;
            if (r.state == host::PartState::ok &&
                (r.result->run != tasks[i].run || r.result->dataset.arm != tasks[i].dataset.arm ||
                 r.result->dataset.shape != tasks[i].dataset.shape)) {
                r.state = host::PartState::invalid;
                r.error = "'" + p.string() + "': holds another task";
            }
            if (r.state == host::PartState::ok && !add_rewards(sums, *r.result)) {
                r.state = host::PartState::invalid;
                r.error = "'" + p.string() + "': the same task as a part loaded before";
            }
            if (r.state == host::PartState::ok) {
                results[i] = std::move(r.result);
                break;
            }
            (r.state == host::PartState::blocked ? found.blocked : found.invalid)
                .push_back(host::task_name(tasks[i]) + ": " + r.error);
        }
        if (!results[i]) found.missing.push_back(i);
    }
    return found;
}

json base_manifest(const char* tool, const ExperimentConfig& config, std::size_t runs, const std::string& study) {
    json m{{"tool", tool},
           {"version", srl::version::string},
           {"git_revision", SRL_GIT_REVISION},
           {"source_hash", host::source_hash()},
           {"config", config_json(config, runs)}};
    if (!study.empty()) {
        m["study"] = study;
        m["default_switch_at"] = srl::default_switch_at;  // the hybrid study's reference schedule
    }
    return m;
}

}  // namespace

// ---------------------------------------------------------------- the grid (srl replicate, srl study)
int run_grid(const char* tool, const GridOptions& o, const GridJob& job) {
    std::size_t shard = 0, shards = 1;
    std::string error;
    if (!parse_shard(o.shard, shard, shards, error)) {
        std::cerr << tool << ": error: " << error << '\n';
        return exit_usage;
    }
    if (!host::is_scalar(o.scalar)) {
        std::string known;
        for (const auto& s : host::scalar_names()) known += (known.empty() ? "" : ", ") + s;
        std::cerr << tool << ": error: --scalar '" << o.scalar << "' is not one of: " << known << '\n';
        return exit_usage;
    }
    const fs::path out(o.out);
    const fs::path parts = out / "parts";
    DirLock lock;
    if (!prepare_output(tool, out, lock)) return exit_failure;
    if (!prepare_parts(tool, parts) || !retire_manifest(tool, out)) return exit_failure;

    const ExperimentConfig config{o.trials, o.seed, o.scalar, job.learners};
    const std::size_t learner_total = config.learners.size();
    const std::uint64_t hash = host::config_hash(config);
    const std::vector<TaskId> all = host::grid(o.runs);
    const std::vector<TaskId> mine = host::shard_slice(all, shard, shards);
    const std::string started = utc_now();

    // resume: what a previous run of this command completed is on disk
    std::vector<std::optional<TaskResult>> results(mine.size());
    host::CurveSums sums(o.runs, o.trials, learner_total);
    std::mutex sums_mutex;
    const PartsFound found = load_parts({out}, mine, hash, o.trials, learner_total, results, sums);
    if (!found.blocked.empty()) {
        for (const std::string& b : found.blocked) std::cerr << tool << ": error: " << b << '\n';
        return exit_failure;
    }
    for (const std::string& why : found.invalid) std::cerr << tool << ": note: recomputing " << why << '\n';
    const std::vector<std::size_t>& todo = found.missing;
    const std::size_t already = mine.size() - todo.size();
    if (already > 0) std::cerr << tool << ": resuming: " << already << " of " << mine.size() << " runs already done\n";

    std::size_t threads = o.threads ? o.threads : std::thread::hardware_concurrency();
    if (threads == 0) threads = 1;
    // The workers compute; one writer thread puts each finished task's part on the disk
    // (fsync included) behind them.
    host::BackgroundWriter writer;
    // Each pool task is a batch of runs of one network shape, computed in lockstep
    // (host::run_tasks: every run's results are those of its own Agent).
    const std::vector<std::vector<std::size_t>> batches = host::batches(mine, todo);
    std::atomic<std::size_t> runs_done{0};
    const auto label = [&](std::size_t n) { return batch_label(host::task_name(mine[batches[n].front()]), batches[n].size()); };
    host::TaskPool pool(
        batches.size(),
        [&](std::size_t n, std::string& why) {
            const std::vector<std::size_t>& b = batches[n];
            std::vector<TaskId> tasks;
            for (const std::size_t i : b) tasks.push_back(mine[i]);
            auto r = host::run_tasks(config, tasks, &why);
            if (!r) return false;
            for (std::size_t k = 0; k < b.size(); ++k) {
                const std::size_t i = b[k];
                if (!writer.put((parts / host::part_name(mine[i].dataset, mine[i].run)).string(),
                                host::encode_part(hash, (*r)[k]))) {
                    why = "not written: " + writer.error();
                    return false;
                }
                {
                    const std::lock_guard<std::mutex> hold(sums_mutex);
                    if (!add_rewards(sums, (*r)[k])) {
                        why = "internal: " + host::task_name(mine[i]) + " computed twice";
                        return false;
                    }
                }
                results[i] = std::move((*r)[k]);
                ++runs_done;
            }
            return true;
        },
        label);

    const PoolRun ran = run_pool(tool, pool, writer, threads, batches.size(), mine.size(), already,
                                 o.trials * learner_total, parts.string(), label, [&] { return runs_done.load(); });
    const double wall = ran.wall_seconds;
    const std::size_t started_threads = ran.threads_started;
    const std::size_t done = already + writer.written();

    if (writer.failed() || pool.failed()) {
        std::cerr << tool << ": error: " << (writer.failed() ? writer.error() : pool.error()) << "; the " << done
                  << " completed runs are kept in " << parts.string() << '\n';
        return exit_failure;
    }
    if (done < mine.size()) {
        std::cerr << tool << ": interrupted: " << done << " of " << mine.size() << " runs are complete in "
                  << parts.string() << "; run the same command again to resume\n";
        return exit_interrupted;
    }

    const std::size_t fresh_trials = (mine.size() - already) * o.trials * learner_total;
    json manifest = base_manifest(tool, config, o.runs, job.study);
    manifest["options"] = {{"threads", started_threads ? started_threads : threads},
                           {"shard", o.shard},
                           {"report", !o.no_report},
                           {"figures", !o.no_figures}};
    manifest["start_time"] = started;
    manifest["end_time"] = utc_now();
    manifest["shards"] =
        json::array({{{"index", shard}, {"count", shards}, {"tasks", mine.size()}, {"complete", true}}});
    manifest["benchmark"] = {{"wall_seconds", wall},
                             {"trials_computed", fresh_trials},
                             {"trials_per_second", wall > 0 ? static_cast<double>(fresh_trials) / wall : 0.0}};
    std::printf("benchmark: %zu trials (%zu learner runs of %zu trials) in %.2f s wall on %zu threads: %.3g trials/s\n",
                fresh_trials, (mine.size() - already) * learner_total, o.trials, wall,
                started_threads ? started_threads : threads,
                wall > 0 ? static_cast<double>(fresh_trials) / wall : 0.0);
    if (shards > 1) {
        if (!host::write_file_atomic((out / "manifest.json").string(), manifest.dump(2) + "\n", &error)) {
            std::cerr << tool << ": error: " << error << '\n';
            return exit_failure;
        }
        std::printf("shard %zu/%zu complete (%zu runs) in %s; combine all shards with: srl merge --out DIR %s ...\n",
                    shard, shards, mine.size(), out.string().c_str(), out.string().c_str());
        return exit_ok;
    }
    std::vector<TaskResult> complete;
    complete.reserve(results.size());
    for (auto& r : results) complete.push_back(std::move(*r));
    const int rc =
        finalize(tool, out, config, complete, sums, manifest, !o.no_report, !o.no_figures, job.study);
    if (rc == exit_ok)
        std::printf("results in %s: runs.csv curves.csv run_curves.csv manifest.json%s\n", out.string().c_str(),
                    report_files(job.study, !o.no_report, !o.no_figures).c_str());
    return rc;
}

namespace {

// ---------------------------------------------------------------- srl replicate
int run_replicate(const ReplicateOptions& o) {
    const char* tool = "srl replicate";
    if (!host::is_scalar(o.scalar)) {
        std::string known;
        for (const auto& s : host::scalar_names()) known += (known.empty() ? "" : ", ") + s;
        std::cerr << tool << ": error: --scalar '" << o.scalar << "' is not one of: " << known << '\n';
        return exit_usage;
    }
    GridJob job;
    std::string error;
    if (!o.learners.empty() && !host::parse_learners(o.learners, o.switch_at, o.scalar, job.learners, error)) {
        std::cerr << tool << ": error: " << error << '\n';
        return exit_usage;
    }
    return run_grid(tool, o, job);
}

// ---------------------------------------------------------------- srl merge
struct MergeOptions {
    std::vector<std::string> dirs;
    std::string out;
    bool no_report = false;
    bool no_figures = false;
};

// config.<key>: a whole number in [lo, hi].
bool config_number(const json& config, const char* key, std::uint64_t lo, std::uint64_t hi, std::uint64_t& value,
                   std::string& error) {
    const std::string field = std::string("config.") + key;
    if (!config.contains(key)) {
        error = field + " is missing";
        return false;
    }
    const json& v = config[key];
    if (!v.is_number_unsigned() || v.get<std::uint64_t>() < lo || v.get<std::uint64_t>() > hi) {
        error = field + " is " + v.dump() + ", not a whole number in " + std::to_string(lo) + ".." + std::to_string(hi);
        return false;
    }
    value = v.get<std::uint64_t>();
    return true;
}

// The configuration of a shard's manifest, every field checked.
bool parse_config(const json& config, ExperimentConfig& c, std::size_t& runs, std::string& error) {
    if (!config.is_object()) {
        error = "config is not a JSON object";
        return false;
    }
    std::uint64_t trials = 0, r = 0;
    if (!config_number(config, "trials", min_trials, max_trials, trials, error) ||
        !config_number(config, "seed", 0, UINT64_MAX, c.seed, error) ||
        !config_number(config, "runs", 1, max_runs, r, error))
        return false;
    if (!config.contains("scalar") || !config["scalar"].is_string() ||
        !host::is_scalar(config["scalar"].get<std::string>())) {
        error = "config.scalar is " + (config.contains("scalar") ? config["scalar"].dump() : std::string("missing")) +
                ", not a scalar type of this srl";
        return false;
    }
    c.trials = static_cast<std::size_t>(trials);
    c.scalar = config["scalar"].get<std::string>();
    runs = static_cast<std::size_t>(r);
    // the learners: absent for the paper's six; a hybrid's switch trial in switch_at or slug@N
    std::uint64_t switch_at = srl::default_switch_at;
    if (config.contains("switch_at") && !config_number(config, "switch_at", 0, UINT64_MAX, switch_at, error))
        return false;
    if (config.contains("learners")) {
        const json& l = config["learners"];
        std::string list;
        bool strings = l.is_array() && !l.empty();
        for (const json& name : l) {
            strings = strings && name.is_string();
            if (strings) list += (list.empty() ? "" : ",") + name.get<std::string>();
        }
        std::string why;
        if (!strings) {
            error = "config.learners is " + l.dump() + ", not a non-empty list of learner names";
            return false;
        }
        if (!host::parse_learners(list, switch_at, c.scalar, c.learners, why)) {
            error = "config.learners: " + why;
            return false;
        }
    }
    return true;
}

int run_merge(const MergeOptions& o) {
    const char* tool = "srl merge";
    std::optional<json> config;
    std::string study;  // the study the shards belong to ("": a replication)
    json shards = json::array();
    std::vector<fs::path> dirs;
    for (const std::string& d : o.dirs) {
        const fs::path path = fs::path(d) / "manifest.json";
        if (const auto holder = lock_holder(d)) {
            std::cerr << tool << ": error: '" << d << "' is in use by " << *holder << "; wait for it to finish\n";
            return exit_failure;
        }
        std::string error;
        bool missing = false;
        const std::optional<json> m = read_manifest(path, error, missing);
        if (missing) {
            std::cerr << tool << ": error: '" << path.string() << "' is missing: is '" << d
                      << "' the --out folder of a finished srl replicate shard?\n";
            return exit_failure;
        }
        if (!m) {
            std::cerr << tool << ": error: " << error << '\n';
            return exit_failure;
        }
        if (!m->is_object() || !m->contains("config") || !m->contains("shards") || !(*m)["shards"].is_array()) {
            std::cerr << tool << ": error: '" << path.string() << "': not an srl replicate manifest (no config and shards)\n";
            return exit_failure;
        }
        ExperimentConfig c;
        std::size_t runs = 0;
        if (!parse_config((*m)["config"], c, runs, error)) {
            std::cerr << tool << ": error: '" << path.string() << "': " << error << '\n';
            return exit_failure;
        }
        if (config && *config != (*m)["config"]) {
            std::cerr << tool << ": error: '" << path.string() << "' has config " << (*m)["config"].dump()
                      << ", the first folder has " << config->dump() << '\n';
            return exit_failure;
        }
        if (m->contains("source_hash") && (*m)["source_hash"] != host::source_hash()) {
            std::cerr << tool << ": error: '" << path.string() << "': computed by other code (source hash "
                      << (*m)["source_hash"].dump() << ", this srl is \"" << host::source_hash()
                      << "\"): merge with the srl that computed the shards, or compute them again\n";
            return exit_failure;
        }
        const std::vector<std::string> bad = mismatched_outputs(d, *m);
        if (!bad.empty()) {
            std::cerr << tool << ": error: '" << bad.front() << "' does not match its SHA-256 in '" << path.string()
                      << "': the folder changed or was damaged after it was written\n";
            return exit_failure;
        }
        const std::string its_study = m->contains("study") && (*m)["study"].is_string() ? (*m)["study"].get<std::string>() : "";
        if (config && its_study != study) {
            std::cerr << tool << ": error: '" << path.string() << "' is " << (its_study.empty() ? "a replication" : "the study " + its_study)
                      << ", the first folder " << (study.empty() ? "a replication" : "the study " + study) << '\n';
            return exit_failure;
        }
        study = its_study;
        config = (*m)["config"];
        for (const auto& s : (*m)["shards"]) shards.push_back(s);
        dirs.emplace_back(d);
    }
    ExperimentConfig c;
    std::size_t runs = 0;
    std::string error;
    parse_config(*config, c, runs, error);  // checked above
    const std::vector<TaskId> all = host::grid(runs);
    std::vector<std::optional<TaskResult>> results(all.size());
    host::CurveSums sums(runs, c.trials, c.learners.size());
    const PartsFound found = load_parts(dirs, all, host::config_hash(c), c.trials, c.learners.size(), results, sums);
    if (!found.blocked.empty() || !found.invalid.empty()) {
        const auto& unusable = found.blocked.empty() ? found.invalid : found.blocked;
        for (std::size_t i = 0; i < unusable.size() && i < 3; ++i)
            std::cerr << tool << ": error: " << unusable[i] << '\n';
        if (unusable.size() > 3) std::cerr << tool << ": error: ... and " << unusable.size() - 3 << " more\n";
        std::cerr << tool << ": error: " << found.blocked.size() + found.invalid.size()
                  << " part files cannot be used: run srl replicate again with that shard's options in its folder "
                     "(it computes them again), then merge\n";
        return exit_failure;
    }
    if (!found.missing.empty()) {
        std::cerr << tool << ": error: " << found.missing.size() << " of " << all.size() << " runs are missing, e.g. "
                  << host::task_name(all[found.missing.front()]) << " (no part file in any folder); finish every shard first\n";
        return exit_failure;
    }
    const fs::path out(o.out);
    DirLock lock;
    if (!prepare_output(tool, out, lock) || !retire_manifest(tool, out)) return exit_failure;
    json manifest = base_manifest(tool, c, runs, study);
    manifest["config"] = *config;
    manifest["inputs"] = o.dirs;
    manifest["shards"] = shards;
    std::vector<TaskResult> complete;
    complete.reserve(results.size());
    for (auto& r : results) complete.push_back(std::move(*r));
    const int rc = finalize(tool, out, c, complete, sums, manifest, !o.no_report, !o.no_figures, study);
    if (rc == exit_ok) std::printf("merged %zu folders (%zu runs) into %s\n", dirs.size(), all.size(), out.string().c_str());
    return rc;
}

}  // namespace

void add_grid_options(CLI::App* cmd, GridOptions& o, const std::string& report) {
    cmd->add_option("--runs", o.runs, "independent runs per data set and learner")
        ->check(integer_in(1, max_runs))
        ->capture_default_str();
    cmd->add_option("--trials", o.trials, "trials per run (the change is at the half)")
        ->check(integer_in(min_trials, max_trials))
        ->capture_default_str();
    cmd->add_option("--threads", o.threads,
                    "worker threads, at most " + std::to_string(max_threads) +
                        " (0: one per core); results do not depend on it")
        ->check(integer_in(0, max_threads))
        ->capture_default_str();
    cmd->add_option("--seed", o.seed, "master seed of data sets and agents (unsigned 64-bit)")
        ->check(any_u64())
        ->capture_default_str();
    cmd->add_option("--shard", o.shard, "I/N: run only the deterministic 1/N slice I of the grid (srl merge later)")
        ->capture_default_str();
    cmd->add_option("--out", o.out, "output folder (created; completed runs in it are reused; locked while running)")
        ->required()
        ->check(non_empty_path);
    cmd->add_flag("--no-report", o.no_report, "skip " + report + " (no Python needed)");
    cmd->add_flag("--no-figures", o.no_figures, "write " + report + " but no figures");
}

void add_replicate_command(CLI::App& app) {
    auto o = std::make_shared<ReplicateOptions>();
    CLI::App* cmd = app.add_subcommand(
        "replicate",
        "Run the paper's experiment: " + std::to_string(srl::learner_count) + " learners (or --learners) x " +
            std::to_string(host::dataset_count) +
            " data sets x runs; writes runs.csv, curves.csv, run_curves.csv, manifest.json and the report (table1.md, stats.md, "
            "figures) to --out (resumable; --shard for clusters). Exit status: 0 done, 1 failure, 2 bad command "
            "line, 130 interrupted (Ctrl-C; a second Ctrl-C stops at once).");
    add_grid_options(cmd, *o, "table1.md, stats.md and the figures");
    std::string scalars;
    for (const auto& s : host::scalar_names()) scalars += (scalars.empty() ? "" : "|") + s;
    cmd->add_option("--scalar", o->scalar, "the learners' scalar type: " + scalars)->capture_default_str();
    std::string six;
    for (const host::LearnerChoice& l : host::paper_learners()) six += (six.empty() ? "" : ",") + l.label;
    cmd->add_option("--learners", o->learners,
                    "comma-separated learners to run, in the outputs' order (default: the paper's six, " + six +
                        "); also the 24 rule variants v-<n>-<w><s><g> (n s|u|n, w y|1, s a|q, g y|1; v-s-yay is "
                        "ssrl, v-s-1q1 reinforce-s) and the hybrid schedules hybrid-u2s, hybrid-n2s, reinforce-u2s, "
                        "reinforce-n2s (a hybrid also as <slug>@<switch trial>). The six corners run in every "
                        "scalar; the other variants and the hybrids are " +
                        (host::extra_learner_scalars().empty()
                             ? std::string("not built in this srl (the CMake option SRL_EXTRA_LEARNER_SCALARS is empty)")
                             : "built for --scalar " + host::extra_learner_scalars() + " only"))
        ->check(CLI::Validator(
            [](std::string& text) { return text.empty() ? std::string("must name at least one learner") : std::string(); },
            "LIST"));
    cmd->add_option("--switch-at", o->switch_at,
                    "the trial at which a hybrid schedule moves its noise to the synapses (0: from the start)")
        ->check(integer_in(0, max_trials))
        ->capture_default_str();
    cmd->callback([o] {
        const int rc = run_replicate(*o);
        if (rc != 0) throw CLI::RuntimeError(rc);
    });

    auto m = std::make_shared<MergeOptions>();
    CLI::App* merge = app.add_subcommand(
        "merge",
        "Combine the --out folders of srl replicate (or srl study) shards into the outputs of one unsharded run");
    merge->add_option("dirs", m->dirs, "shard output folders")->required()->check(CLI::ExistingDirectory);
    merge->add_option("--out", m->out, "where to write the merged outputs (locked while writing)")
        ->required()
        ->check(non_empty_path);
    merge->add_flag("--no-report", m->no_report, "skip table1.md, stats.md and the figures");
    merge->add_flag("--no-figures", m->no_figures, "write table1.md and stats.md but no figures");
    merge->callback([m] {
        const int rc = run_merge(*m);
        if (rc != 0) throw CLI::RuntimeError(rc);
    });
}

}  // namespace srl::cli
