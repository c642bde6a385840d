// SPDX-License-Identifier: MIT
// The precision study's quantized-storage model (host/experiment: quantize.hpp, precision.hpp)
// against hand-derived values: the formats' bounds and integer bits, saturation, the rounding
// grid, stochastic rounding's mean, eps derived again within 16 sigma; one quantized store of
// a real Agent's state; the double pass against the replication's own runs; the runs of a batch
// in the lanes of one srl::Population against one Agent per run written out here, and the
// batches' grouping derived by hand; the part files.
#include <srl/host/dataset.hpp>
#include <srl/host/experiment.hpp>
#include <srl/host/precision.hpp>
#include <srl/host/quantize.hpp>
#include <srl/learners.hpp>
#include <srl/srl.hpp>

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <unistd.h>

using srl::host::derive_eps;
using srl::host::format_with;
using srl::host::integer_bits_for;
using srl::host::QFormat;
using srl::host::Quantizer;
using srl::host::QuantizeCounts;

namespace {
constexpr auto sat_v = static_cast<std::size_t>(srl::host::Quantity::v);
constexpr auto sat_eps = static_cast<std::size_t>(srl::host::Quantity::eps);
}  // namespace

TEST_CASE("QFormat: bounds, ulp and the split of a total", "[precision]") {
    const QFormat q34 = QFormat::make(3, 4);  // 8 bits: [-8, 8 - 1/16]
    CHECK(q34.total_bits() == 8);
    CHECK(q34.ulp == 0.0625);
    CHECK(q34.scale == 16.0);
    CHECK(q34.max == 7.9375);
    CHECK(q34.lowest == -8.0);
    const QFormat q00 = QFormat::make(0, 7);  // [-1, 1 - 2^-7]
    CHECK(q00.max == 1.0 - 1.0 / 128);
    CHECK(q00.lowest == -1.0);
    // the integer bits never exceed the word after the sign
    CHECK(format_with(8, 10).int_bits == 7);
    CHECK(format_with(8, 10).frac_bits == 0);
    CHECK(format_with(12, 5).int_bits == 5);
    CHECK(format_with(12, 5).frac_bits == 6);
}

TEST_CASE("integer_bits_for: the fewest integer bits whose range holds margin x max", "[precision]") {
    CHECK(integer_bits_for(0.0, 1.0) == 0);
    CHECK(integer_bits_for(0.99, 1.0) == 0);
    CHECK(integer_bits_for(1.0, 1.0) == 1);  // 1 is not below 2^0
    CHECK(integer_bits_for(1.99, 1.0) == 1);
    CHECK(integer_bits_for(20.5, 1.0) == 5);   // SSRL's |w| on the 3x3 data: [-32, 32)
    CHECK(integer_bits_for(48.95, 1.0) == 6);  // REINFORCE S's |eps|
    CHECK(integer_bits_for(4.22, 2.0) == 4);   // 8.44 < 16
    CHECK(integer_bits_for(16.0, 1.0) == 5);
}

TEST_CASE("Quantizer: saturation at the format's bounds, counted", "[precision]") {
    Quantizer q(1);
    const QFormat f = QFormat::make(3, 4);
    std::uint64_t saturated = 0;
    CHECK(q(100.0, f, saturated) == 7.9375);
    CHECK(q(-100.0, f, saturated) == -8.0);
    CHECK(q(7.95, f, saturated) == 7.9375);  // above max, below 8
    CHECK(saturated == 3);
    CHECK(q(7.9375, f, saturated) == 7.9375);  // the bounds themselves are values of the format
    CHECK(q(-8.0, f, saturated) == -8.0);
    CHECK(saturated == 3);
    CHECK(q(std::nan(""), f, saturated) == 0.0);
}

