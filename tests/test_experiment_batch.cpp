// SPDX-License-Identifier: MIT
// The replication's runs in lockstep (host::run_tasks: each learner's runs in the lanes of one
// srl::Population) against the independent truth, one srl::Agent per run written out here: for
// a batch of 16 runs of both arms of one shape, every learner's per-trial rewards (quantised as
// the part files keep them) and window statistics are the Agent's exactly, in double and in
// q4_12; a batch of one run (run_task) too. And host::batches: its grouping by shape, derived
// by hand; host::CurveSums and the curves.csv written from it, against sums written out by hand.
#include <srl/host/dataset.hpp>
#include <srl/host/experiment.hpp>
#include <srl/learners.hpp>
#include <srl/reward.hpp>

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace {

using namespace srl::host;

/// The rewards of learner L in T over `data`, one Agent, as the paper's trial loop runs it.
template <srl::LearnerId L, class T, std::size_t In, std::size_t H, std::size_t J>
std::vector<std::uint32_t> agent_rewards(const Dataset& data, std::uint64_t seed) {
    using A = srl::AgentOf<L, T, In, H, J>;
    using tr = srl::scalar_traits<T>;
    A agent(srl::Params<T>{}, seed);
    typename A::state_type state{};
    typename A::action_type target{};
    std::vector<std::uint32_t> out;
    for (std::size_t t = 0; t < data.rows(); ++t) {
        for (std::size_t i = 0; i < In; ++i) state[i] = tr::from_double(data.input_row(t)[i]);
        for (std::size_t j = 0; j < J; ++j) target[j] = tr::from_double(data.target_row(t)[j]);
        const auto& action = agent.act(state);
        const T r = srl::reward(target, action);
        REQUIRE(agent.learn(r) == srl::Status::ok);
        out.push_back(static_cast<std::uint32_t>(std::lround(tr::to_double(r) * reward_quantum)));
    }
    return out;
}

template <class T> void batch_case(const char* scalar) {
    INFO("scalar " << scalar);
    constexpr std::size_t trials = 300;
    const ExperimentConfig config{trials, 29, scalar, paper_learners()};
    std::vector<TaskId> tasks;  // 16 runs of shape 6x6, both arms, in no grid order
    for (std::size_t k = 0; k < population_lanes; ++k)
        tasks.push_back({{k % 3 == 0 ? Arm::stanford : Arm::puma, Shape::s6x6}, 40 - 2 * k});
    std::string error;
    const auto batch = run_tasks(config, tasks, &error);
    REQUIRE(batch);
    REQUIRE(batch->size() == tasks.size());
    for (std::size_t k = 0; k < tasks.size(); ++k) {
        const TaskResult& got = (*batch)[k];
        CHECK(got.dataset.arm == tasks[k].dataset.arm);
        CHECK(got.run == tasks[k].run);
        const Dataset data = generate(tasks[k].dataset.arm, Shape::s6x6, trials, config.seed, tasks[k].run);
        const std::uint64_t seed = agent_seed(config.seed, tasks[k].dataset, tasks[k].run);
        std::vector<std::vector<std::uint32_t>> expected;
        srl::for_each_learner([&](auto id) { expected.push_back(agent_rewards<decltype(id)::value, T, 6, 7, 6>(data, seed)); });
        for (std::size_t l = 0; l < srl::learner_count; ++l) {
            INFO("task " << k << ", learner " << srl::learners[l].slug);
            CHECK(got.learners[l].rewards == expected[l]);
            double sum = 0;
            for (const std::uint32_t q : expected[l]) sum += static_cast<double>(q);
            CHECK(std::fabs(got.learners[l].windows[0].mean - sum / (reward_quantum * trials)) < 1e-9);
        }
    }
    // one run alone: the same results as in the batch
    const auto one = run_task(config, tasks[5].dataset, tasks[5].run, &error);
    REQUIRE(one);
    for (std::size_t l = 0; l < srl::learner_count; ++l) CHECK(one->learners[l].rewards == (*batch)[5].learners[l].rewards);
}

}  // namespace

