// SPDX-License-Identifier: MIT
// What the long-running commands (srl replicate, srl merge, srl study ...) share: the output
// folder (created, locked, its old manifest.json checked and retired), the SHA-256 entries of a
// manifest, --shard, the worker pool with its progress bar and Ctrl-C handling, and the Python
// report run after the outputs are written.
#pragma once

#include "commands.hpp"
#include "lock.hpp"

#include <srl/host/pool.hpp>

#include <nlohmann/json.hpp>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace srl::cli {

/// The limits of the options, as --help and docs/REPLICATION.md state them.
inline constexpr std::uint64_t max_runs = 100000;
inline constexpr std::uint64_t min_trials = 2, max_trials = 100000000;
inline constexpr std::uint64_t max_threads = 1024;

/// --shard "I/N": two plain decimal numbers, N >= 1 and I < N.
bool parse_shard(const std::string& text, std::size_t& index, std::size_t& count, std::string& error);

// ---------------------------------------------------------------- the output folder
/// "outputs": {"runs.csv": {"bytes": N, "sha256": "..."}, ...}: one entry.
bool describe_output(const std::filesystem::path& file, nlohmann::json& entry, std::string& error);
/// The outputs listed in `manifest` that are missing or differ from their checksum.
std::vector<std::string> mismatched_outputs(const std::filesystem::path& dir, const nlohmann::json& manifest);
/// Reads and parses a manifest.json (bounded); `missing` says when there is none.
std::optional<nlohmann::json> read_manifest(const std::filesystem::path& path, std::string& error, bool& missing);
/// Writes `manifest` with "outputs" (the bytes and SHA-256 of each of `outputs`, files in `dir`) and
/// "end_time" as dir/manifest.json, after the outputs, so that it vouches only for what is there:
/// false after an error line. The outputs already in `described` (describe_output's entries,
/// by name: read back by the caller, e.g. on the thread that wrote them) are not read again.
bool write_manifest(const char* tool, const std::filesystem::path& dir, nlohmann::json manifest,
                    const std::vector<std::string>& outputs, nlohmann::json described = nlohmann::json::object());
/// Before writing into `out`: an earlier manifest.json is checked against its outputs (a
/// mismatch is reported; the files are written again) and removed, so that until the command
/// has finished nothing in the folder claims to be complete.
bool retire_manifest(const char* tool, const std::filesystem::path& out);
/// Creates `dir` and locks it for `tool`, removing the temporary files an interrupted writer left.
bool prepare_output(const char* tool, const std::filesystem::path& dir, DirLock& lock);
/// Creates the parts folder inside a locked output folder, removing the temporary files there.
bool prepare_parts(const char* tool, const std::filesystem::path& parts);

// ---------------------------------------------------------------- the workers
struct PoolRun {
    std::size_t threads_started = 0;  ///< 0 when there was nothing to compute
    double wall_seconds = 0;
    bool interrupted = false;  ///< Ctrl-C was pressed (the running tasks were let finish)
};
/// Runs `pool` on `threads` workers (when `todo` > 0) with a progress bar on a terminal (`total`
/// tasks, `already` of them done before, `trials_per_task` trials each, for the rate) and
/// Ctrl-C handling: the first Ctrl-C stops starting tasks and names the running ones
/// (`label(n)` for the pool's task n), the second ends the process at once with a message
/// pointing at `parts_dir`. Returns when every worker has returned and `writer` has written
/// everything it was given (or has failed).
/// `runs_done`, when given, counts the completed runs (a pool task that computes several runs
/// at once); otherwise each pool task is one run.
PoolRun run_pool(const char* tool, host::TaskPool& pool, host::BackgroundWriter& writer, std::size_t threads,
                 std::size_t todo, std::size_t total, std::size_t already, std::size_t trials_per_task,
                 const std::string& parts_dir, const std::function<std::string(std::size_t)>& label,
                 const std::function<std::size_t()>& runs_done = nullptr);
/// A batch's name in messages: its first run's, and "and N more runs" when it holds N + 1.
std::string batch_label(std::string first_run, std::size_t runs);

// ---------------------------------------------------------------- the report
/// A Python script that draws a command's report from its CSVs.
struct ReportScript {
    const char* file;      ///< "report.py": in host/experiment/ of the source tree, or <prefix>/share/srl/
    const char* env;       ///< "SRL_REPORT_SCRIPT": names the script instead
    const char* what;      ///< "the report (table1.md, stats.md, figures)"
    const char* complete;  ///< "runs.csv, curves.csv and manifest.json": what is complete without it
};
/// Runs the script on `dir` (with --no-figures unless `figures`; `name`, when given, is the script's
/// first argument: study.py's study): exit_ok, or exit_failure after an error line and a one-line
/// hint. SRL_PYTHON names the interpreter (default /usr/bin/python3).
int run_report(const char* tool, const ReportScript& script, const std::filesystem::path& dir, bool figures,
               const std::string& name = "");

}  // namespace srl::cli