TEST_CASE("Quantizer: values on the grid are kept, others go to one of their two neighbours", "[precision]") {
    Quantizer q(2);
    const QFormat f = QFormat::make(2, 5);  // ulp 1/32
    std::uint64_t saturated = 0;
    for (int k = -128; k <= 127; ++k) {
        const double x = k / 32.0;
        for (int i = 0; i < 20; ++i) REQUIRE(q(x, f, saturated) == x);
    }
    for (int i = 0; i < 2000; ++i) {
        const double x = -4.0 + 7.96875 * (i + 0.5) / 2000.0;  // inside [-4, 4 - 1/32]: no saturation
        const double down = std::floor(x * 32.0) / 32.0;
        const double r = q(x, f, saturated);
        REQUIRE((r == down || r == down + 1.0 / 32.0));
    }
    CHECK(saturated == 0);
}

TEST_CASE("Quantizer: stochastic rounding's mean is the value, over a sweep", "[precision]") {
    // x = k + p ulps: the rounded value is k + Bernoulli(p) ulps, mean x, standard error
    // sqrt(p (1 - p) / n) ulps; the mean of n draws within 5 standard errors (and 1e-9 ulp).
    Quantizer q(3);
    const QFormat f = QFormat::make(1, 3);  // ulp 1/8: coarse, so the fractions are large
    const int n = 20000;
    std::uint64_t saturated = 0;
    for (const double x : {0.3, -0.3, 1.0 / 3.0, -1.7, 0.01, -0.01, 1.5 + 1.0 / 1024, 0.0625}) {
        double sum = 0;
        for (int i = 0; i < n; ++i) sum += q(x, f, saturated);
        const double mean = sum / n;
        const double p = x * 8.0 - std::floor(x * 8.0);
        const double se = std::sqrt(p * (1 - p) / n) / 8.0;
        INFO("x = " << x << ", mean " << mean << ", se " << se);
        CHECK(std::fabs(mean - x) <= 5 * se + 1e-9);
    }
    // round to nearest would give 0 for every update below half an ulp: here the mean keeps it
    double sum = 0;
    for (int i = 0; i < n; ++i) sum += q(0.25 / 8.0, f, saturated);
    CHECK(sum / n > 0.25 / 8.0 * 0.9);
    CHECK(saturated == 0);
}

TEST_CASE("Quantizer: the same seed gives the same offsets", "[precision]") {
    Quantizer a(42), b(42), c(43);
    const QFormat f = QFormat::make(0, 4);
    std::uint64_t s = 0;
    int differ = 0;
    for (int i = 0; i < 200; ++i) {
        const double x = 0.5 / 16.0 + i * 1e-3;
        const double ra = a(x, f, s);
        REQUIRE(ra == b(x, f, s));
        differ += ra != c(x, f, s);
    }
    CHECK(differ > 0);
}

TEST_CASE("derive_eps: eps = sigma_q z rounded, never above 16 sigma_q, 0 with sigma", "[precision]") {
    Quantizer q(5);
    QuantizeCounts counts;
    const QFormat eps_fmt = QFormat::make(4, 3);  // ulp 1/8
    // sigma_q or sigma 0: eps 0
    CHECK(derive_eps(0.3, 0.1, 0.0, eps_fmt, q, counts) == 0.0);
    CHECK(derive_eps(0.0, 0.0, 0.0, eps_fmt, q, counts) == 0.0);
    // sigma_q = 2^-10, z = 8: sigma_q z = 2^-7 rounds to 0 or 1/8, but 16 sigma_q = 2^-6 < 1/8, so
    // the largest multiple of 1/8 within it is 0: always 0, and each rounding up is counted
    std::uint64_t ups = 0;
    for (int i = 0; i < 4000; ++i) {
        const double e = derive_eps(0.8, 0.1, 1.0 / 1024, eps_fmt, q, counts);  // z = 8
        REQUIRE(e == 0.0);
    }
    ups = counts.eps_bounded;
    CHECK(ups > 100);    // P(up) = 2^-7 / 2^-3 = 1/16: about 250 of 4000
    CHECK(ups < 500);
    // a sweep: |eps| <= 16 sigma_q always, and where not cut, within one ulp of sigma_q z
    counts = QuantizeCounts{};
    const QFormat fine = QFormat::make(3, 8);
    for (int i = 0; i < 20000; ++i) {
        const double sigma = 0.001 + 0.5 * (i % 97) / 97.0;
        const double z = -8.2 + 16.4 * ((i * 7919) % 10007) / 10007.0;
        const double sigma_q = std::floor(sigma * 256.0) / 256.0;
        const double e = derive_eps(sigma * z, sigma, sigma_q, fine, q, counts);
        REQUIRE(std::fabs(e) <= 16.0 * sigma_q);
        if (sigma_q > 0 && std::fabs(sigma_q * z) < fine.max - fine.ulp)
            REQUIRE(std::fabs(e - sigma_q * z) < fine.ulp);
        if (sigma_q == 0) REQUIRE(e == 0.0);
    }
}

