// SPDX-License-Identifier: MIT
// srl_bench_population: srl::Population against the single Agent, on the paper's largest
// network (6x6 SSRL: In 6, Hidden 7, Out 6) in double and float, measured in one run:
//  - ns per agent-trial (act + reward + learn of every lane, divided by the lanes) for several
//    lane counts on every instruction set of host/simd that this CPU has, the dispatched one
//    marked; ns per trial of the single Agent (as srl replicate runs it); their ratio; the
//    targets;
//  - instructions per agent-trial counted by valgrind's callgrind (this program run under it
//    with --count: the instruction count of N2 trials minus that of N1, over the agent-trials
//    in between, as host/scripts/callgrind.sh does for the Agent). valgrind has no AVX-512:
//    under it the dispatch takes AVX2.
// Every lane reads the benchmark's data set (PUMA, seed 1, run 0) from its own row offset, and
// a fresh Population (fresh seeds) starts every --rows trials, as a fresh Agent does in
// srl_bench. Figures only: nothing here passes or fails. Markdown on stdout.
#include "bench_common.hpp"
#include "bench_timing.hpp"

#include <srl/host/simd.hpp>
#include <srl/population.hpp>

#include <CLI/CLI.hpp>

#include <cstdio>
#include <cstdlib>
#include <memory>
#include <optional>
#include <string>
#include <thread>
#include <type_traits>
#include <unistd.h>
#include <vector>

