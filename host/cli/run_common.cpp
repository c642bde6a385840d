// SPDX-License-Identifier: MIT
// The output folder, the workers and the report of the long-running commands (run_common.hpp).
#include "run_common.hpp"

#include "options.hpp"

#include <srl/host/files.hpp>

#include <atomic>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <iostream>
#include <spawn.h>
#include <string_view>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

#ifndef SRL_SOURCE_DIR
#define SRL_SOURCE_DIR ""
#endif

extern char** environ;

namespace srl::cli {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;

constexpr std::size_t max_manifest_bytes = 16 << 20;

// ---------------------------------------------------------------- Ctrl-C
// The first Ctrl-C asks the workers to stop after their running tasks; the second ends the
// process at once (write and _exit only: async-signal-safe). Every part on disk stays valid
// either way: each is renamed into place whole.
std::atomic<int> sigint_count{0};
char stop_message[1024];
std::size_t stop_message_size = 0;
static_assert(std::atomic<int>::is_always_lock_free, "the signal handler needs a lock-free counter");

extern "C" void on_sigint(int) {
    if (sigint_count.fetch_add(1) >= 1) {
        [[maybe_unused]] const ssize_t n = ::write(STDERR_FILENO, stop_message, stop_message_size);
        ::_exit(exit_interrupted);
    }
}

class SigintScope {
public:
    explicit SigintScope(const std::string& message) {
        stop_message_size = message.copy(stop_message, sizeof stop_message);
        sigint_count = 0;
        struct sigaction sa{};
        sa.sa_handler = on_sigint;
        sigemptyset(&sa.sa_mask);
        ::sigaction(SIGINT, &sa, &previous_);
    }
    ~SigintScope() { ::sigaction(SIGINT, &previous_, nullptr); }
    SigintScope(const SigintScope&) = delete;
    SigintScope& operator=(const SigintScope&) = delete;

private:
    struct sigaction previous_{};
};

class Progress {
public:
    Progress(std::size_t total, std::size_t already, std::size_t trials_per_task)
        : total_(total), already_(already), trials_(trials_per_task), tty_(isatty(STDERR_FILENO) != 0),
          start_(std::chrono::steady_clock::now()) {}
    void show(std::size_t done, bool final = false) const {
        if (!tty_) return;
        const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
        const std::size_t fresh = done - already_;
        const double rate = secs > 0 ? static_cast<double>(fresh * trials_) / secs : 0.0;
        const double left = fresh > 0 ? secs / static_cast<double>(fresh) * static_cast<double>(total_ - done) : 0.0;
        const int width = 30;
        const int filled = total_ ? static_cast<int>(width * done / total_) : width;
        std::string bar(static_cast<std::size_t>(filled), '#');
        bar.resize(static_cast<std::size_t>(width), '.');
        std::fprintf(stderr, "\r[%s] %zu/%zu runs  %.2f M trials/s  %s %.0f s   ", bar.c_str(), done, total_,
                     rate / 1e6, final ? "took" : "left", final ? secs : left);
        if (final) std::fprintf(stderr, "\n");
        std::fflush(stderr);
    }
    void end_line() const {
        if (tty_) std::fprintf(stderr, "\n");
    }

private:
    std::size_t total_, already_, trials_;
    bool tty_;
    std::chrono::steady_clock::time_point start_;
};

fs::path report_script(const ReportScript& s) {
    if (const char* env = std::getenv(s.env)) return env;
    const fs::path in_source = fs::path(SRL_SOURCE_DIR) / "host" / "experiment" / s.file;
    std::error_code ec;
    if (!std::string(SRL_SOURCE_DIR).empty() && fs::exists(in_source, ec)) return in_source;
    const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
    return exe.parent_path().parent_path() / "share" / "srl" / s.file;
}

std::string python_interpreter() {
    const char* env = std::getenv("SRL_PYTHON");
    return env != nullptr && *env != '\0' ? env : "/usr/bin/python3";
}

}  // namespace

bool parse_shard(const std::string& text, std::size_t& index, std::size_t& count, std::string& error) {
    const auto slash = text.find('/');
    std::uint64_t i = 0, n = 0;
    if (slash == std::string::npos || !parse_u64(std::string_view(text).substr(0, slash), i) ||
        !parse_u64(std::string_view(text).substr(slash + 1), n) || n > max_threads * 1000) {
        error = "--shard '" + text + "': expected I/N with whole numbers (digits only), N at most " +
                std::to_string(max_threads * 1000) + ", e.g. 0/4";
        return false;
    }
    if (n == 0 || i >= n) {
        error = "--shard '" + text + "': need N >= 1 and 0 <= I < N";
        return false;
    }
    index = static_cast<std::size_t>(i);
    count = static_cast<std::size_t>(n);
    return true;
}

