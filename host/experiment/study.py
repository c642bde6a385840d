#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""The studies of `srl study`: the paper's open questions answered on its protocol.

Usage: /usr/bin/python3 host/experiment/study.py {ablation,hybrid} DIR [--no-figures]

Reads the folder that `srl study <name>` (or `srl merge` of its shards) wrote: manifest.json,
runs.csv, run_curves.csv and (for the figures) curves.csv, checked as report.py checks them; writes
DIR/<name>.md, DIR/<name>-*.csv and (unless --no-figures) DIR/<name>-*.png. Needs Debian's numpy,
scipy and matplotlib. docs/STUDIES.md shows the measured answers and the commands.

Method (both studies)
---------------------
Pairing. Run k of every learner of a data set sees the same generated data and starts from the
same initial weights (the agents' seed is the run's), so two learners are compared on the R
per-run differences d_k = a_k - b_k of a per-run statistic, the run's mean reward in a window.

Paired tests, for each comparison: the mean difference with its 95 % confidence interval
(mean +- t(0.975, R - 1) sd(d) / sqrt(R)); the paired t-test (report.paired_t: scipy.stats.ttest_rel,
two-sided; all-zero differences give p = 1, equal non-zero ones p = 0); the Wilcoxon signed-rank
test (scipy.stats.wilcoxon, two-sided, zero differences dropped; exact distribution for R <= 50
without zeros or ties, else the normal approximation; all-zero differences give p = 1).

Families. Each table of <name>.md is one family: the p-values of its t-tests are Holm-corrected
over the table's tests, and so are those of its Wilcoxon tests (holm(): Holm 1979, step-down, the
adjusted p of the i-th smallest of m p-values is max over j <= i of min(1, (m - j + 1) p_(j)); an
untestable comparison, p = nan, is left out of m).

Verdicts. A comparison is significant when both Holm-adjusted p-values are below ALPHA = 0.05 (the
family-wise error rate of each table): then the sign of the mean difference says which is ahead;
otherwise `no significant difference` (`untestable` below 2 runs).

Ablation
--------
The 24 rule variants v-<n>-<w><s><g> (registry.py, extra_learners.def): at each noise level n (s,
u, n) the 8 combinations of the three terms in which S*RL differs from REINFORCE SUN: (w) the
weight update's factor y_k (w = y) or 1, (s) the sigma term of eq. 5 (s = a) or eq. 4 (s = q),
(g) the gain y* on the sigma update (g = y) or 1. v-<n>-yay is S*RL, v-<n>-1q1 REINFORCE.
- A term's effect in a context: the pair of variants that differ in that term only (4 contexts,
  the other two terms' settings), with the term minus without it.
