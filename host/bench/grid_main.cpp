// SPDX-License-Identifier: MIT
// srl_bench_grid: the full default replication grid (2 arms x 3 shapes x 50 runs x 20,000
// trials x the six learners, double, seed 1) computed in memory as `srl replicate` computes it
// (host::batches, host::run_tasks: each learner's runs in lockstep on srl::Population, on the
// widest vector set of the CPU) and, in the same run, with one srl::Agent per run as before;
// the wall time of each on --threads threads (default 2), the median of --reps repetitions, their
// ratio, whether both give the same rewards, and the targets. Then the firmware's instructions
// per trial, read from docs/FOOTPRINT.md (measured there by host/scripts/footprint.sh under QEMU),
// beside their targets. No part files, no CSVs, no report: the computation alone. Figures only:
// nothing here passes or fails. Markdown on stdout.
#include "bench_timing.hpp"

#include <srl/host/dataset.hpp>
#include <srl/host/experiment.hpp>
#include <srl/host/simd.hpp>
#include <srl/learners.hpp>
#include <srl/reward.hpp>

#include <CLI/CLI.hpp>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>
#if defined(__GLIBC__)
#include <malloc.h>
#endif

#ifndef SRL_SOURCE_DIR
#define SRL_SOURCE_DIR "."
#endif

