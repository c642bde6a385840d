#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""Self-checking tests of host/experiment/report.py (run by CTest as report:quade_and_ttest).

Run: /usr/bin/python3 tests/report/test_report.py     (prints 'N passed, M failed'; exit 1 on failure)

Independent truth used:
- Quade test, Conover (1999, p. 375f) hand-lotion example (7 stores x 5 brands): R's
  stats::quade.test gives F = 3.829252, d.f. (4, 24), p = 0.01518902 (as asserted in the
  tidystats R package's test suite); Conover's A2 = 1366.5.
- Quade test and Conover post-hoc, the example in G. Cardillo's QUADETEST (MATLAB File
  Exchange 25926): W = 10.3788, d.f. (4, 24), p = 0.0001 (4 decimals), post-hoc critical
  value 35.6981 at alpha = 0.05, and the printed |S_i - S_j| matrix.
- Quade post-hoc p-values with within-block ties, scikit-posthocs' test suite
  (posthoc_quade, t distribution, no adjustment; 3 blocks x 7 groups).
- A 3 x 3 example derived by hand below, and the closed form of the F(2, n) tail,
  (1 + 2F/n)^(-n/2).
- Paired t-tests against scipy.stats.ttest_rel and the textbook formula.
- report.py end to end on a synthetic folder (3 runs, 2000 trials) built here from the
  spec's file formats, with verdicts fixed by construction; the randomized ANOVA's section
  (its own tests: test_anova.py) with F against scipy's paired t and p-values fixed by
  construction (3 runs: every one of the 8 relabelings).
