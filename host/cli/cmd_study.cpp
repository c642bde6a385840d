// SPDX-License-Identifier: MIT
// `srl study <name>`: the paper's open questions, each answered on the paper's protocol by a
// grid of learners (the machinery of srl replicate: part files, resumable, --shard and srl merge)
// and a report of paired tests drawn by host/experiment/study.py (docs/STUDIES.md). Each study
// registers itself on the `study` command with an add_study_<name> function (commands.hpp).
#include "commands.hpp"
#include "grid.hpp"
#include "options.hpp"

#include <srl/agent.hpp>
#include <srl/host/experiment.hpp>

#include <CLI/CLI.hpp>

#include <algorithm>
#include <functional>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

namespace srl::cli {
namespace {

// The learner of this slug, for a study's fixed list (the registry has it: a test runs each study).
host::LearnerChoice learner(const std::string& slug, std::uint64_t switch_at = 0) {
    const std::size_t id = host::find_host_learner(slug).value_or(0);
    return {id, switch_at, host::host_learner(id).hybrid() ? slug + "@" + std::to_string(switch_at) : slug};
}

void add_callback(CLI::App* cmd, std::shared_ptr<GridOptions> o, std::function<int(const GridOptions&)> run) {
    cmd->callback([o, run] {
        const int rc = run(*o);
        if (rc != 0) throw CLI::RuntimeError(rc);
    });
}

// The switch trials of the hybrid study: a comma-separated list of whole numbers.
bool parse_switch_list(const std::string& text, std::vector<std::uint64_t>& out, std::string& error) {
    out.clear();
    std::size_t from = 0;
    while (true) {
        const std::size_t comma = text.find(',', from);
        const std::string item = text.substr(from, comma == std::string::npos ? std::string::npos : comma - from);
        std::uint64_t n = 0;
        if (!parse_u64(item, n) || n > max_trials) {
            error = "--switch-at '" + text + "': '" + item + "' is not a whole number (digits only) in 0.." +
                    std::to_string(max_trials);
            return false;
        }
        if (std::find(out.begin(), out.end(), n) != out.end()) {
            error = "--switch-at '" + text + "': " + item + " is named twice";
            return false;
        }
        out.push_back(n);
        if (comma == std::string::npos) return true;
        from = comma + 1;
    }
}

}  // namespace

void add_study_ablation(CLI::App& study) {
    auto o = std::make_shared<GridOptions>();
    CLI::App* cmd = study.add_subcommand(
        "ablation",
        "Credit assignment: which of the three terms in which S*RL differs from REINFORCE SUN (w: the y_k "
        "factor of the weight update, s: the sigma term, g: the gain on the sigma update) gives S*RL its "
        "advantage. Runs the 24 rule variants v-<n>-<w><s><g> (8 per noise level) on the paper's protocol "
        "(scalar double) and writes ablation.md (paired t and Wilcoxon tests of each term, Holm-corrected, with "
        "verdicts), ablation-*.csv and ablation-*.png beside runs.csv, curves.csv, run_curves.csv and manifest.json "
        "(resumable; --shard and srl merge as for srl replicate). docs/STUDIES.md.");
    add_grid_options(cmd, *o, "ablation.md, its CSVs and figures");
    add_callback(cmd, o, [](const GridOptions& options) {
        GridJob job;
        job.study = "ablation";
        job.learners.clear();
        for (const host::ExtraLearner& e : host::extra_learners)
            if (std::string(e.slug).rfind("v-", 0) == 0) job.learners.push_back(learner(e.slug));
        return run_grid("srl study ablation", options, job);
    });
}

void add_study_hybrid(CLI::App& study) {
    auto o = std::make_shared<GridOptions>();
    auto switches = std::make_shared<std::string>("250,500,1000,2000,5000");
    CLI::App* cmd = study.add_subcommand(
        "hybrid",
        "The hybrid noise schedule: hybrid-u2s and hybrid-n2s (S*RL, unit- or network-level noise until the switch "
        "trial, then synapse level) against SSRL, SURL and SNRL, at the default switch trial (" +
            std::to_string(srl::default_switch_at) +
            ") and at each --switch-at. Runs on the paper's protocol (scalar double) and writes hybrid.md (paired t "
            "and Wilcoxon tests, Holm-corrected, with verdicts; the sweep of switch trials and the criterion behind the "
            "default), hybrid-*.csv and hybrid-*.png beside runs.csv, curves.csv, run_curves.csv and manifest.json "
            "(resumable; --shard and srl merge as for srl replicate). docs/STUDIES.md.");
    add_grid_options(cmd, *o, "hybrid.md, its CSVs and figures");
    cmd->add_option("--switch-at", *switches,
                    "comma-separated switch trials of the sweep (the default switch trial is always among them)")
        ->capture_default_str();
    add_callback(cmd, o, [switches](const GridOptions& options) {
        std::vector<std::uint64_t> sweep;
        std::string error;
        if (!parse_switch_list(*switches, sweep, error)) {
            std::cerr << "srl study hybrid: error: " << error << '\n';
            return static_cast<int>(exit_usage);
        }
        if (std::find(sweep.begin(), sweep.end(), srl::default_switch_at) == sweep.end())
            sweep.push_back(srl::default_switch_at);
        std::sort(sweep.begin(), sweep.end());
        GridJob job;
        job.study = "hybrid";
        job.learners = {learner("ssrl"), learner("surl"), learner("snrl")};
        for (const std::uint64_t n : sweep) {
            job.learners.push_back(learner("hybrid-u2s", n));
            job.learners.push_back(learner("hybrid-n2s", n));
        }
        return run_grid("srl study hybrid", options, job);
    });
}

void add_study_command(CLI::App& app) {
    CLI::App* study = app.add_subcommand(
        "study",
        "The paper's open questions, each answered on its protocol: a grid of learners like srl replicate's, and a "
        "report of paired tests with verdicts (docs/STUDIES.md)");
    study->require_subcommand(1);
    add_study_ablation(*study);
    add_study_hybrid(*study);
    add_study_precision(*study);
}

}  // namespace srl::cli
