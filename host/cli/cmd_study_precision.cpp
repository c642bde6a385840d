// SPDX-License-Identifier: MIT
// `srl study precision`: how many bits a stochastic synapse needs (docs/STUDIES.md,
// "Precision"; the engine is host/experiment's precision.hpp, the statistics precision.py).
//
// The double pass (every data set and run) gives the reference and the measured ranges; the
// quantized pass (every format, data set and run) uses them. Each task is a part file in
// DIR/parts/, written atomically as it completes, so an interrupted study resumes; --shard I/N
// computes the double pass and the slice I of the quantized pass, and a last run with --from
// naming the shards' folders finds every part and writes the outputs. The output folder is
// locked while the command writes into it; manifest.json is removed first and written last.
#include "commands.hpp"
#include "lock.hpp"
#include "options.hpp"
#include "run_common.hpp"

#include <srl/host/experiment.hpp>
#include <srl/host/files.hpp>
#include <srl/host/pool.hpp>
#include <srl/host/precision.hpp>
#include <srl/version.hpp>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <atomic>
#include <charconv>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <iostream>
#include <map>
#include <memory>
#include <new>
#include <optional>
#include <string>
#include <string_view>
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
using host::PrecisionConfig;
using host::PrecisionResult;
using host::PrecisionTask;

constexpr double min_margin = 0.125, max_margin = 1024.0;

constexpr ReportScript precision_report{"precision.py", "SRL_PRECISION_SCRIPT",
                                        "the report (precision.md, precision.csv, figures)",
                                        "runs.csv, splits.csv and manifest.json"};

struct PrecisionOptions {
    std::size_t runs = 50;
    std::size_t trials = 20000;
    std::size_t threads = 0;
    std::uint64_t seed = 1;
    std::string bits = "8-16";
    std::string margin = "1";
    std::string int_bits;
    std::string shard = "0/1";
    std::string out;
    std::vector<std::string> from;
    bool no_report = false;
    bool no_figures = false;
};

// "8-16", "8,10,12", "8-12,16": total bits in [min_total_bits, max_total_bits], as a sorted set.
bool parse_bits(const std::string& text, std::vector<int>& bits, std::string& error) {
    bits.clear();
    const std::string range = std::to_string(host::min_total_bits) + ".." + std::to_string(host::max_total_bits);
    auto number = [&](std::string_view t, int& v) {
        std::uint64_t u = 0;
        if (!parse_u64(t, u) || u < static_cast<std::uint64_t>(host::min_total_bits) ||
            u > static_cast<std::uint64_t>(host::max_total_bits))
            return false;
        v = static_cast<int>(u);
        return true;
    };
    std::string_view rest(text);
    while (true) {
        const std::size_t comma = rest.find(',');
        const std::string_view item = rest.substr(0, comma);
        const std::size_t dash = item.find('-');
        int lo = 0, hi = 0;
        if (dash == std::string_view::npos ? !number(item, lo) : (!number(item.substr(0, dash), lo) ||
                                                                   !number(item.substr(dash + 1), hi) || hi < lo)) {
            error = "--bits '" + text + "': expected total bits in " + range +
                    " as a list of numbers and ranges, e.g. 8-16 or 8,10,12,14,16";
            return false;
        }
        if (dash == std::string_view::npos) hi = lo;
        for (int b = lo; b <= hi; ++b) bits.push_back(b);
        if (comma == std::string_view::npos) break;
        rest.remove_prefix(comma + 1);
    }
    std::sort(bits.begin(), bits.end());
    bits.erase(std::unique(bits.begin(), bits.end()), bits.end());
    return true;
}

// A plain decimal number (digits, at most one point) in [min_margin, max_margin].
bool parse_margin(const std::string& text, double& margin) {
    if (text.empty() || text.find_first_not_of("0123456789.") != std::string::npos ||
        std::count(text.begin(), text.end(), '.') > 1 || text.front() == '.' || text.back() == '.')
        return false;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), margin);
    return ec == std::errc{} && end == text.data() + text.size() && margin >= min_margin && margin <= max_margin;
}

