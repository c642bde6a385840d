// SPDX-License-Identifier: MIT
// Running one task of the grid: every learner over one generated data set.
#include <srl/host/dataset.hpp>
#include <srl/host/experiment.hpp>
#include <srl/srl.hpp>

#include "run_learners.hpp"
#include "srl_source_hash.hpp"

#include <sstream>

namespace srl::host {

std::array<DataSetId, dataset_count> all_datasets() noexcept {
    std::array<DataSetId, dataset_count> all{};
    std::size_t i = 0;
    for (const Arm arm : all_arms)
        for (const Shape shape : all_shapes) all[i++] = {arm, shape};
    return all;
}

std::uint64_t config_hash(const ExperimentConfig& config) {
    std::ostringstream key;
    key << "srl-replicate/1|srl " << srl::version::string << "|trials " << config.trials << "|seed " << config.seed
        << "|scalar " << config.scalar << "|source " << SRL_SOURCE_HASH << "|learners";
    for (const LearnerInfo& l : learners) key << ' ' << l.slug;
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

std::vector<TaskId> shard_slice(const std::vector<TaskId>& all, std::size_t shard, std::size_t shards) {
    std::vector<TaskId> mine;
    for (std::size_t t = 0; t < all.size(); ++t)
        if (t % shards == shard) mine.push_back(all[t]);
    return mine;
}

namespace {

// ------------------------------------------------------------ the scalars of scalars.def
using RunScalar = bool (*)(const Dataset&, std::uint64_t, TaskResult&, std::string*);
struct ScalarEntry {
    const char* name;
    RunScalar run;
};
constexpr ScalarEntry scalars[] = {
#define SRL_SCALAR(name, type) {#name, detail::run_scalar<type>},
#include <srl/host/scalars.def>
};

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
    for (const ScalarEntry& s : scalars)
        if (name == s.name) return &s;
    return nullptr;
}

}  // namespace

std::vector<std::string> scalar_names() {
    std::vector<std::string> names;
    for (const ScalarEntry& s : scalars) names.emplace_back(s.name);
    return names;
}

bool is_scalar(std::string_view name) noexcept { return find_scalar(name) != nullptr; }

std::uint64_t agent_seed(std::uint64_t seed, DataSetId dataset, std::size_t run) noexcept {
    SplitMix64 mix(stream_seed(seed, dataset.arm, dataset.shape, run) ^ 0x5EEDA6E7C0FFEE01ULL);
    return mix.next();
}

std::optional<TaskResult> run_task(const ExperimentConfig& config, DataSetId dataset, std::size_t run,
                                   std::string* error) {
    TaskResult result;
    result.dataset = dataset;
    result.run = run;
    const Dataset data = generate(dataset.arm, dataset.shape, config.trials, config.seed, run);
    std::string why;
    const ScalarEntry* scalar = find_scalar(config.scalar);
    if (scalar == nullptr) {
        if (error) *error = "unknown scalar type '" + config.scalar + "'";
        return std::nullopt;
    }
    const bool ok = scalar->run(data, agent_seed(config.seed, dataset, run), result, &why);
    if (!ok) {
        if (error)
            *error = std::string(to_string(dataset.arm)) + " " + std::string(to_string(dataset.shape)) + " run " +
                     std::to_string(run) + ": " + why;
        return std::nullopt;
    }
    return result;
}

}  // namespace srl::host
