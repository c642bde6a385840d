// SPDX-License-Identifier: MIT
// srl_bench: how fast the learners run on this machine, and how far that is from
// what the machine's own arithmetic would allow.
//
// For every learner x network shape x scalar type it reports nanoseconds per trial
// (act + reward + learn, one thread) on a generated PUMA data set, next to the Eigen
// reference (srl::ref::Model) measured in the same run on the same inputs; an
// operation count per trial derived from the dimensions (bench_common.hpp states the
// formulas) with the time this machine's measured per-operation costs would give; the
// samplers alone; and what the figures imply for the full replication grid.
//
// Every figure is the median over --reps repetitions of about --seconds each, in the
// thread's CPU time (CLOCK_THREAD_CPUTIME_ID: time the thread was descheduled on a
// shared machine does not count). Figures only: nothing here passes or fails.
// Output is Markdown, to paste into docs/PERFORMANCE.md.
#include "bench_common.hpp"
#include "bench_timing.hpp"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <random>
#include <sched.h>
#include <string>
#include <thread>
#include <unistd.h>
#include <vector>

#if defined(__GNUC__) && !defined(__clang__)
// Scalar throughput: keep GCC from packing the independent chains into SIMD registers.
#define SRL_BENCH_SCALAR __attribute__((noinline, optimize("no-tree-vectorize")))
#else
#define SRL_BENCH_SCALAR __attribute__((noinline))
#endif
#define SRL_BENCH_NOINLINE __attribute__((noinline))