namespace {

using namespace srl;
using namespace srl::host;

// ------------------------------------------------------------------ one Agent per run
template <LearnerId L, std::size_t In, std::size_t H, std::size_t J>
void agent_rewards(const Dataset& data, std::uint64_t seed, std::vector<std::uint32_t>& out) {
    using A = AgentOf<L, double, In, H, J>;
    A agent(Params<double>{}, seed);
    typename A::state_type state{};
    typename A::action_type target{};
    out.resize(data.rows());
    for (std::size_t t = 0; t < data.rows(); ++t) {
        for (std::size_t i = 0; i < In; ++i) state[i] = data.input_row(t)[i];
        for (std::size_t j = 0; j < J; ++j) target[j] = data.target_row(t)[j];
        const auto& action = agent.act(state);
        const double r = reward(target, action);
        agent.learn(r);
        out[t] = static_cast<std::uint32_t>(std::lround(r * reward_quantum));
    }
}

/// The six learners over run `task` with single Agents.
TaskResult agent_task(const ExperimentConfig& config, const TaskId& task) {
    const Dataset data = generate(task.dataset.arm, task.dataset.shape, config.trials, config.seed, task.run);
    const std::uint64_t seed = agent_seed(config.seed, task.dataset, task.run);
    TaskResult r;
    r.dataset = task.dataset;
    r.run = task.run;
    r.learners.resize(learner_count);
    for_each_learner([&](auto id) {
        constexpr LearnerId L = decltype(id)::value;
        std::vector<std::uint32_t>& out = r.learners[static_cast<std::size_t>(L)].rewards;
        switch (task.dataset.shape) {
#define SRL_SHAPE(in, hidden, outputs) \
    case Shape::s##in##x##outputs: agent_rewards<L, in, hidden, outputs>(data, seed, out); break;
#include <srl/host/datasets.def>
        }
    });
    return r;
}

// ------------------------------------------------------------------ the grid on N threads
/// Runs work(i) for i < n on `threads` threads (an atomic counter hands out the items).
template <class Work> void parallel(std::size_t n, unsigned threads, Work&& work) {
    std::atomic<std::size_t> next{0};
    std::vector<std::thread> pool;
    for (unsigned t = 0; t < threads; ++t)
        pool.emplace_back([&] {
            for (std::size_t i = next++; i < n; i = next++) work(i);
        });
    for (std::thread& th : pool) th.join();
}

struct GridRun {
    double seconds = 0;
    std::vector<TaskResult> results;  // in grid order
};

GridRun population_grid(const ExperimentConfig& config, const std::vector<TaskId>& tasks, unsigned threads) {
    std::vector<std::size_t> all(tasks.size());
    for (std::size_t i = 0; i < all.size(); ++i) all[i] = i;
    const std::vector<std::vector<std::size_t>> b = batches(tasks, all);
    GridRun g;
    g.results.resize(tasks.size());
    const auto t0 = std::chrono::steady_clock::now();
    parallel(b.size(), threads, [&](std::size_t n) {
        std::vector<TaskId> mine;
        for (const std::size_t i : b[n]) mine.push_back(tasks[i]);
        std::string error;
        std::optional<std::vector<TaskResult>> r = run_tasks(config, mine, &error);
        if (!r) {
            std::fprintf(stderr, "srl_bench_grid: %s\n", error.c_str());
            std::exit(1);
        }
        for (std::size_t k = 0; k < b[n].size(); ++k) g.results[b[n][k]] = std::move((*r)[k]);
    });
    g.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return g;
}

GridRun agent_grid(const ExperimentConfig& config, const std::vector<TaskId>& tasks, unsigned threads) {
    GridRun g;
    g.results.resize(tasks.size());
    const auto t0 = std::chrono::steady_clock::now();
    parallel(tasks.size(), threads, [&](std::size_t i) { g.results[i] = agent_task(config, tasks[i]); });
    g.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return g;
}

bool same_rewards(const std::vector<TaskResult>& a, const std::vector<TaskResult>& b) {
    if (a.size() != b.size()) return false;
    for (std::size_t i = 0; i < a.size(); ++i)
        for (std::size_t l = 0; l < learner_count; ++l)
            if (a[i].learners[l].rewards != b[i].learners[l].rewards) return false;
    return true;
}

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    const std::size_t n = v.size();
    return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// ------------------------------------------------------------------ FOOTPRINT.md
/// The instr/trial column of FOOTPRINT.md's first table ("SSRL 6x6 on every target") in the
/// row of `target` and `scalar`, or "" when the file or the row is missing.
std::string footprint_instructions(const std::string& path, const std::string& target, const std::string& scalar) {
    std::ifstream in(path);
    std::string line;
    bool in_table = false;
    while (std::getline(in, line)) {
        if (line.rfind("## ", 0) == 0) {
            if (in_table) break;
            in_table = line.find("SSRL 6x6 on every target") != std::string::npos;
            continue;
        }
        if (!in_table || line.rfind("| ", 0) != 0) continue;
        std::vector<std::string> cells;
        std::stringstream ss(line.substr(1));
        std::string cell;
        while (std::getline(ss, cell, '|')) {
            const auto b = cell.find_first_not_of(' ');
            const auto e = cell.find_last_not_of(' ');
            cells.push_back(b == std::string::npos ? "" : cell.substr(b, e - b + 1));
        }
        // target | scalar | flash | static RAM | Agent | Snapshot | stack app | stack trial | instr/trial | ...
        if (cells.size() > 8 && cells[0] == target && cells[1].rfind(scalar, 0) == 0) return cells[8];
    }
    return "";
}

long as_number(const std::string& s) {
    std::string digits;
    for (const char c : s)
        if (c >= '0' && c <= '9') digits += c;
    return digits.empty() ? -1 : std::stol(digits);
}

}  // namespace

