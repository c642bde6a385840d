// SPDX-License-Identifier: MIT
// The subcommands of the `srl` tool. Each lives in its own cmd_<name>.cpp and registers
// itself on the application here; main.cpp calls every add_*_command.
#pragma once

namespace CLI {
class App;
}

namespace srl::cli {

// The exit status of every subcommand (docs/REPLICATION.md, "Exit status"); CLI11's own
// parse errors are mapped to exit_usage in main.cpp.
enum ExitCode : int {
    exit_ok = 0,             // done
    exit_failure = 1,        // a file, the disk, memory, a computation, or a bound that does not hold
    exit_usage = 2,          // a bad command line: unknown option, bad value, missing argument
    exit_interrupted = 130,  // Ctrl-C (srl replicate); completed work is kept
};

// `srl dataset`: write the inverse-kinematics data sets as CSV files.
void add_dataset_command(CLI::App& app);

// `srl replicate` (the paper's experiment grid) and `srl merge` (combine shards).
void add_replicate_command(CLI::App& app);

// `srl study`: the parent of the studies (cmd_study.cpp), each registered on it by its own
// add_study_<name>: ablation and hybrid (cmd_study.cpp), precision (cmd_study_precision.cpp).
void add_study_command(CLI::App& app);
void add_study_ablation(CLI::App& study);
void add_study_hybrid(CLI::App& study);
void add_study_precision(CLI::App& study);

// `srl accuracy`: error tables of the fixed-point functions against double.
void add_accuracy_command(CLI::App& app);

}  // namespace srl::cli