namespace {

using namespace srl;
using namespace srl::bench;

// ------------------------------------------------------------------ primitives
constexpr int batch = 64;    // operations per call in the arithmetic loops
constexpr int buffer = 256;  // calls per call in the function loops

std::uint64_t g_sink_u64 = 0;

SRL_BENCH_NOINLINE void int_add_chain(std::uint64_t calls) {
    std::uint64_t x = opaque(std::uint64_t{1});
    const std::uint64_t c = opaque(std::uint64_t{3});
    for (std::uint64_t n = 0; n < calls; ++n) {
        for (int u = 0; u < batch; ++u) {
            x += c;
            __asm__ __volatile__("" : "+r"(x));  // no folding: one add per step, 1-cycle latency
        }
    }
    g_sink_u64 += x;
}

/// x = x a + b, each step waiting for the previous one.
template <class T> SRL_BENCH_SCALAR void madd_dependent(std::uint64_t calls) {
    T x = opaque(T(0.5));
    const T a = opaque(T(0.75));
    const T b = opaque(T(0.25));
    for (std::uint64_t n = 0; n < calls; ++n)
        for (int u = 0; u < batch; ++u) x = x * a + b;
    keep(x);
}

/// Eight independent chains of x = x a + b (scalar instructions).
template <class T> SRL_BENCH_SCALAR void madd_independent(std::uint64_t calls) {
    T x[8];
    for (int i = 0; i < 8; ++i) x[i] = opaque(T(0.0625 * (i + 1)));
    const T a = opaque(T(0.75));
    const T b = opaque(T(0.25));
    for (std::uint64_t n = 0; n < calls; ++n)
        for (int u = 0; u < batch / 8; ++u)
            for (int i = 0; i < 8; ++i) x[i] = x[i] * a + b;
    keep(x);
}

/// x = c / x (it alternates between two values near 1.3 and 1.5).
template <class T> SRL_BENCH_SCALAR void div_dependent(std::uint64_t calls) {
    T x = opaque(T(1.3));
    const T c = opaque(T(2.0));
    for (std::uint64_t n = 0; n < calls; ++n)
        for (int u = 0; u < batch; ++u) x = c / x;
    keep(x);
}

template <class T> SRL_BENCH_SCALAR void div_independent(std::uint64_t calls) {
    T x[8];
    for (int i = 0; i < 8; ++i) x[i] = opaque(T(1.0 + 0.0625 * i));
    const T c = opaque(T(2.0));
    for (std::uint64_t n = 0; n < calls; ++n)
        for (int u = 0; u < batch / 8; ++u)
            for (int i = 0; i < 8; ++i) x[i] = c / x[i];
    keep(x);
}

/// Inputs of exp / logistic: 256 values evenly over [-6, 6] (|lambda net| stays below 4
/// for the hidden layer of a trained network; the output layer's reach is similar).
template <class T> std::vector<T> function_inputs() {
    std::vector<T> in(buffer);
    for (int i = 0; i < buffer; ++i) in[static_cast<std::size_t>(i)] = T(-6.0 + 12.0 * (i + 0.5) / buffer);
    return in;
}

/// The machine's costs of the operations a trial is made of, in scalar type T.
struct Primitives {
    std::string scalar;
    Timing madd_dep, madd_indep, div_dep, div_indep, logistic, gauss;
    std::optional<Timing> exp;  // floating types: srl::math::exp alone
};

template <class T> Primitives measure_primitives(const Options& opt) {
    using tr = scalar_traits<T>;
    Primitives p;
    p.scalar = scalar_name<T>();
    p.madd_dep = measure([](std::uint64_t k) { madd_dependent<T>(k); }, batch, opt);
    p.madd_indep = measure([](std::uint64_t k) { madd_independent<T>(k); }, batch, opt);
    p.div_dep = measure([](std::uint64_t k) { div_dependent<T>(k); }, batch, opt);
    p.div_indep = measure([](std::uint64_t k) { div_independent<T>(k); }, batch, opt);
    const std::vector<T> in = function_inputs<T>();
    std::vector<T> out(buffer);
    p.logistic = measure(
        [&](std::uint64_t k) {
            for (std::uint64_t n = 0; n < k; ++n) {
                for (std::size_t i = 0; i < in.size(); ++i) out[i] = tr::logistic(in[i]);
                keep(out[0]);
            }
        },
        buffer, opt);
    if constexpr (std::is_floating_point_v<T>) {
        p.exp = measure(
            [&](std::uint64_t k) {
                for (std::uint64_t n = 0; n < k; ++n) {
                    for (std::size_t i = 0; i < in.size(); ++i) out[i] = math::exp(in[i]);
                    keep(out[0]);
                }
            },
            buffer, opt);
    }
    Xoshiro128ss g(std::uint64_t{42});
    p.gauss = measure(
        [&](std::uint64_t k) {
            for (std::uint64_t n = 0; n < k; ++n) {
                Xoshiro128ss local = g;  // as Agent::draw_noise: the state in registers
                for (std::size_t i = 0; i < out.size(); ++i) out[i] = tr::standard_normal(local);
                g = local;
                keep(out[0]);
            }
        },
        buffer, opt);
    return p;
}

/// ns per call of `draw()` into a buffer, as Agent::draw_noise fills eps.
template <class V, class Draw> Timing per_draw(Draw&& draw, const Options& opt) {
    std::vector<V> out(buffer);
    return measure(
        [&](std::uint64_t k) {
            for (std::uint64_t n = 0; n < k; ++n) {
                for (std::size_t i = 0; i < out.size(); ++i) out[i] = draw();
                keep(out[0]);
            }
        },
        buffer, opt);
}

/// The same for srl's generators, used as Agent::draw_noise uses them: a local copy of the
/// generator fills the buffer (so its state can stay in registers) and is written back after.
/// Drawing through a reference to a generator in memory instead adds a store-to-load
/// forwarding stall per draw on this machine (the compiler packs the four state words into
/// one 128-bit store, and the next draw reloads them one by one).
template <class V, class Gen, class Draw> Timing per_draw_local(Gen& gen, Draw&& draw, const Options& opt) {
    std::vector<V> out(buffer);
    return measure(
        [&](std::uint64_t k) {
            for (std::uint64_t n = 0; n < k; ++n) {
                Gen g = gen;
                for (std::size_t i = 0; i < out.size(); ++i) out[i] = draw(g);
                gen = g;
                keep(out[0]);
            }
        },
        buffer, opt);
}

// ------------------------------------------------------------------ learners
constexpr std::size_t arm_count = std::size(host::all_arms);

struct Cell {
    bool measured = false;
    Timing t;
};

struct Results {
    std::vector<std::string> scalars;
    std::vector<Primitives> prims;                                   // per scalar
    Cell ref[shape_count][learner_count];                            // the Eigen reference
    Cell core[shape_count][learner_count][scalar_count];             // per scalar
    std::string shape_name[shape_count];
    std::size_t dims[shape_count][3]{};
    double gen_ms[arm_count][shape_count]{};  // generate() of one 20,000-row data set, per arm and shape
};

template <class Runner> Timing time_runner(Runner& runner, const Options& opt, const char* what) {
    const Timing t = measure([&](std::uint64_t k) { runner.run(k); }, 1.0, opt);
    if (!runner.ok()) {
        std::fprintf(stderr, "srl_bench: %s: a trial failed (%s)\n", what, runner.error().c_str());
        std::exit(1);
    }
    return t;
}

void measure_learners(Results& res, const Options& opt) {
    std::size_t si = 0;
    for_each_shape([&](auto shape) {
        using S = decltype(shape);
        constexpr std::size_t In = S::inputs, H = S::hidden, J = S::outputs;
        res.shape_name[si] = std::to_string(In) + "x" + std::to_string(J);
        res.dims[si][0] = In;
        res.dims[si][1] = H;
        res.dims[si][2] = J;
        const host::Dataset data = bench_dataset(S::data_shape, opt.rows);
        const RefData ref_data(data);
        for_each_learner([&](auto id) {
            constexpr LearnerId L = decltype(id)::value;
            constexpr std::size_t li = static_cast<std::size_t>(L);
            RefRunner<AgentOf<L, double, In, H, J>> runner(ref_data);
            const std::string what = std::string(learners[li].name) + " " + res.shape_name[si] + " ref";
            res.ref[si][li] = {true, time_runner(runner, opt, what.c_str())};
            std::fprintf(stderr, ".");
        });
        std::size_t ti = 0;
        for_each_scalar([&](auto zero) {
            using T = decltype(zero);
            const CoreData<T, In, J> core_data(data);
            for_each_learner([&](auto id) {
                constexpr LearnerId L = decltype(id)::value;
                constexpr std::size_t lj = static_cast<std::size_t>(L);
                CoreRunner<AgentOf<L, T, In, H, J>> runner(core_data);
                const std::string what = std::string(learners[lj].name) + " " + res.shape_name[si] + " " + scalar_name<T>();
                res.core[si][lj][ti] = {true, time_runner(runner, opt, what.c_str())};
                std::fprintf(stderr, ".");
            });
            ++ti;
        });
        ++si;
    });
    std::fprintf(stderr, "\n");
}

void measure_generation(Results& res) {
    for (std::size_t a = 0; a < arm_count; ++a) {
        for (std::size_t s = 0; s < shape_count; ++s) {
            std::vector<double> ms;
            for (std::size_t r = 0; r < 3; ++r) {
                const double t0 = cpu_now();
                const host::Dataset d = host::generate(host::all_arms[a], host::all_shapes[s], 20000, 1, r);
                keep(d.data()[0]);
                ms.push_back((cpu_now() - t0) * 1e3);
            }
            std::sort(ms.begin(), ms.end());
            res.gen_ms[a][s] = ms[1];
        }
    }
}

// ------------------------------------------------------------------ printing
std::string fmt(const char* f, double v) {
    char b[64];
    std::snprintf(b, sizeof b, f, v);
    return b;
}

double limit_ns(const OpCount& c, const Primitives& p, bool dependent) {
    const double pairs = static_cast<double>(std::max(c.mul, c.add));
    const double madd = dependent ? p.madd_dep.median : p.madd_indep.median;
    const double div = dependent ? p.div_dep.median : p.div_indep.median;
    return pairs * madd + static_cast<double>(c.div) * div + static_cast<double>(c.logistic) * p.logistic.median +
           static_cast<double>(c.gauss) * p.gauss.median;
}

void print_header(const Options& opt) {
    std::printf("# srl_bench\n\n");
    std::printf("- machine: %s (lscpu model name; cpu family %s, model %s), %ld cores available (nproc), %u online\n",
                first_line_with("/proc/cpuinfo", "model name").c_str(),
                first_line_with("/proc/cpuinfo", "cpu family").c_str(),
                first_line_with("/proc/cpuinfo", "model\t").c_str(), cores_available(),
                std::thread::hardware_concurrency());
    std::printf("- load average at start: %s\n", load_average().c_str());
    std::printf("- compiler: %s, build type %s, flags `%s`\n", __VERSION__, SRL_BENCH_BUILD_TYPE, SRL_BENCH_FLAGS);
    std::string scalars;
    for_each_scalar([&](auto zero) { scalars += (scalars.empty() ? "" : ", ") + std::string(scalar_name<decltype(zero)>()); });
    std::printf("- srl %s; scalars: %s\n", srl::version::string, scalars.c_str());
    std::printf("- method: one thread; median of %d repetitions of ~%.3g s each, thread CPU time; "
                "data: PUMA, seed 1, run 0, %zu rows, a fresh learner every %zu trials\n\n",
                opt.reps, opt.seconds, opt.rows, opt.rows);
}

/// ns per dependent integer add: one cycle, so 1 / ns is the clock the thread actually got
/// (a virtual machine's stolen time counts as CPU time and shows up as a lower clock).
double cycle_ns(const Options& opt) {
    return measure([](std::uint64_t k) { int_add_chain(k); }, batch, opt).median;
}

void print_primitives(const Results& res, double cycle) {
    std::printf("## The machine's operation costs (ns per operation)\n\n");
    std::printf("Dependent 64-bit integer add (1 cycle): %.3f ns, i.e. about %.2f GHz while measured "
                "(measured again at the end).\n\n",
                cycle, 1.0 / cycle);
    std::printf("| scalar | multiply-add, dependent | multiply-add, 8 independent | divide, dependent | "
                "divide, 8 independent | logistic | srl::math::exp | Gaussian draw |\n");
    std::printf("|---|---:|---:|---:|---:|---:|---:|---:|\n");
    for (const Primitives& p : res.prims) {
        std::printf("| %s | %.3f | %.3f | %.3f | %.3f | %.2f | %s | %.2f |\n", p.scalar.c_str(), p.madd_dep.median,
                    p.madd_indep.median, p.div_dep.median, p.div_indep.median, p.logistic.median,
                    p.exp ? fmt("%.2f", p.exp->median).c_str() : "—", p.gauss.median);
    }
    std::printf("\nMultiply-add: x = x*a + b as two instructions (no FMA: -ffp-contract=off, baseline x86-64; "
                "fixed point: the rounding, saturating operators). Independent: 8 chains, scalar code. "
                "logistic = 1/(1 + exp(-z)) (fixed point: srl::logistic, integer only); "
                "Gaussian draw = the scalar's srl sampler into a buffer.\n\n");
}

void print_samplers(const Options& opt) {
    std::printf("## The samplers alone (ns per draw into a buffer)\n\n");
    std::printf("| sampler | ns per draw | spread |\n|---|---:|---:|\n");
    auto row = [](const char* name, const Timing& t) {
        std::printf("| %s | %.2f | %.0f%% |\n", name, t.median, 100 * t.spread());
    };
    {
        Xoshiro128ss g(std::uint64_t{7});
        row("srl::Xoshiro128ss::next() (32 random bits)", per_draw_local<std::uint32_t>(g, [](Xoshiro128ss& r) { return r.next(); }, opt));
    }
    for_each_scalar([&](auto zero) {
        using T = decltype(zero);
        Xoshiro128ss g(std::uint64_t{7});
        if constexpr (std::is_floating_point_v<T>) {
            row(("srl::ziggurat::standard_normal<" + std::string(scalar_name<T>()) + ">").c_str(),
                per_draw_local<T>(g, [](Xoshiro128ss& r) { return ziggurat::standard_normal<T>(r); }, opt));
        } else {
            row(("srl::ziggurat::standard_normal_fixed<" + std::string(scalar_name<T>()) + ">").c_str(),
                per_draw_local<T>(g, [](Xoshiro128ss& r) { return ziggurat::standard_normal_fixed<T>(r); }, opt));
        }
    });
    {
        std::mt19937 mt(7);
        row("std::mt19937 () (32 random bits)", per_draw<std::uint32_t>([&] { return static_cast<std::uint32_t>(mt()); }, opt));
    }
    {
        std::mt19937 mt(7);
        std::normal_distribution<double> nd;
        row("std::normal_distribution<double> on std::mt19937", per_draw<double>([&] { return nd(mt); }, opt));
    }
    {
        std::mt19937 mt(7);
        std::normal_distribution<float> nd;
        row("std::normal_distribution<float> on std::mt19937", per_draw<float>([&] { return nd(mt); }, opt));
    }
    {
        std::vector<double> in = function_inputs<double>();
        std::size_t i = 0;
        row("(for scale) std::exp<double>, libm",
            per_draw<double>([&] { return std::exp(in[i++ & (buffer - 1)]); }, opt));
        i = 0;
        row("(for scale) srl::math::exp<double>",
            per_draw<double>([&] { return math::exp(in[i++ & (buffer - 1)]); }, opt));
    }
    std::printf("\n");
}

void print_learners(const Results& res) {
    const std::size_t ns = res.scalars.size();
    std::printf("## ns per trial (act + reward + learn), and speed-up over the Eigen reference\n\n");
    std::printf("\"x ref\" = reference ns / core ns, both measured in this run on the same inputs "
                "(the reference: srl::ref::Model in double, fed the same noise).\n\n");
    std::printf("| shape (In,H,Out) | learner | S | Eigen ref |");
    for (const std::string& s : res.scalars) std::printf(" %s | x ref |", s.c_str());
    std::printf("\n|---|---|---:|---:|");
    for (std::size_t t = 0; t < ns; ++t) std::printf("---:|---:|");
    std::printf("\n");
    double worst_spread = 0;
    std::vector<double> spreads;
    for (std::size_t s = 0; s < shape_count; ++s) {
        for (std::size_t l = 0; l < learner_count; ++l) {
            const Cell& r = res.ref[s][l];
            std::printf("| %s (%zu,%zu,%zu) | %s | %zu | %.0f |", res.shape_name[s].c_str(), res.dims[s][0],
                        res.dims[s][1], res.dims[s][2], learners[l].name,
                        sigma_count(learners[l].noise, res.dims[s][1], res.dims[s][2]), r.t.median);
            spreads.push_back(r.t.spread());
            for (std::size_t t = 0; t < ns; ++t) {
                const Cell& c = res.core[s][l][t];
                std::printf(" %.0f | %.1f |", c.t.median, r.t.median / c.t.median);
                spreads.push_back(c.t.spread());
            }
            std::printf("\n");
        }
    }
    std::sort(spreads.begin(), spreads.end());
    worst_spread = spreads.back();
    std::printf("\nSpread of the repetitions, (max - min) / median: median %.1f%%, worst %.1f%% "
                "(large spreads mean a busy machine).\n\n",
                100 * spreads[spreads.size() / 2], 100 * worst_spread);
}

void print_limits(const Results& res) {
    std::printf("## Operation count per trial and the time this machine's arithmetic would allow\n\n");
    std::printf("Counts from the dimensions (formulas in host/bench/bench_common.hpp, `op_count`), "
                "I = In + 1, S = sigma count; logistic = one exp + 1 add + 1 div each. "
                "Limit = max(mul, add) multiply-adds + div divides + logistic calls + gauss draws at the costs "
                "above: \"indep\" with the independent-chain costs (a lower bound for scalar code), "
                "\"dep\" with the dependent ones (everything serial). \"/limit\" = measured ns / indep limit.\n\n");
    std::printf("| shape | learner | mul | add | div | logistic | gauss |");
    for (const std::string& s : res.scalars) std::printf(" %s limit indep–dep | /limit |", s.c_str());
    std::printf("\n|---|---|---:|---:|---:|---:|---:|");
    for (std::size_t t = 0; t < res.scalars.size(); ++t) std::printf("---:|---:|");
    std::printf("\n");
    for (std::size_t s = 0; s < shape_count; ++s) {
        for (std::size_t l = 0; l < learner_count; ++l) {
            const OpCount c =
                op_count(learners[l].rule, learners[l].noise, res.dims[s][0], res.dims[s][1], res.dims[s][2]);
            std::printf("| %s | %s | %zu | %zu | %zu | %zu | %zu |", res.shape_name[s].c_str(), learners[l].name,
                        c.mul, c.add, c.div, c.logistic, c.gauss);
            for (std::size_t t = 0; t < res.scalars.size(); ++t) {
                const double lo = limit_ns(c, res.prims[t], false);
                const double hi = limit_ns(c, res.prims[t], true);
                std::printf(" %.0f–%.0f | %.2f |", lo, hi, res.core[s][l][t].t.median / lo);
            }
            std::printf("\n");
        }
    }
    std::printf("\n");
}

void print_grid(const Results& res) {
    // The paper's grid: every arm x shape x 50 runs x 20,000 trials x learner.
    constexpr double runs = 50, trials = 20000, arms = arm_count, cores = 2;
    constexpr double grid_trials = arms * shape_count * runs * trials * learner_count;
    double gen_s = 0;
    std::string per_set;  // PUMA 3x3/6x3/6x6 a/b/c ms, Stanford d/e/f ms
    for (std::size_t a = 0; a < arm_count; ++a) {
        std::string shapes, ms;
        for (std::size_t s = 0; s < shape_count; ++s) {
            gen_s += res.gen_ms[a][s] * 1e-3 * runs;
            shapes += (s ? "/" : "") + std::string(host::to_string(host::all_shapes[s]));
            ms += (s ? "/" : "") + fmt("%.1f", res.gen_ms[a][s]);
        }
        per_set += (a ? ", " : "") + std::string(host::display_name(host::all_arms[a])) + " " +
                   (a ? "" : shapes + " ") + ms + " ms";
    }
    std::printf("## What this means for the replication grid\n\n");
    std::printf("Grid: %zu arms x %zu shapes x 50 runs x 20,000 trials x %zu learners = %.0f M trials; target: "
                "under 20 s wall on 2 cores, i.e. 40 core-s, %.0f ns per trial on average including the data "
                "generation. Generating the %.0f data sets (20,000 rows each) costs %.2f core-s here "
                "(per data set: %s). "
                "Projection = trials x measured ns + generation, divided by 2 cores (perfect scaling, "
                "no part-file or report time).\n\n",
                arm_count, shape_count, learner_count, grid_trials / 1e6, 40e9 / grid_trials,
                arms * shape_count * runs, gen_s, per_set.c_str());
    std::printf("| implementation | mean ns per trial | learners core-s | projected wall on 2 cores |\n");
    std::printf("|---|---:|---:|---:|\n");
    auto row = [&](const std::string& name, auto&& cell) {
        double sum_ns = 0;
        for (std::size_t s = 0; s < shape_count; ++s)
            for (std::size_t l = 0; l < learner_count; ++l) sum_ns += cell(s, l);
        const double core_s = sum_ns * 1e-9 * arms * runs * trials;
        std::printf("| %s | %.0f | %.1f | %.1f s |\n", name.c_str(), sum_ns / static_cast<double>(shape_count * learner_count), core_s,
                    (core_s + gen_s) / cores);
    };
    row("Eigen reference", [&](std::size_t s, std::size_t l) { return res.ref[s][l].t.median; });
    for (std::size_t t = 0; t < res.scalars.size(); ++t)
        row("core, " + res.scalars[t], [&](std::size_t s, std::size_t l) { return res.core[s][l][t].t.median; });
    std::printf("\n");
}

}  // namespace

