// SPDX-License-Identifier: MIT
// Firmware test: resume from a checkpoint written on the host. Reads the checkpoint file
// (<srl/checkpoint.hpp>) through semihosting, loads it into the app's Agent type, then runs the
// data set from row N on, printing the reward trace from there (srl_io/trace.hpp, header field
// from=N; the rows before N are only read). The test compares that trace with the host's
// uninterrupted run printed from row N (srl_trace --from N): equal bytes mean the checkpoint
// loads on this target and continues bit for bit.
//
// Usage under QEMU:  -kernel srl_resume.elf -append "DATA.csv CHECKPOINT from=N [seed=N]"
//   seed=N  the seed the host built its agent with (printed in the header only)
// Exit status: 0 the data set ran; 1 the data set is malformed; 2 bad usage or a file that
// cannot be opened; 3 the checkpoint was refused (the reason on standard error).
//
// Build-time choices: as firmware/app (SRL_FW_LEARNER, SRL_FW_SCALAR, SRL_FW_IN/HIDDEN/OUT).
#include <cstddef>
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
constexpr const char* program_name = "srl_resume";
constexpr std::size_t checkpoint_bytes = srl::checkpoint_size<AgentType>;

alignas(AgentType) unsigned char agent_storage[sizeof(AgentType)];
std::uint8_t checkpoint[checkpoint_bytes + 1];  // one more: a longer file is noticed

void fail(const char* what, const char* detail) { srl_fw::program::fail(program_name, what, detail); }

}  // namespace

int main() {
    const char* data_path = nullptr;
    const char* checkpoint_path = nullptr;
    std::uint64_t seed = SRL_FW_SEED;
    std::uint64_t from = 0;
    bool have_from = false;

    srl_fw::CommandLine cmd;
    if (cmd.read()) {
        for (std::size_t i = 1; i < cmd.argc(); ++i) {
            const char* a = cmd.arg(i);
            if (starts_with(a, "seed=")) {
                if (!parse_u64(a + 5, seed)) {
                    fail("seed= needs an unsigned decimal number, got: ", a);
                    return 2;
                }
            } else if (starts_with(a, "from=")) {
                if (!parse_u64(a + 5, from)) {
                    fail("from= needs an unsigned decimal number, got: ", a);
                    return 2;
                }
                have_from = true;
            } else if (data_path == nullptr) {
                data_path = a;
            } else if (checkpoint_path == nullptr) {
                checkpoint_path = a;
            } else {
                fail("unexpected argument (usage: DATA.csv CHECKPOINT from=N [seed=N]): ", a);
                return 2;
            }
        }
    }
    if (data_path == nullptr || checkpoint_path == nullptr || !have_from) {
        fail("usage: DATA.csv CHECKPOINT from=N [seed=N]", "");
        return 2;
    }

    srl_fw::InputFile file;
    if (!file.open(checkpoint_path)) {
        fail("cannot open the checkpoint ", checkpoint_path);
        return 2;
    }
    std::size_t size = 0;
    for (int c = file.get(); c >= 0 && size < sizeof checkpoint; c = file.get()) checkpoint[size++] = static_cast<std::uint8_t>(c);
    file.close();

    const srl::Params<Scalar> params{};
    AgentType* agent = ::new (static_cast<void*>(agent_storage)) AgentType(params, seed);
    const srl::Status loaded = srl::load_checkpoint(*agent, checkpoint, size);
    if (loaded != srl::Status::ok) {
        srl_io::Line line;
        line.str("srl_resume: error: ").str(checkpoint_path).str(": ").str(srl::to_string(loaded)).put('\n');
        srl_fw::eprint(line);
        return 3;
    }
    const std::uint64_t resumed_after = agent->trials();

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
    srl_io::CsvReader<srl_fw::InputFile> csv(data);
    const srl_io::TraceResult result =
        srl_io::run_trace(*agent, learner_name, seed, csv, out, 0, srl_io::TraceStart{from, true});
    out.close();

    srl_io::Line line;
    srl_fw::program::describe(line, program_name)
        .str("loaded a ")
        .dec(size)
        .str("-byte checkpoint after ")
        .dec(resumed_after)
        .str(" trials, resumed at row ")
        .dec(from)
        .str(", ")
        .dec(result.rows)
        .str(" rows\n");
    srl_fw::eprint(line);
    return srl_fw::program::finish(program_name, out, result, data_path);
}
