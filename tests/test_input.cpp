// SPDX-License-Identifier: MIT
// Bad input is rejected through return values and leaves the learned state untouched.
#include <srl/srl.hpp>

#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <cstring>
#include <limits>

namespace {

template <class A> bool same_state(const typename A::Snapshot& a, const typename A::Snapshot& b) {
    return a.v == b.v && a.w == b.w && a.sigma == b.sigma && a.eps == b.eps && a.r_hat == b.r_hat && a.rng == b.rng;
}

template <class T> void check_bad_states() {
    using A = srl::SSRL<T, 3, 5, 2>;
    A agent(srl::Params<T>{}, 42);
    const std::array<T, 3> good{T(0.1), T(0.5), T(0.9)};
    agent.act(good);
    REQUIRE(agent.learn(T(0.5)) == srl::Status::ok);
    const auto before = agent.snapshot();
    const auto action_before = agent.action();
    using lim = std::numeric_limits<T>;
    const T bad_values[] = {lim::quiet_NaN(), lim::infinity(), -lim::infinity(), T(-0.001), T(1.001), T(-1e30)};
    for (std::size_t pos = 0; pos < 3; ++pos) {
        for (T bad : bad_values) {
            auto s = good;
            s[pos] = bad;
            INFO("position " << pos << " value " << bad);
            std::array<T, 2> out{T(7), T(7)};
            CHECK(agent.act(s, out) == srl::Status::invalid_state);
            CHECK(out == std::array<T, 2>{T(7), T(7)});  // untouched
            CHECK(agent.act(s) == action_before);        // the previous action
            CHECK(agent.status() == srl::Status::invalid_state);
            CHECK_FALSE(agent.pending());
            CHECK(agent.learn(T(0.5)) == srl::Status::no_action);  // nothing to learn from
            CHECK(same_state<A>(agent.snapshot(), before));
        }
    }
    // the boundaries are valid
    CHECK(agent.act(std::array<T, 3>{T(0), T(1), T(0)}) != std::array<T, 2>{});
    CHECK(agent.status() == srl::Status::ok);
}

TEST_CASE("act rejects NaN, infinite and out-of-range states (double)", "[input]") { check_bad_states<double>(); }
TEST_CASE("act rejects NaN, infinite and out-of-range states (float)", "[input]") { check_bad_states<float>(); }

TEST_CASE("learn rejects NaN, infinite and out-of-range rewards", "[input]") {
    using A = srl::SURL<double, 3, 5, 2>;
    A agent(srl::Params<double>{}, 7);
    const std::array<double, 3> s{0.2, 0.4, 0.6};
    agent.act(s);
    const auto before = agent.snapshot();
    using lim = std::numeric_limits<double>;
    for (double bad : {lim::quiet_NaN(), lim::infinity(), -lim::infinity(), -1e-9, 1.0 + 1e-9, 2.0}) {
        INFO("reward " << bad);
        CHECK(agent.learn(bad) == srl::Status::invalid_reward);
        CHECK(same_state<A>(agent.snapshot(), before));
        CHECK(agent.pending());  // the trial is still there to learn from
        CHECK(agent.trials() == 0);
    }
    CHECK(agent.learn(1.0) == srl::Status::ok);
    CHECK(agent.trials() == 1);
    CHECK_FALSE(same_state<A>(agent.snapshot(), before));
}

TEST_CASE("learn without act, or twice for one act, is refused", "[input]") {
    srl::SNRL<double, 2, 3, 1> agent(srl::Params<double>{}, 1);
    CHECK(agent.learn(0.5) == srl::Status::no_action);
    agent.act(std::array<double, 2>{0.5, 0.5});
    CHECK(agent.learn(0.5) == srl::Status::ok);
    const auto before = agent.snapshot();
    CHECK(agent.learn(0.5) == srl::Status::no_action);
    CHECK(same_state<srl::SNRL<double, 2, 3, 1>>(agent.snapshot(), before));
}

TEST_CASE("invalid parameters are reported and the agent refuses to run", "[input]") {
    using lim = std::numeric_limits<double>;
    auto expect_invalid = [](srl::Params<double> p) {
        CHECK(p.validate() == srl::Status::invalid_params);
        srl::ReinforceS<double, 2, 3, 2> agent(p, 1);
        CHECK(agent.status() == srl::Status::invalid_params);
        std::array<double, 2> out{};
        CHECK(agent.act(std::array<double, 2>{0.5, 0.5}, out) == srl::Status::invalid_params);
        CHECK(agent.learn(0.5) == srl::Status::invalid_params);
        for (std::size_t j = 0; j < 2; ++j)
            for (std::size_t k = 0; k < 3; ++k) CHECK(agent.sigma(j, k) == 0.0);
    };
    srl::Params<double> p;
    CHECK(p.validate() == srl::Status::ok);
    p.eta_w = lim::quiet_NaN(); expect_invalid(p); p = {};
    p.eta_sigma = -0.1; expect_invalid(p); p = {};
    p.discount = 1.5; expect_invalid(p); p = {};
    p.lambda = 0.0; expect_invalid(p); p = {};
    p.weight_min = 3.0; expect_invalid(p); p = {};
    p.sigma_min = -0.5; expect_invalid(p); p = {};
    p.sigma_max = lim::infinity(); expect_invalid(p); p = {};
}

TEST_CASE("an update that would overflow saturates; the values that do not overflow are the equations'", "[input]") {
    // float with eta_w = 3e38 and an eps of 100 (from a sigma of 10): eta_w * delta * y * eps
    // overflows to inf for every w_kj (y_k > 0.01 here). learn() sets each to the saturation
    // bound B = 2^45 (docs/RELIABILITY.md: 2^(48 - floor((ceil(log2 14) + 3) / 2)), 14 values)
    // and returns ok. The new v and sigma do not depend on the new w (backpropagation reads the
    // old ones), so they, the next noise and r_hat equal those of a twin with the default eta_w,
    // whose update stays inside the range.
    srl::Params<float> p;
    p.eta_w = 3e38f;
    using A = srl::SSRL<float, 2, 2, 2>;
    A agent(p, 3);
    A twin(srl::Params<float>{}, 3);
    auto st = agent.snapshot();
    for (float& e : st.eps) e = 100.0f;
    for (float& s : st.sigma) s = 10.0f;
    REQUIRE(agent.restore(st) == srl::Status::ok);
    REQUIRE(twin.restore(st) == srl::Status::ok);
    agent.act(std::array<float, 2>{0.5f, 0.5f});
    twin.act(std::array<float, 2>{0.5f, 0.5f});
    CHECK(agent.learn(1.0f) == srl::Status::ok);
    REQUIRE(twin.learn(1.0f) == srl::Status::ok);
    const auto after = agent.snapshot();
    const auto expected = twin.snapshot();
    for (float w : after.w) CHECK(w == 35184372088832.0f);  // 2^45
    for (float w : expected.w) CHECK(std::fabs(w) < 100.0f);
    CHECK(after.v == expected.v);
    CHECK(after.sigma == expected.sigma);
    CHECK(after.eps == expected.eps);
    CHECK(after.r_hat == expected.r_hat);
    CHECK(after.rng == expected.rng);
    CHECK(A::validate(after) == srl::Status::ok);
    std::array<float, 2> o{};
    CHECK(agent.act(std::array<float, 2>{0.25f, 0.75f}, o) == srl::Status::ok);
    for (float x : o) CHECK(srl::math::is_finite(x));
}

TEST_CASE("restore rejects non-finite or impossible states", "[input]") {
    using A = srl::SSRL<double, 2, 2, 2>;
    A agent(srl::Params<double>{}, 3);
    const auto good = agent.snapshot();
    auto st = good;
    st.v[3] = std::numeric_limits<double>::quiet_NaN();
    CHECK(agent.restore(st) == srl::Status::invalid_snapshot);
    st = good;
    st.sigma[0] = -0.1;
    CHECK(agent.restore(st) == srl::Status::invalid_snapshot);
    st = good;
    st.r_hat = 1.5;
    CHECK(agent.restore(st) == srl::Status::invalid_snapshot);
    CHECK(same_state<A>(agent.snapshot(), good));
    CHECK(agent.restore(good) == srl::Status::ok);
}

TEST_CASE("out-of-range inspection indices read zero, never out of bounds", "[input]") {
    srl::SSRL<double, 2, 3, 2> agent(srl::Params<double>{}, 3);
    CHECK(agent.hidden_weight(3, 0) == 0.0);
    CHECK(agent.hidden_weight(0, 3) == 0.0);
    CHECK(agent.hidden_weight(0, 2) != 0.0);  // the bias weight exists
    CHECK(agent.output_weight(2, 0) == 0.0);
    CHECK(agent.sigma(0, 3) == 0.0);
    CHECK(agent.eps(5, 5) == 0.0);
    CHECK(agent.hidden_output(3) == 0.0);
}

TEST_CASE("status strings name the problem", "[input]") {
    CHECK(std::strstr(srl::to_string(srl::Status::invalid_state), "state") != nullptr);
    CHECK(std::strstr(srl::to_string(srl::Status::invalid_reward), "reward") != nullptr);
    CHECK(std::strstr(srl::to_string(srl::Status::no_action), "act()") != nullptr);
}

}  // namespace