int main(int argc, char** argv) {
    CLI::App app{"srl_bench: ns per trial of the learners vs the Eigen reference, operation counts, "
                 "the machine's limits and the samplers (figures only; Markdown on stdout)"};
    Options opt;
    app.add_option("--reps", opt.reps, "repetitions per figure (the median is printed)")
        ->check(CLI::Range(1, 101))
        ->capture_default_str();
    app.add_option("--seconds", opt.seconds, "CPU seconds per repetition")
        ->check(CLI::Range(0.001, 10.0))
        ->capture_default_str();
    app.add_option("--rows", opt.rows, "rows of the data set (a fresh learner every `rows` trials)")
        ->check(CLI::Range(std::size_t{100}, std::size_t{1000000}))
        ->capture_default_str();
    CLI11_PARSE(app, argc, argv);

    const auto wall0 = std::chrono::steady_clock::now();
    const double cpu0 = cpu_now();
    print_header(opt);
    std::fflush(stdout);

    Results res;
    const double cycle_start = cycle_ns(opt);
    for_each_scalar([&](auto zero) {
        using T = decltype(zero);
        res.scalars.emplace_back(scalar_name<T>());
        res.prims.push_back(measure_primitives<T>(opt));
    });
    print_primitives(res, cycle_start);
    print_samplers(opt);
    std::fflush(stdout);

    measure_learners(res, opt);
    measure_generation(res);
    print_learners(res);
    print_limits(res);
    print_grid(res);

    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    const double cpu = cpu_now() - cpu0;
    const double cycle_end = cycle_ns(opt);
    std::printf("Clock the thread got (1 / ns per dependent integer add): %.2f GHz at the start, %.2f GHz at the "
                "end.\n\n",
                1.0 / cycle_start, 1.0 / cycle_end);
    std::printf("Run: %.1f s wall, %.1f s CPU (%.0f%% of a core: the rest went to other processes); "
                "load average at end: %s.\n",
                wall, cpu, 100 * cpu / wall, load_average().c_str());
    return 0;
}