TEST_CASE("quantize_snapshot: one store of a real Agent's state is in its formats and restores", "[precision]") {
    using Agent = srl::SSRL<double, 3, 20, 3>;
    Agent agent(srl::Params<double>{}, 99);
    const std::array<double, 3> state{0.2, 0.5, 0.9}, target{0.4, 0.6, 0.1};
    for (int t = 0; t < 300; ++t) {
        agent.act(state);
        REQUIRE(agent.learn(srl::reward(target, agent.action())) == srl::Status::ok);
    }
    const Agent::Snapshot before = agent.snapshot();
    srl::host::Split split{QFormat::make(2, 7), QFormat::make(3, 6), QFormat::make(0, 9), QFormat::make(3, 6)};
    Quantizer q(7);
    QuantizeCounts counts;
    Agent::Snapshot st = before;
    srl::host::quantize_snapshot(st, split, q, counts);
    auto on_grid = [](double x, const QFormat& f) { return x * f.scale == std::floor(x * f.scale); };
    for (std::size_t i = 0; i < st.v.size(); ++i) {
        REQUIRE(on_grid(st.v[i], split[0]));
        if (std::fabs(before.v[i]) < split[0].max) REQUIRE(std::fabs(st.v[i] - before.v[i]) < split[0].ulp);
    }
    for (std::size_t i = 0; i < st.w.size(); ++i) {
        REQUIRE(on_grid(st.w[i], split[1]));
        if (std::fabs(before.w[i]) < split[1].max) REQUIRE(std::fabs(st.w[i] - before.w[i]) < split[1].ulp);
    }
    std::size_t sigmas_at_zero = 0;
    for (std::size_t s = 0; s < st.sigma.size(); ++s) {
        REQUIRE(on_grid(st.sigma[s], split[2]));
        REQUIRE(st.sigma[s] >= 0.0);
        REQUIRE(std::fabs(st.eps[s]) <= 16.0 * st.sigma[s]);
        sigmas_at_zero += st.sigma[s] == 0.0;
        if (st.sigma[s] > 0 && before.sigma[s] > 0) {
            // the sign of z is kept, and eps is within one ulp of sigma_q z
            const double z = before.eps[s] / before.sigma[s];
            REQUIRE(std::fabs(st.eps[s] - st.sigma[s] * z) <= split[3].ulp);
        } else {
            REQUIRE(st.eps[s] == 0.0);
        }
    }
    CHECK(st.r_hat == before.r_hat);
    CHECK(st.rng == before.rng);
    CHECK(st.trials == before.trials);
    CHECK(counts.saturated[sat_v] == 0);
    (void)sat_eps;
    REQUIRE(agent.restore(st) == srl::Status::ok);
    const Agent::Snapshot after = agent.snapshot();
    CHECK(after.v == st.v);
    CHECK(after.w == st.w);
    CHECK(after.sigma == st.sigma);
    CHECK(after.eps == st.eps);
    // storing again draws new offsets, but values on the grid do not move
    Agent::Snapshot again = after;
    srl::host::quantize_snapshot(again, split, q, counts);
    CHECK(again.v == after.v);
    CHECK(again.w == after.w);
    CHECK(again.sigma == after.sigma);
}