"""

import csv
import json
import math
import os
import subprocess
import sys
import tempfile

import numpy as np
from scipy import stats

HERE = os.path.dirname(os.path.abspath(__file__))
SCRIPT = os.path.normpath(os.path.join(HERE, "..", "..", "host", "experiment", "report.py"))
sys.path.insert(0, os.path.dirname(SCRIPT))
sys.dont_write_bytecode = True  # leave no __pycache__ in the source tree
import checks  # noqa: E402  (this folder: the runner)
import report  # noqa: E402

LEARNERS = list(report.LEARNERS)  # the registry's (include/srl/learners.def)
CHECKS = []


def check(fn):
    CHECKS.append(fn)
    return fn


def close(a, b, rel=1e-6, abs_=0.0):
    return math.isclose(a, b, rel_tol=rel, abs_tol=abs_)


# --------------------------------------------------------------------------- Quade

CONOVER_LOTION = [[5, 4, 7, 10, 12],
                  [1, 3, 1, 0, 2],
                  [16, 12, 22, 22, 35],
                  [5, 4, 3, 5, 4],
                  [10, 9, 7, 13, 10],
                  [19, 18, 28, 37, 58],
                  [10, 7, 6, 8, 7]]

CARDILLO = [[115, 142, 36, 91, 28],
            [28, 31, 7, 21, 6],
            [220, 311, 108, 51, 117],
            [82, 56, 24, 46, 33],
            [256, 298, 124, 46, 84],
            [294, 322, 176, 54, 86],
            [98, 87, 55, 84, 25]]


@check
def quade_conover_hand_lotion_matches_r():
    q = report.quade_test(CONOVER_LOTION)
    assert (q["df1"], q["df2"]) == (4, 24), (q["df1"], q["df2"])
    assert close(q["F"], 3.829252, rel=1e-6), q["F"]
    assert close(q["p"], 0.01518902, rel=1e-6), q["p"]
    assert q["A2"] == 1366.5, q["A2"]


@check
def quade_cardillo_example_and_posthoc_critical_value():
    q = report.quade_test(CARDILLO)
    assert (q["df1"], q["df2"]) == (4, 24)
    assert abs(q["F"] - 10.3788) < 5e-5, q["F"]
    assert round(q["p"], 4) == 0.0001, q["p"]
    crit = stats.t.ppf(1 - 0.05 / 2, 24) * report.quade_posthoc_se(q)
    assert abs(crit - 35.6981) < 5e-5, crit
    # Cardillo's printed lower triangle of |S_i - S_j|
    expected = {(1, 0): 18, (2, 0): 51, (2, 1): 69, (3, 0): 69, (3, 1): 87, (3, 2): 18,
                (4, 0): 63, (4, 1): 81, (4, 2): 12, (4, 3): 6}
    for (i, j), v in expected.items():
        assert abs(q["S"][i] - q["S"][j]) == v, (i, j, q["S"])
        # the post-hoc p is consistent with that critical value
        ph = report.quade_posthoc(q, i, j)
        assert (ph["p"] < 0.05) == (v > crit), (i, j, ph)


@check
def quade_posthoc_with_ties_matches_scikit_posthocs():
    x = [[4, 3, 4, 4, 5, 6, 3],
         [1, 2, 3, 5, 6, 7, 7],
         [1, 2, 6, 4, 1, 5, 1]]
    expected = [[1.00000000, 0.67651326, 0.15432143, 0.17954686, 0.2081421, 0.02267043, 0.2081421],
                [0.67651326, 1.00000000, 0.29595042, 0.33809987, 0.38443835, 0.0494024, 0.38443835],
                [0.15432143, 0.29595042, 1.00000000, 0.92586499, 0.85245022, 0.29595042, 0.85245022],
                [0.17954686, 0.33809987, 0.92586499, 1.00000000, 0.92586499, 0.25789648, 0.92586499],
                [0.2081421, 0.38443835, 0.85245022, 0.92586499, 1.00000000, 0.22378308, 1.00000000],
                [0.02267043, 0.0494024, 0.29595042, 0.25789648, 0.22378308, 1.00000000, 0.22378308],
                [0.2081421, 0.38443835, 0.85245022, 0.92586499, 1.00000000, 0.22378308, 1.00000000]]
    q = report.quade_test(x)
    assert q["df2"] == 12
    for i in range(7):
        for j in range(7):
            if i != j:
                p = report.quade_posthoc(q, i, j)["p"]
                assert close(p, expected[i][j], rel=1e-6), (i, j, p, expected[i][j])


@check
def quade_hand_derived_3x3():
    # blocks (runs) x treatments:
    #   [1, 2, 3] range 2, [2, 4, 9] range 7, [5, 1, 3] range 4  ->  Q = (1, 3, 2)
    #   ranks - 2: (-1, 0, 1), (-1, 0, 1), (1, -1, 0)
    #   S_ij: (-1, 0, 1), (-3, 0, 3), (2, -2, 0);  S = (-2, -2, 4)
    #   A2 = 2 + 18 + 8 = 28;  B = (4 + 4 + 16) / 3 = 8;  F = (3 - 1) * 8 / (28 - 8) = 0.8
    #   F(2, 4) tail: (1 + 2 * 0.8 / 4)^(-2) = 1.4^-2
    #   post-hoc SE = sqrt(2 * 3 * 20 / 4) = sqrt(30);  t(3 vs 1) = 6 / sqrt(30)
    q = report.quade_test([[1, 2, 3], [2, 4, 9], [5, 1, 3]])
    assert list(q["Q"]) == [1, 3, 2], q["Q"]
    assert list(q["S"]) == [-2, -2, 4], q["S"]
    assert q["A2"] == 28 and close(q["B"], 8.0), (q["A2"], q["B"])
    assert close(q["F"], 0.8) and (q["df1"], q["df2"]) == (2, 4)
    assert close(q["p"], 1.4 ** -2), q["p"]
    ph = report.quade_posthoc(q, 2, 0)
    assert close(ph["t"], 6 / math.sqrt(30)), ph
    assert close(ph["p"], 2 * stats.t.sf(6 / math.sqrt(30), 4)), ph
    assert ph["df"] == 4
    ph = report.quade_posthoc(q, 0, 1)
    assert ph["t"] == 0 and close(ph["p"], 1.0), ph


@check
def quade_degenerate_inputs_give_notes_not_crashes():
    q = report.quade_test([[0.5, 0.5, 0.5], [0.7, 0.7, 0.7]])  # every run ties
    assert q["p"] == 1.0 and math.isnan(q["F"]) and "tie" in q["note"], q
    assert report.quade_posthoc(q, 0, 1)["p"] == 1.0
    q = report.quade_test([[3, 2, 1], [4, 3, 2]])  # same order, equal ranges -> A2 = B > 0
    assert q["F"] == math.inf and q["p"] == 0.0 and "identically" in q["note"], q
    ph = report.quade_posthoc(q, 0, 1)
    assert ph["t"] == math.inf and ph["p"] == 0.0, ph
    q = report.quade_test([[0.9, 0.7, 0.3]])  # one run
    assert math.isnan(q["p"]) and "untestable" in q["note"], q
    assert report.h2_verdict(q, {pair: report.quade_posthoc(q, *pair) for pair in report.H2_ORDERED})[0] == \
        "untestable"


@check
def h2_verdict_rules():
    def ph(t, p):
        return {"t": t, "p": p}
    sig = {"p": 1e-9}
    good = {(0, 1): ph(5, 1e-5), (1, 2): ph(5, 1e-5), (0, 2): ph(10, 1e-9)}
    assert report.h2_verdict(sig, good)[0] == "holds"
    assert report.h2_verdict({"p": 0.01}, good)[0] == "not significant"
    weak = dict(good)
    weak[(1, 2)] = ph(2, 0.05)
    assert report.h2_verdict(sig, weak)[0] == "not significant"
    wrong = dict(good)
    wrong[(0, 1)] = ph(-5, 1e-5)
    assert report.h2_verdict(sig, wrong)[0] == "fails"


# --------------------------------------------------------------------------- t-tests

@check
def paired_t_matches_scipy_and_formula():
    rng = np.random.default_rng(7)
    for n in (2, 3, 10, 50):
        a = rng.uniform(0.5, 0.9, n)
        b = a - rng.normal(0.02, 0.05, n)
        res = report.paired_t(a, b)
        ref = stats.ttest_rel(a, b)
        assert close(res["t"], float(ref.statistic), rel=1e-12), (res, ref)
        assert close(res["p"], float(ref.pvalue), rel=1e-12), (res, ref)
        d = a - b
        t = d.mean() / (d.std(ddof=1) / math.sqrt(n))
        assert close(res["t"], t, rel=1e-9), (res["t"], t)
        assert close(res["p"], 2 * stats.t.sf(abs(t), n - 1), rel=1e-9)
        assert res["df"] == n - 1 and res["note"] == ""


@check
def paired_t_degenerate_inputs_give_notes_not_crashes():
    res = report.paired_t([0.5, 0.6, 0.7], [0.5, 0.6, 0.7])
    assert res["p"] == 1.0 and "zero difference" in res["note"], res
    assert report.directional_verdict(res) == "not significant"
    res = report.paired_t([0.5, 0.6, 0.7], [0.4, 0.5, 0.6])
    assert res["t"] == math.inf and res["p"] == 0.0 and "zero variance" in res["note"], res
    assert report.directional_verdict(res) == "holds"
    res = report.paired_t([0.5], [0.4])
    assert math.isnan(res["p"]) and "untestable" in res["note"], res
    assert report.directional_verdict(res) == "untestable"


@check
def verdict_combination_rules():
    assert report.combine_all(["holds", "holds"]) == "holds"
    assert report.combine_all(["holds", "not significant"]) == "not significant"
    assert report.combine_all(["holds", "fails"]) == "fails"
    assert report.combine_all(["untestable", "untestable"]) == "untestable"
    assert report.directional_verdict({"t": -40.0, "p": 1e-5}) == "fails"
    assert report.directional_verdict({"t": 40.0, "p": 0.002}) == "not significant"


# --------------------------------------------------------------------------- end to end

# Per learner (any other learner of the registry: the defaults); the verdicts below follow.
ASYMPTOTE = {"ssrl": 0.90, "surl": 0.70, "snrl": 0.30,
             "reinforce-s": 0.50, "reinforce-u": 0.70, "reinforce-n": 0.60}
TAU = {"ssrl": 300.0, "surl": 150.0, "snrl": 100.0,
       "reinforce-s": 120.0, "reinforce-u": 150.0, "reinforce-n": 80.0}
DEFAULT_ASYMPTOTE, DEFAULT_TAU = 0.5, 150.0


def make_dir(folder, runs, trials, seed=12345, run_sd=0.0, nested_manifest=True):
    """Writes manifest.json, runs.csv, curves.csv and run_curves.csv as `srl replicate` would (the brief's formats).

    run_sd > 0 adds a per-run, per-learner offset to the asymptote (spread across runs)."""
    rng = np.random.default_rng(seed)
    half = trials // 2
    width = min(1000, half)
    windows = [(0, trials), (half - width, half), (trials - width, trials)]
    datasets = [(a, s) for a in report.ARMS for s in report.SHAPES]
    rows, curves, run_curves = [], [], []
    bins = [(lo, min(lo + 100, trials)) for lo in range(0, trials, 100)]
    for arm, shape in datasets:
        rewards = {}  # learner -> runs x trials
        for learner in LEARNERS:
            t = np.arange(trials) % half
            asymptote, tau = ASYMPTOTE.get(learner, DEFAULT_ASYMPTOTE), TAU.get(learner, DEFAULT_TAU)
            base = asymptote - (asymptote - 0.3) * np.exp(-t / tau)
            r = np.empty((runs, trials))
            for k in range(runs):
                offset = rng.normal(0.0, run_sd) * (1 - np.exp(-t / tau)) if run_sd > 0 else 0.0
                r[k] = np.clip(base + offset + rng.uniform(-0.05, 0.05, trials), 0.0, 1.0)
            rewards[learner] = r
        for learner in LEARNERS:
            for k in range(runs):
                fields = [arm, shape, learner, str(k)]
                for lo, hi in windows:
                    x = rewards[learner][k, lo:hi]
                    sd = float(np.std(x, ddof=1)) if x.size > 1 else 0.0
                    fields += ["%.17g" % float(x.mean()), "%.17g" % sd]
                rows.append(fields)
                run_curves.append([arm, shape, learner, str(k)] +
                                  ["%.8f" % float(rewards[learner][k, lo:hi].mean()) for lo, hi in bins])
        mean = {l: rewards[l].mean(axis=0) for l in LEARNERS}
        ma = {}
        for l in LEARNERS:  # the trailing 100-trial mean, by the definition, one trial at a time
            ma[l] = [sum(mean[l][max(0, t - 99):t + 1]) / (t - max(0, t - 99) + 1) for t in range(trials)]
        for t in range(trials):
            curves.append([arm, shape, str(t)] + ["%.8f" % mean[l][t] for l in LEARNERS]
                          + ["%.8f" % ma[l][t] for l in LEARNERS])
    with open(os.path.join(folder, "manifest.json"), "w") as f:
        config = {"runs": runs, "trials": trials, "scalar": "double", "seed": seed}
        # srl replicate nests the configuration under "config"; the brief's minimum is top level
        json.dump({"tool": "test_report.py", "config": config} if nested_manifest else config, f)
    with open(os.path.join(folder, "runs.csv"), "w", newline="") as f:
        w = csv.writer(f, lineterminator="\n")
        w.writerow(report.RUNS_HEADER)
        w.writerows(rows)
    with open(os.path.join(folder, "curves.csv"), "w", newline="") as f:
        w = csv.writer(f, lineterminator="\n")
        w.writerow(report.CURVES_HEADER)
        w.writerows(curves)
    with open(os.path.join(folder, "run_curves.csv"), "w", newline="") as f:
        w = csv.writer(f, lineterminator="\n")
        w.writerow(["arm", "shape", "learner", "run"] + [f"t{lo}" for lo, _ in bins])
        w.writerows(run_curves)
    return datasets


def run_report(folder, *extra):
    return subprocess.run([sys.executable, SCRIPT, folder, *extra], capture_output=True, text=True, timeout=600)


def read_runs_means(folder, arm, shape, learner, column):
    with open(os.path.join(folder, "runs.csv"), newline="") as f:
        return np.array([float(r[column]) for r in csv.DictReader(f)
                         if r["arm"] == arm and r["shape"] == shape and r["learner"] == learner])


def table_row(text, starts):
    for line in text.splitlines():
        if line.startswith(starts):
            return [c.strip() for c in line.strip().strip("|").split("|")]
    raise AssertionError(f"no row starting {starts!r} in stats.md")


E2E = {}


def e2e_folder():
    if "dir" not in E2E:
        E2E["tmp"] = tempfile.TemporaryDirectory(prefix="srl-report-test-")
        E2E["dir"] = E2E["tmp"].name
        E2E["datasets"] = make_dir(E2E["dir"], runs=3, trials=2000)
        E2E["proc"] = run_report(E2E["dir"])
    return E2E["dir"]


@check
def e2e_every_output_exists_and_parses():
    folder = e2e_folder()
    proc = E2E["proc"]
    assert proc.returncode == 0, proc.stderr
    text = open(os.path.join(folder, "stats.md"), encoding="utf-8").read()
    assert text.startswith("# Statistics of the replication")
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.image as mpimg
    for arm, shape in E2E["datasets"]:
        assert f"## {report.dataset_name(arm, shape)}" in text
        for fig in ("figure1", "figure2"):
            path = os.path.join(folder, f"{fig}-{arm}-{shape}.png")
            with open(path, "rb") as f:
                assert f.read(8) == b"\x89PNG\r\n\x1a\n", path
            img = mpimg.imread(path)
            assert img.shape[0] == 600 and img.shape[1] == 960, (path, img.shape)  # 8 x 5 in at 120 dpi
            assert float(img[..., :3].std()) > 0.01, path  # not blank


@check
def e2e_verdicts_follow_the_construction():
    folder = e2e_folder()
    text = open(os.path.join(folder, "stats.md"), encoding="utf-8").read()
    for arm, shape in E2E["datasets"]:
        row = table_row(text, f"| {report.dataset_name(arm, shape)} |")
        # SSRL 0.9 vs R-S 0.5: holds; SURL vs R-U identical: not significant; SNRL 0.3 vs R-N 0.6: fails.
        # H2 with 3 runs can reach at most F = 12, p = 1/49 (below): not significant.
        assert row[1:] == ["holds", "not significant", "fails", "fails", "not significant", "not significant"], row


@check
def e2e_numbers_match_independent_computation():
    folder = e2e_folder()
    text = open(os.path.join(folder, "stats.md"), encoding="utf-8").read()
    section = text.split("## PUMA 3x3", 1)[1].split("\n## ", 1)[0]
    a = read_runs_means(folder, "puma", "3x3", "ssrl", "mean_entire")
    b = read_runs_means(folder, "puma", "3x3", "reinforce-s", "mean_entire")
    ref = stats.ttest_rel(a, b)
    row = table_row(section, "| SSRL vs REINFORCE S | entire run |")
    assert close(float(row[5]), float(ref.statistic), abs_=0.0015), (row, ref)
    assert row[6] == "2"
    assert close(float(row[2]), 100 * a.mean(), abs_=0.006) and close(float(row[3]), 100 * b.mean(), abs_=0.006)
    # last 1k of run: SSRL > SURL > SNRL in every run, distinct ranges -> Q a permutation of 1..3,
    # S = (6, 0, -6), A2 = 28, B = 24, F = 2 * 24 / 4 = 12, p = (1 + 2 * 12 / 4)^-2 = 1/49.
    row = table_row(section, "| last 1k of run | ")
    assert row[4] == "6.0, 0.0, -6.0" and row[5] == "12.000" and row[6] == "(2, 4)", row
    assert close(float(row[7]), 1 / 49, abs_=5e-5), row
    # post-hoc: SE = sqrt(2 * 3 * 4 / 4) = sqrt(6), t(SSRL vs SURL) = 6 / sqrt(6)
    row = table_row(section, "| last 1k of run | SSRL vs SURL |")
    assert close(float(row[3]), math.sqrt(6), abs_=0.0005) and row[4] == "4", row
    assert close(float(row[5]), 2 * stats.t.sf(math.sqrt(6), 4), abs_=5e-5), row


def read_run_curves(folder, arm, shape, learner):
    with open(os.path.join(folder, "run_curves.csv"), newline="") as f:
        return np.array([[float(v) for v in r[4:]] for r in csv.reader(f)
                         if r[:3] == [arm, shape, learner]])


@check
def e2e_randomized_anova_section():
    folder = e2e_folder()
    text = open(os.path.join(folder, "stats.md"), encoding="utf-8").read()
    assert f"\n## {report.ANOVA_TITLE}\n" in text
    section = text.split(f"\n## {report.ANOVA_TITLE}\n", 1)[1]
    assert "Piater" in report.ANOVA_TITLE and "1998" in report.ANOVA_TITLE
    assert "A Randomized ANOVA Procedure for Comparing Performance Curves" in section
    assert "20 bin(s) of 100 trials" in section and "d.f. (1, 2)" in section and "d.f. (19, 38)" in section
    assert "every one of the 2^3 = 8 relabelings" in section
    for arm, shape in E2E["datasets"]:
        for a, b in report.ANOVA_PAIRS:
            row = table_row(section, f"| {report.dataset_name(arm, shape)} | "
                                     f"{report.LEARNER_NAMES[a]} vs {report.LEARNER_NAMES[b]} |")
            assert len(row) == 8, row
            # 3 runs: p is a multiple of 1/8, at least 2/8 (a relabeling and its mirror tie)
            for cell in (row[4], row[6]):
                assert float(cell) in (0.25, 0.5, 0.75, 1.0), row
            assert row[7] == "no", row
    # SSRL (asymptote 0.9, tau 300) vs REINFORCE S (0.5, 120): the same large difference in every
    # run, and a difference curve of the same shape in every run: only the identity and its
    # mirror reach the observed F, p = 2/8 for both.
    row = table_row(section, "| PUMA 3x3 | SSRL vs REINFORCE S |")
    a, b = read_run_curves(folder, "puma", "3x3", "ssrl"), read_run_curves(folder, "puma", "3x3", "reinforce-s")
    t = stats.ttest_rel(a.mean(axis=1), b.mean(axis=1)).statistic
    assert close(float(row[3]), t * t, rel=5e-4), (row, t * t)
    assert close(float(row[2]), 100 * (a - b).mean(), abs_=0.006), row
    assert row[4] == "0.2500" and row[6] == "0.2500", row
    assert "Both p < 0.001 in 0 of 36 comparisons" in section


@check
def e2e_table1_matches_independent_computation():
    folder = e2e_folder()
    text = open(os.path.join(folder, "table1.md"), encoding="utf-8").read()
    assert text.startswith("# Table 1: mean reward and mean standard deviation of reward, in percent")
    assert "shared" not in text
    for arm, shape in E2E["datasets"]:
        section = text.split(f"\n## {arm} {shape}\n", 1)[1].split("\n## ", 1)[0]
        for learner in LEARNERS:
            cells = table_row(section, f"| {learner} |")
            for w_index, w in enumerate(report.WINDOWS):
                means = read_runs_means(folder, arm, shape, learner, f"mean_{w}")
                sds = read_runs_means(folder, arm, shape, learner, f"sd_{w}")
                r, sd, between = cells[1 + 5 * w_index: 4 + 5 * w_index]
                assert abs(float(r) - 100 * means.mean()) <= 0.05 + 1e-9, (arm, shape, learner, w, r)
                assert abs(float(sd) - 100 * sds.mean()) <= 0.05 + 1e-9, (arm, shape, learner, w, sd)
                assert abs(float(between) - 100 * np.std(means, ddof=1)) <= 0.05 + 1e-9, (arm, shape, learner, w)
    # a legible paper value of the published Table 1 (Stanford 6x3, SSRL, entire run: r 85.6, sd 2.2),
    # shown against our r and our between-run sd
    cells = table_row(text.split("\n## stanford 6x3\n", 1)[1].split("\n## ", 1)[0], "| ssrl |")
    ours_r, ours_between = float(cells[1]), float(cells[3])
    assert cells[4].startswith("85.6 (") and cells[5].startswith("2.2 ("), cells
    assert abs(float(cells[4].split("(")[1].rstrip(")")) - (ours_r - 85.6)) <= 0.1, cells
    assert abs(float(cells[5].split("(")[1].rstrip(")")) - (ours_between - 2.2)) <= 0.1, cells
    # no paper value where the paper has none (PUMA 3x3)
    cells = table_row(text.split("\n## puma 3x3\n", 1)[1].split("\n## ", 1)[0], "| ssrl |")
    assert cells[4] == cells[5] == "", cells


def corrupt_copy(edit):
    tmp = tempfile.TemporaryDirectory(prefix="srl-report-bad-")
    src = e2e_folder()
    for name in ("manifest.json", "runs.csv", "curves.csv", "run_curves.csv"):
        with open(os.path.join(src, name)) as f, open(os.path.join(tmp.name, name), "w") as g:
            g.write(f.read())
    edit(tmp.name)
    return tmp, run_report(tmp.name, "--no-figures")


def edit_lines(path, fn):
    with open(path) as f:
        lines = f.read().splitlines()
    lines = fn(lines)
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")


def shift_two_bins(line):
    """Moves 0.03 of reward from bin t100 to bin t0: the run's mean stays, the bins' do not."""
    cells = line.split(",")
    cells[4] = "%.8f" % (float(cells[4]) + 0.03)
    cells[5] = "%.8f" % (float(cells[5]) - 0.03)
    return ",".join(cells)


@check
def bad_input_is_rejected_naming_file_and_line():
    cases = [
        (lambda d: edit_lines(os.path.join(d, "runs.csv"),
                              lambda L: [",".join(l.split(",")[:-1]) for l in L]),
         ["runs.csv line 1", "missing column(s) sd_post"]),
        (lambda d: edit_lines(os.path.join(d, "runs.csv"), lambda L: L[:5] + L[6:]),
         ["runs.csv", "learner surl has 2 runs, expected 3", "missing run(s) 1"]),
        (lambda d: edit_lines(os.path.join(d, "runs.csv"),
                              lambda L: L[:3] + [L[3].replace("ssrl,2,", "ssrl,2,abc", 1)] + L[4:]),
         ["runs.csv line 4", "not a number"]),
        (lambda d: edit_lines(os.path.join(d, "runs.csv"), lambda L: [L[0], L[2], L[1]] + L[3:]),
         ["runs.csv line 3", "out of order"]),
        (lambda d: edit_lines(os.path.join(d, "curves.csv"),
                              lambda L: L[:501] + [L[501].rsplit(",", 1)[0] + ",0.12345678"] + L[502:]),
         ["curves.csv line 502", LEARNERS[-1] + "_ma100"]),
        (lambda d: edit_lines(os.path.join(d, "curves.csv"), lambda L: L[:100] + L[101:]),
         ["curves.csv line 101", "expected 99"]),
        (lambda d: json.dump({"runs": 4, "trials": 2000, "scalar": "double", "seed": 1},
                             open(os.path.join(d, "manifest.json"), "w")),
         ["runs.csv", "expected 4"]),
        (lambda d: os.remove(os.path.join(d, "manifest.json")), ["manifest.json", "missing"]),
        (lambda d: os.remove(os.path.join(d, "run_curves.csv")), ["run_curves.csv: missing", "--only-stats"]),
        (lambda d: json.dump({"config": {"runs": 3, "trials": 2000, "seed": 1}},
                             open(os.path.join(d, "manifest.json"), "w")),
         ["manifest.json", 'missing key "scalar"']),
        (lambda d: open(os.path.join(d, "manifest.json"), "w").write('{"config": {"runs": 3,\n oops}'),
         ["manifest.json line 2", "not valid JSON"]),
    ]
    for edit, needles in cases:
        tmp, proc = corrupt_copy(edit)
        with tmp:
            assert proc.returncode == 2, (needles, proc.returncode, proc.stderr)
            assert "Traceback" not in proc.stderr, proc.stderr
            for n in needles:
                assert n in proc.stderr, (n, proc.stderr)
            assert not os.path.exists(os.path.join(tmp.name, "stats.md"))
            assert not os.path.exists(os.path.join(tmp.name, "table1.md"))


@check
def bad_run_curves_are_rejected_naming_file_and_line():
    # in-process (report.load_run_curves and check_run_curves, as main() calls them); the exit
    # status and the absence of outputs on an error are checked above, for a missing file
    folder = e2e_folder()
    runs, trials = 3, 2000
    runs_data = report.load_runs(os.path.join(folder, "runs.csv"), runs)
    curves = report.load_curves(os.path.join(folder, "curves.csv"), trials, runs_data.keys())
    with open(os.path.join(folder, "run_curves.csv")) as f:
        original = f.read().splitlines()
    cases = [
        (lambda L: [L[0].rsplit(",", 1)[0]] + L[1:], ["run_curves.csv line 1", "19 bin column(s)", "expected 20"]),
        (lambda L: [L[0], L[2], L[1]] + L[3:], ["run_curves.csv line 2", "puma,3x3,ssrl,1, expected puma,3x3,ssrl,0"]),
        (lambda L: L[:-1], ["run_curves.csv line", "ends early", f"stanford,6x6,{LEARNERS[-1]},2"]),
        (lambda L: L + [L[-1]], ["run_curves.csv line", "more rows than the"]),
        (lambda L: L[:4] + [L[4] + ",0.5"] + L[5:], ["run_curves.csv line 5", "25 fields, expected 24"]),
        (lambda L: L[:4] + [L[4].rsplit(",", 1)[0] + ",1.5"] + L[5:],
         ["run_curves.csv line 5", "column t1900", "outside [0.0, 1.0]"]),
        (lambda L: L[:4] + [L[4].rsplit(",", 1)[0] + ",x"] + L[5:],
         ["run_curves.csv line 5", "column t1900", "not a number"]),
        (lambda L: L[:2] + [L[2].rsplit(",", 1)[0] + ",0.00000000"] + L[3:],
         ["run_curves.csv line 3", "ssrl run 1", "mean_entire"]),
        (lambda L: [L[0], shift_two_bins(L[1])] + L[2:],
         ["run_curves.csv", "puma,3x3 ssrl", "the mean over runs of bin t", "but curves.csv's mean over trials"]),
    ]
    with tempfile.TemporaryDirectory(prefix="srl-report-rc-") as d:
        path = os.path.join(d, "run_curves.csv")
        for edit, needles in cases:
            with open(path, "w") as f:
                f.write("\n".join(edit(list(original))) + "\n")
            try:
                rc = report.load_run_curves(path, runs, trials, list(runs_data.keys()))
                report.check_run_curves(path, rc, runs_data, curves, trials)
            except report.InputError as e:
                for n in needles:
                    assert n in str(e), (n, str(e))
            else:
                raise AssertionError(f"accepted: {needles}")


@check
def one_run_is_reported_as_untestable():
    with tempfile.TemporaryDirectory(prefix="srl-report-r1-") as d:
        make_dir(d, runs=1, trials=400, nested_manifest=False)
        os.remove(os.path.join(d, "curves.csv"))
        proc = run_report(d, "--only-stats")
        assert proc.returncode == 0, proc.stderr
        text = open(os.path.join(d, "stats.md")).read()
        assert "only 1 run(s)" in text and "untestable" in text
        row = table_row(text, "| PUMA 3x3 |")
        assert set(row[1:]) == {"untestable"}, row
        assert not any(name.endswith(".png") for name in os.listdir(d))
        section = text.split(f"\n## {report.ANOVA_TITLE}\n", 1)[1]
        assert "Not computed: --only-stats" in section, section


def main():
    return checks.run(CHECKS, E2E["tmp"].cleanup if "tmp" in E2E else None)


if __name__ == "__main__":
    sys.exit(main())
