// SPDX-License-Identifier: MIT
// Running one task of the grid: every learner over one generated data set.
#include <srl/host/dataset.hpp>
#include <srl/host/experiment.hpp>
#include <srl/srl.hpp>

#include "run_learners.hpp"
#include "srl_source_hash.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <sstream>
#include <system_error>

namespace srl::host {

std::array<DataSetId, dataset_count> all_datasets() noexcept {
    std::array<DataSetId, dataset_count> all{};
    std::size_t i = 0;
    for (const Arm arm : all_arms)
        for (const Shape shape : all_shapes) all[i++] = {arm, shape};
    return all;
}

std::vector<std::string> learner_labels(const ExperimentConfig& config) {
    std::vector<std::string> labels;
    for (const LearnerChoice& l : config.learners) labels.push_back(l.label);
    return labels;
}

std::uint64_t config_hash(const ExperimentConfig& config) {
    std::ostringstream key;
    key << "srl-replicate/1|srl " << srl::version::string << "|trials " << config.trials << "|seed " << config.seed
        << "|scalar " << config.scalar << "|source " << SRL_SOURCE_HASH << "|learners";
    // a hybrid with the switch trial it runs with (the paper's six: their slugs, as before)
    for (const LearnerChoice& l : config.learners) {
        key << ' ' << l.label;
        if (host_learner(l.id).hybrid()) key << '@' << l.switch_at;
    }
    std::uint64_t h = 0xcbf29ce484222325ULL;  // FNV-1a 64
    for (const char c : key.str()) {
        h ^= static_cast<unsigned char>(c);
        h *= 0x100000001b3ULL;
    }
    return h;
}

std::string source_hash() { return SRL_SOURCE_HASH; }

WindowBounds window_bounds(Window w, std::size_t trials) noexcept {
    const std::size_t half = trials / 2;
    const std::size_t width = half < 1000 ? half : 1000;
    switch (w) {
        case entire: return {0, trials};
        case pre: return {half - width, half};
        case post: return {trials - width, trials};
    }
    return {0, trials};
}

std::vector<TaskId> grid(std::size_t runs) {
    std::vector<TaskId> tasks;
    for (const DataSetId d : all_datasets())
        for (std::size_t r = 0; r < runs; ++r) tasks.push_back({d, r});
    return tasks;
}

std::string task_name(const TaskId& task) {
    return std::string(to_string(task.dataset.arm)) + " " + std::string(to_string(task.dataset.shape)) + " run " +
           std::to_string(task.run);
}

std::vector<std::vector<std::size_t>> batches(const std::vector<TaskId>& tasks, const std::vector<std::size_t>& todo) {
    std::vector<std::vector<std::size_t>> out;
    for (const Shape shape : all_shapes) {
        bool started = false;  // a batch of this shape is open
        for (const std::size_t i : todo) {
            if (tasks[i].dataset.shape != shape) continue;
            if (!started || out.back().size() == population_lanes) out.emplace_back();
            started = true;
            out.back().push_back(i);
        }
    }
    return out;
}

std::vector<TaskId> shard_slice(const std::vector<TaskId>& all, std::size_t shard, std::size_t shards) {
    std::vector<TaskId> mine;
    for (std::size_t t = 0; t < all.size(); ++t)
        if (t % shards == shard) mine.push_back(all[t]);
    return mine;
}

namespace {

// ------------------------------------------------------------ the scalars of scalars.def
struct ScalarEntry {
    const char* name;
    std::array<LearnerRun, learner_count> paper;     // indexed as srl::learners
    std::array<LearnerRun, extra_learner_count> extra;  // indexed as extra_learners; null where not built
};

std::vector<ScalarEntry> make_scalars() {
    std::vector<ScalarEntry> all = {
#define SRL_SCALAR(name, type) {#name, detail::paper_runners<type>(), {}},
#include <srl/host/scalars.def>
    };
    struct Extra {
        const char* name;
        std::array<LearnerRun, extra_learner_count> runners;
    };
    std::vector<Extra> extras;  // none when SRL_EXTRA_LEARNER_SCALARS is empty
#define SRL_EXTRA_SCALAR(name, type) extras.push_back({#name, detail::extra_runners<type>()});
    SRL_EXTRA_SCALARS
#undef SRL_EXTRA_SCALAR
    for (const Extra& e : extras)
        for (ScalarEntry& s : all)
            if (std::string_view(s.name) == e.name) s.extra = e.runners;
    return all;
}

const std::vector<ScalarEntry>& scalars() {
    static const std::vector<ScalarEntry> all = make_scalars();
    return all;
}

constexpr bool same_text(const char* a, const char* b) noexcept {
    while (*a != '\0' && *a == *b) ++a, ++b;
    return *a == *b;
}
// A scalar's name in the registry is the one its traits print (traces, benchmarks).
#define SRL_SCALAR(id, type)                                 \
    static_assert(same_text(#id, scalar_traits<type>::name), \
                  "scalars.def: " #id " is not scalar_traits<" #type ">::name");
#include <srl/host/scalars.def>

const ScalarEntry* find_scalar(std::string_view name) noexcept {
    for (const ScalarEntry& s : scalars())
        if (name == s.name) return &s;
    return nullptr;
}

// The runner of learner `id` in scalar s, or null where it is not built.
LearnerRun runner(const ScalarEntry& s, std::size_t id) noexcept {
    const std::size_t as = host_learner(id).same_as;
    return as < learner_count ? s.paper[as] : s.extra[as - learner_count];
}

// ------------------------------------------------------------ the learners
constexpr bool unique_slugs() noexcept {
    for (std::size_t i = 0; i < host_learner_count; ++i)
        for (std::size_t j = 0; j < i; ++j) {
            const char* a = i < learner_count ? learners[i].slug : extra_learners[i - learner_count].slug;
            const char* b = j < learner_count ? learners[j].slug : extra_learners[j - learner_count].slug;
            if (same_text(a, b)) return false;
        }
    return true;
}
static_assert(unique_slugs(), "learners.def and extra_learners.def: every slug once");
constexpr std::size_t corner_count() noexcept {
    std::size_t n = 0;
    for (const ExtraLearner& e : extra_learners) n += paper_learner_of(e.rule, e.noise) < learner_count ? 1U : 0U;
    return n;
}
static_assert(corner_count() == learner_count, "extra_learners.def: each of the paper's six is one variant");

}  // namespace

HostLearner host_learner(std::size_t id) noexcept {
    if (id < learner_count) {
        const LearnerInfo& l = learners[id];
        return {l.slug, l.name, l.rule, l.noise, true, id};
    }
    const ExtraLearner& e = extra_learners[id - learner_count];
    const std::size_t paper = paper_learner_of(e.rule, e.noise);
    return {e.slug, e.name, e.rule, e.noise, false, paper < learner_count ? paper : id};
}

std::optional<std::size_t> find_host_learner(std::string_view slug) noexcept {
    for (std::size_t id = 0; id < host_learner_count; ++id)
        if (slug == host_learner(id).slug) return id;
    return std::nullopt;
}

std::vector<std::string> learner_scalars(std::size_t id) {
    std::vector<std::string> names;
    for (const ScalarEntry& s : scalars())
        if (runner(s, id) != nullptr) names.emplace_back(s.name);
    return names;
}

std::string learner_slugs() {
    std::string all;
    for (std::size_t id = 0; id < host_learner_count; ++id) all += (id ? ", " : "") + std::string(host_learner(id).slug);
    return all;
}

std::string extra_learner_scalars() {
    std::string names;
    for (const ScalarEntry& s : scalars()) {
        bool built = false;
        for (const LearnerRun r : s.extra) built = built || r != nullptr;
        if (built) names += (names.empty() ? "" : ", ") + std::string(s.name);
    }
    return names;
}

std::vector<LearnerChoice> paper_learners() {
    std::vector<LearnerChoice> six;
    for (std::size_t id = 0; id < learner_count; ++id) six.push_back({id, 0, learners[id].slug});
    return six;
}

bool is_paper_set(const std::vector<LearnerChoice>& chosen) noexcept {
    if (chosen.size() != learner_count) return false;
    for (std::size_t id = 0; id < learner_count; ++id)
        if (chosen[id].id != id || chosen[id].label != learners[id].slug) return false;
    return true;
}

std::string learner_list(const std::vector<LearnerChoice>& chosen) {
    std::string list;
    for (const LearnerChoice& l : chosen) list += (list.empty() ? "" : ",") + l.label;
    return list;
}

bool parse_learners(std::string_view list, std::uint64_t switch_at, std::string_view scalar,
                    std::vector<LearnerChoice>& out, std::string& error) {
    out.clear();
    const std::string valid = "; the learners: " + learner_slugs() + " (a hybrid also as <slug>@<switch trial>)";
    std::size_t from = 0;
    while (true) {
        const std::size_t comma = list.find(',', from);
        const std::string_view item = list.substr(from, comma == std::string_view::npos ? std::string_view::npos : comma - from);
        const std::string text(item);
        const std::size_t at = item.find('@');
        const std::string_view slug = item.substr(0, at);
        if (item.empty()) {
            error = "--learners '" + std::string(list) + "': an empty name (names are separated by single commas)" + valid;
            return false;
        }
        const std::optional<std::size_t> id = find_host_learner(slug);
        if (!id) {
            error = "--learners: unknown learner '" + std::string(slug) + "'" + valid;
            return false;
        }
        const HostLearner l = host_learner(*id);
        LearnerChoice choice{*id, l.hybrid() ? switch_at : 0, text};
        if (at != std::string_view::npos) {
            const std::string_view number = item.substr(at + 1);
            std::uint64_t n = 0;
            bool digits = !number.empty() && number.find_first_not_of("0123456789") == std::string_view::npos;
            if (digits) {
                const auto [end, ec] = std::from_chars(number.data(), number.data() + number.size(), n);
                digits = ec == std::errc{} && end == number.data() + number.size();
            }
            if (!l.hybrid()) {
                error = "--learners: '" + text + "': only a hybrid schedule (hybrid-u2s, hybrid-n2s, reinforce-u2s, "
                        "reinforce-n2s) takes @<switch trial>";
                return false;
            }
            if (!digits) {
                error = "--learners: '" + text + "': the switch trial after '@' must be a whole number (digits only)";
                return false;
            }
            choice.switch_at = n;
        }
        bool built = false;
        std::string where;
        for (const std::string& s : learner_scalars(*id)) {
            built = built || s == scalar;
            where += (where.empty() ? "" : ", ") + s;
        }
        if (!built) {
            error = "--learners: " + std::string(slug) +
                    (where.empty() ? std::string(" is not built in this srl") : " is built for --scalar " + where +
                                                                                 " only, not " + std::string(scalar)) +
                    " (the rule variants other than the six corners and the hybrid schedules are compiled for the "
                    "scalars of the CMake option SRL_EXTRA_LEARNER_SCALARS" +
                    (where.empty() ? ", empty in this build" : "") + ")";
            return false;
        }
        for (const LearnerChoice& c : out)
            if (c.label == choice.label) {
                error = "--learners: '" + text + "' is named twice";
                return false;
            }
        out.push_back(std::move(choice));
        if (comma == std::string_view::npos) break;
        from = comma + 1;
    }
    return true;
}

std::vector<std::string> scalar_names() {
    std::vector<std::string> names;
    for (const ScalarEntry& s : scalars()) names.emplace_back(s.name);
    return names;
}

bool is_scalar(std::string_view name) noexcept { return find_scalar(name) != nullptr; }

std::uint64_t agent_seed(std::uint64_t seed, DataSetId dataset, std::size_t run) noexcept {
    SplitMix64 mix(stream_seed(seed, dataset.arm, dataset.shape, run) ^ 0x5EEDA6E7C0FFEE01ULL);
    return mix.next();
}

namespace {

// round(x * reward_quantum) as std::lround rounds it (halves away from zero), for a reward in
// [0, 1] without the call: the truncation is the floor, and x - floor(x) is exact.
std::uint32_t quantise(double reward) noexcept {
    const double x = reward * reward_quantum;
    if (!(x >= 0.0 && x <= reward_quantum)) return static_cast<std::uint32_t>(std::lround(x));
    const auto whole = static_cast<std::uint32_t>(x);
    return whole + (x - static_cast<double>(whole) >= 0.5 ? 1U : 0U);
}

// detail::window_stats of the first n lanes' rewards into learner c's windows of their results,
// the lanes side by side (independent sums that overlap in the CPU, where one lane's is a chain
// of dependent additions): each lane's sums add the same values in the same order.
void lane_windows(const std::vector<std::vector<double>>& rewards, std::size_t n, std::size_t trials,
                  std::vector<TaskResult>& results, std::size_t c) {
    std::array<const double*, population_lanes> r{};
    for (std::size_t l = 0; l < n; ++l) r[l] = rewards[l].data();
    for (std::size_t w = 0; w < window_count; ++w) {
        const WindowBounds b = window_bounds(static_cast<Window>(w), trials);
        const double count = static_cast<double>(b.end - b.begin);
        std::array<double, population_lanes> sum{}, mean{}, ss{};
        for (std::size_t t = b.begin; t < b.end; ++t)
            for (std::size_t l = 0; l < n; ++l) sum[l] += r[l][t];
        for (std::size_t l = 0; l < n; ++l) mean[l] = sum[l] / count;
        for (std::size_t t = b.begin; t < b.end; ++t)
            for (std::size_t l = 0; l < n; ++l) ss[l] += (r[l][t] - mean[l]) * (r[l][t] - mean[l]);
        for (std::size_t l = 0; l < n; ++l)
            results[l].learners[c].windows[w] = {mean[l], b.end - b.begin > 1 ? std::sqrt(ss[l] / (count - 1)) : 0.0};
    }
}

}  // namespace

std::optional<std::vector<TaskResult>> run_tasks(const ExperimentConfig& config, const std::vector<TaskId>& tasks,
                                                 std::string* error) {
    const ScalarEntry* scalar = find_scalar(config.scalar);
    if (scalar == nullptr) {
        if (error) *error = "unknown scalar type '" + config.scalar + "'";
        return std::nullopt;
    }
    bool one_shape = !tasks.empty() && tasks.size() <= population_lanes;
    for (const TaskId& t : tasks) one_shape = one_shape && t.dataset.shape == tasks.front().dataset.shape;
    if (!one_shape) {
        if (error)
            *error = "run_tasks: " + std::to_string(tasks.size()) + " tasks (1 to " + std::to_string(population_lanes) +
                     ", all of one shape)";
        return std::nullopt;
    }
    const std::size_t n = tasks.size();
    const detail::BatchData batch(tasks, config.trials, config.seed);
    std::vector<TaskResult> results(n);
    for (std::size_t l = 0; l < n; ++l) {
        results[l].dataset = tasks[l].dataset;
        results[l].run = tasks[l].run;
        results[l].learners.resize(config.learners.size());
    }
    std::vector<std::vector<double>> rewards(n, std::vector<double>(config.trials));
    for (std::size_t c = 0; c < config.learners.size(); ++c) {
        const LearnerChoice& choice = config.learners[c];
        const LearnerRun run_learner = choice.id < host_learner_count ? runner(*scalar, choice.id) : nullptr;
        if (run_learner == nullptr) {
            if (error) *error = task_name(tasks[0]) + ": learner " + choice.label + " is not built for scalar " + config.scalar;
            return std::nullopt;
        }
        LaneError failed;
        if (!run_learner(batch.lanes.data(), batch.seeds.data(), n, choice.switch_at, rewards.data(), &failed)) {
            if (error)
                *error = task_name(tasks[failed.lane]) + ": " + choice.label + ", trial " + std::to_string(failed.trial) +
                         ": " + to_string(failed.status);
            return std::nullopt;
        }
        lane_windows(rewards, n, config.trials, results, c);
        for (std::size_t l = 0; l < n; ++l) {
            LearnerResult& lr = results[l].learners[c];
            const std::vector<double>& r = rewards[l];
            lr.rewards.clear();
            lr.rewards.reserve(r.size());  // every value written once: not zero-filled first
            for (const double x : r) lr.rewards.push_back(quantise(x));
        }
    }
    return results;
}

std::optional<TaskResult> run_task(const ExperimentConfig& config, DataSetId dataset, std::size_t run,
                                   std::string* error) {
    std::optional<std::vector<TaskResult>> one = run_tasks(config, {TaskId{dataset, run}}, error);
    if (!one) return std::nullopt;
    return std::move(one->front());
}

}  // namespace srl::host