TEST_CASE("run_precision_task: the double pass is the replication's run", "[precision]") {
    const srl::host::ExperimentConfig replicate{300, 11, "double"};
    srl::host::PrecisionConfig config;
    config.trials = 300;
    config.seed = 11;
    for (const srl::host::DataSetId d : srl::host::all_datasets()) {
        std::string error;
        const auto ours = srl::host::run_precision_task(config, d, 1, srl::host::double_bits, nullptr, &error);
        const auto theirs = srl::host::run_task(replicate, d, 1, &error);
        REQUIRE(ours);
        REQUIRE(theirs);
        for (std::size_t l = 0; l < srl::learner_count; ++l)
            for (std::size_t w = 0; w < srl::host::window_count; ++w) {
                CHECK(ours->learners[l].windows[w].mean == theirs->learners[l].windows[w].mean);
                CHECK(ours->learners[l].windows[w].sd == theirs->learners[l].windows[w].sd);
            }
    }
}

TEST_CASE("run_precision_task: a quantized run stays within its formats' rounding of double", "[precision]") {
    // At 32 total bits the 31 after the sign less the measured integer bits (2 to 4 here) leave 27 to
    // 29 fraction bits: every store moves a value by less than 2^-27. Over 200 trials the windows'
    // mean reward stays within 1e-5 of double's (measured: 1e-9), while 8 bits move it by 1e-2. It is
    // not equal: stochastic rounding moves every value that is not on the grid.
    srl::host::PrecisionConfig config;
    config.trials = 200;
    config.seed = 3;
    const srl::host::DataSetId d{srl::host::Arm::puma, srl::host::Shape::s6x3};
    std::vector<srl::host::PrecisionResult> doubles;
    std::string error;
    for (std::size_t run = 0; run < 2; ++run) {
        auto r = srl::host::run_precision_task(config, d, run, srl::host::double_bits, nullptr, &error);
        REQUIRE(r);
        doubles.push_back(*r);
    }
    const srl::host::Ranges ranges = srl::host::ranges_of({&doubles[0], &doubles[1]});
    for (const int bits : {32, 8}) {
        const srl::host::Splits splits = srl::host::splits_for(ranges, bits, config);
        for (std::size_t run = 0; run < 2; ++run) {
            const auto q = srl::host::run_precision_task(config, d, run, bits, &splits, &error);
            REQUIRE(q);
            double worst = 0;
            for (std::size_t l = 0; l < srl::learner_count; ++l) {
                for (std::size_t w = 0; w < srl::host::window_count; ++w)
                    worst = std::max(worst, std::fabs(q->learners[l].windows[w].mean - doubles[run].learners[l].windows[w].mean));
                CHECK(q->learners[l].rounded[0] == 201 * 7 * 7);  // trials + 1 stores of H (I + 1) values
                for (std::size_t k = 0; k < srl::host::quantity_count; ++k)  // saturated at the format's bounds
                    CHECK(q->learners[l].max_abs[k] <= -splits[l][k].lowest);
            }
            INFO("bits " << bits << " run " << run << ": largest |difference| " << worst);
            if (bits == 32) CHECK(worst < 1e-5);
            if (bits == 8) CHECK(worst > 1e-4);
        }
    }
}

