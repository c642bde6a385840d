// SPDX-License-Identifier: MIT
// What the firmware programs (the app, the resume and power-cut tests) share: the learner
// chosen at build time, and their diagnostics on standard error. Include it only from a
// program built with the app's compile definitions (firmware/app/CMakeLists.txt):
//   SRL_FW_LEARNER  a learner's alias in <srl/learners.def> (SSRL, ReinforceS, ...)
//   SRL_FW_SCALAR   the scalar type (float, double, ...)
//   SRL_FW_IN, SRL_FW_HIDDEN, SRL_FW_OUT   the network shape
#pragma once

#include <srl/srl.hpp>

#include "srl_fw/console.hpp"
#include "srl_fw/runtime.hpp"
#include "srl_io/text.hpp"
#include "srl_io/trace.hpp"

#define SRL_FW_STRINGIFY2(x) #x
#define SRL_FW_STRINGIFY(x) SRL_FW_STRINGIFY2(x)

namespace srl_fw::program {

using Scalar = SRL_FW_SCALAR;
using AgentType = srl::SRL_FW_LEARNER<Scalar, SRL_FW_IN, SRL_FW_HIDDEN, SRL_FW_OUT>;
inline constexpr const char* learner_name = SRL_FW_STRINGIFY(SRL_FW_LEARNER);

/// "<name>: error: <what><detail>" on standard error.
inline void fail(const char* name, const char* what, const char* detail) {
    srl_io::Line line;
    line.str(name).str(": error: ").str(what).str(detail).put('\n');
    srl_fw::eprint(line);
}

/// Starts `line` with "<name>: <learner><<scalar>,<In>,<Hidden>,<Out>> ".
inline srl_io::Line& describe(srl_io::Line& line, const char* name) {
    line.clear();
    return line.str(name)
        .str(": ")
        .str(learner_name)
        .put('<')
        .str(srl::scalar_traits<Scalar>::name)
        .put(',')
        .dec(SRL_FW_IN)
        .put(',')
        .dec(SRL_FW_HIDDEN)
        .put(',')
        .dec(SRL_FW_OUT)
        .str("> ");
}

/// Ends `line` with the memory figures, "static RAM <n> B, stack peak <n> B", and prints it.
inline void print_memory(srl_io::Line& line) {
    line.str("static RAM ")
        .dec(srl_fw::static_ram_bytes())
        .str(" B, stack peak ")
        .dec(srl_fw::stack_peak_bytes())
        .str(" B\n");
    srl_fw::eprint(line);
}

/// The exit status of a finished trace: 2 when it could not be written, 1 when the data set
/// is malformed (printed with its line and column), else 0.
template <class Output>
int finish(const char* name, const Output& out, const srl_io::TraceResult& result, const char* data_path) {
    if (!out.ok()) {
        fail(name, "writing the trace failed", "");
        return 2;
    }
    if (result.data_error) {
        srl_io::Line line;
        line.str(name).str(": error: ");
        srl_io::format_data_error(line, data_path, result.error);
        line.put('\n');
        srl_fw::eprint(line);
        return 1;
    }
    return 0;
}

}  // namespace srl_fw::program
