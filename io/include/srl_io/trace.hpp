// SPDX-License-Identifier: MIT
// srl firmware/host shared code: one run of a learner over a data set, printed as a
// reward trace. The firmware app (firmware/app) and the host tool srl_trace
// (host/tools/trace_main.cpp) both call run_trace(), with the same parser (csv.hpp) and the
// same formatting (text.hpp), so for the same Agent type, seed and data the two traces are
// the same bytes exactly when the arithmetic gives the same bits.
//
// Trace format (text, '\n' line ends):
//   srl-trace 1 learner=<name> scalar=<name> shape=<In>x<Hidden>x<Out> seed=<seed>[ from=<row>]
//   <trial> <reward>                      one line per data row; reward = raw bits in hex
//   <trial> <reward> learn=<status>       ... when learn() refused the reward
//   <trial> - act=<status>                ... when act() refused the state (no reward)
//   end trials=<rows> learned=<n> rejected=<n>
// Trials count data rows from 0. Nothing else goes to the trace; diagnostics go elsewhere.
// A trace from row N (TraceStart, header field from=N) has lines for the rows from N on only,
// and learned/rejected count those rows; the rows before N either run without a line (the
// uninterrupted run) or are only read (`skip`: a run resumed from a checkpoint taken after
// row N - 1): both give the same trace exactly when the checkpoint continues bit for bit.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

#include <srl/srl.hpp>  // the learners and every scalar type, fixed point included

#include "srl_io/csv.hpp"
#include "srl_io/text.hpp"