namespace {

/// Learner L over `data` as one srl::Agent per run stores it: after construction and after every
/// learn() the snapshot rounded to `split` (none: double) with the run's own quantizer, restored,
/// and its ranges recorded; the windows' mean and sample standard deviation of the rewards.
template <srl::LearnerId L, std::size_t In, std::size_t H, std::size_t J>
srl::host::PrecisionLearner agent_run(const srl::host::Dataset& data, std::uint64_t seed, const srl::host::Split* split) {
    using A = srl::AgentOf<L, double, In, H, J>;
    A agent(srl::Params<double>{}, seed);
    REQUIRE(agent.status() == srl::Status::ok);
    Quantizer quantizer(seed);
    srl::host::PrecisionLearner out;
    typename A::Snapshot st{};
    std::uint64_t stores = 0;
    auto store = [&] {
        st = agent.snapshot();
        if (split != nullptr) {
            srl::host::quantize_snapshot(st, *split, quantizer, out.counts);
            REQUIRE(agent.restore(st) == srl::Status::ok);
            ++stores;
        }
        srl::host::observe_ranges(st, out.max_abs);
    };
    store();
    typename A::state_type state{};
    typename A::action_type target{};
    std::vector<double> rewards;
    for (std::size_t t = 0; t < data.rows(); ++t) {
        for (std::size_t i = 0; i < In; ++i) state[i] = data.input_row(t)[i];
        for (std::size_t j = 0; j < J; ++j) target[j] = data.target_row(t)[j];
        const double r = srl::reward(target, agent.act(state));
        REQUIRE(agent.learn(r) == srl::Status::ok);
        rewards.push_back(r);
        store();
    }
    for (std::size_t w = 0; w < srl::host::window_count; ++w) {
        const srl::host::WindowBounds b = srl::host::window_bounds(static_cast<srl::host::Window>(w), data.rows());
        const double n = static_cast<double>(b.end - b.begin);
        double sum = 0, ss = 0;
        for (std::size_t t = b.begin; t < b.end; ++t) sum += rewards[t];
        const double mean = sum / n;
        for (std::size_t t = b.begin; t < b.end; ++t) ss += (rewards[t] - mean) * (rewards[t] - mean);
        out.windows[w] = {mean, std::sqrt(ss / (n - 1))};
    }
    out.rounded = {stores * st.v.size(), stores * st.w.size(), stores * st.sigma.size(), stores * st.eps.size()};
    out.sigmas = static_cast<std::uint32_t>(st.sigma.size());
    for (const double s : st.sigma) out.sigma_zero += s == 0.0;
    return out;
}

bool same(const srl::host::PrecisionLearner& a, const srl::host::PrecisionLearner& b) {
    bool ok = a.max_abs == b.max_abs && a.counts.saturated == b.counts.saturated &&
              a.counts.eps_bounded == b.counts.eps_bounded && a.rounded == b.rounded && a.sigma_zero == b.sigma_zero &&
              a.sigmas == b.sigmas;
    for (std::size_t w = 0; w < srl::host::window_count; ++w)
        ok = ok && a.windows[w].mean == b.windows[w].mean && a.windows[w].sd == b.windows[w].sd;
    return ok;
}

srl::host::Splits splits_of(const srl::host::Split& split) {
    srl::host::Splits s;
    s.fill(split);
    return s;
}

}  // namespace

TEST_CASE("run_precision_tasks: a batch's runs in lockstep are each run's own Agent, rounded and restored",
          "[precision][population]") {
    // 7 runs of shape 6x3 of both arms (9 lanes of the Population repeat the first and are dropped),
    // in double and in two formats, one per arm: 12 bits, and a 4-to-8-bit one that saturates
    // sigma and v and cuts eps to 16 sigma, so every count of the part is exercised.
    srl::host::PrecisionConfig config;
    config.trials = 200;
    config.seed = 17;
    const srl::host::Splits fine = splits_of({format_with(12, 2), format_with(12, 3), format_with(12, 1), format_with(12, 3)});
    const srl::host::Splits coarse = splits_of({format_with(6, 1), format_with(8, 3), format_with(8, 0), format_with(6, 3)});
    for (const int bits : {srl::host::double_bits, 12}) {
        std::vector<srl::host::PrecisionTask> tasks;
        std::vector<const srl::host::Splits*> splits;
        for (std::size_t k = 0; k < 7; ++k) {
            const srl::host::Arm arm = k % 3 == 0 ? srl::host::Arm::stanford : srl::host::Arm::puma;
            tasks.push_back({bits, {arm, srl::host::Shape::s6x3}, 9 - k});
            splits.push_back(bits == srl::host::double_bits ? nullptr : arm == srl::host::Arm::puma ? &fine : &coarse);
        }
        std::string error;
        const auto batch = srl::host::run_precision_tasks(config, tasks, splits, &error);
        INFO(error);
        REQUIRE(batch);
        REQUIRE(batch->size() == tasks.size());
        std::uint64_t saturated = 0, bounded = 0;
        for (std::size_t k = 0; k < tasks.size(); ++k) {
            const srl::host::PrecisionResult& got = (*batch)[k];
            CHECK(got.dataset.arm == tasks[k].dataset.arm);
            CHECK(got.run == tasks[k].run);
            CHECK(got.bits == bits);
            CHECK(got.trials == config.trials);
            const srl::host::Dataset data =
                srl::host::generate(tasks[k].dataset.arm, tasks[k].dataset.shape, config.trials, config.seed, tasks[k].run);
            const std::uint64_t seed = srl::host::agent_seed(config.seed, tasks[k].dataset, tasks[k].run);
            srl::for_each_learner([&](auto id) {
                constexpr std::size_t l = static_cast<std::size_t>(decltype(id)::value);
                INFO("bits " << bits << ", task " << k << ", learner " << srl::learners[l].slug);
                const auto expected = agent_run<decltype(id)::value, 6, 7, 3>(data, seed, splits[k] ? &(*splits[k])[l] : nullptr);
                CHECK(same(got.learners[l], expected));
                for (const std::uint64_t s : expected.counts.saturated) saturated += s;
                bounded += expected.counts.eps_bounded;
            });
        }
        if (bits != srl::host::double_bits) {
            CHECK(saturated > 0);
            CHECK(bounded > 0);
        }
        // one run alone (run_precision_task): the same as in the batch
        const auto one = srl::host::run_precision_task(config, tasks[4].dataset, tasks[4].run, bits, splits[4], &error);
        REQUIRE(one);
        for (std::size_t l = 0; l < srl::learner_count; ++l) CHECK(same(one->learners[l], (*batch)[4].learners[l]));
    }
}