// "v=3,w=4": integer bits for some of v, w, sigma, eps (0..31), instead of the measured ones.
bool parse_int_bits(const std::string& text, std::array<int, host::quantity_count>& bits, std::string& error) {
    bits.fill(-1);
    if (text.empty()) return true;
    std::string_view rest(text);
    while (true) {
        const std::size_t comma = rest.find(',');
        const std::string_view item = rest.substr(0, comma);
        const std::size_t eq = item.find('=');
        std::uint64_t v = 0;
        std::size_t q = host::quantity_count;
        if (eq != std::string_view::npos)
            for (std::size_t i = 0; i < host::quantity_count; ++i)
                if (item.substr(0, eq) == host::quantity_names[i]) q = i;
        if (q == host::quantity_count || !parse_u64(item.substr(eq + 1), v) || v > 31 || bits[q] >= 0) {
            error = "--int-bits '" + text + "': expected QUANTITY=N pairs, each of v, w, sigma, eps at most once, N in "
                    "0..31, e.g. v=3,w=4,sigma=3,eps=3";
            return false;
        }
        bits[q] = static_cast<int>(v);
        if (comma == std::string_view::npos) break;
        rest.remove_prefix(comma + 1);
    }
    return true;
}

std::string task_label(const PrecisionTask& t) {
    return host::format_label(t.bits) + " " + std::string(host::to_string(t.dataset.arm)) + " " +
           std::string(host::to_string(t.dataset.shape)) + " run " + std::to_string(t.run);
}

std::size_t dataset_index(host::DataSetId d) {
    const auto all = host::all_datasets();
    for (std::size_t i = 0; i < all.size(); ++i)
        if (all[i].arm == d.arm && all[i].shape == d.shape) return i;
    return all.size();
}

// One pass: the tasks' parts are loaded from `dirs` (the output folder first), the missing ones
// computed on the workers and written into `parts`.
struct Pass {
    std::vector<std::optional<PrecisionResult>> results;
    std::size_t computed = 0;
    std::size_t threads = 0;
    double wall = 0;
};

