// SPDX-License-Identifier: MIT
// One trial of each of the six learners against the spec's equations
// (docs/ALGORITHM.md, "The equations" and "One trial"), with small dimensions and
// chosen values: In = 2, H = 2, J = 2. Two independent truths: literal numbers
// computed with a separate Python transcription of the spec, and the formulas
// written out again here.
#include <srl/srl.hpp>

#include <catch2/catch.hpp>

#include <array>
#include <cfloat>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <type_traits>
#include <utility>
#include <vector>

#include "test_size.hpp"

namespace {

using srl::Noise;
using srl::Rule;

constexpr std::size_t In = 2, H = 2, J = 2, I = In + 1;

struct Expected {
    std::array<double, J> o;
    double r;
    std::array<double, J * H> w;  // w[j*H + k]
    std::array<double, H * I> v;  // v[k*I + i]
    std::vector<double> sigma;
    double r_hat;
};

// Literal values computed outside this code base (tests/tools/hand_trial.py): a Python transcription of
// the spec's formulas in plain double arithmetic.
Expected literal(Rule rule, Noise noise) {
    const bool s = rule == Rule::srl;
    switch (noise) {
        case Noise::synapse:
            return s ? Expected{{0.4886450279157432, 0.46992376661000257}, 0.8593606306528703,
                                {0.8101502597435049, -0.6254465464841785, -1.1949248701282476, 0.43816981972626784},
                                {0.5001001334746977, -0.9996495328385578, 0.2505006673734888, 1.5015090134490616,
                                 0.7552815470717155, -0.4924549327546921},
                                {0.28961120915252275, 0.4825373074752325, 0.1913824294777644, 0.1295879719244786},
                                0.6296803153264352}
                     : Expected{{0.4886450279157432, 0.46992376661000257}, 0.8593606306528703,
                                {0.8229680315326435, -0.6459360630652871, -1.188515984233678, 0.4689040945979306},
                                {0.5002265822611882, -0.9992069620858411, 0.2511329113059412, 1.5027240685491667,
                                 0.7595342399220834, -0.4863796572541666},
                                {0.23875191591295064, 0.40353426756289723, 0.15693494087629342, 0.2837442522611481},
                                0.6296803153264352};
        case Noise::unit:
            return s ? Expected{{0.5301531228053027, 0.3756834335981451}, 0.9272348446035787,
                                {0.8116500419527611, -0.5853967611871574, -1.2233000839055221, 0.370793522374315},
                                {0.5018388639669658, -0.99356397611562, 0.2591943198348286, 1.4989896770047297,
                                 0.7464638695165544, -0.5050516149763509},
                                {0.2865648835682023, 0.4819836860746045},
                                0.6636174223017894}
                     : Expected{{0.5301531228053027, 0.3756834335981451}, 0.9272348446035787,
                                {0.826361742230179, -0.573638257769821, -1.2527234844603579, 0.3472765155396421},
                                {0.5041609856934486, -0.98543655007293, 0.27080492846724286, 1.4981761666222213,
                                 0.7436165831777748, -0.5091191668888931},
                                {0.22970202071952284, 0.38928068263324844},
                                0.6636174223017894};
        case Noise::network:
            return s ? Expected{{0.5301531228053027, 0.4479035089598675}, 0.8911248069227176,
                                {0.8108521366963016, -0.5863969293459802, -1.1891478633036983, 0.4136030706540198},
                                {0.4997858848575789, -1.0007494029984738, 0.24892942428789464, 1.4998655533566005,
                                 0.7495294367481016, -0.5006722332169977},
                                {0.28748504763847305},
                                0.6455624034613587}
                     : Expected{{0.5301531228053027, 0.4479035089598675}, 0.8911248069227176,
                                {0.824556240346136, -0.5754437596538641, -1.175443759653864, 0.4245562403461359},
                                {0.4995154997539949, -1.0016957508610178, 0.24757749876997454, 1.4997572971446653,
                                 0.7491505400063284, -0.5012135142766736},
                                {0.23451669241030432},
                                0.6455624034613587};
        default: break;  // the hybrid schedules have no literal values
    }
    return {};
}

// The chosen starting point.
constexpr std::array<double, H * I> v0 = {0.5, -1.0, 0.25, 1.5, 0.75, -0.5};
constexpr std::array<double, J * H> w0 = {0.8, -0.6, -1.2, 0.4};
constexpr std::array<double, 4> sigma0 = {0.3, 0.5, 0.2, 0.1};
constexpr std::array<double, 4> eps0 = {0.1, -0.2, 0.05, 0.3};
constexpr double r_hat0 = 0.4;
constexpr std::array<double, In> x0 = {0.2, 0.7};
constexpr std::array<double, J> t0 = {0.6, 0.3};

// The spec's formulas once more, as an oracle written independently of agent.hpp.
Expected by_formula(Rule rule, Noise noise) {
    const std::size_t S = noise == Noise::synapse ? H * J : noise == Noise::unit ? J : 1;
    auto sidx = [&](std::size_t j, std::size_t k) {
        return noise == Noise::synapse ? j * H + k : noise == Noise::unit ? j : 0;
    };
    const double eta = 0.5, d = 0.5, c = 0.6745, lambda = 2;
    const double x[I] = {x0[0], x0[1], 1.0};
    double y[H];
    for (std::size_t k = 0; k < H; ++k) {
        double net = 0;
        for (std::size_t i = 0; i < I; ++i) net += v0[k * I + i] * x[i];
        y[k] = 1 / (1 + std::exp(-lambda * net / I));
    }
    Expected e{};
    for (std::size_t j = 0; j < J; ++j) {
        double net = 0;
        for (std::size_t k = 0; k < H; ++k) net += y[k] * (w0[j * H + k] + eps0[sidx(j, k)]);
        e.o[j] = 1 / (1 + std::exp(-lambda * net / H));
    }
    e.r = 1 - (std::abs(t0[0] - e.o[0]) + std::abs(t0[1] - e.o[1])) / J;  // eq. 6
    const double delta = e.r - r_hat0;
    double dw[J * H];
    for (std::size_t j = 0; j < J; ++j)
        for (std::size_t k = 0; k < H; ++k)
            dw[j * H + k] = srl::has(rule, Rule::weight_y) ? delta * y[k] * eps0[sidx(j, k)]   // eq. 3
                                                           : delta * eps0[sidx(j, k)];         // eq. 2
    for (std::size_t k = 0; k < H; ++k) {
        double back = 0;
        for (std::size_t j = 0; j < J; ++j) back += dw[j * H + k] * w0[j * H + k];  // OLD weights
        for (std::size_t i = 0; i < I; ++i) e.v[k * I + i] = v0[k * I + i] + eta * back * y[k] * (1 - y[k]) * x[i];
    }
    for (std::size_t s = 0; s < J * H; ++s) e.w[s] = w0[s] + eta * dw[s];
    const double ybar = (y[0] + y[1]) / H;
    for (std::size_t s = 0; s < S; ++s) {
        const double sg = sigma0[s], ep = eps0[s];
        const double y_star = srl::has(rule, Rule::gain_y) ? (noise == Noise::synapse ? y[s % H] : ybar) : 1.0;
        double next = srl::has(rule, Rule::sigma_abs) ? sg + eta * delta * y_star * (std::abs(ep) - c * sg)  // eq. 5
                                                      : sg + eta * delta * y_star * (ep * ep - sg * sg) / sg;  // eq. 4

        e.sigma.push_back(next < 0 ? 0 : next);
    }
    e.r_hat = d * e.r + (1 - d) * r_hat0;
    return e;
}

template <class A> typename A::Snapshot chosen_state(const A& agent) {
    typename A::Snapshot st = agent.snapshot();
    st.v = v0;
    st.w = w0;
    for (std::size_t s = 0; s < A::sigma_count; ++s) {
        st.sigma[s] = sigma0[s];
        st.eps[s] = eps0[s];
    }
    st.r_hat = r_hat0;
    return st;
}

template <Rule R, Noise N> void check_one_trial() {
    using A = srl::Agent<double, In, H, J, R, N>;
    A agent(srl::Params<double>{}, 2024);
    const auto st = chosen_state(agent);
    REQUIRE(agent.restore(st) == srl::Status::ok);

    const bool corner = R == Rule::srl || R == Rule::reinforce;  // the paper's six have literal values
    const Expected lit = corner ? literal(R, N) : by_formula(R, N);
    const Expected formula = by_formula(R, N);
    const auto& o = agent.act(x0);
    REQUIRE(agent.status() == srl::Status::ok);
    const double r = srl::reward(t0, o);
    REQUIRE(agent.learn(r) == srl::Status::ok);

    for (const Expected* e : {&lit, &formula}) {
        for (std::size_t j = 0; j < J; ++j) CHECK(o[j] == Approx(e->o[j]).epsilon(1e-13));
        CHECK(r == Approx(e->r).epsilon(1e-13));
        for (std::size_t j = 0; j < J; ++j)
            for (std::size_t k = 0; k < H; ++k) CHECK(agent.output_weight(j, k) == Approx(e->w[j * H + k]).epsilon(1e-13));
        for (std::size_t k = 0; k < H; ++k)
            for (std::size_t i = 0; i < I; ++i) CHECK(agent.hidden_weight(k, i) == Approx(e->v[k * I + i]).epsilon(1e-13));
        const auto after = agent.snapshot();
        REQUIRE(e->sigma.size() == A::sigma_count);
        for (std::size_t s = 0; s < A::sigma_count; ++s) CHECK(after.sigma[s] == Approx(e->sigma[s]).epsilon(1e-13));
        CHECK(agent.expected_reward() == Approx(e->r_hat).epsilon(1e-13));
    }
    // step 8: the next trial's noise is the new sigma times the next standard normals of the stream
    auto g = srl::Xoshiro128ss::from_state(st.rng[0], st.rng[1], st.rng[2], st.rng[3]);
    const auto after = agent.snapshot();
    for (std::size_t s = 0; s < A::sigma_count; ++s) {
        CHECK(after.eps[s] == after.sigma[s] * srl::ziggurat::standard_normal<double>(g));
    }
    // sigma(j, k) and noise(j, k) report the parameter behind each synapse
    for (std::size_t j = 0; j < J; ++j)
        for (std::size_t k = 0; k < H; ++k) {
            CHECK(agent.sigma(j, k) == after.sigma[A::sigma_index(j, k)]);
            CHECK(agent.eps(j, k) == after.eps[A::sigma_index(j, k)]);
        }
    CHECK(agent.trials() == 1);
}

TEST_CASE("SSRL: one trial by hand", "[agent]") { check_one_trial<Rule::srl, Noise::synapse>(); }
TEST_CASE("SURL: one trial by hand", "[agent]") { check_one_trial<Rule::srl, Noise::unit>(); }
TEST_CASE("SNRL: one trial by hand", "[agent]") { check_one_trial<Rule::srl, Noise::network>(); }
TEST_CASE("REINFORCE S: one trial by hand", "[agent]") { check_one_trial<Rule::reinforce, Noise::synapse>(); }
TEST_CASE("REINFORCE U: one trial by hand", "[agent]") { check_one_trial<Rule::reinforce, Noise::unit>(); }
TEST_CASE("REINFORCE N: one trial by hand", "[agent]") { check_one_trial<Rule::reinforce, Noise::network>(); }

template <Noise N, std::uint8_t... Rules> void check_variants(std::integer_sequence<std::uint8_t, Rules...>) {
    (check_one_trial<static_cast<Rule>(Rules), N>(), ...);
}

TEST_CASE("every combination of the rule's terms: one trial by the equations", "[agent]") {
    // the rule's 8 combinations of weight_y, sigma_abs, gain_y at the 3 noise levels
    check_variants<Noise::synapse>(std::make_integer_sequence<std::uint8_t, 8>{});
    check_variants<Noise::unit>(std::make_integer_sequence<std::uint8_t, 8>{});
    check_variants<Noise::network>(std::make_integer_sequence<std::uint8_t, 8>{});
    // the corners are the paper's learners
    STATIC_REQUIRE(std::is_same_v<srl::SSRL<double, In, H, J>, srl::Agent<double, In, H, J, Rule::weight_y | Rule::sigma_abs | Rule::gain_y, Noise::synapse>>);
    STATIC_REQUIRE(std::is_same_v<srl::ReinforceU<double, In, H, J>, srl::Agent<double, In, H, J, static_cast<Rule>(0), Noise::unit>>);
}

TEST_CASE("a sigma of exactly 0 gives eps = 0 and is never updated", "[agent]") {
    srl::SSRL<double, In, H, J> agent(srl::Params<double>{}, 1);
    auto st = chosen_state(agent);
    st.sigma[1] = 0.0;
    st.eps[1] = 0.0;
    REQUIRE(agent.restore(st) == srl::Status::ok);
    for (int t = 0; t < 200; ++t) {
        agent.act(x0);
        REQUIRE(agent.learn(srl::reward(t0, agent.action())) == srl::Status::ok);
        REQUIRE(agent.sigma(0, 1) == 0.0);
        REQUIRE(agent.eps(0, 1) == 0.0);
    }
    CHECK(agent.sigma(0, 0) != sigma0[0]);  // the others did learn
    // an eps on a zero sigma is an impossible state: rejected
    st.eps[1] = 0.1;
    CHECK(agent.restore(st) == srl::Status::invalid_snapshot);
}

TEST_CASE("a sigma update below zero is clamped at 0, with no upper clamp", "[agent]") {
    // eq. 4 with delta = -1: sigma + 0.5 (eps^2 - sigma^2) / sigma * (-1) = 1.5 sigma - 0.5 eps^2 / sigma,
    // negative for eps = 2 sigma.
    srl::ReinforceN<double, In, H, J> agent(srl::Params<double>{}, 3);
    auto st = agent.snapshot();
    st.sigma[0] = 0.1;
    st.eps[0] = 0.2;
    st.r_hat = 1.0;
    REQUIRE(agent.restore(st) == srl::Status::ok);
    agent.act(x0);
    REQUIRE(agent.learn(0.0) == srl::Status::ok);  // delta = 0 - 1 = -1
    CHECK(agent.sigma(0, 0) == 0.0);
    CHECK(agent.eps(0, 0) == 0.0);

    // and upwards nothing stops it: eq. 4 with delta = +1, eps = 3 sigma: 0.5 sigma + 0.5 * 9 sigma = 5 sigma
    srl::ReinforceN<double, In, H, J> up(srl::Params<double>{}, 3);
    auto su = up.snapshot();
    su.sigma[0] = 0.9;
    su.eps[0] = 2.7;
    su.r_hat = 0.0;
    REQUIRE(up.restore(su) == srl::Status::ok);
    up.act(x0);
    REQUIRE(up.learn(1.0) == srl::Status::ok);
    CHECK(up.sigma(0, 0) == Approx(4.5).epsilon(1e-14));
}

TEST_CASE("r_hat follows r_hat = d r + (1 - d) r_hat from 0", "[agent]") {
    srl::Params<double> p;
    p.discount = 0.25;
    srl::SURL<double, In, H, J> agent(p, 5);
    CHECK(agent.expected_reward() == 0.0);
    double r_hat = 0.0;
    const double rewards[] = {0.5, 1.0, 0.0, 0.75, 0.2};
    for (double r : rewards) {
        agent.act(x0);
        REQUIRE(agent.learn(r) == srl::Status::ok);
        r_hat = 0.25 * r + 0.75 * r_hat;
        CHECK(agent.expected_reward() == r_hat);
    }
}

TEST_CASE("the hidden-weight update backpropagates through the OLD output weights", "[agent]") {
    // With a large eta_w the new output weights differ a lot from the old; the hidden
    // update must still equal eta_v * (sum_j dw_kj w_kj(old)) y_k (1 - y_k) x_i.
    srl::Params<double> p;
    p.eta_w = 50.0;
    srl::SSRL<double, In, H, J> agent(p, 9);
    REQUIRE(agent.restore(chosen_state(agent)) == srl::Status::ok);
    agent.act(x0);
    const double y[H] = {agent.hidden_output(0), agent.hidden_output(1)};
    const double r = srl::reward(t0, agent.action());
    REQUIRE(agent.learn(r) == srl::Status::ok);
    const double delta = r - r_hat0;
    const double x[I] = {x0[0], x0[1], 1.0};
    for (std::size_t k = 0; k < H; ++k) {
        double with_old = 0, with_new = 0;
        for (std::size_t j = 0; j < J; ++j) {
            const double dw = delta * y[k] * eps0[j * H + k];
            with_old += dw * w0[j * H + k];
            with_new += dw * agent.output_weight(j, k);
        }
        for (std::size_t i = 0; i < I; ++i) {
            const double old_rule = v0[k * I + i] + 0.5 * with_old * y[k] * (1 - y[k]) * x[i];
            const double new_rule = v0[k * I + i] + 0.5 * with_new * y[k] * (1 - y[k]) * x[i];
            REQUIRE(std::abs(old_rule - new_rule) > 1e-6);  // the two readings really differ here
            CHECK(agent.hidden_weight(k, i) == Approx(old_rule).epsilon(1e-13));
        }
    }
}

TEST_CASE("reward is eq. 6", "[agent][reward]") {
    CHECK(srl::reward(std::array<double, 2>{0.2, 0.8}, std::array<double, 2>{0.5, 0.5}) == Approx(0.7));
    CHECK(srl::reward(std::array<double, 3>{0.1, 0.2, 0.3}, std::array<double, 3>{0.1, 0.2, 0.3}) == 1.0);
    CHECK(srl::reward(std::array<double, 1>{0.0}, std::array<double, 1>{1.0}) == 0.0);
    CHECK(srl::reward(std::array<float, 2>{1.0f, 0.0f}, std::array<float, 2>{0.75f, 0.5f}) == 0.625f);
}

TEST_CASE("initial weights and sigmas follow the documented draws", "[agent]") {
    srl::Params<double> p;
    srl::SNRL<double, 3, 4, 2> agent(p, 77);
    auto streams = srl::agent_streams(77);
    auto draw = [&](double lo, double hi) { return lo + (hi - lo) * (static_cast<double>(streams.init.next() >> 8) / 16777216.0); };
    for (std::size_t k = 0; k < 4; ++k)
        for (std::size_t i = 0; i < 4; ++i) CHECK(agent.hidden_weight(k, i) == draw(-2, 2));
    for (std::size_t j = 0; j < 2; ++j)
        for (std::size_t k = 0; k < 4; ++k) CHECK(agent.output_weight(j, k) == draw(-2, 2));
    const double sigma = draw(0, 1);
    CHECK(agent.sigma(1, 3) == sigma);
    CHECK(agent.eps(0, 0) == sigma * srl::ziggurat::standard_normal<double>(streams.noise));

    // the authors' 2-decimal rounding, as an option
    p.round_init = true;
    srl::SSRL<double, 3, 4, 2> rounded(p, 77);
    for (std::size_t k = 0; k < 4; ++k)
        for (std::size_t i = 0; i < 4; ++i) {
            const double w = rounded.hidden_weight(k, i) * 100;
            CHECK(std::abs(w - std::round(w)) < 1e-9);
            CHECK(std::abs(rounded.hidden_weight(k, i) - agent.hidden_weight(k, i)) <= 0.005 + 1e-12);
        }
}

TEST_CASE("the same seed gives the same run; another seed another", "[agent]") {
    auto run = [](std::uint64_t seed) {
        srl::SSRL<float, 6, 7, 6> a(srl::Params<float>{}, seed);
        std::vector<float> rewards;
        std::array<float, 6> s{0.1f, 0.9f, 0.4f, 0.5f, 0.3f, 0.7f};
        std::array<float, 6> t{0.2f, 0.3f, 0.4f, 0.6f, 0.7f, 0.8f};
        for (int i = 0; i < 500; ++i) {
            const float r = srl::reward(t, a.act(s));
            rewards.push_back(r);
            a.learn(r);
        }
        return rewards;
    };
    CHECK(run(11) == run(11));
    CHECK(run(11) != run(12));
}

TEST_CASE("the learners learn a fixed mapping", "[agent]") {
    // A sanity check of the whole loop: on a constant state/target pair every learner's
    // reward over the last 500 of 5,000 trials beats its first 500.
    auto improves = [](auto agent) {
        std::array<double, 6> s{0.1, 0.9, 0.4, 0.5, 0.3, 0.7};
        std::array<double, 6> t{0.2, 0.3, 0.4, 0.6, 0.7, 0.8};
        double first = 0, last = 0;
        for (int i = 0; i < 5000; ++i) {
            const double r = srl::reward(t, agent.act(s));
            if (i < 500) first += r;
            if (i >= 4500) last += r;
            agent.learn(r);
        }
        return last > first;
    };
    const srl::Params<double> p;
    CHECK(improves(srl::SSRL<double, 6, 7, 6>(p, 1)));
    CHECK(improves(srl::SURL<double, 6, 7, 6>(p, 1)));
    CHECK(improves(srl::SNRL<double, 6, 7, 6>(p, 1)));
    CHECK(improves(srl::ReinforceS<double, 6, 7, 6>(p, 1)));
    CHECK(improves(srl::ReinforceU<double, 6, 7, 6>(p, 1)));
    CHECK(improves(srl::ReinforceN<double, 6, 7, 6>(p, 1)));
}

// ------------------------------------------------------------------ the learned values' range
// The documented range (docs/RELIABILITY.md, "The range of the learned values"), written out
// here by hand: for float the squares of every w, v and sigma (in that order) added in float
// to -2^96 leave it negative, the norm of the values below 2^48; for double -2^992, 2^496;
// sigma >= 0 and |eps| <= 16 sigma; r_hat in [0, 1]. Initial bounds (Params) within 2^32
// (float) and 2^480 (double).
template <class F> struct Documented;
template <> struct Documented<float> {
    static constexpr int k = 48;
    static float value() { return std::ldexp(1.0f, 48); }
    static float initial() { return std::ldexp(1.0f, 32); }
};
template <> struct Documented<double> {
    static constexpr int k = 496;
    static double value() { return std::ldexp(1.0, 496); }
    static double initial() { return std::ldexp(1.0, 480); }
};
// The saturation bound as docs/RELIABILITY.md states it: B = 2^(K - floor((ceil(log2 N) + 3) / 2)),
// N the number of v, w and sigma.
template <class A> typename A::scalar_type saturation_bound() {
    using F = typename A::scalar_type;
    const std::size_t n = A::hidden * A::fan_in + A::outputs * A::hidden + A::sigma_count;
    int c = 0;
    while ((std::size_t{1} << c) < n) ++c;
    return std::ldexp(F(1), Documented<F>::k - (c + 3) / 2);
}
template <class F> F below(F x) { return std::nextafter(x, F(0)); }

// A small deterministic generator for the tests' inputs.
struct TestRng {
    std::uint64_t s;
    std::uint32_t next() {
        s = s * 6364136223846793005ULL + 1442695040888963407ULL;
        return static_cast<std::uint32_t>(s >> 32);
    }
    template <class F> F unit() { return static_cast<F>(next() >> 8) / F(16777216.0); }
};

// Whether st lies in the documented range, by the test's own reading of it.
template <class A> bool documented_range(const typename A::Snapshot& st) {
    using F = typename A::scalar_type;
    const F limit = Documented<F>::value() * Documented<F>::value();
    volatile F acc = -limit;  // one rounding per step, in the documented order
    for (F x : st.w) acc = acc + static_cast<F>(x * x);
    for (F x : st.v) acc = acc + static_cast<F>(x * x);
    for (F x : st.sigma) acc = acc + static_cast<F>(x * x);
    if (!(acc < F(0))) return false;
    for (std::size_t s = 0; s < A::sigma_count; ++s) {
        if (!(st.sigma[s] >= F(0))) return false;
        if (!(std::fabs(st.eps[s]) <= F(16) * st.sigma[s])) return false;
    }
    return st.r_hat >= F(0) && st.r_hat <= F(1);
}

// Every w, v and sigma of st set to x (with alternating signs for the weights), eps to
// 8 sigma with alternating signs.
template <class A> typename A::Snapshot filled(typename A::Snapshot st, typename A::scalar_type x) {
    for (std::size_t i = 0; i < st.v.size(); ++i) st.v[i] = i % 2 == 0 ? x : -x;
    for (std::size_t i = 0; i < st.w.size(); ++i) st.w[i] = i % 3 == 0 ? -x : x;
    for (std::size_t s = 0; s < A::sigma_count; ++s) {
        st.sigma[s] = x;
        st.eps[s] = (s % 2 == 0 ? 8 : -8) * x;
    }
    return st;
}

// The value that puts the norm of all A's learned values at `fraction` of the bound.
template <class A> typename A::scalar_type spread(double fraction) {
    using F = typename A::scalar_type;
    const double n = static_cast<double>(A::hidden * A::fan_in + A::outputs * A::hidden + A::sigma_count);
    return static_cast<F>(static_cast<double>(Documented<F>::value()) * fraction / std::sqrt(n));
}

// Two snapshots equal bit for bit, field by field (a memcmp of the whole struct would also
// compare its padding).
template <class S> bool same_bits(const S& a, const S& b) {
    return std::memcmp(a.v.data(), b.v.data(), sizeof a.v) == 0 && std::memcmp(a.w.data(), b.w.data(), sizeof a.w) == 0 &&
           std::memcmp(a.sigma.data(), b.sigma.data(), sizeof a.sigma) == 0 &&
           std::memcmp(a.eps.data(), b.eps.data(), sizeof a.eps) == 0 && std::memcmp(&a.r_hat, &b.r_hat, sizeof a.r_hat) == 0 &&
           a.rng == b.rng && a.dither == b.dither && a.trials == b.trials;
}

/// The number of v, w and sigma of st at +-B (saturated).
template <class A> int at_bound(const typename A::Snapshot& st) {
    using F = typename A::scalar_type;
    const F b = saturation_bound<A>();
    int n = 0;
    for (F x : st.v) n += std::fabs(x) == b ? 1 : 0;
    for (F x : st.w) n += std::fabs(x) == b ? 1 : 0;
    for (F x : st.sigma) n += x == b ? 1 : 0;
    return n;
}

/// From the agent's current state: `trials` trials of random valid states and rewards. Every
/// act() must be ok with a finite action in [0, 1]; every learn() ok (float and double saturate
/// an update that would leave the range); after each, the agent's state must lie in the
/// documented range, every eps within 16 sigma, and its own snapshot must restore. Returns the
/// trials after which some value was at the saturation bound.
template <class A> int drive(A& agent, int trials, std::uint64_t seed) {
    using F = typename A::scalar_type;
    TestRng g{seed};
    int saturated = 0;
    for (int t = 0; t < trials; ++t) {
        typename A::state_type x{};
        for (F& v : x) v = g.unit<F>();
        typename A::action_type o{};
        REQUIRE(agent.act(x, o) == srl::Status::ok);
        for (F v : o) REQUIRE((std::isfinite(v) && v >= F(0) && v <= F(1)));
        REQUIRE(agent.learn(g.unit<F>()) == srl::Status::ok);
        const auto st = agent.snapshot();
        REQUIRE(documented_range<A>(st));
        REQUIRE(A::validate(st) == srl::Status::ok);
        REQUIRE(agent.restore(st) == srl::Status::ok);
        saturated += at_bound<A>(st) > 0 ? 1 : 0;
    }
    return saturated;
}

template <class F> void check_initial_ranges() {
    using A = srl::SSRL<F, 2, 3, 2>;
    const F huge = std::numeric_limits<F>::max();
    srl::Params<F> p;
    p.weight_min = -huge;  // the width 2 max overflows: the weights would start at inf
    p.weight_max = huge;
    CHECK(p.validate() == srl::Status::invalid_params);
    CHECK(A(p, 1).status() == srl::Status::invalid_params);
    p = {};
    p.sigma_max = huge;
    CHECK(p.validate() == srl::Status::invalid_params);
    // within the documented initial bound: accepted, and the initial state restores
    p = {};
    p.weight_min = -Documented<F>::initial();
    p.weight_max = Documented<F>::initial();
    p.sigma_max = Documented<F>::initial();
    REQUIRE(p.validate() == srl::Status::ok);
    A a(p, 1);
    REQUIRE(a.status() == srl::Status::ok);
    CHECK(a.restore(a.snapshot()) == srl::Status::ok);
    drive(a, 20, 1);
    // beyond it: refused
    p.weight_max = Documented<F>::initial() * 2;
    CHECK(p.validate() == srl::Status::invalid_params);
    p.weight_max = Documented<F>::initial();
    p.weight_min = -Documented<F>::initial() * 2;
    CHECK(p.validate() == srl::Status::invalid_params);
    p.weight_min = -Documented<F>::initial();
    p.sigma_max = Documented<F>::initial() * 2;
    CHECK(p.validate() == srl::Status::invalid_params);
    // the authors' 2-decimal rounding multiplies by 100 into an int: bounds up to 2^24
    p = {};
    p.round_init = true;
    p.weight_max = F(1e8);
    CHECK(p.validate() == srl::Status::invalid_params);
    p.weight_max = F(1e6);
    CHECK(p.validate() == srl::Status::ok);
}

TEST_CASE("Params::validate refuses an initial range whose width overflows or that leaves the state range", "[agent][range]") {
    check_initial_ranges<double>();
    check_initial_ranges<float>();
    // fixed point: a width that saturates (q16_16: 2^16 > max) or wraps would not span the range
    using Q = srl::q16_16;
    srl::Params<Q> q;
    q.weight_min = std::numeric_limits<Q>::lowest();
    q.weight_max = std::numeric_limits<Q>::max();
    CHECK(q.validate() == srl::Status::invalid_params);
    q.weight_min = Q(-16000);
    q.weight_max = Q(16000);
    CHECK(q.validate() == srl::Status::ok);
    using Q4 = srl::q4_12;
    srl::Params<Q4> q4;
    q4.weight_min = Q4(-8.0);
    q4.weight_max = Q4(7.5);  // width 15.5, beyond q4_12's 8
    CHECK(q4.validate() == srl::Status::invalid_params);
    q4.weight_min = Q4(-3.5);
    q4.weight_max = Q4(3.5);
    CHECK(q4.validate() == srl::Status::ok);
    using W = srl::fixed<std::int32_t, 16, srl::wrap>;
    srl::Params<W> qw;
    qw.weight_min = W(-20000);
    qw.weight_max = W(20000);  // the width wraps to a negative value
    CHECK(qw.validate() == srl::Status::invalid_params);
}

template <class F, class A> void check_extremes() {
    const F bound = Documented<F>::value();
    A agent(srl::Params<F>{}, 5);
    const auto good = agent.snapshot();
    // the finite extremes: w = eps = max with a sigma that could have drawn that eps
    auto st = good;
    for (F& w : st.w) w = std::numeric_limits<F>::max();
    for (std::size_t s = 0; s < A::sigma_count; ++s) {
        st.sigma[s] = std::numeric_limits<F>::max() / 16;
        st.eps[s] = s % 2 == 0 ? std::numeric_limits<F>::max() / 16 : -std::numeric_limits<F>::max() / 16;
    }
    CHECK(agent.restore(st) == srl::Status::invalid_snapshot);
    CHECK(agent.snapshot().w == good.w);
    // one value at the bound: refused, whichever it is; just below: accepted
    for (std::size_t i = 0; i < good.v.size() + good.w.size() + A::sigma_count; ++i) {
        st = good;
        F* x = i < good.v.size() ? &st.v[i]
                                 : (i < good.v.size() + good.w.size() ? &st.w[i - good.v.size()]
                                                                      : &st.sigma[i - good.v.size() - good.w.size()]);
        *x = bound;
        INFO("value " << i);
        CHECK(agent.restore(st) == srl::Status::invalid_snapshot);
        *x = i % 2 == 0 || i >= good.v.size() + good.w.size() ? below(bound) : -below(bound);
        CHECK(agent.restore(st) == srl::Status::ok);
        drive(agent, 5, i);
    }
    // the norm, not each value, is bounded: four values at half the bound reach it, three do not
    st = good;
    for (std::size_t i = 0; i < 3; ++i) st.v[i] = bound / 2;
    CHECK(agent.restore(st) == srl::Status::ok);
    st.w[0] = -bound / 2;
    CHECK(agent.restore(st) == srl::Status::invalid_snapshot);
    // every value just inside the norm: accepted; |eps| <= 16 sigma, exactly
    const auto edge = filled<A>(good, spread<A>(0.999));
    REQUIRE(A::validate(edge) == srl::Status::ok);
    REQUIRE(!(A::validate(filled<A>(good, spread<A>(1.001))) == srl::Status::ok));
    st = edge;
    st.eps[0] = F(16) * st.sigma[0];
    CHECK(agent.restore(st) == srl::Status::ok);
    st.eps[0] = std::nextafter(F(16) * st.sigma[0], std::numeric_limits<F>::max());
    CHECK(agent.restore(st) == srl::Status::invalid_snapshot);
    // from the edge itself, act() stays finite and learn() learns (saturating), keeping the
    // agent restorable
    REQUIRE(agent.restore(edge) == srl::Status::ok);
    drive(agent, 50, 7);
}

TEST_CASE("restore refuses the finite extremes from which act() would not be finite", "[agent][range]") {
    check_extremes<double, srl::SSRL<double, 2, 3, 2>>();
    check_extremes<double, srl::ReinforceS<double, 2, 3, 2>>();
    check_extremes<double, srl::SURL<double, 3, 2, 2>>();
    check_extremes<double, srl::ReinforceN<double, 3, 2, 2>>();
    check_extremes<float, srl::SSRL<float, 2, 3, 2>>();
    check_extremes<float, srl::ReinforceS<float, 2, 3, 2>>();
    check_extremes<float, srl::SNRL<float, 2, 3, 2>>();
    check_extremes<float, srl::ReinforceU<float, 2, 3, 2>>();
}

// States of random bytes with sigma made non-negative, eps 0 where sigma is 0 and r_hat in
// [0, 1] (all the old check asked): restore() must accept exactly those in the documented
// range, and act finitely from each.
template <class A> void check_random_states(int count, std::uint64_t seed) {
    using F = typename A::scalar_type;
    A agent(srl::Params<F>{}, 3);
    TestRng g{seed};
    for (int n = 0; n < count; ++n) {
        auto st = agent.snapshot();
        auto fill = [&g](auto& arr) {
            for (auto& x : arr) {
                std::uint64_t bits = (static_cast<std::uint64_t>(g.next()) << 32) | g.next();
                std::memcpy(&x, &bits, sizeof x);
            }
        };
        fill(st.v);
        fill(st.w);
        fill(st.sigma);
        fill(st.eps);
        for (std::size_t s = 0; s < A::sigma_count; ++s) {
            st.sigma[s] = std::fabs(st.sigma[s]);
            if (st.sigma[s] == F(0)) st.eps[s] = F(0);
        }
        st.r_hat = g.unit<F>();
        const bool expected = documented_range<A>(st);
        REQUIRE((agent.restore(st) == srl::Status::ok) == expected);
        if (expected) drive(agent, 3, seed + static_cast<std::uint64_t>(n));
    }
}

TEST_CASE("random states that restore() accepts act finitely", "[agent][range]") {
    const int n = srl_test::sized(2000, 500);
    check_random_states<srl::SSRL<double, 6, 7, 6>>(n, 11);
    check_random_states<srl::SSRL<float, 6, 7, 6>>(n, 12);
    check_random_states<srl::ReinforceS<float, 6, 7, 6>>(n, 13);
    // and with the bytes made in range (as a checkpoint of a learning agent would be), many
    // are accepted, and act() and learn() stay finite from each
    using A = srl::SSRL<float, 2, 2, 2>;
    A agent(srl::Params<float>{}, 3);
    TestRng g{99};
    int accepted = 0;
    for (int n2 = 0; n2 < n; ++n2) {
        auto st = agent.snapshot();
        auto draw = [&g](float limit) {
            const float m = std::ldexp(g.unit<float>(), -static_cast<int>(g.next() % 60U));  // in [0, 1), any scale
            return (g.next() & 1U) != 0U ? -m * limit : m * limit;
        };
        const float limit = spread<A>(0.99);
        for (float& x : st.v) x = draw(limit);
        for (float& x : st.w) x = draw(limit);
        for (std::size_t s = 0; s < A::sigma_count; ++s) {
            st.sigma[s] = std::fabs(draw(limit));
            st.eps[s] = st.sigma[s] * draw(16.0f);
        }
        st.r_hat = g.unit<float>();
        REQUIRE(documented_range<A>(st));
        REQUIRE(agent.restore(st) == srl::Status::ok);
        ++accepted;
        drive(agent, 5, static_cast<std::uint64_t>(n2));
    }
    CHECK(accepted == n);
}

template <class F, class A> void check_top_sigma() {
    A agent(srl::Params<F>{}, 8);
    auto st = agent.snapshot();
    // a sigma of max: the next noise eps = sigma z would be infinite for |z| > 1
    st.sigma[0] = std::numeric_limits<F>::max();
    st.eps[0] = F(0);
    CHECK(agent.restore(st) == srl::Status::invalid_snapshot);
    // the sigmas as large as the range allows: learn() keeps them there (delta = 0: no step
    // leaves the range), and every eps it draws lies within 16 sigma (|z| < 8.21), finite
    const F top = static_cast<F>(static_cast<double>(Documented<F>::value()) * 0.999 /
                                 std::sqrt(static_cast<double>(A::sigma_count)));
    for (std::size_t s = 0; s < A::sigma_count; ++s) {
        st.sigma[s] = top;
        st.eps[s] = F(0);
    }
    for (F& v : st.v) v = F(0);
    for (F& w : st.w) w = F(0);
    st.r_hat = F(0.5);
    REQUIRE(agent.restore(st) == srl::Status::ok);
    typename A::state_type x{};
    for (int t = 0; t < 300; ++t) {
        agent.act(x);
        REQUIRE(agent.learn(agent.expected_reward()) == srl::Status::ok);  // delta = 0: sigma stays, new noise
        const auto now = agent.snapshot();
        for (std::size_t s = 0; s < A::sigma_count; ++s) {
            REQUIRE(now.sigma[s] == top);
            REQUIRE(std::isfinite(now.eps[s]));
            REQUIRE(std::fabs(now.eps[s]) <= F(16) * now.sigma[s]);
        }
        REQUIRE(agent.restore(now) == srl::Status::ok);
    }
}

TEST_CASE("restore refuses a sigma whose next noise would leave the range; learn() never draws one", "[agent][range]") {
    check_top_sigma<double, srl::SSRL<double, 2, 3, 2>>();
    check_top_sigma<double, srl::ReinforceU<double, 2, 3, 2>>();
    check_top_sigma<float, srl::ReinforceS<float, 2, 3, 2>>();
    check_top_sigma<float, srl::SNRL<float, 2, 3, 2>>();
}

template <class A> void check_growth() {
    using F = typename A::scalar_type;
    // from values whose norm is a quarter of the bound (each below B), learning rates large
    // enough that updates soon carry them past it: learn() saturates those at +-B and returns
    // ok, so the state stays in the range and the agent's own snapshot always restores
    srl::Params<F> p;
    p.eta_w = F(64);
    p.eta_v = F(64);
    p.eta_sigma = F(8);
    A agent(p, 21);
    const auto start = filled<A>(agent.snapshot(), spread<A>(0.25));
    REQUIRE(std::fabs(start.v[0]) < saturation_bound<A>());
    REQUIRE(agent.restore(start) == srl::Status::ok);
    const int saturated = drive(agent, srl_test::sized(200, 50), 5);
    CHECK(saturated > 0);
}

TEST_CASE("learn() keeps every learned value inside the range, so the agent's own snapshot restores", "[agent][range]") {
    check_growth<srl::SSRL<double, 3, 4, 3>>();
    check_growth<srl::ReinforceS<double, 3, 4, 3>>();
    check_growth<srl::SSRL<float, 3, 4, 3>>();
    check_growth<srl::SNRL<float, 3, 4, 3>>();
    check_growth<srl::ReinforceU<float, 3, 4, 3>>();
}

// learn() from a state placed near the bound, with a reward that pushes it outward, by hand.
// REINFORCE N 1x1x1 holds N = 4 values (v_0, v_bias, w, sigma): B = 2^(K - floor((2 + 3) / 2)) =
// 2^(K - 2). With v = 0, y = logistic(0) = 1/2; eq. 2: w += eta_w delta eps; v += eta_v (...);
// eq. 4: sigma += eta_s delta (eps^2 - sigma^2) / sigma; r_hat = (reward + r_hat) / 2.
template <class F> void check_saturation_by_hand() {
    using A = srl::ReinforceN<F, 1, 1, 1>;
    const F half = std::ldexp(F(1), Documented<F>::k - 1);  // 2^(K - 1)
    const F b = std::ldexp(F(1), Documented<F>::k - 2);
    REQUIRE(saturation_bound<A>() == b);
    struct Start {
        F w, sigma, eps, r_hat;
    };
    // restores `start` (v = 0), acts on x = 1/2 and learns `reward`; returns the status
    auto trial = [](A& agent, const Start& start, F reward) {
        auto st = agent.snapshot();
        st.v = {F(0), F(0)};
        st.w = {start.w};
        st.sigma = {start.sigma};
        st.eps = {start.eps};
        st.r_hat = start.r_hat;
        REQUIRE(agent.restore(st) == srl::Status::ok);
        typename A::action_type o{};
        REQUIRE(agent.act({F(0.5)}, o) == srl::Status::ok);
        REQUIRE(std::isfinite(o[0]));
        return agent.learn(reward);
    };
    // after every saturating learn(): in the range, eps drawn within 16 sigma, act() finite
    auto check_after = [](A& agent) {
        const auto st = agent.snapshot();
        REQUIRE(documented_range<A>(st));
        CHECK(A::validate(st) == srl::Status::ok);
        CHECK(std::isfinite(st.eps[0]));
        CHECK(std::fabs(st.eps[0]) <= F(16) * st.sigma[0]);
        CHECK(st.trials == 1);
        CHECK(st.r_hat == F(0.5));
        typename A::action_type o{};
        CHECK(agent.act({F(0.25)}, o) == srl::Status::ok);
        CHECK(std::isfinite(o[0]));
    };
    srl::Params<F> p;
    p.eta_w = F(1);
    p.eta_v = F(0);
    p.eta_sigma = F(0);
    {
        // w = 2^(K-1) = 2B, eps = 2^(K-2), delta = 1: the new w, 1.5 2^(K-1), is above B but the
        // norm stays inside the range: learned as the equation gives it, nothing clamped
        A agent(p, 3);
        REQUIRE(trial(agent, {half, half / F(16), half / F(2), F(0)}, F(1)) == srl::Status::ok);
        CHECK(agent.output_weight(0, 0) == F(1.5) * half);
        check_after(agent);
    }
    {
        // w = 1.5 2^(K-1), eps = 2^(K-1) (16 sigma), delta = 1: the new w, 2.5 2^(K-1), is past
        // the bound: w = B; v (eta_v = 0) stays 0 and sigma (eta_s = 0) 2^(K-5), both as the
        // equations give them
        A agent(p, 3);
        REQUIRE(trial(agent, {F(1.5) * half, half / F(16), half, F(0)}, F(1)) == srl::Status::ok);
        CHECK(agent.output_weight(0, 0) == b);
        CHECK(agent.hidden_weight(0, 0) == F(0));
        CHECK(agent.hidden_weight(0, 1) == F(0));
        CHECK(agent.sigma(0, 0) == half / F(16));
        check_after(agent);
    }
    {
        // the same outward push with the signs turned: w = -1.5 2^(K-1), delta = 0 - 1 = -1: w = -B
        A agent(p, 3);
        REQUIRE(trial(agent, {-F(1.5) * half, half / F(16), half, F(1)}, F(0)) == srl::Status::ok);
        CHECK(agent.output_weight(0, 0) == -b);
        CHECK(agent.sigma(0, 0) == half / F(16));
        check_after(agent);
    }
    {
        // sigma: eta_s = 1, sigma = 2^(K-5), eps = 16 sigma, delta = 1: sigma + (256 - 1) sigma =
        // 2^(K+3), past the bound: sigma = B; w = 1 (eta_w = 0) unchanged
        srl::Params<F> ps = p;
        ps.eta_w = F(0);
        ps.eta_sigma = F(1);
        A agent(ps, 3);
        REQUIRE(trial(agent, {F(1), half / F(16), half, F(0)}, F(1)) == srl::Status::ok);
        CHECK(agent.sigma(0, 0) == b);
        CHECK(agent.output_weight(0, 0) == F(1));
        check_after(agent);
    }
    {
        // a learning rate that makes the step overflow to inf (max x 2): saturated to B
        srl::Params<F> pi = p;
        pi.eta_w = std::numeric_limits<F>::max();
        A agent(pi, 3);
        REQUIRE(trial(agent, {F(1), F(1), F(2), F(0)}, F(1)) == srl::Status::ok);
        CHECK(agent.output_weight(0, 0) == b);
        CHECK(agent.sigma(0, 0) == F(1));
        check_after(agent);
    }
}

// eq. 5 with a huge c_s: c_s sigma overflows to inf, and the step g (|eps| - c_s sigma) is
// g x (-inf). SNRL 1x1x1 (N = 4, B = 2^(K - 2)), v = 0 so y = y* = 1/2, w = 1, sigma = 2, eps = 3,
// x = 1/2, default rates (1/2) and c_s = max: the equations' values, by hand.
template <class F> void check_huge_c_sigma() {
    using A = srl::SNRL<F, 1, 1, 1>;
    const F b = std::ldexp(F(1), Documented<F>::k - 2);
    REQUIRE(saturation_bound<A>() == b);
    srl::Params<F> p;
    p.c_sigma = std::numeric_limits<F>::max();
    REQUIRE(p.validate() == srl::Status::ok);
    auto trial = [&](F r_hat, F reward) {
        A agent(p, 4);
        auto st = agent.snapshot();
        st.v = {F(0), F(0)};
        st.w = {F(1)};
        st.sigma = {F(2)};
        st.eps = {F(3)};
        st.r_hat = r_hat;
        REQUIRE(agent.restore(st) == srl::Status::ok);
        typename A::action_type o{};
        REQUIRE(agent.act({F(0.5)}, o) == srl::Status::ok);
        REQUIRE(agent.hidden_output(0) == F(0.5));
        REQUIRE(agent.learn(reward) == srl::Status::ok);
        const auto now = agent.snapshot();
        REQUIRE(documented_range<A>(now));
        CHECK(A::validate(now) == srl::Status::ok);
        CHECK(std::fabs(now.eps[0]) <= F(16) * now.sigma[0]);
        CHECK(agent.act({F(0.75)}, o) == srl::Status::ok);
        CHECK(std::isfinite(o[0]));
        return now;
    };
    {
        // delta = 0 (the reward equals r_hat): g = 0 and 0 x (-inf) is NaN in floating point, but
        // the equation's step is exactly 0: every value stays as it was
        const auto now = trial(F(0.5), F(0.5));
        CHECK(now.sigma[0] == F(2));
        CHECK(now.w[0] == F(1));
        CHECK(now.v[0] == F(0));
        CHECK(now.v[1] == F(0));
        CHECK(now.r_hat == F(0.5));
    }
    {
        // delta = 1/2: g = 1/2 1/2 1/2 > 0, the step -inf: sigma clamped at 0 (so eps = 0), as the
        // equation's hugely negative value is. dw = delta y eps = 3/4: w = 1 + 3/8; backprop:
        // dw w y (1 - y) = 3/16, v_i += 1/2 x_i 3/16 (x = 1/2, 1)
        const auto now = trial(F(0.5), F(1));
        CHECK(now.sigma[0] == F(0));
        CHECK(now.eps[0] == F(0));
        CHECK(now.w[0] == F(1.375));
        CHECK(now.v[0] == F(0.046875));
        CHECK(now.v[1] == F(0.09375));
    }
    {
        // delta = -1/2: g < 0, the step +inf: sigma = B; w = 1 - 3/8, v_i -= 1/2 x_i 3/16
        const auto now = trial(F(0.5), F(0));
        CHECK(now.sigma[0] == b);
        CHECK(now.w[0] == F(0.625));
        CHECK(now.v[0] == F(-0.046875));
        CHECK(now.v[1] == F(-0.09375));
    }
}

TEST_CASE("learn() saturates an update that would leave the range at +-B, by hand", "[agent][range]") {
    check_saturation_by_hand<float>();
    check_saturation_by_hand<double>();
    check_huge_c_sigma<float>();
    check_huge_c_sigma<double>();
}

}  // namespace