TEST_CASE("run_precision_tasks: a batch of several formats or shapes, or too many runs, is refused", "[precision]") {
    srl::host::PrecisionConfig config;
    config.trials = 10;
    const srl::host::DataSetId a{srl::host::Arm::puma, srl::host::Shape::s3x3};
    const srl::host::DataSetId b{srl::host::Arm::puma, srl::host::Shape::s6x6};
    const srl::host::Splits s = splits_of({format_with(8, 2), format_with(8, 2), format_with(8, 2), format_with(8, 2)});
    std::string error;
    CHECK_FALSE(srl::host::run_precision_tasks(config, {{8, a, 0}, {8, b, 0}}, {&s, &s}, &error));
    CHECK_THAT(error, Catch::Contains("all of one format and network shape"));
    CHECK_FALSE(srl::host::run_precision_tasks(config, {{8, a, 0}, {9, a, 1}}, {&s, &s}, &error));
    CHECK_FALSE(srl::host::run_precision_tasks(config, {{8, a, 0}}, {nullptr}, &error));  // a format without splits
    CHECK_FALSE(srl::host::run_precision_tasks(config, {{srl::host::double_bits, a, 0}}, {&s}, &error));
    CHECK_FALSE(srl::host::run_precision_tasks(config, {}, {}, &error));
    std::vector<srl::host::PrecisionTask> many;
    for (std::size_t r = 0; r <= srl::host::population_lanes; ++r) many.push_back({8, a, r});
    CHECK_FALSE(srl::host::run_precision_tasks(config, many, std::vector<const srl::host::Splits*>(many.size(), &s), &error));
    CHECK(srl::host::run_precision_tasks(config, {{8, a, 0}}, {&s}, &error));
}

TEST_CASE("precision_batches: one format and network shape each, at most 16, in the order given", "[precision]") {
    using srl::host::Arm;
    using srl::host::Shape;
    std::vector<srl::host::PrecisionTask> tasks;
    for (std::size_t r = 0; r < 10; ++r) tasks.push_back({8, {Arm::puma, Shape::s6x6}, r});     // 0..9
    for (std::size_t r = 0; r < 10; ++r) tasks.push_back({8, {Arm::stanford, Shape::s6x6}, r}); // 10..19
    tasks.push_back({10, {Arm::puma, Shape::s6x6}, 0});                                         // 20
    tasks.push_back({8, {Arm::puma, Shape::s3x3}, 0});                                          // 21
    tasks.push_back({srl::host::double_bits, {Arm::puma, Shape::s3x3}, 1});                     // 22
    std::vector<std::size_t> todo;
    for (std::size_t i = tasks.size(); i-- > 0;)
        if (i != 3) todo.push_back(i);  // backwards, without task 3
    // formats in the order of their first task in todo (0, 8, 10), then shapes as host::batches
    // orders them (3x3, 6x3, 6x6), within a batch the order of todo
    const std::vector<std::vector<std::size_t>> expected = {
        {22}, {21}, {19, 18, 17, 16, 15, 14, 13, 12, 11, 10, 9, 8, 7, 6, 5, 4}, {2, 1, 0}, {20}};
    CHECK(srl::host::precision_batches(tasks, todo) == expected);
    CHECK(srl::host::precision_batches(tasks, {}).empty());
}