int run_pass(const char* tool, const char* what, const std::vector<PrecisionTask>& tasks,
             const std::function<std::uint64_t(const PrecisionTask&)>& hash,
             const std::function<const host::Splits*(const PrecisionTask&)>& splits, const PrecisionConfig& config,
             const std::vector<fs::path>& dirs, const fs::path& parts, std::size_t threads, Pass& pass) {
    pass.results.assign(tasks.size(), std::nullopt);
    std::vector<std::size_t> todo;
    std::vector<std::string> blocked;
    std::size_t other_configuration = 0;
    for (std::size_t i = 0; i < tasks.size(); ++i) {
        const std::string name = host::precision_part_name(tasks[i].bits, tasks[i].dataset, tasks[i].run);
        std::string unusable;  // why the output folder's own part could not be used
        std::size_t unusable_elsewhere = 0;
        for (std::size_t k = 0; k < dirs.size(); ++k) {
            host::PrecisionPartRead r = host::read_precision_part((dirs[k] / "parts" / name).string(), hash(tasks[i]),
                                                                  tasks[i], config.trials);
            if (r.state == host::PartState::ok) {
                pass.results[i] = std::move(r.result);
                break;
            }
            if (r.state == host::PartState::missing) continue;
            if (k > 0) {
                ++unusable_elsewhere;  // another configuration's part, or damaged: not ours to fix
            } else if (r.state == host::PartState::blocked) {
                blocked.push_back(task_label(tasks[i]) + ": " + r.error);
            } else {
                unusable = r.error;
            }
        }
        if (pass.results[i]) continue;
        if (!unusable.empty()) std::cerr << tool << ": note: recomputing " << task_label(tasks[i]) << ": " << unusable << '\n';
        other_configuration += unusable_elsewhere;
        todo.push_back(i);
    }
    if (!blocked.empty()) {
        for (const std::string& b : blocked) std::cerr << tool << ": error: " << b << '\n';
        return exit_failure;
    }
    if (other_configuration > 0)
        std::cerr << tool << ": note: " << what << ": " << other_configuration
                  << " parts in the --from folders are of another configuration (or damaged) and were not used\n";
    const std::size_t already = tasks.size() - todo.size();
    if (already > 0 && !todo.empty())
        std::cerr << tool << ": " << what << ": resuming: " << already << " of " << tasks.size() << " runs already done\n";
    host::BackgroundWriter writer;
    // Each pool task is a batch of runs of one format and network shape, computed in lockstep
    // (host::run_precision_tasks: every run's results are those of its own Agent); one part per run.
    const std::vector<std::vector<std::size_t>> batches = host::precision_batches(tasks, todo);
    std::atomic<std::size_t> runs_done{0};
    const auto label = [&](std::size_t n) { return batch_label(task_label(tasks[batches[n].front()]), batches[n].size()); };
    host::TaskPool pool(
        batches.size(),
        [&](std::size_t n, std::string& why) {
            const std::vector<std::size_t>& b = batches[n];
            std::vector<PrecisionTask> batch;
            std::vector<const host::Splits*> batch_splits;
            for (const std::size_t i : b) {
                batch.push_back(tasks[i]);
                batch_splits.push_back(splits(tasks[i]));
            }
            auto r = host::run_precision_tasks(config, batch, batch_splits, &why);
            if (!r) return false;
            for (std::size_t k = 0; k < b.size(); ++k) {
                const PrecisionTask& t = tasks[b[k]];
                if (!writer.put((parts / host::precision_part_name(t.bits, t.dataset, t.run)).string(),
                                host::encode_precision_part(hash(t), (*r)[k]))) {
                    why = "not written: " + writer.error();
                    return false;
                }
                pass.results[b[k]] = std::move((*r)[k]);
                ++runs_done;
            }
            return true;
        },
        label);
    const PoolRun ran = run_pool(tool, pool, writer, threads, batches.size(), tasks.size(), already,
                                 config.trials * srl::learner_count, parts.string(), label,
                                 [&] { return runs_done.load(); });
    const std::size_t done = already + writer.written();
    pass.computed = writer.written();
    pass.threads = ran.threads_started;
    pass.wall = ran.wall_seconds;
    if (writer.failed() || pool.failed()) {
        std::cerr << tool << ": error: " << (writer.failed() ? writer.error() : pool.error()) << "; the completed runs are kept in "
                  << parts.string() << '\n';
        return exit_failure;
    }
    if (done < tasks.size()) {
        std::cerr << tool << ": interrupted: " << what << ": " << done << " of " << tasks.size()
                  << " runs are complete in " << parts.string() << "; run the same command again to resume\n";
        return exit_interrupted;
    }
    return exit_ok;
}

