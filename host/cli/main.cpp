// SPDX-License-Identifier: MIT
// The `srl` command-line tool. Exit status (commands.hpp, docs/REPLICATION.md): 0 done,
// 1 a failure, 2 a bad command line (CLI11's parse errors included), 130 interrupted.
#include "commands.hpp"

#include <srl/version.hpp>

#include <CLI/CLI.hpp>

#include <exception>
#include <iostream>
#if defined(__GLIBC__)
#include <malloc.h>
#endif
#include <new>
#include <string>

int main(int argc, char** argv) {
    using namespace srl::cli;
#if defined(__GLIBC__)
    // The grid's workers allocate and free buffers of megabytes per batch (data sets, rewards,
    // part files): from the heap rather than fresh mappings, which the kernel would fault in and
    // zero page by page each time (a tenth of a replication's time).
    mallopt(M_MMAP_THRESHOLD, 256 << 20);
    mallopt(M_TRIM_THRESHOLD, 512 << 20);
#endif
    try {
        CLI::App app{"srl: stochastic-synapse reinforcement learners - data sets, experiments and tools", "srl"};
        app.set_version_flag("--version", std::string("srl ") + srl::version::string);
        app.require_subcommand(1);
        app.footer("Exit status: 0 done, 1 failure, 2 bad command line, 130 interrupted.");

        add_dataset_command(app);
        add_replicate_command(app);
        add_study_command(app);
        add_accuracy_command(app);

        try {
            app.parse(argc, argv);
        } catch (const CLI::RuntimeError& e) {
            return e.get_exit_code();  // a subcommand's own status (it has said why)
        } catch (const CLI::ParseError& e) {
            const int rc = app.exit(e);  // prints --help, --version, or the parse error
            return rc == 0 ? exit_ok : exit_usage;
        }
    } catch (const std::bad_alloc&) {
        std::cerr << "srl: error: out of memory\n";
        return exit_failure;
    } catch (const std::exception& e) {
        std::cerr << "srl: error: " << e.what() << '\n';
        return exit_failure;
    }
    return exit_ok;
}