namespace srl_io {

inline constexpr unsigned trace_format_version = 1;

struct TraceResult {
    std::uint64_t rows = 0;      // data rows read
    std::uint64_t learned = 0;   // trials whose learn() returned ok (from TraceStart::from on)
    std::uint64_t rejected = 0;  // trials whose act() or learn() did not (from TraceStart::from on)
    bool started = false;        // row TraceStart::from was reached (and the at_start hook ran)
    bool data_error = false;     // the data set could not be read to its end, or has no row
    CsvError error{};            // ... and where (when data_error)
};

// Where a trace starts: its first printed row, and whether the rows before it are only read.
struct TraceStart {
    std::uint64_t from = 0;
    bool skip = false;
};

// The default at_start hook of run_trace: nothing.
struct NoStartHook {
    template <class Agent> void operator()(Agent&) const {}
};

template <class Agent>
void trace_header(Line& line, const char* learner_name, std::uint64_t seed, std::uint64_t from = 0) {
    using T = typename Agent::scalar_type;
    line.str("srl-trace ")
        .dec(trace_format_version)
        .str(" learner=")
        .str(learner_name)
        .str(" scalar=")
        .str(srl::scalar_traits<T>::name)
        .str(" shape=")
        .dec(Agent::inputs)
        .put('x')
        .dec(Agent::hidden)
        .put('x')
        .dec(Agent::outputs)
        .str(" seed=")
        .dec(seed);
    if (from != 0U) {
        line.str(" from=").dec(from);
    }
    line.put('\n');
}

// Reads the next row of `csv` (Agent::inputs state values, then Agent::outputs targets) into
// `state` and `target`. False at the end of the data, or on a data error (recorded in `result`).
template <class Agent, class Source>
bool next_trial(CsvReader<Source>& csv, typename Agent::state_type& state, typename Agent::action_type& target,
                TraceResult& result) {
    using tr = srl::scalar_traits<typename Agent::scalar_type>;
    constexpr std::size_t In = Agent::inputs;
    constexpr std::size_t Out = Agent::outputs;
    std::array<double, In + Out> row{};
    const CsvResult got = csv.read_row(row);
    if (got == CsvResult::error) {
        result.data_error = true;
        result.error = csv.error();
    }
    if (got != CsvResult::row) {
        return false;
    }
    for (std::size_t i = 0; i < In; ++i) {
        state[i] = tr::from_double(row[i]);
    }
    for (std::size_t j = 0; j < Out; ++j) {
        target[j] = tr::from_double(row[In + j]);
    }
    return true;
}

// One traced trial, row result.rows: act(), the reward (eq. 6), learn(), and the row's line in
// `line` ("<trial> <reward>", with " learn=<status>" or as "<trial> - act=<status>" when refused),
// counted in `result`.
template <class Agent>
void trace_trial(Agent& agent, const typename Agent::state_type& state, const typename Agent::action_type& target,
                 Line& line, TraceResult& result) {
    typename Agent::action_type action{};
    line.clear();
    line.dec(result.rows).put(' ');
    const srl::Status acted = agent.act(state, action);
    if (acted != srl::Status::ok) {
        line.str("- act=").dec(static_cast<unsigned>(acted));
        ++result.rejected;
    } else {
        const typename Agent::scalar_type r = srl::reward(target, action);
        line.hex(raw_bits(r), raw_hex_digits<typename Agent::scalar_type>());
        const srl::Status learned = agent.learn(r);
        if (learned == srl::Status::ok) {
            ++result.learned;
        } else {
            line.str(" learn=").dec(static_cast<unsigned>(learned));
            ++result.rejected;
        }
    }
    line.put('\n');
    ++result.rows;
}

// The trace's last line: "end trials=<rows> learned=<n> rejected=<n>".
inline void trace_end(Line& line, const TraceResult& result) {
    line.clear();
    line.str("end trials=").dec(result.rows).str(" learned=").dec(result.learned).str(" rejected=").dec(result.rejected);
    line.put('\n');
}

// Runs `agent` over the rows of `csv` (each row: Agent::inputs state values, then
// Agent::outputs targets), at most `max_trials` rows (0 = all), writing the trace to `sink`
// (anything with write(const Line&)). The header names `learner_name` and `seed`, the
// seed the caller built `agent` with. A data set without a single row (an empty file, a
// header only) is a data error too. `start`: the trace's first row (see above);
// at_start(agent) runs once, just before that row (e.g. to save a checkpoint there), or after
// the last row when the data end (or max_trials stops) exactly there.
template <class Agent, class Source, class Sink, class AtStart = NoStartHook>
TraceResult run_trace(Agent& agent, const char* learner_name, std::uint64_t seed, CsvReader<Source>& csv,
                      Sink& sink, std::uint64_t max_trials = 0, TraceStart start = {}, AtStart&& at_start = {}) {
    TraceResult result;
    Line line;
    trace_header<Agent>(line, learner_name, seed, start.from);
    sink.write(line);

    typename Agent::state_type state{};
    typename Agent::action_type target{};
    typename Agent::action_type action{};
    while ((max_trials == 0U || result.rows < max_trials) && next_trial<Agent>(csv, state, target, result)) {
        if (result.rows == start.from) {
            at_start(agent);
            result.started = true;
        }
        if (result.rows < start.from) {
            if (!start.skip && agent.act(state, action) == srl::Status::ok) {
                agent.learn(srl::reward(target, action));
            }
            ++result.rows;
            continue;
        }
        trace_trial(agent, state, target, line, result);
        sink.write(line);
    }
    if (result.rows == 0U && !result.data_error) {
        result.data_error = true;
        result.error.line = csv.line();
        result.error.column = 1;
        result.error.what = "no data rows (an empty file, or a header only)";
    }

    if (!result.started && !result.data_error && result.rows == start.from) {
        at_start(agent);  // the trace ends where it starts: the hook runs after the last row
        result.started = true;
    }
    trace_end(line, result);
    sink.write(line);
    return result;
}

// "<name>: line L, column C: <what>" for a data error.
inline void format_data_error(Line& line, const char* source_name, const CsvError& error) {
    line.str(source_name).str(": line ").dec(error.line).str(", column ").dec(error.column).str(": ").str(error.what);
}

}  // namespace srl_io