int run_study_precision(const PrecisionOptions& o) {
    const char* tool = "srl study precision";
    std::size_t shard = 0, shards = 1;
    std::string error;
    PrecisionConfig config;
    config.runs = o.runs;
    config.trials = o.trials;
    config.seed = o.seed;
    if (!parse_shard(o.shard, shard, shards, error) || !parse_bits(o.bits, config.bits, error) ||
        !parse_int_bits(o.int_bits, config.int_bits, error)) {
        std::cerr << tool << ": error: " << error << '\n';
        return exit_usage;
    }
    if (!parse_margin(o.margin, config.margin)) {
        std::cerr << tool << ": error: --margin '" << o.margin << "': expected a plain decimal number in " << min_margin
                  << ".." << max_margin << ", e.g. 1, 2 or 0.5\n";
        return exit_usage;
    }
    std::vector<fs::path> dirs = {fs::path(o.out)};
    for (const std::string& d : o.from) {
        if (const auto holder = lock_holder(d)) {
            std::cerr << tool << ": error: --from '" << d << "' is in use by " << *holder << "; wait for it to finish\n";
            return exit_failure;
        }
        dirs.emplace_back(d);
    }
    const fs::path out(o.out);
    const fs::path parts = out / "parts";
    DirLock lock;
    if (!prepare_output(tool, out, lock) || !prepare_parts(tool, parts) || !retire_manifest(tool, out))
        return exit_failure;
    std::size_t threads = o.threads ? o.threads : std::thread::hardware_concurrency();
    if (threads == 0) threads = 1;
    const std::string started = utc_now();

    // The double pass: the reference and the ranges.
    std::vector<PrecisionTask> reference;
    for (const host::TaskId& t : host::grid(config.runs)) reference.push_back({host::double_bits, t.dataset, t.run});
    const std::uint64_t double_hash = host::precision_hash(config, host::double_bits, nullptr);
    Pass first;
    int rc = run_pass(
        tool, "double pass", reference, [&](const PrecisionTask&) { return double_hash; },
        [](const PrecisionTask&) -> const host::Splits* { return nullptr; }, config, dirs, parts, threads, first);
    if (rc != exit_ok) return rc;

    // The formats of every data set, from the ranges of its double runs.
    const auto datasets = host::all_datasets();
    std::vector<host::Ranges> ranges(datasets.size());
    for (std::size_t d = 0; d < datasets.size(); ++d) {
        std::vector<const PrecisionResult*> runs;
        for (const auto& r : first.results)
            if (dataset_index(r->dataset) == d) runs.push_back(&*r);
        ranges[d] = host::ranges_of(runs);
    }
    std::map<std::pair<int, std::size_t>, host::Splits> splits;
    std::map<std::pair<int, std::size_t>, std::uint64_t> hashes;
    for (const int b : config.bits)
        for (std::size_t d = 0; d < datasets.size(); ++d) {
            splits[{b, d}] = host::splits_for(ranges[d], b, config);
            hashes[{b, d}] = host::precision_hash(config, b, &splits[{b, d}]);
        }

    // The quantized pass, sliced for --shard.
    const std::vector<PrecisionTask> all = host::precision_grid(config.bits, config.runs);
    std::vector<PrecisionTask> mine;
    for (std::size_t t = 0; t < all.size(); ++t)
        if (t % shards == shard) mine.push_back(all[t]);
    Pass second;
    rc = run_pass(
        tool, "quantized pass", mine, [&](const PrecisionTask& t) { return hashes.at({t.bits, dataset_index(t.dataset)}); },
        [&](const PrecisionTask& t) -> const host::Splits* { return &splits.at({t.bits, dataset_index(t.dataset)}); },
        config, dirs, parts, threads, second);
    if (rc != exit_ok) return rc;

    const std::size_t computed = first.computed + second.computed;
    const double wall = first.wall + second.wall;
    const std::size_t fresh_trials = computed * config.trials * srl::learner_count;
    json manifest{{"tool", tool},
                  {"version", srl::version::string},
                  {"git_revision", SRL_GIT_REVISION},
                  {"source_hash", host::source_hash()},
                  {"config", {{"runs", config.runs}, {"trials", config.trials}, {"seed", config.seed},
                              {"bits", config.bits}, {"margin", config.margin}}}};
    for (std::size_t q = 0; q < host::quantity_count; ++q)
        if (config.int_bits[q] >= 0) manifest["config"]["int_bits"][host::quantity_names[q]] = config.int_bits[q];
    const std::size_t started_threads = std::max(first.threads, second.threads);
    manifest["options"] = {{"threads", started_threads ? started_threads : threads},
                           {"shard", o.shard},
                           {"from", o.from},
                           {"report", !o.no_report},
                           {"figures", !o.no_figures}};
    manifest["start_time"] = started;
    manifest["shards"] = json::array({{{"index", shard}, {"count", shards}, {"tasks", mine.size()}, {"complete", true}}});
    manifest["benchmark"] = {{"wall_seconds", wall},
                             {"trials_computed", fresh_trials},
                             {"trials_per_second", wall > 0 ? static_cast<double>(fresh_trials) / wall : 0.0}};
    std::printf("benchmark: %zu trials (%zu learner runs of %zu trials) in %.2f s wall: %.3g trials/s\n", fresh_trials,
                computed * srl::learner_count, config.trials, wall,
                wall > 0 ? static_cast<double>(fresh_trials) / wall : 0.0);
    if (shards > 1) {
        manifest["end_time"] = utc_now();
        if (!host::write_file_atomic((out / "manifest.json").string(), manifest.dump(2) + "\n", &error)) {
            std::cerr << tool << ": error: " << error << '\n';
            return exit_failure;
        }
        std::printf("shard %zu/%zu complete (%zu quantized runs) in %s; when every shard is done, write the outputs with "
                    "the same options and --from for each shard folder, without --shard\n",
                    shard, shards, mine.size(), out.string().c_str());
        return exit_ok;
    }

    std::vector<const PrecisionResult*> results;
    for (const auto& r : first.results) results.push_back(&*r);
    for (const auto& r : second.results) results.push_back(&*r);
    try {
        if (!host::write_precision_runs_csv((out / "runs.csv").string(), results, &error) ||
            !host::write_precision_splits_csv((out / "splits.csv").string(),
                                              std::vector<host::DataSetId>(datasets.begin(), datasets.end()), ranges,
                                              config, &error)) {
            std::cerr << tool << ": error: " << error << '\n';
            return exit_failure;
        }
    } catch (const std::bad_alloc&) {
        std::cerr << tool << ": error: out of memory writing runs.csv and splits.csv\n";
        return exit_failure;
    }
    if (!write_manifest(tool, out, std::move(manifest), {"runs.csv", "splits.csv"})) return exit_failure;
    rc = o.no_report ? exit_ok : run_report(tool, precision_report, out, !o.no_figures);
    if (rc == exit_ok)
        std::printf("results in %s: runs.csv splits.csv manifest.json%s\n", out.string().c_str(),
                    o.no_report ? "" : (o.no_figures ? " precision.md precision.csv answer.csv" : " precision.md precision.csv answer.csv precision-*.png"));
    return rc;
}

}  // namespace