TEST_CASE("run_tasks: 16 runs in lockstep give each run's Agent results, double", "[experiment][population]") {
    batch_case<double>("double");
}

TEST_CASE("run_tasks: 16 runs in lockstep give each run's Agent results, q4_12", "[experiment][population]") {
    batch_case<srl::q4_12>("q4_12");
}

TEST_CASE("run_tasks refuses an empty batch, too many runs and mixed shapes", "[experiment][population]") {
    const ExperimentConfig config{20, 1, "double", paper_learners()};
    std::string error;
    CHECK_FALSE(run_tasks(config, {}, &error));
    CHECK_THAT(error, Catch::Contains("0 tasks"));
    std::vector<TaskId> many(population_lanes + 1, TaskId{{Arm::puma, Shape::s3x3}, 0});
    CHECK_FALSE(run_tasks(config, many, &error));
    CHECK_THAT(error, Catch::Contains("17 tasks"));
    CHECK_FALSE(run_tasks(config, {TaskId{{Arm::puma, Shape::s3x3}, 0}, TaskId{{Arm::puma, Shape::s6x3}, 0}}, &error));
    CHECK_THAT(error, Catch::Contains("all of one shape"));
}

TEST_CASE("batches: by shape, both arms, at most population_lanes each, in the order given", "[experiment]") {
    const std::vector<TaskId> all = grid(20);  // 6 data sets x 20 runs: PUMA 3x3, 6x3, 6x6, Stanford 3x3, 6x3, 6x6
    REQUIRE(all.size() == 120);
    std::vector<std::size_t> todo;
    for (std::size_t i = 0; i < all.size(); ++i)
        if (i % 7 != 3) todo.push_back(i);  // some done already
    const auto b = batches(all, todo);
    // per shape: 40 tasks less those with i % 7 == 3 (3x3: i in 0-19 and 60-79)
    std::vector<std::size_t> seen;
    std::size_t total = 0;
    for (const auto& batch : b) {
        REQUIRE(!batch.empty());
        CHECK(batch.size() <= population_lanes);
        for (const std::size_t i : batch) CHECK(all[i].dataset.shape == all[batch.front()].dataset.shape);
        for (std::size_t k = 1; k < batch.size(); ++k) CHECK(batch[k - 1] < batch[k]);
        total += batch.size();
    }
    CHECK(total == todo.size());
    // 3x3 holds i = 0..19 and 60..79 without 3, 10, 17, 66, 73: 35 tasks, so batches of 16, 16, 3
    REQUIRE(b.size() >= 3);
    CHECK(b[0].size() == 16);
    CHECK(b[1].size() == 16);
    CHECK(b[2].size() == 3);
    CHECK(b[0].front() == 0);
    CHECK(b[1].front() == 19);  // 0..19 less 3, 10, 17 is 17 tasks: the 17th, 19, opens the second batch
    CHECK(b[1][1] == 60);       // then Stanford's 3x3 (the same network)
}

namespace {

/// A task of data set d and run r whose learner l has reward(d, r, l, t) in trial t, in units of
/// 10^5 quanta: numbers whose sums are easy to write out.
constexpr std::uint64_t unit = 100000;
std::uint64_t units_of(std::size_t d, std::size_t r, std::size_t l, std::size_t t) { return 1000 * d + 100 * r + 10 * l + t % 7; }
std::uint32_t reward_of(std::size_t d, std::size_t r, std::size_t l, std::size_t t) {
    return static_cast<std::uint32_t>(unit * units_of(d, r, l, t));
}
TaskResult task_of(std::size_t d, std::size_t r, std::size_t learners, std::size_t trials) {
    TaskResult task;
    task.dataset = all_datasets()[d];
    task.run = r;
    task.learners.resize(learners);
    for (std::size_t l = 0; l < learners; ++l)
        for (std::size_t t = 0; t < trials; ++t) task.learners[l].rewards.push_back(reward_of(d, r, l, t));
    return task;
}

}  // namespace