int main(int argc, char** argv) {
    CLI::App app{"srl_bench_grid: the default replication grid on srl::Population and on single Agents, and the targets"};
    unsigned threads = 2;
    int reps = 3;
    std::size_t runs = 50;
    std::size_t trials = 20000;
    std::string footprint = std::string(SRL_SOURCE_DIR) + "/docs/FOOTPRINT.md";
    app.add_option("--threads", threads, "worker threads (the target is for 2)")->check(CLI::Range(1U, 1024U));
    app.add_option("--reps", reps, "repetitions of each grid (the median is printed)")->check(CLI::Range(1, 100));
    app.add_option("--runs", runs, "runs per data set")->check(CLI::Range(std::size_t{1}, std::size_t{100000}));
    app.add_option("--trials", trials, "trials per run")->check(CLI::Range(std::size_t{2}, std::size_t{100000000}));
    app.add_option("--footprint", footprint, "docs/FOOTPRINT.md, for the firmware's counts");
    CLI11_PARSE(app, argc, argv);
#if defined(__GLIBC__)
    // the large buffers from the heap, as the srl tool takes them (host/cli/main.cpp)
    mallopt(M_MMAP_THRESHOLD, 256 << 20);
    mallopt(M_TRIM_THRESHOLD, 512 << 20);
#endif

    const ExperimentConfig config{trials, 1, "double", paper_learners()};
    const std::vector<TaskId> tasks = grid(runs);
    const std::string load_start = srl::bench::load_average();
    std::vector<double> pop_s, agent_s;
    bool same = true;
    for (int r = 0; r < reps; ++r) {
        GridRun p = population_grid(config, tasks, threads);
        GridRun a = agent_grid(config, tasks, threads);
        pop_s.push_back(p.seconds);
        agent_s.push_back(a.seconds);
        same = same && same_rewards(p.results, a.results);
        std::fprintf(stderr, ".");
    }
    std::fprintf(stderr, "\n");
    const double pop = median(pop_s), agent = median(agent_s);
    const bool full_default = runs == 50 && trials == 20000;

    std::printf("#### srl_bench_grid\n\n");
    std::printf("- machine: %s, %ld cores available; load average at start %s, at end %s\n",
                srl::bench::first_line_with("/proc/cpuinfo", "model name").c_str(), srl::bench::cores_available(),
                load_start.c_str(), srl::bench::load_average().c_str());
    std::printf("- grid: 2 arms x 3 shapes x %zu runs x %zu trials x 6 learners = %.4g trials, double, seed 1; %u threads; "
                "median of %d repetitions (wall time); instruction set of the Population: %s\n\n",
                runs, trials, static_cast<double>(tasks.size() * trials * learner_count), threads, reps,
                srl::host::simd::name(srl::host::simd::selected()));
    std::printf("| grid | wall (s), median | fastest | slowest | target |\n|---|---:|---:|---:|---|\n");
    const auto minmax_p = std::minmax_element(pop_s.begin(), pop_s.end());
    const auto minmax_a = std::minmax_element(agent_s.begin(), agent_s.end());
    std::printf("| srl::Population, as srl replicate computes it | %.2f | %.2f | %.2f | %s |\n", pop, *minmax_p.first,
                *minmax_p.second,
                full_default && threads == 2 ? (pop <= 2.0 ? "<= 2 s on 2 cores: met" : "<= 2 s on 2 cores: missed")
                                             : "(<= 2 s for the default grid on 2 threads)");
    std::printf("| one srl::Agent per run | %.2f | %.2f | %.2f | |\n\n", agent, *minmax_a.first, *minmax_a.second);
    std::printf("Speed-up of the Population over the Agents in this run: %.2fx. Same rewards in every trial of every run: %s.\n\n",
                pop > 0 ? agent / pop : 0.0, same ? "yes" : "NO");

    std::printf("On target (instructions per 6x6 SSRL trial, -Os, QEMU -icount; from %s, "
                "regenerated by `bash host/scripts/footprint.sh`):\n\n",
                footprint.c_str());
    std::printf("| target | scalar | instructions per trial | target |\n|---|---|---:|---|\n");
    const struct {
        const char* target;
        const char* scalar;
        long limit;
    } rows[] = {{"Cortex-M4F", "float", 3000}, {"Cortex-M0", "q4_12", 10000}};
    for (const auto& row : rows) {
        const std::string n = footprint_instructions(footprint, row.target, row.scalar);
        const long v = as_number(n);
        std::printf("| %s | %s | %s | <= %ld: %s |\n", row.target, row.scalar, n.empty() ? "(not found)" : n.c_str(),
                    row.limit, v < 0 ? "unknown" : (v <= row.limit ? "met" : "missed"));
    }
    return 0;
}