void add_study_precision(CLI::App& study) {
    auto o = std::make_shared<PrecisionOptions>();
    CLI::App* cmd = study.add_subcommand(
        "precision",
        "How many bits a stochastic synapse needs: every learner on the paper's protocol in double and with v, w, "
        "sigma and eps stored in fixed formats of --bits total bits (integer bits per quantity from the ranges the "
        "double runs reach); writes runs.csv, splits.csv, manifest.json and the report (precision.md, precision.csv, "
        "figures) to --out (resumable; --shard and --from for clusters). Exit status: 0 done, 1 failure, 2 bad "
        "command line, 130 interrupted.");
    cmd->add_option("--runs", o->runs, "independent runs per data set and learner")
        ->check(integer_in(1, max_runs))
        ->capture_default_str();
    cmd->add_option("--trials", o->trials, "trials per run (the change is at the half)")
        ->check(integer_in(min_trials, max_trials))
        ->capture_default_str();
    cmd->add_option("--bits", o->bits,
                    "total bits of the formats (sign included), numbers and ranges in " +
                        std::to_string(host::min_total_bits) + ".." + std::to_string(host::max_total_bits) +
                        ", e.g. 8-16 or 8,10,12; double is always the reference")
        ->capture_default_str();
    cmd->add_option("--margin", o->margin,
                    "the integer bits of a quantity hold MARGIN times the largest |value| the double runs reach (0.125..1024; "
                    "below 1, larger values saturate)")
        ->capture_default_str();
    cmd->add_option("--int-bits", o->int_bits,
                    "integer bits given for some quantities instead of measured, e.g. v=3,w=4,sigma=3,eps=3 (the "
                    "layout of the core's q4_12 at --bits 16)");
    cmd->add_option("--threads", o->threads,
                    "worker threads, at most " + std::to_string(max_threads) +
                        " (0: one per core); results do not depend on it")
        ->check(integer_in(0, max_threads))
        ->capture_default_str();
    cmd->add_option("--seed", o->seed, "master seed of data sets and agents (unsigned 64-bit)")
        ->check(any_u64())
        ->capture_default_str();
    cmd->add_option("--shard", o->shard,
                    "I/N: compute the double pass and only the slice I of the quantized runs (then --from)")
        ->capture_default_str();
    cmd->add_option("--from", o->from,
                    "a finished shard's --out folder whose parts are used (repeatable); no part is computed twice")
        ->check(CLI::ExistingDirectory);
    cmd->add_option("--out", o->out, "output folder (created; completed runs in it are reused; locked while running)")
        ->required()
        ->check(non_empty_path);
    cmd->add_flag("--no-report", o->no_report, "skip precision.md, precision.csv and the figures (no Python needed)");
    cmd->add_flag("--no-figures", o->no_figures, "write precision.md and precision.csv but no figures");
    cmd->callback([o] {
        const int rc = run_study_precision(*o);
        if (rc != 0) throw CLI::RuntimeError(rc);
    });
}

}  // namespace srl::cli
