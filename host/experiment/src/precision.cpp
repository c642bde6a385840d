// SPDX-License-Identifier: MIT
// The precision study's engine (precision.hpp): the double and quantized runs of one task, the
// formats from the ranges, the part files and the CSV outputs.
//
// Part layout (the replication's envelope, part_bytes.hpp; little-endian):
//   "SRLPREC1" | u64 hash | u8 arm | u8 shape | u32 run | u32 trials | u8 bits | u32 learners
//   | learners x (3 windows x (f64 mean, f64 sd) | 4 x f64 max |value| | 4 x u64 saturated
//                 | u64 eps cut to 16 sigma | 4 x u64 rounded | u32 sigmas at 0 | u32 sigmas)
//   | u64 checksum
#include <srl/host/dataset.hpp>
#include <srl/host/precision.hpp>
#include <srl/srl.hpp>

#include "part_bytes.hpp"
#include "run_learners.hpp"

#include <algorithm>
#include <cstdio>
#include <iterator>
#include <memory>
#include <sstream>
#include <tuple>

namespace srl::host {
namespace {

constexpr std::string_view magic = "SRLPREC1";

// ------------------------------------------------------------ the runs
// A lane's refusal: its lane and why ("construction: ...", "trial t: ...").
struct LaneFailure {
    std::size_t lane = 0;
    std::string why;
};

// One learner over the batch's n runs in the lanes of one srl::Population (lane k the Agent of
// seeds[k] over *data[k], bit for bit; the lanes from n up repeat lane 0, are never stored and
// their results are dropped). After construction and after every learn() each of the n lanes'
// stored values are rounded to its formats (*splits[k]; none in double) with its own quantizer and
// loaded back (restore() validates them), then their ranges recorded: what one Agent per run does.
template <class AgentType>
bool run_learner(const Dataset* const* data, const std::uint64_t* seeds, const Split* const* splits, std::size_t n,
                 std::vector<double>* rewards, PrecisionLearner* const* out, LaneFailure& failed) {
    constexpr std::size_t Lanes = population_lanes;
    using P = Population<AgentType, Lanes>;
    const detail::BatchLanes<Lanes> batch(data, seeds, n);
    const auto pop = std::make_unique<P>(Params<double>{}, batch.seeds);  // tens of KiB: not on the stack
    for (std::size_t k = 0; k < n; ++k) {
        if (pop->status(k) != Status::ok) {
            failed = {k, std::string("construction: ") + to_string(pop->status(k))};
            return false;
        }
    }
    std::vector<Quantizer> quantizers;
    quantizers.reserve(n);
    for (std::size_t k = 0; k < n; ++k) quantizers.emplace_back(seeds[k]);
    typename AgentType::Snapshot st{};
    auto store = [&](std::size_t trial) {
        for (std::size_t k = 0; k < n; ++k) {
            st = pop->lane_snapshot(k);
            if (splits[k] != nullptr) {
                quantize_snapshot(st, *splits[k], quantizers[k], out[k]->counts);
                const Status s = pop->restore(k, st);
                if (s != Status::ok) {
                    failed = {k, "trial " + std::to_string(trial) + ": the quantized state was refused (" + to_string(s) + ")"};
                    return false;
                }
            }
            observe_ranges(st, out[k]->max_abs);
        }
        return true;
    };
    if (!store(0)) return false;
    const std::size_t rows = batch.data[0]->rows();
    std::array<typename AgentType::state_type, Lanes> states{};
    std::array<typename AgentType::action_type, Lanes> targets{};
    std::array<double, Lanes> r{};
    for (std::size_t t = 0; t < rows; ++t) {
        batch.template load_row<double>(t, states, targets);
        const auto& actions = pop->act(states);
        for (std::size_t k = 0; k < n; ++k) {
            if (pop->status(k) != Status::ok) {
                failed = {k, "trial " + std::to_string(t) + ": " + to_string(pop->status(k))};
                return false;
            }
        }
        for (std::size_t k = 0; k < Lanes; ++k) r[k] = srl::reward(targets[k], actions[k]);
        pop->learn(r);
        for (std::size_t k = 0; k < n; ++k) {
            if (pop->status(k) != Status::ok) {
                failed = {k, "trial " + std::to_string(t) + ": " + to_string(pop->status(k))};
                return false;
            }
            rewards[k][t] = r[k];
        }
        if (!store(t + 1)) return false;
    }
    const std::size_t stores = rows + 1;
    for (std::size_t k = 0; k < n; ++k) {
        PrecisionLearner& o = *out[k];
        for (std::size_t w = 0; w < window_count; ++w)
            o.windows[w] = detail::window_stats(rewards[k], window_bounds(static_cast<Window>(w), rows));
        st = pop->lane_snapshot(k);  // the last store's values, as loaded
        const std::size_t rounded = splits[k] != nullptr ? stores : 0;
        o.rounded = {rounded * st.v.size(), rounded * st.w.size(), rounded * st.sigma.size(), rounded * st.eps.size()};
        o.sigmas = static_cast<std::uint32_t>(st.sigma.size());
        o.sigma_zero = static_cast<std::uint32_t>(std::count(st.sigma.begin(), st.sigma.end(), 0.0));
    }
    return true;
}

// Every learner over the batch's runs (one network shape), learner by learner.
template <std::size_t In, std::size_t H, std::size_t J>
bool run_shape(const Dataset* const* data, const std::uint64_t* seeds, const Splits* const* splits,
               std::size_t n, std::vector<PrecisionResult>& results, std::string* error, std::size_t& failed_lane) {
    std::vector<std::vector<double>> rewards(n, std::vector<double>(data[0]->rows()));
    std::vector<const Split*> lane_splits(n);
    std::vector<PrecisionLearner*> out(n);
    bool ok = true;
    for_each_learner([&](auto id) {
        constexpr LearnerId L = decltype(id)::value;
        constexpr std::size_t l = static_cast<std::size_t>(L);
        if (!ok) return;
        for (std::size_t k = 0; k < n; ++k) {
            lane_splits[k] = splits[k] != nullptr ? &(*splits[k])[l] : nullptr;
            out[k] = &results[k].learners[l];
        }
        LaneFailure failed;
        ok = run_learner<AgentOf<L, double, In, H, J>>(data, seeds, lane_splits.data(), n, rewards.data(), out.data(), failed);
        if (!ok) {
            failed_lane = failed.lane;
            if (error) *error = std::string(learners[l].slug) + ", " + failed.why;
        }
    });
    return ok;
}

// ------------------------------------------------------------ order
std::size_t dataset_index(DataSetId d) noexcept {
    const auto all = all_datasets();
    for (std::size_t i = 0; i < all.size(); ++i)
        if (all[i].arm == d.arm && all[i].shape == d.shape) return i;
    return all.size();
}

std::string number(const char* fmt, double v) {
    char buf[64];
    std::snprintf(buf, sizeof buf, fmt, v);
    return buf;
}

}  // namespace

std::string format_label(int bits) {
    if (bits == double_bits) return "double";
    char buf[16];
    std::snprintf(buf, sizeof buf, "b%02d", bits);
    return buf;
}

// ------------------------------------------------------------ formats
Ranges ranges_of(const std::vector<const PrecisionResult*>& double_runs) {
    Ranges r{};
    for (const PrecisionResult* run : double_runs)
        for (std::size_t l = 0; l < learner_count; ++l)
            for (std::size_t q = 0; q < quantity_count; ++q)
                r[l][q] = std::max(r[l][q], run->learners[l].max_abs[q]);
    return r;
}

Splits splits_for(const Ranges& ranges, int bits, const PrecisionConfig& config) {
    Splits s{};
    for (std::size_t l = 0; l < learner_count; ++l)
        for (std::size_t q = 0; q < quantity_count; ++q)
            s[l][q] = format_with(bits, config.int_bits[q] >= 0 ? config.int_bits[q]
                                                                : integer_bits_for(ranges[l][q], config.margin));
    return s;
}

std::optional<std::vector<PrecisionResult>> run_precision_tasks(const PrecisionConfig& config,
                                                               const std::vector<PrecisionTask>& tasks,
                                                               const std::vector<const Splits*>& splits,
                                                               std::string* error) {
    bool one_kind = !tasks.empty() && tasks.size() <= population_lanes && splits.size() == tasks.size();
    for (std::size_t k = 0; one_kind && k < tasks.size(); ++k)
        one_kind = tasks[k].bits == tasks[0].bits && tasks[k].dataset.shape == tasks[0].dataset.shape &&
                   (splits[k] == nullptr) == (tasks[k].bits == double_bits);
    if (!one_kind) {
        if (error)
            *error = "run_precision_tasks: " + std::to_string(tasks.size()) + " tasks and " +
                     std::to_string(splits.size()) + " splits (1 to " + std::to_string(population_lanes) +
                     " tasks, all of one format and network shape, with splits for a quantized format only)";
        return std::nullopt;
    }
    const std::size_t n = tasks.size();
    std::vector<TaskId> runs;
    std::vector<PrecisionResult> results(n);
    for (std::size_t k = 0; k < n; ++k) {
        const PrecisionTask& t = tasks[k];
        runs.push_back({t.dataset, t.run});
        results[k].dataset = t.dataset;
        results[k].run = t.run;
        results[k].bits = t.bits;
        results[k].trials = config.trials;
    }
    const detail::BatchData batch(runs, config.trials, config.seed);
    std::string why;
    std::size_t failed = 0;
    bool ok = false;
    switch (tasks[0].dataset.shape) {
#define SRL_SHAPE(in, hidden, outputs)                                                                   \
    case Shape::s##in##x##outputs:                                                                       \
        ok = run_shape<in, hidden, outputs>(batch.lanes.data(), batch.seeds.data(), splits.data(), n, results, &why, failed); \
        break;
#include <srl/host/datasets.def>
    }
    if (!ok) {
        const PrecisionTask& t = tasks[failed < n ? failed : 0];
        if (error)
            *error = format_label(t.bits) + " " + std::string(to_string(t.dataset.arm)) + " " +
                     std::string(to_string(t.dataset.shape)) + " run " + std::to_string(t.run) + ": " + why;
        return std::nullopt;
    }
    return results;
}

std::optional<PrecisionResult> run_precision_task(const PrecisionConfig& config, DataSetId dataset, std::size_t run,
                                                  int bits, const Splits* splits, std::string* error) {
    auto one = run_precision_tasks(config, {PrecisionTask{bits, dataset, run}}, {splits}, error);
    if (!one) return std::nullopt;
    return std::move(one->front());
}

// ------------------------------------------------------------ tasks and parts
std::vector<PrecisionTask> precision_grid(const std::vector<int>& bits, std::size_t runs) {
    std::vector<PrecisionTask> tasks;
    for (const int b : bits)
        for (const TaskId& t : grid(runs)) tasks.push_back({b, t.dataset, t.run});
    return tasks;
}

std::vector<std::vector<std::size_t>> precision_batches(const std::vector<PrecisionTask>& tasks,
                                                       const std::vector<std::size_t>& todo) {
    std::vector<int> formats;  // in the order of their first task in todo
    for (const std::size_t i : todo)
        if (std::find(formats.begin(), formats.end(), tasks[i].bits) == formats.end()) formats.push_back(tasks[i].bits);
    std::vector<TaskId> runs;  // the tasks as the replication's, for its grouping rule
    for (const PrecisionTask& t : tasks) runs.push_back({t.dataset, t.run});
    std::vector<std::vector<std::size_t>> out;
    for (const int b : formats) {
        std::vector<std::size_t> of_format;
        for (const std::size_t i : todo)
            if (tasks[i].bits == b) of_format.push_back(i);
        for (std::vector<std::size_t>& batch : batches(runs, of_format)) out.push_back(std::move(batch));
    }
    return out;
}

std::string precision_part_name(int bits, DataSetId dataset, std::size_t run) {
    return format_label(bits) + "-" + part_name(dataset, run);
}

std::uint64_t precision_hash(const PrecisionConfig& config, int bits, const Splits* splits) {
    std::ostringstream key;
    key << "srl-precision/1|srl " << srl::version::string << "|trials " << config.trials << "|seed " << config.seed
        << "|source " << source_hash() << "|learners";
    for (const LearnerInfo& l : learners) key << ' ' << l.slug;
    key << "|format " << format_label(bits);
    if (splits != nullptr) {
        for (std::size_t l = 0; l < learner_count; ++l) {
            key << '|' << learners[l].slug;
            for (std::size_t q = 0; q < quantity_count; ++q)
                key << ' ' << quantity_names[q] << ' ' << (*splits)[l][q].int_bits << '.' << (*splits)[l][q].frac_bits;
        }
    }
    const std::string text = key.str();
    return detail::fnv1a(text, text.size());
}

std::uint64_t precision_part_size() noexcept {
    constexpr std::uint64_t per_learner = window_count * 16 + quantity_count * 8 + quantity_count * 8 + 8 +
                                          quantity_count * 8 + 4 + 4;
    return 8 + 8 + 1 + 1 + 4 + 4 + 1 + 4 + learner_count * per_learner + 8;
}

std::string encode_precision_part(std::uint64_t hash, const PrecisionResult& r) {
    using detail::put;
    using detail::put_f64;
    std::string b(magic);
    b.reserve(static_cast<std::size_t>(precision_part_size()));
    put(b, hash, 8);
    put(b, static_cast<std::uint64_t>(r.dataset.arm), 1);
    put(b, static_cast<std::uint64_t>(r.dataset.shape), 1);
    put(b, r.run, 4);
    put(b, r.trials, 4);
    put(b, static_cast<std::uint64_t>(r.bits), 1);
    put(b, learner_count, 4);
    for (const PrecisionLearner& l : r.learners) {
        for (const WindowStats& w : l.windows) {
            put_f64(b, w.mean);
            put_f64(b, w.sd);
        }
        for (const double m : l.max_abs) put_f64(b, m);
        for (const std::uint64_t s : l.counts.saturated) put(b, s, 8);
        put(b, l.counts.eps_bounded, 8);
        for (const std::uint64_t n : l.rounded) put(b, n, 8);
        put(b, l.sigma_zero, 4);
        put(b, l.sigmas, 4);
    }
    detail::seal(b);
    return b;
}

PrecisionPartRead read_precision_part(const std::string& path, std::uint64_t hash, const PrecisionTask& task,
                                      std::size_t expected_trials) {
    PrecisionPartRead out;
    auto fail = [&](PartState state, const std::string& why) {
        out.state = state;
        out.error = "'" + path + "': " + why;
        return out;
    };
    detail::PartBytes file = detail::read_part_bytes(path, magic, precision_part_size());
    if (file.state != PartState::ok) {
        out.state = file.state;
        out.error = std::move(file.error);
        return out;
    }
    detail::Reader rd(file.bytes);
    std::uint64_t h = 0, arm = 0, shape = 0, run = 0, trials = 0, bits = 0, n = 0;
    rd.get(h, 8);
    rd.get(arm, 1);
    rd.get(shape, 1);
    rd.get(run, 4);
    rd.get(trials, 4);
    rd.get(bits, 1);
    rd.get(n, 4);
    if (h != hash)
        return fail(PartState::invalid,
                    "from another configuration (trials, seed, learners, formats, ranges, version or source code differ)");
    if (n != learner_count || arm >= std::size(all_arms) || shape >= std::size(all_shapes) || trials != expected_trials)
        return fail(PartState::invalid, "header does not match");
    PrecisionResult r;
    r.dataset = {static_cast<Arm>(arm), static_cast<Shape>(shape)};
    r.run = static_cast<std::size_t>(run);
    r.bits = static_cast<int>(bits);
    r.trials = static_cast<std::size_t>(trials);
    if (r.dataset.arm != task.dataset.arm || r.dataset.shape != task.dataset.shape || r.run != task.run ||
        r.bits != task.bits)
        return fail(PartState::invalid, "holds another task");
    for (PrecisionLearner& l : r.learners) {
        for (WindowStats& w : l.windows) {
            rd.get_f64(w.mean);
            rd.get_f64(w.sd);
        }
        for (double& m : l.max_abs) rd.get_f64(m);
        for (std::uint64_t& s : l.counts.saturated) rd.get(s, 8);
        rd.get(l.counts.eps_bounded, 8);
        for (std::uint64_t& c : l.rounded) rd.get(c, 8);
        std::uint64_t zero = 0, sigmas = 0;
        rd.get(zero, 4);
        rd.get(sigmas, 4);
        l.sigma_zero = static_cast<std::uint32_t>(zero);
        l.sigmas = static_cast<std::uint32_t>(sigmas);
    }
    if (!rd.checksum_ok()) return fail(PartState::invalid, "checksum mismatch: the file is corrupt");
    out.state = PartState::ok;
    out.result = std::move(r);
    return out;
}

// ------------------------------------------------------------ outputs
bool write_precision_runs_csv(const std::string& path, const std::vector<const PrecisionResult*>& results,
                              std::string* error) {
    std::vector<const PrecisionResult*> sorted = results;
    std::sort(sorted.begin(), sorted.end(), [](const PrecisionResult* a, const PrecisionResult* b) {
        const auto key = [](const PrecisionResult* r) {
            return std::make_tuple(dataset_index(r->dataset), r->bits, r->run);
        };
        return key(a) < key(b);
    });
    std::string out = "arm,shape,learner,bits,run,mean_entire,sd_entire,mean_pre,sd_pre,mean_post,sd_post";
    for (const char* prefix : {"max_", "saturated_", "rounded_"})
        for (const char* q : quantity_names) out += "," + std::string(prefix) + q;
    out += ",eps_bounded,sigma_zero,sigmas\n";
    // rows: data set, learner, format, run
    std::size_t begin = 0;
    while (begin < sorted.size()) {
        std::size_t end = begin;
        while (end < sorted.size() && dataset_index(sorted[end]->dataset) == dataset_index(sorted[begin]->dataset)) ++end;
        for (std::size_t l = 0; l < learner_count; ++l) {
            for (std::size_t i = begin; i < end; ++i) {
                const PrecisionResult& r = *sorted[i];
                const PrecisionLearner& x = r.learners[l];
                out += std::string(to_string(r.dataset.arm)) + "," + std::string(to_string(r.dataset.shape)) + "," +
                       learners[l].slug + "," + (r.bits == double_bits ? std::string("double") : std::to_string(r.bits)) +
                       "," + std::to_string(r.run);
                for (const WindowStats& w : x.windows) out += "," + number("%.17g", w.mean) + "," + number("%.17g", w.sd);
                for (const double m : x.max_abs) out += "," + number("%.17g", m);
                for (const std::uint64_t s : x.counts.saturated) out += "," + std::to_string(s);
                for (const std::uint64_t c : x.rounded) out += "," + std::to_string(c);
                out += "," + std::to_string(x.counts.eps_bounded) + "," + std::to_string(x.sigma_zero) + "," +
                       std::to_string(x.sigmas) + "\n";
            }
        }
        begin = end;
    }
    return write_file_atomic(path, out, error);
}

bool write_precision_splits_csv(const std::string& path, const std::vector<DataSetId>& datasets,
                                const std::vector<Ranges>& ranges, const PrecisionConfig& config, std::string* error) {
    std::string out = "arm,shape,learner";
    for (const char* q : quantity_names) out += ",max_" + std::string(q);
    out += ",margin,bits";
    for (const char* q : quantity_names) out += ",int_" + std::string(q) + ",frac_" + std::string(q);
    out += "\n";
    for (std::size_t d = 0; d < datasets.size() && d < ranges.size(); ++d) {
        for (std::size_t l = 0; l < learner_count; ++l) {
            for (const int bits : config.bits) {
                const Splits s = splits_for(ranges[d], bits, config);
                out += std::string(to_string(datasets[d].arm)) + "," + std::string(to_string(datasets[d].shape)) + "," +
                       learners[l].slug;
                for (const double m : ranges[d][l]) out += "," + number("%.17g", m);
                out += "," + number("%.17g", config.margin) + "," + std::to_string(bits);
                for (const QFormat& f : s[l]) out += "," + std::to_string(f.int_bits) + "," + std::to_string(f.frac_bits);
                out += "\n";
            }
        }
    }
    return write_file_atomic(path, out, error);
}

}  // namespace srl::host