TEST_CASE("CurveSums: exact sums per data set, learner and trial, and per run and bin", "[experiment]") {
    constexpr std::size_t runs = 3, trials = 250, learners = 2;  // bins of 100, 100 and 50 trials
    CurveSums sums(runs, trials, learners);
    CHECK(sums.bins() == 3);
    // refused, adding nothing: a run out of range, other learner or trial counts
    CHECK_FALSE(sums.add(task_of(0, runs, learners, trials)));
    CHECK_FALSE(sums.add(task_of(0, 0, learners + 1, trials)));
    CHECK_FALSE(sums.add(task_of(0, 0, learners, trials - 1)));
    for (std::size_t d = 0; d < dataset_count; ++d)
        for (std::size_t r = runs; r-- > 0;) {  // any order
            CHECK_FALSE(sums.complete());
            REQUIRE(sums.add(task_of(d, r, learners, trials)));
        }
    CHECK(sums.complete());
    CHECK_FALSE(sums.add(task_of(2, 1, learners, trials)));  // a run already added
    for (std::size_t d = 0; d < dataset_count; ++d)
        for (std::size_t l = 0; l < learners; ++l) {
            for (std::size_t t = 0; t < trials; ++t) {
                // sum over r = 0, 1, 2 of 1000 d + 100 r + 10 l + t mod 7
                const std::uint64_t expected = 3 * (1000 * d + 10 * l + t % 7) + 100 * (0 + 1 + 2);
                CHECK(sums.trial_sum(d, l, t) == unit * expected);
            }
            for (std::size_t r = 0; r < runs; ++r) {
                const std::uint64_t base = 1000 * d + 100 * r + 10 * l;
                // t mod 7 over 0..99: 14 full cycles (21 each) and 0, 1 -> 294 + 1; over 100..199 (start
                // 100 mod 7 = 2): 14 cycles and 2, 3 -> 299; over 200..249 (start 4): 7 cycles and 4 -> 151
                CHECK(sums.bin_sum(d, l, r, 0) == unit * (100 * base + 295));
                CHECK(sums.bin_sum(d, l, r, 1) == unit * (100 * base + 299));
                CHECK(sums.bin_sum(d, l, r, 2) == unit * (50 * base + 151));
            }
        }
    // curves.csv from the sums: each learner's mean over the runs and its trailing 100-trial
    // moving average, against the same computed here from the rewards' formula
    const std::string path = "test_experiment_batch_curves.csv";
    std::string error;
    REQUIRE(write_curves_csv(path, {"a", "b"}, sums, &error));
    std::ifstream in(path);
    std::string line;
    REQUIRE(std::getline(in, line));
    CHECK(line == "arm,shape,trial,a,b,a_ma100,b_ma100");
    auto mean_of = [&](std::size_t d, std::size_t l, std::size_t t) {
        double sum = 0;
        for (std::size_t r = 0; r < runs; ++r) sum += static_cast<double>(reward_of(d, r, l, t));
        return sum / reward_quantum / static_cast<double>(runs);
    };
    std::size_t rows = 0;
    for (std::size_t d = 0; d < dataset_count; ++d)
        for (std::size_t t = 0; t < trials; ++t) {
            REQUIRE(std::getline(in, line));
            ++rows;
            std::vector<std::string> f;
            std::stringstream cells(line);
            for (std::string c; std::getline(cells, c, ',');) f.push_back(c);
            REQUIRE(f.size() == 7);
            CHECK(f[0] == to_string(all_datasets()[d].arm));
            CHECK(f[1] == to_string(all_datasets()[d].shape));
            CHECK(f[2] == std::to_string(t));
            for (std::size_t l = 0; l < learners; ++l) {
                double ma = 0;
                const std::size_t from = t >= 99 ? t - 99 : 0;
                for (std::size_t u = from; u <= t; ++u) ma += mean_of(d, l, u);
                ma /= static_cast<double>(t - from + 1);
                CHECK(std::fabs(std::stod(f[3 + l]) - mean_of(d, l, t)) <= 5.1e-9);  // 8 decimals
                CHECK(std::fabs(std::stod(f[5 + l]) - ma) <= 5.1e-9);
            }
        }
    CHECK(rows == dataset_count * trials);
    CHECK_FALSE(std::getline(in, line));
    in.close();
    std::remove(path.c_str());
}