// ---------------------------------------------------------------- the report
int run_report(const char* tool, const ReportScript& s, const fs::path& dir, bool figures, const std::string& name) {
    const fs::path script = report_script(s);
    const std::string python = python_interpreter();
    const std::string redraw = python + " " + script.string() + (name.empty() ? "" : " " + name) + " " + dir.string();
    auto hint = [&] {
        std::cerr << tool << ": hint: " << s.complete << " are complete; draw the report later with `" << redraw
                  << "` (Python 3 with numpy, scipy and matplotlib; SRL_PYTHON names the interpreter), "
                  << "or pass --no-report\n";
    };
    std::error_code ec;
    if (!fs::exists(script, ec)) {
        std::cerr << tool << ": error: the report script '" << script.string() << "' is missing (set " << s.env
                  << ", or pass --no-report)\n";
        return exit_failure;
    }
    std::vector<std::string> args = {python, script.string()};
    if (!name.empty()) args.push_back(name);
    args.push_back(dir.string());
    if (!figures) args.emplace_back("--no-figures");
    std::vector<char*> argv;
    for (std::string& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    std::cout.flush();
    std::fflush(stdout);
    pid_t pid = 0;
    const int spawn = ::posix_spawnp(&pid, python.c_str(), nullptr, nullptr, argv.data(), environ);
    if (spawn != 0) {
        std::cerr << tool << ": error: cannot run the report's interpreter '" << python
                  << "' (SRL_PYTHON): " << host::describe_errno(spawn) << '\n';
        hint();
        return exit_failure;
    }
    int status = 0;
    while (::waitpid(pid, &status, 0) < 0) {
        if (errno != EINTR) {
            status = -1;
            break;
        }
    }
    if (status == 0) return exit_ok;
    const std::string how = WIFEXITED(status) ? "exit status " + std::to_string(WEXITSTATUS(status))
                            : WIFSIGNALED(status) ? "signal " + std::to_string(WTERMSIG(status))
                                                  : "unknown status";
    std::cerr << tool << ": error: " << s.what << " failed (" << python << ", " << how << ")\n";
    hint();
    return exit_failure;
}

// ---------------------------------------------------------------- manifest.json
bool describe_output(const fs::path& file, json& entry, std::string& error) {
    std::string hex;
    std::uint64_t bytes = 0;
    if (!host::sha256_file(file.string(), hex, bytes, &error)) return false;
    entry = json{{"bytes", bytes}, {"sha256", hex}};
    return true;
}

std::vector<std::string> mismatched_outputs(const fs::path& dir, const json& manifest) {
    std::vector<std::string> bad;
    if (!manifest.is_object() || !manifest.contains("outputs") || !manifest["outputs"].is_object()) return bad;
    for (const auto& [name, expected] : manifest["outputs"].items()) {
        json actual;
        std::string why;
        if (name.find('/') != std::string::npos || !describe_output(dir / name, actual, why) ||
            !expected.is_object() || expected.value("sha256", "") != actual["sha256"])
            bad.push_back((dir / name).string());
    }
    return bad;
}

std::optional<json> read_manifest(const fs::path& path, std::string& error, bool& missing) {
    const host::ReadFileResult r = host::read_file(path.string(), max_manifest_bytes);
    missing = !r.content && r.failure == host::ReadFailure::missing;
    if (!r.content) {
        error = r.error;
        return std::nullopt;
    }
    try {
        return json::parse(*r.content);
    } catch (const json::exception& e) {
        error = "'" + path.string() + "': not valid JSON: " + e.what();
        return std::nullopt;
    }
}

bool write_manifest(const char* tool, const fs::path& dir, json manifest, const std::vector<std::string>& outputs,
                    json described) {
    std::string error;
    for (const std::string& name : outputs) {
        if (described.contains(name)) continue;
        if (!describe_output(dir / name, described[name], error)) {
            std::cerr << tool << ": error: reading back " << error << '\n';
            return false;
        }
    }
    manifest["outputs"] = described;
    manifest["end_time"] = utc_now();
    if (!host::write_file_atomic((dir / "manifest.json").string(), manifest.dump(2) + "\n", &error)) {
        std::cerr << tool << ": error: " << error << '\n';
        return false;
    }
    return true;
}

bool retire_manifest(const char* tool, const fs::path& out) {
    const fs::path path = out / "manifest.json";
    std::string error;
    bool missing = false;
    const std::optional<json> old = read_manifest(path, error, missing);
    if (missing) return true;
    if (old) {
        for (const std::string& f : mismatched_outputs(out, *old))
            std::cerr << tool << ": note: '" << f
                      << "' does not match its SHA-256 in manifest.json (changed or damaged since it was written)\n";
    }
    if (::unlink(path.c_str()) != 0 && errno != ENOENT) {
        std::cerr << tool << ": error: cannot remove the old '" << path.string() << "': " << host::describe_errno(errno)
                  << '\n';
        return false;
    }
    if (!host::sync_directory(out.string(), &error)) {
        std::cerr << tool << ": error: " << error << '\n';
        return false;
    }
    return true;
}

bool prepare_output(const char* tool, const fs::path& dir, DirLock& lock) {
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec || !fs::is_directory(dir, ec)) {
        std::cerr << tool << ": error: cannot create the folder '" << dir.string()
                  << "': " << (ec ? host::describe_errno(ec.value()) : std::string("a file has that name")) << '\n';
        return false;
    }
    std::string error, note;
    if (!lock.acquire(dir.string(), tool, &error, &note)) {
        std::cerr << tool << ": error: " << error << '\n';
        return false;
    }
    if (!note.empty()) std::cerr << tool << ": note: " << note << '\n';
    host::remove_temporaries(dir.string());
    return true;
}