- A term's main effect: per run, the mean over the 4 with-term variants minus the mean over the 4
  without it (the 2^3 factorial's main effect), tested against 0 as a paired comparison.
- S*RL's advantage: v-<n>-yay minus v-<n>-1q1.
- The answer: at each level, data set and window, the terms whose main effect is significantly
  positive deserve credit (listed by size); a term whose effect is significantly negative works
  against S*RL. Judged on the entire run and the last 1k of the run (the windows of the paper's
  H1), the last 1k before the change shown in the detail tables.
Tables: the answer, one per window (entire, last 1k of run), rows data set x level, 4 tests each
(advantage and three main effects); the contexts, one per data set and window, 36 tests each.
Figures: ablation-effects-<arm>-<shape>.png (the advantage and main effects with their 95 %
intervals), ablation-curves-<arm>-<shape>.png (the 8 variants per level, 100-trial moving average).
CSVs: ablation-tests.csv (every test of every table), ablation-means.csv (per data set, variant
and window, the mean over runs and the sd across runs of the runs' mean reward).

Hybrid
------
hybrid-u2s@N and hybrid-n2s@N (S*RL at unit or network level until trial N, then at synapse level,
each synapse inheriting its unit's or the network's sigma) with SSRL, SURL and SNRL; N over the sweep
of `srl study hybrid --switch-at`, which always holds the build's default switch trial
(manifest.json default_switch_at).
- Windows, from run_curves.csv's bins of 100 trials: the first 2k trials, the entire run, the
  first 2k after the change, the last 1k of the run (each rounded to whole bins, min(2000, T/2)
  and min(1000, T/2) for short runs).
- At the default switch trial, per window: each hybrid against SSRL, SURL and SNRL (6 pairs per
  data set, 36 tests per table).
- The sweep and the default. The criterion, fixed before measuring: the switch trial with the
  largest mean, over the six data sets and both hybrids, of the runs' entire-run mean reward (the
  area under the learning curve, which counts fast early learning and the final level alike).
  Per run k, the score is that mean over data sets and hybrids for run k (paired across switch
  trials: run k of each data set is the same); the best switch trial is tested against each other
  one (a family: Holm). hybrid.md says whether the build's default is the criterion's choice.
Figures: hybrid-<arm>-<shape>.png (the first 2,000 trials zoomed, 20-trial trailing means, and the
whole run, 100-trial), hybrid-sweep.png (each hybrid minus SSRL over the switch trials, entire run).
CSVs: hybrid-tests.csv (every test), hybrid-sweep.csv (per data set, hybrid, switch trial and
window, the mean reward and its difference from SSRL).
"""

import argparse
import csv
import math
import os
import sys

sys.dont_write_bytecode = True  # leave no __pycache__ beside the script
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import numpy as np  # noqa: E402
from scipy import stats  # noqa: E402

import report  # noqa: E402

ALPHA = 0.05  # family-wise, per table, after Holm
STUDIES = ("ablation", "hybrid")
LEVELS = (("s", "synapse"), ("u", "unit"), ("n", "network"))
# (term, letter with it, letter without it, description)
TERMS = (("w", "y", "1", "the factor y_k in the weight update (eq. 3; without it eq. 2)"),
         ("s", "a", "q", "the sigma term |eps| - c_s sigma (eq. 5; without it (eps^2 - sigma^2) / sigma, eq. 4)"),
         ("g", "y", "1", "the gain y* on the sigma update (y_k or the mean of y; without it 1)"))
ANSWER_WINDOWS = ("entire", "post")
HYBRID_BASELINES = ("ssrl", "surl", "snrl")
HYBRID_PARENTS = {"hybrid-u2s": "surl", "hybrid-n2s": "snrl"}  # the coarse learner a hybrid starts as
TEST_FIELDS = ["table", "arm", "shape", "window", "comparison", "a", "b", "runs", "mean_diff", "ci_low",
               "ci_high", "t", "p_t", "p_t_holm", "p_w", "p_w_holm", "family", "verdict"]


# ----------------------------------------------------------------------------- statistics

def holm(pvalues):
    """Holm's (1979) step-down adjustment of a family of p-values, in their order; nan stays nan
    and does not count in the family's size."""
    p = np.asarray(pvalues, dtype=float)
    out = np.full(p.shape, np.nan)
    ok = np.flatnonzero(~np.isnan(p))
    m = ok.size
    running = 0.0
    for rank, i in enumerate(ok[np.argsort(p[ok], kind="stable")]):
        running = max(running, min(1.0, (m - rank) * p[i]))
        out[i] = running
    return out


def ci95(d):
    """(low, high): the 95 % t interval of the mean of d; nan below 2 values."""
    d = np.asarray(d, dtype=float)
    n = d.size
    if n < 2:
        return float("nan"), float("nan")
    half = float(stats.t.ppf(0.975, n - 1)) * float(d.std(ddof=1)) / math.sqrt(n)
    m = float(d.mean())
    return m - half, m + half


def wilcoxon_p(d):
    """Two-sided Wilcoxon signed-rank p of the differences d (zeros dropped); 1 if all are zero."""
    d = np.asarray(d, dtype=float)
    if d.size < 1 or np.all(d == 0):
        return 1.0 if d.size else float("nan")
    with np.errstate(all="ignore"):
        import warnings
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            return float(stats.wilcoxon(d, zero_method="wilcox", alternative="two-sided").pvalue)


def paired_test(a, b):
    """The paired comparison of a and b (1-D, run k with run k): dict(runs, mean_diff, ci_low, ci_high,
    t, p_t, p_w, note)."""
    a = np.asarray(a, dtype=float)
    b = np.asarray(b, dtype=float)
    t = report.paired_t(a, b)
    low, high = ci95(a - b)
    p_w = wilcoxon_p(a - b) if a.size >= 2 else float("nan")
    return {"runs": int(a.size), "mean_diff": t["mean_diff"], "ci_low": low, "ci_high": high, "t": t["t"],
            "p_t": t["p"], "p_w": p_w, "note": t["note"]}


def adjust(family):
    """Holm-corrects a family (a list of paired_test dicts) in place, and sets each one's verdict sign:
    +1 significantly positive, -1 negative, 0 not significant, None untestable."""
    p_t = holm([x["p_t"] for x in family])
    p_w = holm([x["p_w"] for x in family])
    for x, pt, pw in zip(family, p_t, p_w):
        x["p_t_holm"], x["p_w_holm"], x["family"] = float(pt), float(pw), len(family)
        if pt != pt or pw != pw:
            x["sign"] = None
        elif pt < ALPHA and pw < ALPHA and x["mean_diff"] != 0:
            x["sign"] = 1 if x["mean_diff"] > 0 else -1
        else:
            x["sign"] = 0
    return family


def verdict(x, ahead, behind, none="no significant difference"):
    return {1: ahead, -1: behind, 0: none, None: "untestable"}[x["sign"]]


def cell(x):
    """A comparison in a table: the mean difference and its 95 % interval in percent, ** if significant."""
    if x["mean_diff"] != x["mean_diff"]:
        return "n/a"
    mark = {1: " **", -1: " **"}.get(x["sign"], "")
    return (f"{100 * x['mean_diff']:+.2f} ({100 * x['ci_low']:+.2f}, {100 * x['ci_high']:+.2f}){mark}"
            if x["ci_low"] == x["ci_low"] else f"{100 * x['mean_diff']:+.2f}{mark}")


def write_csv(path, header, rows):
    """A CSV file, written atomically; floats with 9 significant digits."""
    def fmt(v):
        return f"{v:.9g}" if isinstance(v, float) else str(v)
    tmp = path + ".tmp"
    with open(tmp, "w", newline="", encoding="utf-8") as f:
        w = csv.writer(f, lineterminator="\n")
        w.writerow(header)
        for r in rows:
            w.writerow([fmt(v) for v in r])
    os.replace(tmp, path)


def write_outputs(folder, study, lines, tables):
    """<study>.md from `lines`, then <study>-<name>.csv for each (name, header, rows) of `tables`: the paths."""
    written = [os.path.join(folder, f"{study}.md")]
    report._atomic_write(written[0], "\n".join(lines))
    for name, header, rows in tables:
        written.append(os.path.join(folder, f"{study}-{name}.csv"))
        write_csv(written[-1], header, rows)
    import matplotlib
    matplotlib.use("Agg")  # for the figures that follow
    return written


def tests_table(rows):
    """The tests CSV: every test, one row each (TEST_FIELDS)."""
    return "tests", TEST_FIELDS, [[r[k] for k in TEST_FIELDS] for r in rows]


def test_row(table, key, window, comparison, a, b, x, verdict_text):
    return {"table": table, "arm": key[0], "shape": key[1], "window": window, "comparison": comparison, "a": a,
            "b": b, **{k: x[k] for k in ("runs", "mean_diff", "ci_low", "ci_high", "t", "p_t", "p_t_holm", "p_w",
                                         "p_w_holm", "family")}, "verdict": verdict_text}


def method_lines(runs):
    return [f"Method (study.py's header): per-run paired comparisons over the R = {runs} runs (run k of every "
            "learner saw the same data and initial weights), each the mean difference of the runs' mean reward "
            "in a window with its 95 % confidence interval, a paired t-test and a Wilcoxon signed-rank test; in "
            "each table both tests' p-values are Holm-corrected over the table's tests, and a difference is "
            f"significant (`**`) when both corrected p-values are below {ALPHA} (the table's family-wise error "
            "rate). Differences in percentage points (reward x 100), first-named minus second."]


# ----------------------------------------------------------------------------- input

def load(folder, need_curves):
    """manifest, runs_data, run_curves, curves (None unless need_curves), each checked as report.py does."""
    manifest = report.load_manifest(os.path.join(folder, "manifest.json"))
    runs, trials, learners = manifest["runs"], manifest["trials"], manifest["learners"]
    runs_data = report.load_runs(os.path.join(folder, "runs.csv"), runs, learners)
    keys = list(runs_data.keys())
    curves = None
    if need_curves:
        path = os.path.join(folder, "curves.csv")
        curves = report.load_curves(path, trials, keys, learners)
        report.check_curves(path, curves, runs_data, trials)
    path = os.path.join(folder, "run_curves.csv")
    run_curves = report.load_run_curves(path, runs, trials, keys, learners)
    report.check_run_curves(path, run_curves, runs_data, curves, trials)
    return manifest, runs_data, run_curves, curves


def require(manifest, learners, study):
    missing = [l for l in learners if l not in manifest["learners"]]
    if missing:
        raise report.InputError(f"manifest.json: the {study} study needs the learners {', '.join(missing)} "
                                f"(this folder has {', '.join(manifest['learners'])}); write it with `srl study {study}`")


# ----------------------------------------------------------------------------- ablation

def variant(level, w, s, g):
    return f"v-{level}-{w}{s}{g}"


def term_sets(level, term):
    """(with, without, contexts): the 4 variants with the term, the 4 without, in matching order, and each
    pair's context label (the other two terms' letters)."""
    i = [t[0] for t in TERMS].index(term)
    on, off = TERMS[i][1], TERMS[i][2]
    others = [t for j, t in enumerate(TERMS) if j != i]
    with_, without, contexts = [], [], []
    for x in (others[0][1], others[0][2]):
        for y in (others[1][1], others[1][2]):
            def name(letter):
                letters = {TERMS[i][0]: letter, others[0][0]: x, others[1][0]: y}
                return variant(level, letters["w"], letters["s"], letters["g"])
            with_.append(name(on))
            without.append(name(off))
            contexts.append(f"{others[0][0]}={x}, {others[1][0]}={y}")
    return with_, without, contexts


def ablation_analysis(runs_data):
    """{"answer": {window: [(key, level, {"advantage": test, term: test})]}, "detail": {(key, window):
    [(level, term, context, a, b, test)]}}, every family adjusted."""
    answer, detail = {}, {}
    for window in ANSWER_WINDOWS:
        rows, family = [], []
        for key, d in runs_data.items():
            for level, _ in LEVELS:
                tests = {"advantage": paired_test(d[variant(level, "y", "a", "y")]["mean"][window],
                                                  d[variant(level, "1", "q", "1")]["mean"][window])}
                for term, *_ in TERMS:
                    with_, without, _ = term_sets(level, term)
                    tests[term] = paired_test(np.mean([d[v]["mean"][window] for v in with_], axis=0),
                                              np.mean([d[v]["mean"][window] for v in without], axis=0))
                family += list(tests.values())
                rows.append((key, level, tests))
        adjust(family)
        answer[window] = rows
    for key, d in runs_data.items():
        for window in report.WINDOWS:
            rows = []
            for level, _ in LEVELS:
                for term, *_ in TERMS:
                    with_, without, contexts = term_sets(level, term)
                    for a, b, c in zip(with_, without, contexts):
                        rows.append((level, term, c, a, b, paired_test(d[a]["mean"][window], d[b]["mean"][window])))
            adjust([r[5] for r in rows])
            detail[(key, window)] = rows
    return {"answer": answer, "detail": detail}


def credit(tests):
    """The answer for one data set, level and window: which terms deserve credit."""
    adv = tests["advantage"]
    helps = sorted((t for t, *_ in TERMS if tests[t]["sign"] == 1), key=lambda t: -tests[t]["mean_diff"])
    hurts = [t for t, *_ in TERMS if tests[t]["sign"] == -1]
    if adv["sign"] is None:
        return "untestable"
    text = ", ".join(f"({t})" for t in helps) if helps else "no single term"
    if hurts:
        text += "; against: " + ", ".join(f"({t})" for t in hurts)
    if adv["sign"] != 1:
        text = ("no advantage to explain" if adv["sign"] == 0 else "REINFORCE ahead") + f" ({text})"
    return text


def write_ablation(folder, manifest, runs_data, run_curves, curves, figures):
    runs, trials = manifest["runs"], manifest["trials"]
    result = ablation_analysis(runs_data)
    L = ["# Ablation: which of S*RL's three terms gives it its advantage", ""]
    add = L.append
    add(f"Runs R = {runs}, trials T = {trials}, scalar {manifest['scalar']}, seed {manifest['seed']}; data sets "
        f"{', '.join(report.dataset_name(*k) for k in runs_data)}. The 24 rule variants v-<n>-<w><s><g> "
        "(docs/ALGORITHM.md, \"Variants\"): at each noise level n (s synapse, u unit, n network) the 8 "
        "combinations of the three terms in which S*RL differs from REINFORCE SUN:")
    add("")
    for t, on, off, text in TERMS:
        add(f"- ({t}) {text}: {t} = {on} with it, {off} without;")
    add("")
    add("v-<n>-yay is S*RL (SSRL, SURL, SNRL) and v-<n>-1q1 REINFORCE (S, U, N). A term's main effect is, per "
        "run, the mean reward of the 4 variants with it minus that of the 4 without it; the advantage is "
        "v-<n>-yay minus v-<n>-1q1. A term deserves credit where its main effect is significantly positive.")
    add("")
    L += method_lines(runs)
    rows_csv = []
    summary = {}  # (window, level, term) -> [helps, hurts]
    for window in ANSWER_WINDOWS:
        add("")
        add(f"## The answer, {report.WINDOW_NAMES[window]} (trials {report.window_bounds(window, trials)[0]}.."
            f"{report.window_bounds(window, trials)[1] - 1})")
        add("")
        add("| data set | level | S*RL - REINFORCE | (w) main effect | (s) main effect | (g) main effect | credit |")
        add("|---|---|---:|---:|---:|---:|---|")
        for key, level, tests in result["answer"][window]:
            add(f"| {report.dataset_name(*key)} | {dict(LEVELS)[level]} | {cell(tests['advantage'])} | " +
                " | ".join(cell(tests[t]) for t, *_ in TERMS) + f" | {credit(tests)} |")
            rows_csv.append(test_row(f"answer-{window}", key, window, f"{level}: S*RL - REINFORCE",
                                     variant(level, "y", "a", "y"), variant(level, "1", "q", "1"), tests["advantage"],
                                     verdict(tests["advantage"], "S*RL ahead", "REINFORCE ahead")))
            for t, *_ in TERMS:
                with_, without, _ = term_sets(level, t)
                rows_csv.append(test_row(f"answer-{window}", key, window, f"{level}: main effect of ({t})",
                                         "+".join(with_), "+".join(without), tests[t],
                                         verdict(tests[t], "helps", "hurts", "no significant effect")))
                s = summary.setdefault((window, level, t), [0, 0])
                s[0] += tests[t]["sign"] == 1
                s[1] += tests[t]["sign"] == -1
        n = len(runs_data)
        add("")
        add(f"Family: the table's {4 * len(result['answer'][window])} tests. Main effects and the advantage in "
            "percentage points with their 95 % intervals; `**` significant.")
    add("")
    add("## Summary over the data sets")
    add("")
    add(f"Per level and term: in how many of the {len(runs_data)} data sets the term's main effect is "
        "significantly positive (it deserves credit) / significantly negative, per window.")
    add("")
    add("| level | term | " + " | ".join(f"{report.WINDOW_NAMES[w]}: credit / against" for w in ANSWER_WINDOWS) + " |")
    add("|---|---|" + "---:|" * len(ANSWER_WINDOWS))
    for level, level_name in LEVELS:
        for t, *_ in TERMS:
            add(f"| {level_name} | ({t}) | " + " | ".join(
                f"{summary[(w, level, t)][0]} / {summary[(w, level, t)][1]}" for w in ANSWER_WINDOWS) + " |")
    add("")
    add("## The terms in each context")
    add("")
    add("Per data set and window, each term's effect with the other two terms held at each of their 4 settings "
        "(the pair of variants that differ in that term only, with it minus without it). Family: the table's "
        "36 tests.")
    for (key, window), rows in result["detail"].items():
        add("")
        add(f"### {report.dataset_name(*key)}, {report.WINDOW_NAMES[window]}")
        add("")
        add("| level | term | context | with - without | verdict |")
        add("|---|---|---|---:|---|")
        for level, term, context, a, b, x in rows:
            v = verdict(x, "helps", "hurts", "no significant effect")
            add(f"| {dict(LEVELS)[level]} | ({term}) | {context} | {cell(x)} | {v} |")
            rows_csv.append(test_row(f"context-{key[0]}-{key[1]}-{window}", key, window,
                                     f"{level}: ({term}) at {context}", a, b, x, v))
    add("")
    written = write_outputs(folder, "ablation", L, [tests_table(rows_csv), means_table(runs_data)])
    if figures:
        for key in runs_data:
            p = os.path.join(folder, f"ablation-effects-{key[0]}-{key[1]}.png")
            figure_effects(p, key, [(w, [r for r in result["answer"][w] if r[0] == key]) for w in ANSWER_WINDOWS],
                           runs)
            written.append(p)
            p = os.path.join(folder, f"ablation-curves-{key[0]}-{key[1]}.png")
            figure_variants(p, key, curves[key], runs, trials)
            written.append(p)
    return written


def means_table(runs_data):
    """The means CSV: per data set, learner and window, the mean over runs and the sd across runs."""
    rows = []
    for (arm, shape), d in runs_data.items():
        for l, v in d.items():
            for window in report.WINDOWS:
                m = v["mean"][window]
                rows.append([arm, shape, l, window, float(m.mean()), float(m.std(ddof=1)) if m.size > 1 else math.nan])
    return "means", ["arm", "shape", "learner", "window", "mean", "sd_across_runs"], rows


def figure_effects(path, key, by_window, runs):
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(1, len(by_window), figsize=(10, 4.4), sharey=True)
    names = ["advantage"] + [t for t, *_ in TERMS]
    labels = ["S*RL - REINFORCE", "(w) main effect", "(s) main effect", "(g) main effect"]
    colours = ["0.35", "tab:blue", "tab:orange", "tab:green"]
    for ax, (window, rows) in zip(axes, by_window):
        for r_index, (_, level, tests) in enumerate(rows):
            for n_index, n in enumerate(names):
                x = r_index * (len(names) + 1) + n_index
                t = tests[n]
                ax.bar(x, 100 * t["mean_diff"], color=colours[n_index], label=labels[n_index] if r_index == 0 else None)
                if t["ci_low"] == t["ci_low"]:
                    ax.errorbar(x, 100 * t["mean_diff"], yerr=[[100 * (t["mean_diff"] - t["ci_low"])],
                                                               [100 * (t["ci_high"] - t["mean_diff"])]],
                                color="black", lw=0.9, capsize=2)
                if t["sign"]:
                    ax.annotate("**", (x, 100 * max(t["ci_high"], t["mean_diff"])), ha="center", va="bottom",
                                fontsize=8)
        ax.set_xticks([r * (len(names) + 1) + 1.5 for r in range(len(rows))])
        ax.set_xticklabels([dict(LEVELS)[r[1]] for r in rows])
        ax.axhline(0, color="black", lw=0.8)
        ax.set_title(report.WINDOW_NAMES[window], fontsize=10)
        ax.grid(True, axis="y", alpha=0.3)
    axes[0].set_ylabel("difference in mean reward (percentage points)")
    fig.suptitle(f"{report.dataset_name(*key)}: S*RL's advantage and each term's main effect, {runs} runs "
                 "(95 % intervals; ** significant, Holm)", fontsize=10)
    axes[0].legend(loc="upper center", bbox_to_anchor=(1.0, -0.1), ncol=4, fontsize=8.5, frameon=False)
    fig.subplots_adjust(left=0.08, right=0.98, top=0.86, bottom=0.2, wspace=0.08)
    report._save(fig, path)
    plt.close(fig)


def figure_variants(path, key, curve, runs, trials):
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(1, 3, figsize=(13, 4.4), sharey=True)
    x = np.arange(trials)
    cmap = plt.get_cmap("tab10")
    combos = [(w, s, g) for w in ("y", "1") for s in ("a", "q") for g in ("y", "1")]
    for ax, (level, level_name) in zip(axes, LEVELS):
        for i, (w, s, g) in enumerate(combos):
            v = variant(level, w, s, g)
            ax.plot(x, curve["ma100"][v], color=cmap(i), lw=1.3 if (w, s, g) in (("y", "a", "y"), ("1", "q", "1"))
                    else 0.8, label=f"{w}{s}{g}")
        ax.axvline(trials // 2, color="0.35", ls="--", lw=0.9)
        ax.set_title(f"{level_name} level (v-{level}-<w><s><g>)", fontsize=10)
        ax.xaxis.set_major_locator(plt.MaxNLocator(4))
        ax.set_xlabel("trial")
        ax.grid(True, alpha=0.3)
    axes[0].set_ylabel(f"reward, mean over {runs} runs (100-trial moving average)")
    axes[1].legend(loc="upper center", bbox_to_anchor=(0.5, -0.14), ncol=8, fontsize=8.5, frameon=False,
                   title="<w><s><g>: yay is S*RL, 1q1 REINFORCE")
    fig.suptitle(f"{report.dataset_name(*key)}: the 8 rule variants at each noise level", fontsize=11)
    fig.subplots_adjust(left=0.06, right=0.99, top=0.88, bottom=0.25, wspace=0.06)
    report._save(fig, path)
    plt.close(fig)


# ----------------------------------------------------------------------------- hybrid

def hybrid_windows(trials):
    """{window: (first trial, end)}, whole bins of run_curves.csv."""
    b = report.RUN_CURVE_BIN
    half = trials // 2
    early = max(b, min(2000, half) // b * b)
    after = -(-half // b) * b
    last = -(-(trials - min(1000, half)) // b) * b
    return {"first 2k": (0, min(early, trials)), "entire run": (0, trials),
            "first 2k after change": (min(after, trials - 1), min(after + early, trials)),
            "last 1k of run": (min(last, trials - 1), trials)}


def window_means(curves, trials, lo, hi):
    """Per run, the mean reward over the bins of [lo, hi) (trial-weighted): array[R]."""
    bounds = report.run_curve_bins(trials)
    pick = [i for i, (a, z) in enumerate(bounds) if a >= lo and z <= hi] or \
           [i for i, (a, z) in enumerate(bounds) if a < hi and z > lo]
    width = np.array([bounds[i][1] - bounds[i][0] for i in pick], dtype=float)
    return curves[:, pick] @ width / width.sum()


def hybrid_labels(manifest):
    """{hybrid slug: {switch trial: label}} of the folder's hybrids given as slug@N."""
    out = {}
    for label in manifest["learners"]:
        slug, switch = report.parse_learner(label)
        if slug in HYBRID_PARENTS and switch is not None:
            out.setdefault(slug, {})[switch] = label
    return out


def hybrid_analysis(manifest, run_curves):
    trials = manifest["trials"]
    default = manifest.get("default_switch_at")
    labels = hybrid_labels(manifest)
    if not isinstance(default, int) or any(default not in labels.get(h, {}) for h in HYBRID_PARENTS):
        raise report.InputError("manifest.json: the hybrid study needs default_switch_at and hybrid-u2s@N, "
                                "hybrid-n2s@N at it; write the folder with `srl study hybrid`")
    switches = sorted(set.intersection(*(set(labels[h]) for h in HYBRID_PARENTS)))
    windows = hybrid_windows(trials)
    means = {key: {w: {l: window_means(c["curves"][l], trials, *b) for l in c["curves"]} for w, b in windows.items()}
             for key, c in run_curves.items()}
    main = {}
    for w in windows:
        rows = []
        for key in run_curves:
            for h in HYBRID_PARENTS:
                for base in HYBRID_BASELINES:
                    rows.append((key, h, base, paired_test(means[key][w][labels[h][default]], means[key][w][base])))
        adjust([r[3] for r in rows])
        main[w] = rows
    # the sweep: the criterion's score per run, and the best switch trial against the others
    score = {s: np.mean([means[key]["entire run"][labels[h][s]] for key in run_curves for h in HYBRID_PARENTS],
                        axis=0) for s in switches}
    best = max(switches, key=lambda s: (float(score[s].mean()), -s))
    against = [(s, paired_test(score[best], score[s])) for s in switches if s != best]
    adjust([x for _, x in against])
    return {"default": default, "labels": labels, "switches": switches, "windows": windows, "means": means,
            "main": main, "score": score, "best": best, "against": against}


def write_hybrid(folder, manifest, runs_data, run_curves, curves, figures):
    runs, trials = manifest["runs"], manifest["trials"]
    require(manifest, HYBRID_BASELINES, "hybrid")
    r = hybrid_analysis(manifest, run_curves)
    default, labels, windows = r["default"], r["labels"], r["windows"]
    L = ["# The hybrid noise schedule: coarse noise first, synapse-level noise later", ""]
    add = L.append
    add(f"Runs R = {runs}, trials T = {trials}, scalar {manifest['scalar']}, seed {manifest['seed']}; data sets "
        f"{', '.join(report.dataset_name(*k) for k in run_curves)}. hybrid-u2s and hybrid-n2s run the S*RL "
        "equations with unit-level (network-level) noise until the switch trial N, then at synapse level, each "
        "synapse kj inheriting sigma_j (sigma) (docs/ALGORITHM.md, \"Hybrid schedules\"); before the switch they "
        "are SURL (SNRL) number for number. Switch trials measured: "
        f"{', '.join(str(s) for s in r['switches'])}; this build's default (srl::default_switch_at): {default}.")
    add("")
    add("Windows (whole bins of run_curves.csv): " + "; ".join(f"{w} = trials {lo}..{hi - 1}"
                                                               for w, (lo, hi) in windows.items()) + ".")
    add("")
    L += method_lines(runs)
    rows_csv = []
    add("")
    add(f"## The answer at the default switch trial ({default})")
    add("")
    add("Each hybrid minus SSRL and minus the coarse learner it starts as (SURL, SNRL), per data set and window; "
        "from the tables below (their families).")
    add("")
    answer_windows = ("first 2k", "entire run", "last 1k of run")
    add("| data set | hybrid | " + " | ".join(f"minus SSRL, {w}" for w in answer_windows) + " | " +
        " | ".join(f"minus its start, {w}" for w in answer_windows) + " |")
    add("|---|---|" + "---:|" * (2 * len(answer_windows)))
    index = {(key, h, base, w): x for w, rows in r["main"].items() for key, h, base, x in rows}
    for key in run_curves:
        for h in HYBRID_PARENTS:
            add(f"| {report.dataset_name(*key)} | {report.learner_name(h)} | " +
                " | ".join(cell(index[(key, h, "ssrl", w)]) for w in answer_windows) + " | " +
                " | ".join(cell(index[(key, h, HYBRID_PARENTS[h], w)]) for w in answer_windows) + " |")
    for w, rows in r["main"].items():
        lo, hi = windows[w]
        add("")
        add(f"## At the default switch trial, {w} (trials {lo}..{hi - 1})")
        add("")
        add("| data set | hybrid | against | hybrid mean | against mean | difference (95 % CI) | p t (Holm) | "
            "p Wilcoxon (Holm) | verdict |")
        add("|---|---|---|---:|---:|---:|---:|---:|---|")
        for key, h, base, x in rows:
            v = verdict(x, f"{report.learner_name(h)} ahead", f"{report.learner_name(base)} ahead")
            add(f"| {report.dataset_name(*key)} | {report.learner_name(h)} | {report.learner_name(base)} | "
                f"{report.pct(r['means'][key][w][labels[h][default]].mean())} | "
                f"{report.pct(r['means'][key][w][base].mean())} | {cell(x)} | {report.fmt_p(x['p_t_holm'])} | "
                f"{report.fmt_p(x['p_w_holm'])} | {v} |")
            rows_csv.append(test_row(f"default-{w}", key, w, f"{h}@{default} - {base}", labels[h][default], base, x, v))
        add("")
        add(f"Family: the table's {len(rows)} tests.")
    # the sweep
    add("")
    add("## The switch trial: the sweep and the default")
    add("")
    add("Criterion, fixed before measuring: the switch trial with the largest mean, over the data sets and both "
        "hybrids, of the runs' entire-run mean reward (the area under the learning curve: fast early learning and "
        "the final level count alike). Per run, the score is that mean for the run; the best switch trial is "
        "compared with each other one, paired over runs (family: those comparisons).")
    add("")
    add("| switch trial | score (mean reward, entire run) | best minus this (95 % CI) | p t (Holm) | "
        "p Wilcoxon (Holm) | " + " | ".join(f"{report.dataset_name(*k)}: U2S, N2S - SSRL" for k in run_curves) + " |")
    add("|---:|---:|---:|---:|---:|" + "---:|" * len(run_curves))
    against = dict(r["against"])
    for s in r["switches"]:
        x = against.get(s)
        diffs = []
        for key in run_curves:
            m = r["means"][key]["entire run"]
            diffs.append(", ".join(f"{100 * float((m[labels[h][s]] - m['ssrl']).mean()):+.2f}" for h in HYBRID_PARENTS))
        add(f"| {s}{' (best)' if s == r['best'] else ''} | {report.pct(r['score'][s].mean())} | "
            f"{cell(x) if x else '-'} | {report.fmt_p(x['p_t_holm']) if x else '-'} | "
            f"{report.fmt_p(x['p_w_holm']) if x else '-'} | " + " | ".join(diffs) + " |")
        if x:
            rows_csv.append(test_row("sweep", ("all", "all"), "entire run", f"score@{r['best']} - score@{s}",
                                     f"switch {r['best']}", f"switch {s}", x,
                                     verdict(x, f"{r['best']} ahead", f"{s} ahead")))
    add("")
    close = [s for s, x in r["against"] if x["sign"] != 1]
    add(f"By the criterion the best switch trial is **{r['best']}**" +
        (f"; not significantly better than {', '.join(str(s) for s in close)}" if close else
         ", significantly better than every other switch trial measured") + ". " +
        ("Switch trial 0 is synapse-level noise from the first trial, no coarse phase at all. " if r["best"] == 0 else
         f"The best is the {'smallest' if r['best'] == r['switches'][0] else 'largest'} switch trial measured: "
         "the trend may go on beyond it (a sweep that reaches further tells). "
         if r["best"] in (r["switches"][0], r["switches"][-1]) and len(r["switches"]) > 1 else "") +
        (f"This build's default, srl::default_switch_at = {default}, is that choice." if default == r["best"] else
         f"This build's default, srl::default_switch_at = {default}, is not: the criterion chooses {r['best']}."))
    add("")
    written = write_outputs(folder, "hybrid", L, [tests_table(rows_csv), sweep_table(r)])
    if figures:
        for key in run_curves:
            p = os.path.join(folder, f"hybrid-{key[0]}-{key[1]}.png")
            figure_hybrid(p, key, curves[key], runs, trials, [labels[h][default] for h in HYBRID_PARENTS], default)
            written.append(p)
        p = os.path.join(folder, "hybrid-sweep.png")
        figure_sweep(p, r, runs)
        written.append(p)
    return written


def sweep_table(r):
    """The sweep CSV: per data set, hybrid, switch trial and window, the mean reward and its differences."""
    rows = []
    for key, by_window in r["means"].items():
        for h in HYBRID_PARENTS:
            for s in r["switches"]:
                for window, m in by_window.items():
                    v = m[r["labels"][h][s]]
                    rows.append([key[0], key[1], h, s, window, float(v.mean()), float((v - m["ssrl"]).mean()),
                                 float((v - m[HYBRID_PARENTS[h]]).mean())])
    return "sweep", ["arm", "shape", "hybrid", "switch_at", "window", "mean", "minus_ssrl", "minus_start"], rows


def figure_hybrid(path, key, curve, runs, trials, hybrids, default):
    import matplotlib.pyplot as plt
    fig, (zoom, whole) = plt.subplots(1, 2, figsize=(13, 4.6), gridspec_kw={"width_ratios": [1, 1.4]})
    shown = list(HYBRID_BASELINES) + hybrids
    colour = {**report.colours(HYBRID_BASELINES), hybrids[0]: "tab:purple", hybrids[1]: "tab:orange"}
    end = min(2000, trials)
    for l in shown:
        zoom.plot(np.arange(end), report.trailing_mean(curve["raw"][l][:end], 20), color=colour[l], lw=1.0,
                  label=report.learner_name(l))
        whole.plot(np.arange(trials), curve["ma100"][l], color=colour[l], lw=1.0, label=report.learner_name(l))
    for ax in (zoom, whole):
        if default < trials:
            ax.axvline(default, color="0.45", ls=":", lw=1.0)
        ax.grid(True, alpha=0.3)
        ax.set_xlabel("trial")
    whole.axvline(trials // 2, color="0.35", ls="--", lw=0.9)
    zoom.set_xlim(0, end - 1)
    whole.set_xlim(0, trials - 1)
    zoom.set_title(f"first {end} trials (20-trial trailing mean; a hybrid is SURL, SNRL until its switch)",
                   fontsize=10)
    whole.set_title(f"whole run (100-trial moving average; change at {trials // 2})", fontsize=10)
    zoom.set_ylabel(f"reward, mean over {runs} runs")
    whole.legend(loc="upper center", bbox_to_anchor=(0.35, -0.12), ncol=5, fontsize=8.5, frameon=False)
    fig.suptitle(f"{report.dataset_name(*key)}: the hybrid schedules against SSRL, SURL and SNRL "
                 f"(switch at trial {default}, dotted)", fontsize=11)
    fig.subplots_adjust(left=0.06, right=0.99, top=0.87, bottom=0.22, wspace=0.12)
    report._save(fig, path)
    plt.close(fig)


def figure_sweep(path, r, runs):
    import matplotlib.pyplot as plt
    keys = list(r["means"])
    cols = 3
    rows = -(-len(keys) // cols)
    fig, axes = plt.subplots(rows, cols, figsize=(12, 3.4 * rows), squeeze=False, sharex=True)
    xs = r["switches"]
    pos = np.arange(len(xs))
    for ax, key in zip(axes.flat, keys):
        m = r["means"][key]["entire run"]
        for h, c in zip(HYBRID_PARENTS, ("tab:purple", "tab:orange")):
            tests = [paired_test(m[r["labels"][h][s]], m["ssrl"]) for s in xs]
            y = [100 * t["mean_diff"] for t in tests]
            err = [[100 * (t["mean_diff"] - t["ci_low"]) for t in tests], [100 * (t["ci_high"] - t["mean_diff"])
                                                                          for t in tests]]
            ax.errorbar(pos, y, yerr=err if tests[0]["ci_low"] == tests[0]["ci_low"] else None, color=c, marker="o",
                        ms=3.5, lw=1.1, capsize=2, label=f"{report.learner_name(h)} - SSRL")
        for base, c in (("surl", report.COLOURS["surl"]), ("snrl", report.COLOURS["snrl"])):
            ax.axhline(100 * float((m[base] - m["ssrl"]).mean()), color=c, ls="--", lw=0.9,
                       label=f"{report.learner_name(base)} - SSRL")
        ax.axhline(0, color="black", lw=0.8)
        ax.set_title(report.dataset_name(*key), fontsize=10)
        ax.grid(True, alpha=0.3)
        ax.set_xticks(pos)
        ax.set_xticklabels([str(s) for s in xs], fontsize=8)
    for ax in axes.flat[len(keys):]:
        ax.axis("off")
    for ax in axes[-1]:
        ax.set_xlabel("switch trial")
    for ax in axes[:, 0]:
        ax.set_ylabel("entire-run reward minus SSRL (pp)")
    axes.flat[0].legend(fontsize=7.5, loc="best")
    fig.suptitle(f"The switch trial: each hybrid's entire-run mean reward minus SSRL's, {runs} runs (95 % "
                 f"intervals); best by the criterion: {r['best']}", fontsize=11)
    fig.tight_layout(rect=(0, 0, 1, 0.95))
    report._save(fig, path)
    plt.close(fig)


# ----------------------------------------------------------------------------- main

def main(argv=None):
    parser = argparse.ArgumentParser(description="The report of an `srl study` folder: <study>.md, CSVs, figures.")
    parser.add_argument("study", choices=STUDIES)
    parser.add_argument("dir", metavar="DIR", help="the --out folder of srl study (or srl merge of its shards)")
    parser.add_argument("--no-figures", action="store_true", help="write <study>.md and the CSVs only")
    args = parser.parse_args(argv)
    folder = args.dir
    try:
        if not os.path.isdir(folder):
            raise report.InputError(f"{folder}: not a folder")
        manifest = report.load_manifest(os.path.join(folder, "manifest.json"))
        if args.study == "ablation":
            require(manifest, [variant(n, w, s, g) for n, _ in LEVELS for w in "y1" for s in "aq" for g in "y1"],
                    "ablation")
        manifest, runs_data, run_curves, curves = load(folder, not args.no_figures)
    except report.InputError as e:
        print(f"study.py: error: {e}", file=sys.stderr)
        return 2
    write = write_ablation if args.study == "ablation" else write_hybrid
    try:
        written = write(folder, manifest, runs_data, run_curves, curves, not args.no_figures)
    except report.InputError as e:
        print(f"study.py: error: {e}", file=sys.stderr)
        return 2
    for p in written:
        print(f"study.py: wrote {p}")
    return 0


if __name__ == "__main__":
    report.run_main(main, "study.py")