TEST_CASE("precision parts: round trip, and refused when corrupt, of another configuration or task", "[precision]") {
    namespace fs = std::filesystem;
    srl::host::PrecisionResult r;
    r.dataset = {srl::host::Arm::stanford, srl::host::Shape::s6x6};
    r.run = 4;
    r.bits = 9;
    r.trials = 1234;
    r.learners[2].windows[1] = {0.625, 0.125};
    r.learners[3].max_abs = {1.5, 20.25, 0.0, 49.0};
    r.learners[5].counts.saturated = {1, 2, 3, 4};
    r.learners[5].counts.eps_bounded = 77;
    r.learners[1].rounded = {10, 20, 30, 40};
    r.learners[0].sigma_zero = 5;
    r.learners[0].sigmas = 42;
    const fs::path dir = fs::temp_directory_path() / ("srl-test-precision-" + std::to_string(::getpid()));
    fs::create_directories(dir);
    const std::string path = (dir / srl::host::precision_part_name(9, r.dataset, 4)).string();
    CHECK(fs::path(path).filename() == "b09-stanford-6x6-run4.part");
    std::string error;
    REQUIRE(srl::host::write_file_atomic(path, srl::host::encode_precision_part(0xABCDEFULL, r), &error));
    CHECK(fs::file_size(path) == srl::host::precision_part_size());
    const srl::host::PrecisionTask task{9, r.dataset, 4};
    const auto ok = srl::host::read_precision_part(path, 0xABCDEFULL, task, 1234);
    REQUIRE(ok.state == srl::host::PartState::ok);
    CHECK(ok.result->learners[2].windows[1].mean == 0.625);
    CHECK(ok.result->learners[2].windows[1].sd == 0.125);
    CHECK(ok.result->learners[3].max_abs == r.learners[3].max_abs);
    CHECK(ok.result->learners[5].counts.saturated == r.learners[5].counts.saturated);
    CHECK(ok.result->learners[5].counts.eps_bounded == 77);
    CHECK(ok.result->learners[1].rounded == r.learners[1].rounded);
    CHECK(ok.result->learners[0].sigma_zero == 5);
    CHECK(ok.result->learners[0].sigmas == 42);
    CHECK(srl::host::read_precision_part(path, 0xABCDEEULL, task, 1234).state == srl::host::PartState::invalid);
    CHECK(srl::host::read_precision_part(path, 0xABCDEFULL, task, 1235).state == srl::host::PartState::invalid);
    const srl::host::PrecisionTask other{10, r.dataset, 4};
    const auto wrong = srl::host::read_precision_part(path, 0xABCDEFULL, other, 1234);
    CHECK(wrong.state == srl::host::PartState::invalid);
    CHECK_THAT(wrong.error, Catch::Contains("another task"));
    {  // one byte of a learner's numbers changed
        std::fstream f(path, std::ios::in | std::ios::out | std::ios::binary);
        f.seekp(100);
        f.put('\x5A');
    }
    const auto corrupt = srl::host::read_precision_part(path, 0xABCDEFULL, task, 1234);
    CHECK(corrupt.state == srl::host::PartState::invalid);
    CHECK_THAT(corrupt.error, Catch::Contains("checksum"));
    CHECK(srl::host::read_precision_part((dir / "missing.part").string(), 1, task, 1234).state ==
          srl::host::PartState::missing);
    fs::remove_all(dir);
}