bool prepare_parts(const char* tool, const fs::path& parts) {
    std::error_code ec;
    fs::create_directories(parts, ec);
    if (ec) {
        std::cerr << tool << ": error: cannot create the folder '" << parts.string()
                  << "': " << host::describe_errno(ec.value()) << '\n';
        return false;
    }
    host::remove_temporaries(parts.string());
    return true;
}

// ---------------------------------------------------------------- the workers
std::string batch_label(std::string first_run, std::size_t runs) {
    if (runs > 1) first_run += " and " + std::to_string(runs - 1) + " more runs";
    return first_run;
}

PoolRun run_pool(const char* tool, host::TaskPool& pool, host::BackgroundWriter& writer, std::size_t threads,
                 std::size_t todo, std::size_t total, std::size_t already, std::size_t trials_per_task,
                 const std::string& parts_dir, const std::function<std::string(std::size_t)>& label,
                 const std::function<std::size_t()>& runs_done) {
    PoolRun run;
    const auto completed = [&] { return runs_done ? runs_done() : pool.done(); };
    const std::string stopped = std::string("\n") + tool + ": stopped at once: the runs completed so far are kept in " +
                                parts_dir + "; run the same command again to resume\n";
    const auto t0 = std::chrono::steady_clock::now();
    const Progress progress(total, already, trials_per_task);
    {  // Ctrl-C is ours while the workers run
        SigintScope sigint(stopped);
        if (todo > 0) {
            std::string note;
            run.threads_started = pool.start(threads, &note);
            if (!note.empty()) std::cerr << tool << ": note: " << note << '\n';
        }
        auto last_shown = std::chrono::steady_clock::now() - std::chrono::seconds(1);
        while (!pool.finished()) {
            if (writer.failed()) pool.stop();
            if (sigint_count > 0 && !run.interrupted) {
                run.interrupted = true;
                pool.stop();
                std::string running;
                const std::vector<std::size_t> now = pool.running();
                for (const std::size_t n : now) running += (running.empty() ? "" : ", ") + label(n);
                progress.end_line();
                std::cerr << tool << ": interrupted: waiting for "
                          << (now.empty() ? std::string("the workers to stop")
                                          : (runs_done ? std::string("the running runs")  // batches: the labels name them
                                                       : "the " + std::to_string(now.size()) + " running run" +
                                                             (now.size() == 1 ? "" : "s")) +
                                                " to finish (" + running + ")")
                          << "; press Ctrl-C again to stop at once (their work is lost, the "
                          << already + completed() << " completed runs are kept)" << std::endl;
            }
            if (!run.interrupted && std::chrono::steady_clock::now() - last_shown >= std::chrono::milliseconds(250)) {
                progress.show(already + completed());
                last_shown = std::chrono::steady_clock::now();
            }
            std::this_thread::sleep_for(std::chrono::milliseconds(20));
        }
        pool.join();
        writer.finish();  // every computed run's part is on the disk, or the writer has failed
    }
    run.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (!run.interrupted) progress.show(already + writer.written(), true);  // the rate and time of the whole run
    return run;
}

}  // namespace srl::cli