namespace {

using namespace srl;
using namespace srl::bench;
namespace simd = srl::host::simd;
using simd::Isa;

constexpr std::size_t In = 6, H = 7, J = 6;
template <class T> using Learner = SSRL<T, In, H, J>;

/// Lanes SSRL learners in a Population, over the data: lane l reads row (pos + l rows / Lanes)
/// mod rows; a fresh Population every `rows` trials.
template <class T, std::size_t Lanes> class PopulationRunner {
    using P = Population<Learner<T>, Lanes>;

public:
    explicit PopulationRunner(const CoreData<T, In, J>& data) : data_(data) {}

    /// n trials of every lane, compiled for isa.
    void run(std::uint64_t n, Isa isa) {
        simd::run(isa, [&] {
            const std::size_t rows = data_.states.size();
            std::array<typename P::state_type, Lanes> states;
            std::array<T, Lanes> rewards;
            for (std::uint64_t t = 0; t < n; ++t) {
                if (!pop_ || pos_ == rows) restart();
                for (std::size_t l = 0; l < Lanes; ++l) states[l] = data_.states[row(l)];
                const auto& actions = pop_->act(states);
                for (std::size_t l = 0; l < Lanes; ++l) rewards[l] = srl::reward(data_.targets[row(l)], actions[l]);
                ok_ &= pop_->learn(rewards) == Status::ok;
                ++pos_;
            }
        });
    }
    bool ok() const noexcept { return ok_; }

private:
    std::size_t row(std::size_t l) const noexcept {
        const std::size_t rows = data_.states.size();
        return (pos_ + l * (rows / Lanes)) % rows;
    }
    void restart() {
        std::array<std::uint64_t, Lanes> seeds{};
        for (auto& s : seeds) s = ++seed_;
        pop_ = std::make_unique<P>(Params<T>{}, seeds);
        pos_ = 0;
    }

    const CoreData<T, In, J>& data_;
    std::unique_ptr<P> pop_;
    std::size_t pos_ = 0;
    std::uint64_t seed_ = 0;
    bool ok_ = true;
};

template <class F> void for_each_lane_count(F&& f) {
    f(std::integral_constant<std::size_t, 4>{});
    f(std::integral_constant<std::size_t, 8>{});
    f(std::integral_constant<std::size_t, 16>{});
    f(std::integral_constant<std::size_t, 32>{});
}

/// The targets of the measured figures.
struct Target {
    double population_ns;  ///< at most, per agent-trial
    double speedup;        ///< at least, over the single Agent (0: none)
};
Target target_for(const std::string& scalar) { return scalar == "double" ? Target{80, 4} : Target{50, 0}; }
constexpr double agent_target_ns = 250;

struct Row {
    std::string scalar;
    std::size_t lanes;
    Isa isa;
    Timing population;
    double agent_ns;
};

/// The single Agent run by simd::run on one instruction set.
struct AgentRow {
    std::string scalar;
    Isa isa;
    double ns;
};

template <class T>
void measure_scalar(const host::Dataset& data, const Options& opt, std::vector<Row>& rows, double& agent_ns,
                    std::vector<AgentRow>& agents) {
    const CoreData<T, In, J> core(data);
    CoreRunner<Learner<T>> agent(core);
    const Timing a = measure([&](std::uint64_t k) { agent.run(k); }, 1.0, opt);
    if (!agent.ok()) {
        std::fprintf(stderr, "srl_bench_population: an Agent trial failed\n");
        std::exit(1);
    }
    agent_ns = a.median;
    // the same Agent compiled for each instruction set by the dispatcher (the same bits: no FMA)
    for (Isa isa : {Isa::baseline, Isa::avx2, Isa::avx512}) {
        if (!simd::supported(isa)) continue;
        CoreRunner<Learner<T>> one(core);
        const Timing t = measure([&](std::uint64_t k) { simd::run(isa, [&] { one.run(k); }); }, 1.0, opt);
        if (!one.ok()) {
            std::fprintf(stderr, "srl_bench_population: an Agent trial failed\n");
            std::exit(1);
        }
        agents.push_back({scalar_traits<T>::name, isa, t.median});
    }
    for_each_lane_count([&](auto lanes) {
        constexpr std::size_t L = decltype(lanes)::value;
        for (Isa isa : {Isa::baseline, Isa::avx2, Isa::avx512}) {
            if (!simd::supported(isa)) continue;
            PopulationRunner<T, L> pop(core);
            const Timing t = measure([&](std::uint64_t k) { pop.run(k, isa); }, static_cast<double>(L), opt);
            if (!pop.ok()) {
                std::fprintf(stderr, "srl_bench_population: a Population trial failed\n");
                std::exit(1);
            }
            rows.push_back({scalar_traits<T>::name, L, isa, t, a.median});
            std::fprintf(stderr, ".");
        }
    });
}

/// The 42 standard normals of a 6x6 SSRL trial, per lane: as the Agent draws them (the scalar
/// ziggurat, one lane after another), as the Population does (lanes::standard_normals: the fast
/// path for all lanes, the slow path per lane that missed), and the fast path alone (every
/// word taken as a hit: not the right deviates, the cost without the rare path).
struct DrawTimes {
    Timing scalar, population, fast_only;
};
template <class T, std::size_t Lanes> DrawTimes measure_draws(Isa isa, const Options& opt) {
    constexpr std::size_t S = Learner<T>::sigma_count;
    using G = srl::detail::lanes::Generators<Lanes>;
    G g{};
    for (std::size_t l = 0; l < Lanes; ++l) g.set(l, Xoshiro128ss(std::uint64_t{l + 1}));
    std::array<std::array<T, Lanes>, S> z{};
    DrawTimes d;
    Xoshiro128ss one(std::uint64_t{7});
    d.scalar = measure(
        [&](std::uint64_t k) {
            for (std::uint64_t n = 0; n < k; ++n) {
                Xoshiro128ss local = one;  // as Agent::draw_noise
                for (std::size_t s = 0; s < S; ++s) z[s][0] = scalar_traits<T>::standard_normal(local);
                one = local;
                keep(z[0][0]);
            }
        },
        1.0, opt);
    d.population = measure(
        [&](std::uint64_t k) {
            simd::run(isa, [&] {
                for (std::uint64_t n = 0; n < k; ++n) {
                    srl::detail::lanes::standard_normals<T, Lanes, S>(g, z);
                    keep(z[0][0]);
                }
            });
        },
        static_cast<double>(Lanes), opt);
    d.fast_only = measure(
        [&](std::uint64_t k) {
            simd::run(isa, [&] {
                std::array<G, 2> gen{g, g};
                std::array<std::uint32_t, Lanes> word{};
                std::array<std::uint32_t, Lanes> missed{};
                // the step the Population takes: double in 16 lanes or more on AVX-512 looks its
                // thresholds up by permutes (srl/detail/lanes.hpp)
                const bool wide = std::is_same_v<T, double> && Lanes >= 16 && srl::detail::lanes::wide_lookup_now();
                for (std::uint64_t n = 0; n < k; ++n) {
                    for (std::size_t s = 0; s < S; ++s) {
                        if (wide) {
                            srl::detail::lanes::normal_fast_wide<T, Lanes>(gen[s % 2], gen[(s + 1) % 2], s % 32, word, z[s], missed);
                        } else {
                            srl::detail::lanes::normal_fast<T, Lanes>(gen[s % 2], gen[(s + 1) % 2], s % 32, word, z[s], missed);
                        }
                    }
                    keep(z[0][0]);
                    keep(missed[0]);
                }
                g = gen[S % 2];
            });
        },
        static_cast<double>(Lanes), opt);
    return d;
}

/// The --count mode: n trials of `lanes` lanes (0: the single Agent) on the selected instruction set.
template <class T> int count_trials(const host::Dataset& data, std::size_t lanes, std::uint64_t n) {
    const CoreData<T, In, J> core(data);
    bool ok = true;
    bool known = lanes == 0;
    if (lanes == 0) {
        CoreRunner<Learner<T>> agent(core);
        agent.run(n);
        ok = agent.ok();
    }
    for_each_lane_count([&](auto l) {
        constexpr std::size_t L = decltype(l)::value;
        if (L != lanes) return;
        known = true;
        PopulationRunner<T, L> pop(core);
        pop.run(n, simd::selected());
        ok = pop.ok();
    });
    if (!known) {
        std::fprintf(stderr, "srl_bench_population: --lanes %zu: expected 0 (the Agent), 4, 8, 16 or 32\n", lanes);
        return 2;
    }
    std::printf("%s %zu lanes, %s: %llu trials\n", scalar_traits<T>::name, lanes, simd::name(simd::selected()),
                static_cast<unsigned long long>(n));
    return ok ? 0 : 1;
}

/// Instructions per agent-trial under callgrind, from two runs of this program (--count n1, n2).
std::optional<double> callgrind(const std::string& scalar, std::size_t lanes, std::uint64_t n1, std::uint64_t n2) {
    char self[4096] = {};
    const ssize_t len = readlink("/proc/self/exe", self, sizeof self - 1);
    if (len <= 0) return std::nullopt;
    const std::string exe(self, static_cast<std::size_t>(len));
    char dir_template[] = "/tmp/srl-bench-population-XXXXXX";
    const char* dir = mkdtemp(dir_template);
    if (dir == nullptr) return std::nullopt;
    auto count = [&](std::uint64_t n) -> std::optional<double> {
        const std::string out = std::string(dir) + "/cg." + std::to_string(n);
        const std::string cmd = "valgrind --tool=callgrind --callgrind-out-file='" + out + "' '" + exe + "' --count " +
                                std::to_string(n) + " --scalar " + scalar + " --lanes " + std::to_string(lanes) +
                                " > /dev/null 2>&1";
        if (std::system(cmd.c_str()) != 0) return std::nullopt;
        std::ifstream in(out);
        std::string line;
        while (std::getline(in, line)) {
            if (line.rfind("summary: ", 0) == 0) return std::strtod(line.c_str() + 9, nullptr);
        }
        return std::nullopt;
    };
    const auto i1 = count(n1);
    const auto i2 = count(n2);
    const std::string cleanup = std::string("rm -rf '") + dir + "'";
    if (std::system(cleanup.c_str()) != 0) std::fprintf(stderr, "srl_bench_population: could not remove %s\n", dir);
    if (!i1 || !i2) return std::nullopt;
    const double agents = static_cast<double>(lanes == 0 ? 1 : lanes);
    return (*i2 - *i1) / (static_cast<double>(n2 - n1) * agents);
}

const char* mark(bool met) { return met ? "met" : "missed"; }

}  // namespace

