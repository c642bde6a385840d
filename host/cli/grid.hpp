// SPDX-License-Identifier: MIT
// The grid machinery behind `srl replicate`, `srl merge` and `srl study`: a set of learners x
// every data set x runs, computed into part files (resumable, shardable, merged byte for byte),
// then runs.csv, curves.csv, run_curves.csv, manifest.json and a report drawn by Python
// (report.py for a replication, study.py for a study). Implemented in cmd_replicate.cpp, on the
// folder, worker and report machinery of run_common.hpp (the options' limits are there too).
#pragma once

#include "run_common.hpp"

#include <srl/agent.hpp>
#include <srl/host/experiment.hpp>

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace CLI {
class App;
}

namespace srl::cli {

/// The options every grid command shares (add_grid_options) and replicate's own.
struct GridOptions {
    std::size_t runs = 50;
    std::size_t trials = 20000;
    std::string scalar = "double";
    std::size_t threads = 0;
    std::uint64_t seed = 1;
    std::string shard = "0/1";
    std::string out;
    bool no_report = false;
    bool no_figures = false;
};

/// What a grid computes and how it is reported.
struct GridJob {
    std::vector<host::LearnerChoice> learners = host::paper_learners();
    /// Empty: the replication's report (report.py: table1.md, stats.md, figures). Otherwise the
    /// study of that name (study.py <study>: <study>.md, its CSVs and figures); the manifest
    /// records it, so that `srl merge` draws the same report.
    std::string study;
};

/// --runs, --trials, --threads, --seed, --shard, --out, --no-report, --no-figures on `cmd`.
/// `report` names what --no-report and --no-figures leave out.
void add_grid_options(CLI::App* cmd, GridOptions& o, const std::string& report);

/// Runs the grid (or this shard of it) into o.out: exit status (commands.hpp).
int run_grid(const char* tool, const GridOptions& o, const GridJob& job);

}  // namespace srl::cli
