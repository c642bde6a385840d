// SPDX-License-Identifier: MIT
// What srl_bench and srl_bench_trials share: the learners, shapes and scalar types
// to measure (the registry's: learners.def, datasets.def, scalars.def), the data a trial
// reads, and one "runner" per implementation that performs N trials (act + reward + learn)
// exactly as the replication does.
//
// Both runners start a fresh learner every `rows` trials (one pass over one
// generated data set, as a replication run does), so a measured trial includes
// 1/rows of a construction.
#pragma once

#include <srl/host/dataset.hpp>
#include <srl/learners.hpp>
#include <srl/srl.hpp>
#include <srl_ref/model.hpp>

#include <array>
#include <cstddef>
#include <cstdint>
#include <iterator>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

namespace srl::bench {

// ------------------------------------------------------------------ what is measured
// The learners: srl::for_each_learner and srl::learners (learners.hpp).

template <host::Shape D, std::size_t In, std::size_t H, std::size_t J> struct ShapeTag {
    static constexpr std::size_t inputs = In, hidden = H, outputs = J;
    static constexpr host::Shape data_shape = D;
};

/// The paper's network shapes (datasets.def): 3x3 -> 3,20,3; 6x3 -> 6,7,3; 6x6 -> 6,7,6.
template <class F> void for_each_shape(F&& f) {
#define SRL_SHAPE(in, hidden, out) f(ShapeTag<host::Shape::s##in##x##out, in, hidden, out>{});
#include <srl/host/datasets.def>
}
inline constexpr std::size_t shape_count = std::size(host::all_shapes);

/// The scalar types of scalars.def, called with a value of each.
template <class F> void for_each_scalar(F&& f) {
#define SRL_SCALAR(name, type) f(type{});
#include <srl/host/scalars.def>
}
inline constexpr std::size_t scalar_count = 0
#define SRL_SCALAR(name, type) +1
#include <srl/host/scalars.def>
    ;

template <class T> const char* scalar_name() noexcept { return scalar_traits<T>::name; }

inline std::size_t sigma_count(Noise noise, std::size_t H, std::size_t J) noexcept {
    return noise == Noise::synapse ? H * J : (noise == Noise::unit ? J : 1);
}

// ------------------------------------------------------------------ operation counts
/// Arithmetic of one trial (act + reward + learn), counted from agent.hpp and reward.hpp
/// with I = In + 1 (the bias), H hidden, J outputs, S sigma parameters
/// (synapse: H*J, unit: J, network: 1); the rule's terms (srl::Rule) weight_y, sigma_abs,
/// gain_y (S*RL has all three, REINFORCE none).
///
///   act      hidden sums   H*I mul, H*I add; H div (/I), H mul (lambda), H logistic
///            output sums   J*H add (w + eps), J*H mul, J*H add; J div (/H), J mul, J logistic
///   reward   J add (t - o), J add (sum), 1 div (/J), 1 add (1 - ...)
///   learn    delta 1 add; dw: weight_y 2*H*J mul, else H*J mul
///            back  H*J mul + H*J add (sum_j dw w), 2H mul + H add (y (1 - y))
///            w     H*J mul + H*J add;  v  2*H*I mul + H*I add;  eta_sigma*delta 1 mul
///            mean_k y_k (gain_y at unit/network level only): H add, 1 div
///            each sigma (counted as if every sigma > 0): sigma_abs 2 mul + 2 add;
///                                                      quadratic 3 mul + 2 add + 1 div (/sigma);
///                                                      gain_y 1 mul more (eta_sigma delta y*)
///            noise S Gaussian draws + S mul (sigma z);  r_hat 2 mul + 2 add
///
/// Totals (S*RL and REINFORCE: 4S mul):
///   mul      = 3HI + 3H + J + (weight_y ? 5 : 4) HJ + (1 + (sigma_abs ? 2 : 3) + (gain_y ? 1 : 0)) S + 3
///   add      = 2HI + 4HJ + H + 2J + 2S + 4 + (gain_y and not synapse ? H : 0)
///   div      = H + J + 1 + (sigma_abs ? 0 : S) + (gain_y and not synapse ? 1 : 0)
///   logistic = H + J        (one exp each; its 1 add and 1 div are counted in "logistic", not above)
///   gauss    = S
/// Not counted: comparisons (input range, sigma > 0, clamp), |x|, copies, the finiteness
/// scan of floating types (H*J + H*I + S words of and/add/or).
struct OpCount {
    std::size_t mul, add, div, logistic, gauss;
};

inline OpCount op_count(Rule rule, Noise noise, std::size_t In, std::size_t H, std::size_t J) noexcept {
    const std::size_t I = In + 1;
    const std::size_t S = sigma_count(noise, H, J);
    const bool weight_y = has(rule, Rule::weight_y), sigma_abs = has(rule, Rule::sigma_abs), gain_y = has(rule, Rule::gain_y);
    const bool mean_y = gain_y && noise != Noise::synapse;
    OpCount c{};
    c.mul = 3 * H * I + 3 * H + J + (weight_y ? 5U : 4U) * H * J + (1U + (sigma_abs ? 2U : 3U) + (gain_y ? 1U : 0U)) * S + 3;
    c.add = 2 * H * I + 4 * H * J + H + 2 * J + 2 * S + 4 + (mean_y ? H : 0);
    c.div = H + J + 1 + (sigma_abs ? 0 : S) + (mean_y ? 1 : 0);
    c.logistic = H + J;
    c.gauss = S;
    return c;
}

// ------------------------------------------------------------------ the data
/// The data set every runner of a shape reads: PUMA, `rows` trials, seed 1, run 0.
inline host::Dataset bench_dataset(host::Shape shape, std::size_t rows) {
    return host::generate(host::Arm::puma, shape, rows, 1, 0);
}

template <class T> T to_scalar(double x) noexcept { return static_cast<T>(x); }  // fixed: explicit, rounded

template <class T, std::size_t In, std::size_t J> struct CoreData {
    std::vector<std::array<T, In>> states;
    std::vector<std::array<T, J>> targets;
    explicit CoreData(const host::Dataset& d) : states(d.rows()), targets(d.rows()) {
        for (std::size_t t = 0; t < d.rows(); ++t) {
            for (std::size_t i = 0; i < In; ++i) states[t][i] = to_scalar<T>(d.input(t, i));
            for (std::size_t j = 0; j < J; ++j) targets[t][j] = to_scalar<T>(d.target(t, j));
        }
    }
};

// ------------------------------------------------------------------ runners
/// The core: an srl::Agent (AgentOf<learner, T, In, H, J>), as srl replicate runs it.
template <class AgentT> class CoreRunner {
    using T = typename AgentT::scalar_type;
    static constexpr std::size_t In = AgentT::inputs, J = AgentT::outputs;

public:
    explicit CoreRunner(const CoreData<T, In, J>& data) : data_(data) {}

    /// `n` trials; the learner restarts (fresh seed) after each pass over the data.
    void run(std::uint64_t n) {
        const std::size_t rows = data_.states.size();
        for (std::uint64_t t = 0; t < n; ++t) {
            if (!agent_ || pos_ == rows) {
                agent_.emplace(Params<T>{}, ++seed_);
                pos_ = 0;
            }
            const auto& action = agent_->act(data_.states[pos_]);
            const T r = srl::reward(data_.targets[pos_], action);
            ok_ &= agent_->learn(r) == Status::ok;
            ++pos_;
        }
    }
    /// False if any act()/learn() so far failed (the timing would then be meaningless).
    bool ok() const noexcept { return ok_; }
    std::string error() const { return agent_ ? std::string(srl::to_string(agent_->status())) : "never ran"; }

private:
    const CoreData<T, In, J>& data_;
    std::optional<AgentT> agent_;
    std::size_t pos_ = 0;
    std::uint64_t seed_ = 0;
    bool ok_ = true;
};

struct RefData {
    std::vector<Eigen::VectorXd> states, targets;
    explicit RefData(const host::Dataset& d) {
        for (std::size_t t = 0; t < d.rows(); ++t) {
            Eigen::VectorXd x(static_cast<Eigen::Index>(d.inputs()));
            Eigen::VectorXd y(static_cast<Eigen::Index>(d.targets()));
            for (std::size_t i = 0; i < d.inputs(); ++i) x(static_cast<Eigen::Index>(i)) = d.input(t, i);
            for (std::size_t j = 0; j < d.targets(); ++j) y(static_cast<Eigen::Index>(j)) = d.target(t, j);
            states.push_back(std::move(x));
            targets.push_back(std::move(y));
        }
    }
};

/// The Eigen reference (srl::ref::Model), started from the state of the core's
/// Agent<double> of the same seed (AgentT) and fed the same standard normals (the core's
/// sampler on the core's noise stream), so it walks the same trajectory on the same inputs.
/// A trial: draw S normals, feed them, act, reward, learn.
template <class AgentT> class RefRunner {
    static_assert(std::is_same_v<typename AgentT::scalar_type, double>, "RefRunner: the core's Agent<double>");
    static constexpr std::size_t In = AgentT::inputs, H = AgentT::hidden, J = AgentT::outputs;
    static constexpr Rule R = AgentT::rule;
    static constexpr Noise N = AgentT::noise_level;

public:
    explicit RefRunner(const RefData& data)
        : data_(data),
          learner_(ref::Rule{has(R, Rule::weight_y), has(R, Rule::sigma_abs), has(R, Rule::gain_y)},
                   N == Noise::synapse ? ref::Noise::synapse : (N == Noise::unit ? ref::Noise::unit : ref::Noise::network),
                   In, H, J),
          z_(static_cast<Eigen::Index>(sigma_count(N, H, J))) {}

    void run(std::uint64_t n) {
        const std::size_t rows = data_.states.size();
        for (std::uint64_t t = 0; t < n; ++t) {
            if (!started_ || pos_ == rows) restart();
            const Eigen::VectorXd& o = learner_.act(data_.states[pos_]);
            const double r = ref::Model::reward(data_.targets[pos_], o);
            learner_.learn(r);
            Xoshiro128ss g = rng_;  // a local copy, as Agent::draw_noise draws (state in registers)
            for (Eigen::Index s = 0; s < z_.size(); ++s) z_(s) = ziggurat::standard_normal<double>(g);
            rng_ = g;
            learner_.feed_standard_normals(z_);
            ++pos_;
        }
    }
    bool ok() const noexcept { return true; }  // the reference throws on any error
    std::string error() const { return {}; }

private:
    void restart() {
        const AgentT agent(Params<double>{}, ++seed_);
        const typename AgentT::Snapshot st = agent.snapshot();
        constexpr auto I = static_cast<Eigen::Index>(In + 1);
        constexpr auto Hi = static_cast<Eigen::Index>(H);
        constexpr auto Ji = static_cast<Eigen::Index>(J);
        Eigen::MatrixXd V(Hi, I), W(Hi, Ji);
        for (Eigen::Index k = 0; k < Hi; ++k)
            for (Eigen::Index i = 0; i < I; ++i) V(k, i) = st.v[static_cast<std::size_t>(k * I + i)];
        for (Eigen::Index j = 0; j < Ji; ++j)
            for (Eigen::Index k = 0; k < Hi; ++k) W(k, j) = st.w[static_cast<std::size_t>(j * Hi + k)];
        Eigen::MatrixXd sigma(learner_.sigma_rows(), learner_.sigma_cols());
        Eigen::MatrixXd eps(learner_.sigma_rows(), learner_.sigma_cols());
        for (std::size_t s = 0; s < st.sigma.size(); ++s) {
            // the core's index order: synapse s = j*H + k, unit s = j, network s = 0
            const auto si = static_cast<Eigen::Index>(s);
            const Eigen::Index k = N == Noise::synapse ? si % Hi : 0;
            const Eigen::Index j = N == Noise::synapse ? si / Hi : (N == Noise::unit ? si : 0);
            sigma(k, j) = st.sigma[s];
            eps(k, j) = st.eps[s];
        }
        learner_.set_V(V);
        learner_.set_W(W);
        learner_.set_sigma(sigma);
        learner_.set_eps(eps);
        learner_.set_r_hat(0.0);
        rng_ = Xoshiro128ss::from_state(st.rng[0], st.rng[1], st.rng[2], st.rng[3]);
        pos_ = 0;
        started_ = true;
    }

    const RefData& data_;
    ref::Model learner_;
    Eigen::VectorXd z_;
    Xoshiro128ss rng_{std::uint64_t{0}};
    std::size_t pos_ = 0;
    std::uint64_t seed_ = 0;
    bool started_ = false;
};

}  // namespace srl::bench