int main(int argc, char** argv) {
    CLI::App app{"srl_bench_population: srl::Population vs the single Agent, 6x6 SSRL in double and float, per "
                 "instruction set (figures only; Markdown on stdout)"};
    Options opt;
    std::uint64_t count = 0;
    std::string scalar = "double";
    std::size_t lanes = 8;
    bool no_callgrind = false;
    app.add_option("--reps", opt.reps, "repetitions per figure (the median is printed)")
        ->check(CLI::Range(1, 101))
        ->capture_default_str();
    app.add_option("--seconds", opt.seconds, "CPU seconds per repetition")->check(CLI::Range(0.001, 10.0))->capture_default_str();
    app.add_option("--rows", opt.rows, "rows of the data set (a fresh Population every `rows` trials)")
        ->check(CLI::Range(std::size_t{100}, std::size_t{1000000}))
        ->capture_default_str();
    app.add_flag("--no-callgrind", no_callgrind, "leave out the instruction counts (valgrind runs)");
    app.add_option("--count", count, "only run this many trials (for callgrind) of --scalar with --lanes, and exit")
        ->check(CLI::Range(std::uint64_t{1}, std::uint64_t{1} << 40));
    app.add_option("--scalar", scalar, "with --count: double or float")->check(CLI::IsMember({"double", "float"}));
    app.add_option("--lanes", lanes, "with --count: 4, 8, 16 or 32 (0: the single Agent)");
    CLI11_PARSE(app, argc, argv);

    const host::Dataset data = bench_dataset(host::Shape::s6x6, opt.rows);
    if (count != 0) return scalar == "double" ? count_trials<double>(data, lanes, count) : count_trials<float>(data, lanes, count);

    const double cpu0 = cpu_now();
    std::printf("### srl_bench_population\n\n");
    std::printf("- machine: %s (cpu family %s, model %s), %ld cores available, %u online; load average at start %s\n",
                first_line_with("/proc/cpuinfo", "model name").c_str(), first_line_with("/proc/cpuinfo", "cpu family").c_str(),
                first_line_with("/proc/cpuinfo", "model\t").c_str(), cores_available(), std::thread::hardware_concurrency(),
                load_average().c_str());
    std::printf("- compiler: %s, build type %s, flags `%s`; srl %s\n", __VERSION__, SRL_BENCH_BUILD_TYPE, SRL_BENCH_FLAGS,
                srl::version::string);
    std::printf("- instruction sets: this CPU up to %s; dispatched: %s (SRL_SIMD=%s)\n", simd::name(simd::detected()),
                simd::name(simd::selected()), std::getenv("SRL_SIMD") != nullptr ? std::getenv("SRL_SIMD") : "unset");
    std::printf("- method: one thread; median of %d repetitions of ~%.3g s each, thread CPU time; 6x6 SSRL (6, 7, 6); "
                "data: PUMA, seed 1, run 0, %zu rows, every lane from its own row offset; a fresh learner every %zu "
                "trials\n\n",
                opt.reps, opt.seconds, opt.rows, opt.rows);
    std::fflush(stdout);

    std::vector<Row> rows;
    double agent_double = 0, agent_float = 0;
    std::vector<AgentRow> agents;
    measure_scalar<double>(data, opt, rows, agent_double, agents);
    measure_scalar<float>(data, opt, rows, agent_float, agents);
    std::fprintf(stderr, "\n");

    std::printf("| scalar | lanes | instruction set | Population, ns per agent-trial | spread | single Agent, ns per "
                "trial | speed-up | target |\n");
    std::printf("|---|---:|---|---:|---:|---:|---:|---|\n");
    for (const Row& r : rows) {
        const Target tg = target_for(r.scalar);
        const double speedup = r.agent_ns / r.population.median;
        const bool met = r.population.median <= tg.population_ns && (tg.speedup == 0 || speedup >= tg.speedup);
        std::string target = "<= " + std::to_string(static_cast<int>(tg.population_ns)) + " ns";
        if (tg.speedup > 0) target += ", >= " + std::to_string(static_cast<int>(tg.speedup)) + "x";
        std::printf("| %s | %zu | %s%s | %.1f | %.0f%% | %.1f | %.2fx | %s: %s |\n", r.scalar.c_str(), r.lanes,
                    simd::name(r.isa), r.isa == simd::selected() ? " (dispatched)" : "", r.population.median,
                    100 * r.population.spread(), r.agent_ns, speedup, target.c_str(), mark(met));
    }
    std::printf("\nSingle Agent (the core as built, one trial at a time): double %.1f ns, float %.1f ns per trial; "
                "target <= %.0f ns: double %s, float %s.\n\n",
                agent_double, agent_float, agent_target_ns, mark(agent_double <= agent_target_ns),
                mark(agent_float <= agent_target_ns));
    std::printf("The single Agent compiled for each instruction set by srl::host::simd::run (the same code and bits: "
                "no FMA), ns per trial:\n\n| scalar | instruction set | ns per trial | target |\n|---|---|---:|---|\n");
    for (const AgentRow& a : agents) {
        std::printf("| %s | %s%s | %.1f | <= %.0f ns: %s |\n", a.scalar.c_str(), simd::name(a.isa),
                    a.isa == simd::selected() ? " (dispatched)" : "", a.ns, agent_target_ns, mark(a.ns <= agent_target_ns));
    }
    std::printf("\n");

    std::printf("The 42 standard normals of one trial alone, ns per lane, 16 lanes on %s: as the Agent draws them "
                "(the scalar ziggurat), as the Population does (the fast path for all lanes, the slow path for each "
                "lane that missed) and the fast path alone (every word taken as a hit: the cost without the rare "
                "path):\n\n",
                simd::name(simd::selected()));
    std::printf("| scalar | as the Agent draws | as the Population draws | fast path alone |\n|---|---:|---:|---:|\n");
    {
        const DrawTimes dd = measure_draws<double, 16>(simd::selected(), opt);
        const DrawTimes df = measure_draws<float, 16>(simd::selected(), opt);
        std::printf("| double | %.1f | %.1f | %.1f |\n", dd.scalar.median, dd.population.median, dd.fast_only.median);
        std::printf("| float | %.1f | %.1f | %.1f |\n\n", df.scalar.median, df.population.median, df.fast_only.median);
    }

    if (!no_callgrind) {
        if (std::system("valgrind --version > /dev/null 2>&1") != 0) {
            std::printf("Instructions per agent-trial: valgrind is not installed (apt-get install valgrind).\n\n");
        } else {
            std::printf("Instructions per agent-trial (callgrind: (I(%d) - I(%d)) / (%d trials x lanes); valgrind "
                        "reports no AVX-512, so the dispatch takes AVX2 under it):\n\n",
                        12000, 2000, 10000);
            std::printf("| scalar | single Agent | Population, 8 lanes | Population, 16 lanes |\n");
            std::printf("|---|---:|---:|---:|\n");
            for (const char* s : {"double", "float"}) {
                std::printf("| %s |", s);
                for (std::size_t l : {std::size_t{0}, std::size_t{8}, std::size_t{16}}) {
                    const auto i = callgrind(s, l, 2000, 12000);
                    if (i) {
                        std::printf(" %.0f |", *i);
                    } else {
                        std::printf(" (failed) |");
                    }
                    std::fflush(stdout);
                }
                std::printf("\n");
            }
            std::printf("\n");
        }
    }
    std::printf("Run: %.1f s CPU; load average at end: %s.\n", cpu_now() - cpu0, load_average().c_str());
    return 0;
}
