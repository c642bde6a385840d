// SPDX-License-Identifier: MIT
// The example application: one learner, chosen at build time, runs over a data set read
// from the host through semihosting, and prints the reward trace (srl_io/trace.hpp) on
// standard output. Diagnostics (RAM use, errors) go to standard error.
//
// Usage under QEMU:  -kernel srl_app.elf -append "[DATA.csv] [seed=N] [trials=N]"
//   DATA.csv  the data set (default: SRL_FW_DEFAULT_DATASET, fixed at build time)
//   seed=N    the Agent's seed (default SRL_FW_SEED)
//   trials=N  stop after N rows (default SRL_FW_TRIALS; 0 = every row)
// Exit status: 0 the whole data set ran; 1 the data set is malformed; 2 bad usage or a file
// that cannot be opened.
//
// Build-time choices (compile definitions set by firmware/app/CMakeLists.txt):
//   SRL_FW_LEARNER  a learner's alias in <srl/learners.def> (SSRL, ReinforceS, ...)
//   SRL_FW_SCALAR   the scalar type (float, double, ...)
//   SRL_FW_IN, SRL_FW_HIDDEN, SRL_FW_OUT   the network shape
#include <cstdint>
#include <new>

#include <srl/srl.hpp>

#include "srl_fw/args.hpp"
#include "srl_fw/console.hpp"
#include "srl_fw/program.hpp"
#include "srl_io/csv.hpp"
#include "srl_io/trace.hpp"

namespace {

using srl_fw::parse_u64;
using srl_fw::starts_with;
using srl_fw::program::AgentType;
using srl_fw::program::learner_name;
using srl_fw::program::Scalar;
constexpr const char* program_name = "srl_app";

// The Agent lives in static storage (so it shows in .bss), built at run time with the
// seed from the command line.
alignas(AgentType) unsigned char agent_storage[sizeof(AgentType)];

void fail(const char* what, const char* detail) { srl_fw::program::fail(program_name, what, detail); }

}  // namespace

int main() {
    const char* data_path = SRL_FW_DEFAULT_DATASET;
    std::uint64_t seed = SRL_FW_SEED;
    std::uint64_t trials = SRL_FW_TRIALS;

    srl_fw::CommandLine cmd;
    if (cmd.read()) {
        for (std::size_t i = 1; i < cmd.argc(); ++i) {
            const char* a = cmd.arg(i);
            if (starts_with(a, "seed=")) {
                if (!parse_u64(a + 5, seed)) {
                    fail("seed= needs an unsigned decimal number, got: ", a);
                    return 2;
                }
            } else if (starts_with(a, "trials=")) {
                if (!parse_u64(a + 7, trials)) {
                    fail("trials= needs an unsigned decimal number, got: ", a);
                    return 2;
                }
            } else if (i == 1) {
                data_path = a;
            } else {
                fail("unexpected argument (usage: [DATA.csv] [seed=N] [trials=N]): ", a);
                return 2;
            }
        }
    }

    srl_fw::InputFile data;
    if (!data.open(data_path)) {
        fail("cannot open the data set ", data_path);
        return 2;
    }
    srl_fw::OutputFile out;
    if (!out.open_stdout()) {
        fail("cannot open the semihosting console", "");
        return 2;
    }

    const srl::Params<Scalar> params{};
    AgentType* agent = ::new (static_cast<void*>(agent_storage)) AgentType(params, seed);
    srl_io::CsvReader<srl_fw::InputFile> csv(data);
    const srl_io::TraceResult result = srl_io::run_trace(*agent, learner_name, seed, csv, out, trials);
    out.close();

    srl_io::Line line;
    srl_fw::program::describe(line, program_name)
        .dec(result.rows)
        .str(" trials; Agent ")
        .dec(sizeof(AgentType))
        .str(" B, ");
    srl_fw::program::print_memory(line);
    return srl_fw::program::finish(program_name, out, result, data_path);
}
