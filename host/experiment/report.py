#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""Table 1, statistics and figures for an `srl replicate` output folder.

Usage: /usr/bin/python3 host/experiment/report.py DIR [--no-figures] [--only-stats]

Reads DIR/manifest.json (runs, trials, scalar, seed: at the top level or under "config"),
DIR/runs.csv and (unless --only-stats) DIR/curves.csv and DIR/run_curves.csv, and writes
DIR/table1.md, DIR/stats.md and (unless --no-figures or --only-stats)
DIR/figure1-<arm>-<shape>.png and DIR/figure2-<arm>-<shape>.png. Needs Debian's numpy, scipy
and matplotlib (Agg backend, no display, no network). --no-figures still reads and checks
curves.csv and run_curves.csv; --only-stats reads only manifest.json and runs.csv (and leaves
out the randomized ANOVA, which needs the per-run curves). The learners, arms and shapes are
the registry's
(registry.py); the paper's published Table 1 values are paper_table1.csv.

Learners. A folder's learners are manifest.json's config.learners (`srl replicate --learners`;
absent: the paper's six, the default), in the order of its rows and columns; a hybrid schedule
may carry its switch trial as slug@N. Table 1 and figure 1 show every learner; the tests of H1
and H2, the randomized ANOVA and figure 2 are computed for the pairs (and the Quade triple) whose
learners are all present, and stats.md says which.

Table 1
-------
Per data set, learner and window, computed once (table1()) from runs.csv and shown by both
table1.md (0.1 percent, beside the paper's values) and stats.md (0.01 percent): r, the mean
over runs of the run's mean reward; sd, the mean over runs of the run's within-window sample
standard deviation (the protocol's measure); between, the sample standard deviation (n - 1)
across runs of the runs' mean reward. Sums run over the runs in run order. table1.md shows a
legible paper value as `paper (ours - paper)`: the paper's r against r, the paper's sd
against between, which the paper's sd values match.

Statistical method
------------------
Windows. For T trials and w = min(1000, T // 2): entire run [0, T), last 1k before the
change [T//2 - w, T//2), last 1k of the run [T - w, T); for T = 20,000 these are trials
0..19,999, 9,000..9,999 and 19,000..19,999.

Per-run statistic. Every test works on one number per (learner, run, window): the run's
mean per-trial reward in the window (runs.csv `mean_<window>`). runs.csv's `sd_<window>` is
the sample standard deviation (n - 1 denominator) of the run's per-trial rewards in the
window; its mean over runs is the paper's Table 1 sd. stats.md shows, per learner and
window, the mean over runs of the run means, the sample standard deviation (ddof = 1)
of the run means across runs (the spread the tests see), and the mean over runs of the
within-run sd. All in percent.

Pairing. Run k of every learner of a data set sees the same generated data, so the
learners are compared as paired samples, blocked by run.

Paired t-tests (H1). For each data set and window: SSRL vs REINFORCE S, SURL vs REINFORCE U,
SNRL vs REINFORCE N, with scipy.stats.ttest_rel(S*RL, REINFORCE): two-sided, t on the
per-run differences S*RL - REINFORCE, d.f. = R - 1. A positive t means S*RL is ahead.

Quade test (H2). Blocks = runs (b = R), treatments = SSRL, SURL, SNRL (k = 3), following
Quade (1979) and Conover, Practical Nonparametric Statistics (3rd ed., 1999, sec. 5.8):
R_ij = rank of learner j within run i (ascending, so higher reward -> higher rank; ties
get average ranks); Q_i = rank of run i's range (max - min over the learners; average
ranks for ties); S_ij = Q_i (R_ij - (k + 1) / 2); S_j = sum_i S_ij; A2 = sum_ij S_ij^2;
B = sum_j S_j^2 / b; F = (b - 1) B / (A2 - B), referred to the F distribution with
(k - 1, (b - 1)(k - 1)) d.f. ((2, 98) for 50 runs), upper tail (scipy.stats.f.sf).
This is the statistic of R's stats::quade.test.

Post-hoc comparisons. Conover's (1999) t-based pairwise comparison for the Quade test:
t_ij = (S_i - S_j) / sqrt(2 b (A2 - B) / ((b - 1)(k - 1))), two-sided p from Student's t
with (b - 1)(k - 1) d.f. (scipy.stats.t.sf); no multiplicity adjustment, the comparisons
being protected by the omnibus test (they count only when the Quade test is
significant), as in Conover (the paper does not say which post-hoc it used). Same as PMCMRplus::quadeAllPairsTest(
dist = "TDist", p.adjust.method = "none"). A positive t_ij means learner i ranks higher.

Randomized ANOVA over the curves (Piater, Cohen, Zhang and Atighetchi 1998, "A Randomized
ANOVA Procedure for Comparing Performance Curves", ICML). For each data set and each pair
(a, b) of ANOVA_PAIRS (the H1 pairs and the H2 post-hoc pairs), on the curves of
run_curves.csv: Y_a[k, t], the mean reward of run k (k = 1..n, n = R) in bin t (t = 1..m,
bins of 100 trials). The design is learner (2, fixed) x bin (m, fixed) x run (n, blocks), one
value per cell. With D[k, t] = Y_a[k, t] - Y_b[k, t], d_k its mean over t, dbar the mean of d_k,
E[k, t] = D[k, t] - d_k and e_t the mean of E[k, t] over k, the repeated-measures sums of
squares (each divided by 2 here, a factor that cancels in every F) are
  learner           SS_L  = n dbar^2                        d.f. 1
  learner x run     SS_LR = sum_k (d_k - dbar)^2             d.f. n - 1
  learner x bin     SS_LT = n sum_t e_t^2                    d.f. m - 1
  residual          SS_E  = sum_kt (E[k, t] - e_t)^2         d.f. (m - 1)(n - 1)
and F_learner = (n - 1) SS_L / SS_LR (= the square of the paired t on the runs' mean
differences), F_interaction = (n - 1) SS_LT / SS_E. Their p-values come from randomization,
not from the F distribution: under the null hypothesis (the two learners are the same
algorithm) the labels of a run's two curves are exchangeable (the run's data and initial
weights are the same for both), so a relabeling swaps the two whole curves in a subset of the
runs, i.e. multiplies row k of D by s_k = +-1; curves are never cut, so the dependence along a
curve (the carryover effects that break the parametric F test) is kept. Under relabeling s,
SS_L = (s . d)^2 / n and SS_LT = |s^T E|^2 / n, while SS_L + SS_LR = sum_k d_k^2 and
SS_LT + SS_E = sum_kt E[k, t]^2 do not change: each F increases with its numerator, so the
tests use (s . d)^2 and s^T (E E^T) s, for all relabelings at once (E E^T is n x n). p =
(count + 1) / (N + 1), count = the relabelings whose statistic is at least the observed one
(ties within 1e-9 of the statistic's largest value), N = ANOVA_PERMUTATIONS = 9,999 random
relabelings: s_k of relabeling i (from 0) is -1 where the top bit of output i n + k + 1 of
SplitMix64 seeded with ANOVA_SEED is set, +1 otherwise; the same relabelings for every data
set and pair, so stats.md is the same on every machine and numpy version. When
2^n <= N + 1 every relabeling is taken once instead and p = count / 2^n (the identity among
them). "Both p < 0.001" is the paper's claim, judged per data set and pair.
Degenerate: n < 2 untestable; m = 1 no interaction test; zero SS_LR (or SS_E) with a
non-zero numerator gives F = inf, with a zero numerator F undefined (every relabeling ties,
p = 1).

Significance level: alpha = 0.001 for every test (the paper's p < 0.001).

Verdicts. Each hypothesis gets `holds`, `fails` (significant in the opposite direction)
or `not significant` (and `untestable` when the data cannot support a test, R < 2):
- H1, per pair and window: `holds` if p < alpha and t > 0, `fails` if p < alpha and
  t < 0, else `not significant`. Per pair, judged on the entire run and the last 1k of
  the run: `holds` if it holds on both, `fails` if it fails on either, else `not
  significant`. Per data set: `holds` if all three pairs hold, `fails` if any pair fails,
  else `not significant`. The last-1k-before-change window is reported but not judged
  (the paper expects no difference there on the Stanford sets).
- H2, per window: `not significant` unless the Quade p < alpha; then `fails` if any of
  the ordered post-hoc pairs (SSRL > SURL, SURL > SNRL, SSRL > SNRL) is significant
  (p < alpha) with the wrong sign, `holds` if SSRL > SURL and SURL > SNRL are both
  significant with the right sign (SSRL > SNRL then follows), else `not significant`.
  Judged on the last 1k of the run; the entire run is reported beside it.

Degenerate input (a clear note, never a crash):
- R < 2: no test has residual d.f.; every test and verdict is `untestable`.
- Paired differences all equal: if all zero, t is undefined and p is taken as 1 (no
  evidence of a difference); if all equal and non-zero, t = +-inf and p = 0 (every run
  agrees), flagged as degenerate.
- Quade with A2 = B: if A2 = 0 every run ties the three learners: F undefined, p = 1; if
  A2 = B > 0 every run ranks them identically with equal weight: F = inf, p = 0; the
  post-hoc t is then +-inf (p = 0) for unequal S_i, S_j and undefined (p = 1) for equal.

Input checks: exact headers, field counts, known arm/shape/learner names, integer runs
0..R-1 (R from manifest.json), finite rewards in [0, 1], sorted order (arm, shape,
learner in the registry's order, run), every data set complete (every learner x R runs),
curves.csv with trials 0..T-1 per data set, its _ma100 columns equal to the trailing
100-trial mean of its per-trial columns, and its window means equal to runs.csv's means
averaged over runs (both to 1e-5); run_curves.csv with the header arm,shape,learner,run,t0,
t100,... (one column per bin, named by its first trial), rows in runs.csv's order, values in
[0, 1], each run's bins averaging (weighted by their trials) to its runs.csv mean_entire, and
each bin's mean over runs equal to curves.csv's mean over the bin's trials (both to 1e-5).
A failed check stops with an error naming the file and line (exit status 2). A subset of the
data sets is accepted if runs.csv, curves.csv and run_curves.csv hold the same ones.

Figures. figure1: every learner's per-trial reward averaged over runs, drawn as its
trailing 100-trial moving average (curves.csv _ma100: the mean of trials t-99..t, fewer at
the start), dark/light blue SSRL/REINFORCE S, dark/light green SURL/REINFORCE U, dark/light
red SNRL/REINFORCE N (any other learner in another colour, OTHER_COLOURS), dashed line at
the change (trial T//2). figure2: box plots (median,
quartiles, whiskers at 1.5 IQR, outliers as circles) of the runs' mean reward, SSRL vs
REINFORCE S, per window. 8 x 5 in at 120 dpi.
"""

import argparse
import csv
import json
import math
import os
import sys

sys.dont_write_bytecode = True  # leave no __pycache__ beside the script
import numpy as np  # noqa: E402
from scipy import stats  # noqa: E402

import registry  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
ALPHA = 0.001
ARMS = tuple(a.id for a in registry.arms())
ARM_NAMES = {a.id: a.name for a in registry.arms()}
SHAPES = tuple(s.data for s in registry.shapes())
LEARNERS = tuple(l.slug for l in registry.learners())  # the paper's six: the default set
# every learner `srl replicate --learners` knows (a hybrid schedule also as slug@N, its switch trial)
ALL_LEARNERS = tuple(l.slug for l in registry.all_learners())
HYBRIDS = tuple(l.slug for l in registry.extra_learners() if l.alias)
LEARNER_NAMES = {l.slug: l.name for l in registry.all_learners()}
WINDOWS = ("entire", "pre", "post")
WINDOW_NAMES = {"entire": "entire run", "pre": "last 1k before change", "post": "last 1k of run"}
# The paper's hypotheses: H1, each S*RL learner against its REINFORCE counterpart; H2 among the
# three S*RL learners.
H1_PAIRS = (("ssrl", "reinforce-s"), ("surl", "reinforce-u"), ("snrl", "reinforce-n"))
H1_WINDOWS = ("entire", "post")
QUADE_LEARNERS = ("ssrl", "surl", "snrl")
H2_ORDERED = ((0, 1), (1, 2), (0, 2))  # indices into QUADE_LEARNERS: (better, worse)
RUNS_HEADER = ["arm", "shape", "learner", "run", "mean_entire", "sd_entire", "mean_pre", "sd_pre",
               "mean_post", "sd_post"]


def curves_header(learners):
    return ["arm", "shape", "trial"] + list(learners) + [l + "_ma100" for l in learners]


CURVES_HEADER = curves_header(LEARNERS)
# Colours as in the paper's Figure 1: dark/light blue, green, red for S*RL / REINFORCE; any
# other learner takes the next of OTHER_COLOURS (then of the tab20 colour map), in its folder's order.
COLOURS = {"ssrl": "#0b3d91", "reinforce-s": "#74b3f0",
           "surl": "#0a6b1f", "reinforce-u": "#8fd68a",
           "snrl": "#9e0f0f", "reinforce-n": "#f28b82"}
OTHER_COLOURS = ("tab:purple", "tab:orange", "tab:brown", "tab:gray", "tab:olive", "tab:cyan", "tab:pink")


def colours(learners):
    """{learner: colour} for a folder's learners: COLOURS, then OTHER_COLOURS and tab20 in order."""
    others = [l for l in learners if l not in COLOURS]
    spare = list(OTHER_COLOURS) + [f"C{i}" for i in range(10)]
    return {**{l: COLOURS[l] for l in learners if l in COLOURS},
            **{l: spare[i % len(spare)] for i, l in enumerate(others)}}


def figure1_order(learners):
    """Figure 1 draws the H1 pairs first, in the paper's order, then any other learner."""
    first = tuple(l for pair in H1_PAIRS for l in pair if l in learners)
    return first + tuple(l for l in learners if l not in first)


FIGURE1_ORDER = figure1_order(LEARNERS)
CONSISTENCY_TOL = 1e-5  # curves.csv vs runs.csv and _ma100 vs its own columns
PAPER_TABLE1 = os.path.join(HERE, "paper_table1.csv")
assert all(l in LEARNERS for pair in H1_PAIRS for l in pair) and all(l in LEARNERS for l in QUADE_LEARNERS)
# The randomized ANOVA over the curves (Piater et al. 1998): every pair the report tests, H1's and H2's.
ANOVA_PAIRS = H1_PAIRS + tuple((QUADE_LEARNERS[i], QUADE_LEARNERS[j]) for i, j in H2_ORDERED)
ANOVA_PERMUTATIONS = 9999  # random relabelings: smallest p 1 / 10,000
ANOVA_SEED = 0x5EED1998  # fixed: stats.md is the same on every run
RUN_CURVE_BIN = 100  # trials per bin of run_curves.csv (host/experiment: run_curve_bin)
RUN_CURVES_FIXED = ["arm", "shape", "learner", "run"]


class InputError(Exception):
    """Bad input: the message names the file and, where it applies, the line."""


def dataset_name(arm, shape):
    return f"{ARM_NAMES[arm]} {shape}"


def learner_name(label):
    """A learner's display name: "SSRL"; a hybrid given as slug@N, "Hybrid U2S @N"."""
    slug, at, switch = label.partition("@")
    return LEARNER_NAMES[slug] + (f" @{switch}" if at else "")


def parse_learner(label):
    """(slug, switch trial or None) of a learner label; ValueError if it is not one."""
    slug, at, switch = label.partition("@")
    if slug not in ALL_LEARNERS:
        raise ValueError(f"unknown learner {label!r} (the learners: {', '.join(ALL_LEARNERS)})")
    if at and (slug not in HYBRIDS or not switch.isdigit() or not switch.isascii()):
        raise ValueError(f"{label!r}: only a hybrid schedule ({', '.join(HYBRIDS)}) takes @<switch trial>, "
                         "a whole number")
    return slug, (int(switch) if at else None)


def short_name(learner):
    """A learner's name for crowded labels: REINFORCE S -> R-S."""
    name = learner_name(learner)
    return "R-" + name[len("REINFORCE "):] if name.startswith("REINFORCE ") else name


def window_bounds(window, trials):
    half = trials // 2
    width = min(1000, half)
    return {"entire": (0, trials), "pre": (half - width, half), "post": (trials - width, trials)}[window]


# ----------------------------------------------------------------------------- statistics

def paired_t(a, b):
    """Two-sided paired t-test of a - b. Returns dict(t, df, p, mean_diff, note)."""
    a = np.asarray(a, dtype=float)
    b = np.asarray(b, dtype=float)
    if a.shape != b.shape or a.ndim != 1:
        raise ValueError("paired_t: a and b must be 1-D and of equal length")
    n = a.size
    d = a - b
    mean_diff = float(d.mean()) if n else float("nan")
    if n < 2:
        return {"t": float("nan"), "df": n - 1, "p": float("nan"), "mean_diff": mean_diff,
                "note": f"untestable: {n} run(s), a t-test needs at least 2"}
    if np.all(d == d[0]):
        if d[0] == 0:
            return {"t": float("nan"), "df": n - 1, "p": 1.0, "mean_diff": 0.0,
                    "note": "degenerate: every run has zero difference; t undefined, p taken as 1"}
        return {"t": math.copysign(math.inf, d[0]), "df": n - 1, "p": 0.0, "mean_diff": float(d[0]),
                "note": f"degenerate: every run has the same difference {d[0]:+.6g} (zero variance); "
                        "t infinite, p taken as 0"}
    res = stats.ttest_rel(a, b)
    return {"t": float(res.statistic), "df": n - 1, "p": float(res.pvalue), "mean_diff": mean_diff,
            "note": ""}


def quade_test(x):
    """Quade (1979) test on x[block][treatment] (rows = blocks = runs).

    Returns dict(F, df1, df2, p, A2, B, S, Q, ranks, b, k, note)."""
    x = np.asarray(x, dtype=float)
    if x.ndim != 2:
        raise ValueError("quade_test: x must be a 2-D array (blocks x treatments)")
    b, k = x.shape
    out = {"b": b, "k": k, "df1": k - 1, "df2": (b - 1) * (k - 1), "note": ""}
    if k < 2:
        raise ValueError("quade_test: needs at least 2 treatments")
    if b < 2:
        out.update(F=float("nan"), p=float("nan"), A2=float("nan"), B=float("nan"),
                   S=np.full(k, float("nan")), Q=np.full(b, float("nan")), ranks=None,
                   note=f"untestable: {b} run(s), the Quade test needs at least 2")
        return out
    ranks = np.apply_along_axis(stats.rankdata, 1, x)  # within-block ranks, ties averaged
    Q = stats.rankdata(x.max(axis=1) - x.min(axis=1))  # ranks of block ranges, ties averaged
    s = Q[:, None] * (ranks - (k + 1) / 2.0)
    S = s.sum(axis=0)
    A2 = float((s ** 2).sum())
    sum_S2 = float((S ** 2).sum())
    # S_ij are multiples of 1/4, so b*A2 and sum_S2 are exact: A2 == B is decided exactly.
    residual = (b * A2 - sum_S2) / b
    B = sum_S2 / b
    out.update(A2=A2, B=B, S=S, Q=Q, ranks=ranks, residual=residual)
    if b * A2 == sum_S2:
        if A2 == 0:
            out.update(F=float("nan"), p=1.0,
                       note="degenerate: every run ties the learners (A2 = 0); F undefined, p taken as 1")
        else:
            out.update(F=math.inf, p=0.0,
                       note="degenerate: every run ranks the learners identically with equal weight "
                            "(A2 = B); F infinite, p taken as 0")
        return out
    F = (b - 1) * B / residual
    out.update(F=float(F), p=float(stats.f.sf(F, k - 1, (b - 1) * (k - 1))))
    return out


def quade_posthoc(q, i, j):
    """Conover's t-based post-hoc comparison of treatments i and j after quade_test."""
    df = q["df2"]
    if q["b"] < 2:
        return {"t": float("nan"), "df": df, "p": float("nan"), "note": q["note"]}
    diff = float(q["S"][i] - q["S"][j])
    if q["b"] * q["A2"] == float((q["S"] ** 2).sum()):
        if diff == 0:
            return {"t": float("nan"), "df": df, "p": 1.0, "note": "degenerate: t undefined, p taken as 1"}
        return {"t": math.copysign(math.inf, diff), "df": df, "p": 0.0,
                "note": "degenerate: zero residual; t infinite, p taken as 0"}
    se = math.sqrt(2.0 * q["b"] * q["residual"] / df)
    t = diff / se
    return {"t": t, "df": df, "p": float(2.0 * stats.t.sf(abs(t), df)), "note": ""}


def quade_posthoc_se(q):
    """The post-hoc denominator sqrt(2 b (A2 - B) / ((b-1)(k-1)))."""
    return math.sqrt(2.0 * q["b"] * q["residual"] / q["df2"])


def directional_verdict(test):
    """holds / fails / not significant / untestable for a test whose positive statistic is the claim."""
    p, t = test["p"], test["t"]
    if p != p:  # nan
        return "untestable"
    if p < ALPHA and t == t and t != 0:
        return "holds" if t > 0 else "fails"
    return "not significant"


def combine_all(verdicts):
    """A claim made jointly: holds only if every part holds; fails if any part fails."""
    verdicts = list(verdicts)
    if any(v == "fails" for v in verdicts):
        return "fails"
    if all(v == "holds" for v in verdicts):
        return "holds"
    if any(v == "untestable" for v in verdicts):
        return "untestable"
    return "not significant"


def h2_verdict(q, posthoc):
    """posthoc: {(i, j): result} for H2_ORDERED pairs (i expected better than j)."""
    if q["p"] != q["p"]:
        return "untestable", "no Quade test"
    if not q["p"] < ALPHA:
        return "not significant", f"Quade p = {fmt_p(q['p'])} >= {ALPHA}"
    wrong = [(i, j) for (i, j) in H2_ORDERED
             if posthoc[(i, j)]["p"] < ALPHA and posthoc[(i, j)]["t"] < 0]
    if wrong:
        names = ", ".join(f"{learner_name(QUADE_LEARNERS[j])} > {learner_name(QUADE_LEARNERS[i])}"
                          for i, j in wrong)
        return "fails", f"significant in the opposite direction: {names}"
    adjacent = [(0, 1), (1, 2)]
    missing = [(i, j) for (i, j) in adjacent
               if not (posthoc[(i, j)]["p"] < ALPHA and posthoc[(i, j)]["t"] > 0)]
    if missing:
        names = ", ".join(f"{learner_name(QUADE_LEARNERS[i])} vs {learner_name(QUADE_LEARNERS[j])}"
                          for i, j in missing)
        return "not significant", f"post-hoc not significant: {names}"
    return "holds", "Quade and post-hoc SSRL > SURL > SNRL significant"


# ----------------------------------------------------------------------------- randomized ANOVA

_MASK64 = np.uint64(0xFFFFFFFFFFFFFFFF)


def splitmix64(counter, seed):
    """SplitMix64 (Steele, Lea and Flood 2014) of seed + (counter + 1) * golden gamma, elementwise.

    A counter-based stream in plain uint64 arithmetic (wrapping), so the relabelings do not
    depend on numpy's generators, which may change between versions."""
    with np.errstate(over="ignore"):
        z = (np.uint64(seed) + (np.asarray(counter, dtype=np.uint64) + np.uint64(1))
             * np.uint64(0x9E3779B97F4A7C15)) & _MASK64
        z = (z ^ (z >> np.uint64(30))) * np.uint64(0xBF58476D1CE4E5B9)
        z = (z ^ (z >> np.uint64(27))) * np.uint64(0x94D049BB133111EB)
        return z ^ (z >> np.uint64(31))


def anova_relabelings(runs, permutations=ANOVA_PERMUTATIONS, seed=ANOVA_SEED):
    """The within-run relabelings as signs, one row each: returns (signs[N, runs], exact).

    exact: every one of the 2^runs relabelings once (the identity among them), when there are at
    most permutations + 1 of them; otherwise `permutations` random ones, sign of run k in row i
    from the top bit of splitmix64(i * runs + k, seed)."""
    if runs < 1:
        raise ValueError("anova_relabelings: needs at least one run")
    if runs < 63 and (1 << runs) <= permutations + 1:
        codes = np.arange(1 << runs, dtype=np.int64)
        bits = (codes[:, None] >> np.arange(runs, dtype=np.int64)[None, :]) & 1
        return 1.0 - 2.0 * bits.astype(float), True
    counter = np.arange(permutations * runs, dtype=np.uint64)
    top = splitmix64(counter, seed) >> np.uint64(63)
    return (1.0 - 2.0 * top.astype(float)).reshape(permutations, runs), False


def _randomization_p(observed, permuted, exact, bound):
    """Share of relabelings at least as extreme as the observed statistic.

    A tie is a value within 1e-9 of `bound`, the largest the statistic can take, of the observed:
    the same sum computed in another order (the identity relabeling among them)."""
    count = int(np.count_nonzero(permuted >= observed - 1e-9 * bound))
    if exact:
        return count / permuted.size, count
    return (count + 1) / (permuted.size + 1), count


def randomized_anova(a, b, signs=None, exact=None):
    """Randomized two-way ANOVA of two learners' curves (Piater et al. 1998), runs as blocks.

    a, b: arrays [runs, bins], run k of a paired with run k of b. Returns dict(n, m, mean_diff,
    F_main, df_main, p_main, F_inter, df_inter, p_inter, permutations, exact, note)."""
    a = np.asarray(a, dtype=float)
    b = np.asarray(b, dtype=float)
    if a.shape != b.shape or a.ndim != 2:
        raise ValueError("randomized_anova: a and b must be 2-D (runs x bins) and of equal shape")
    n, m = a.shape
    D = a - b
    out = {"n": n, "m": m, "mean_diff": float(D.mean()) if D.size else float("nan"),
           "df_main": (1, n - 1), "df_inter": (m - 1, (m - 1) * (n - 1)), "note": "",
           "F_main": float("nan"), "p_main": float("nan"), "F_inter": float("nan"), "p_inter": float("nan"),
           "permutations": 0, "exact": False}
    if n < 2:
        out["note"] = f"untestable: {n} run(s), the ANOVA needs at least 2"
        return out
    if signs is None:
        signs, exact = anova_relabelings(n)
    out["permutations"], out["exact"] = int(signs.shape[0]), bool(exact)
    d = D.mean(axis=1)                  # per-run mean difference
    E = D - d[:, None]                  # per-run difference curve about its own mean
    notes = []
    # main effect: F = (n - 1) n dbar^2 / sum_k (d_k - dbar)^2, increasing in (s . d)^2
    dbar = float(d.mean())
    ss_main, ss_main_err = n * dbar * dbar, float(((d - dbar) ** 2).sum())
    if ss_main_err > 0:
        out["F_main"] = (n - 1) * ss_main / ss_main_err
    elif ss_main > 0:
        out["F_main"] = math.inf
        notes.append("every run has the same mean difference: algorithm F infinite")
    else:
        notes.append("no difference between the curves: algorithm F undefined, p = 1")
    observed = float(d.sum()) ** 2
    out["p_main"], _ = _randomization_p(observed, (signs @ d) ** 2, exact, float(np.abs(d).sum()) ** 2)
    # interaction: F = (n - 1) n sum_t ebar_t^2 / sum_kt (E_kt - ebar_t)^2, increasing in |s^T E|^2
    if m < 2:
        out["note"] = "; ".join(notes + ["one bin: no interaction test"])
        return out
    ebar = E.mean(axis=0)
    ss_inter, ss_inter_err = n * float((ebar ** 2).sum()), float(((E - ebar) ** 2).sum())
    if ss_inter_err > 0:
        out["F_inter"] = (n - 1) * ss_inter / ss_inter_err
    elif ss_inter > 0:
        out["F_inter"] = math.inf
        notes.append("every run has the same difference curve: interaction F infinite")
    else:
        notes.append("the difference between the curves is flat in every run: interaction F undefined, p = 1")
    G = E @ E.T
    observed = float(E.sum(axis=0) @ E.sum(axis=0))
    permuted = np.einsum("ij,ij->i", signs @ G, signs)
    out["p_inter"], _ = _randomization_p(observed, permuted, exact, n * float((E ** 2).sum()))
    out["note"] = "; ".join(notes)
    return out


# ----------------------------------------------------------------------------- input

def load_manifest(path):
    try:
        with open(path, encoding="utf-8") as f:
            m = json.load(f)
    except FileNotFoundError:
        raise InputError(f"{path}: missing (expected the manifest written by `srl replicate`)")
    except json.JSONDecodeError as e:
        raise InputError(f"{path} line {e.lineno}: not valid JSON: {e.msg}")
    if not isinstance(m, dict):
        raise InputError(f"{path} line 1: expected a JSON object")
    keys = ("runs", "trials", "scalar", "seed")
    if "config" in m:  # srl replicate / srl merge nest the configuration under "config"
        config = m["config"]
        if not isinstance(config, dict):
            raise InputError(f"{path}: \"config\" must be a JSON object")
        for key in keys:
            if key in m and key in config and m[key] != config[key]:
                raise InputError(f"{path}: \"{key}\" is {m[key]!r} but \"config\".\"{key}\" is {config[key]!r}")
        m = {**m, **config}
    for key in keys:
        if key not in m:
            raise InputError(f"{path}: missing key \"{key}\" (needs runs, trials, scalar, seed, at the top "
                             "level or under \"config\")")
    for key in ("runs", "trials", "seed"):
        if not isinstance(m[key], int) or isinstance(m[key], bool) or m[key] < 0:
            raise InputError(f"{path}: \"{key}\" must be a non-negative integer, got {m[key]!r}")
    if m["runs"] < 1:
        raise InputError(f"{path}: \"runs\" must be at least 1, got {m['runs']}")
    if m["trials"] < 2:
        raise InputError(f"{path}: \"trials\" must be at least 2, got {m['trials']}")
    if not isinstance(m["scalar"], str):
        raise InputError(f"{path}: \"scalar\" must be a string, got {m['scalar']!r}")
    # the learners: absent for the paper's six (srl replicate's default), else the --learners list
    learners = m.get("learners", list(LEARNERS))
    if not isinstance(learners, list) or not learners or not all(isinstance(l, str) for l in learners):
        raise InputError(f"{path}: \"learners\" must be a non-empty list of learner names, got {learners!r}")
    for l in learners:
        try:
            parse_learner(l)
        except ValueError as e:
            raise InputError(f"{path}: \"learners\": {e}")
    if len(set(learners)) != len(learners):
        raise InputError(f"{path}: \"learners\" names a learner twice: {learners!r}")
    m["learners"] = tuple(learners)
    return m


def _number(path, line, column, text, lo=None, hi=None):
    try:
        v = float(text)
    except ValueError:
        raise InputError(f"{path} line {line}: column {column}: not a number: {text!r}")
    if not math.isfinite(v):
        raise InputError(f"{path} line {line}: column {column}: not finite: {text!r}")
    eps = 1e-9
    if (lo is not None and v < lo - eps) or (hi is not None and v > hi + eps):
        raise InputError(f"{path} line {line}: column {column}: {v!r} outside [{lo}, {hi}]")
    return v


def _order_key(arm, shape, learner=None, learners=LEARNERS):
    key = (ARMS.index(arm), SHAPES.index(shape))
    return key if learner is None else key + (learners.index(learner),)


def _check_header(path, header, expected):
    """Raises InputError naming the file, line 1 and what is wrong with the header row."""
    if header is None:
        raise InputError(f"{path} line 1: empty file, expected header {','.join(expected)}")
    if header != expected:
        missing = [c for c in expected if c not in header]
        extra = [c for c in header if c not in expected]
        detail = []
        if missing:
            detail.append("missing column(s) " + ", ".join(missing))
        if extra:
            detail.append("unexpected column(s) " + ", ".join(extra))
        if not detail:
            detail.append("columns out of order")
        raise InputError(f"{path} line 1: bad header ({'; '.join(detail)}); expected {','.join(expected)}")


def load_runs(path, runs, learners=LEARNERS):
    """Returns {(arm, shape): {learner: {"mean": {window: array[R]}, "sd": {window: array[R]}}}}.

    `learners`: the folder's (manifest.json), whose order the rows and every result keep."""
    try:
        f = open(path, newline="", encoding="utf-8")
    except FileNotFoundError:
        raise InputError(f"{path}: missing (expected the per-run table written by `srl replicate`)")
    data = {}
    with f:
        reader = csv.reader(f)
        header = next(reader, None)
        _check_header(path, header, RUNS_HEADER)
        previous = None
        for row in reader:
            line = reader.line_num
            if not row:
                raise InputError(f"{path} line {line}: empty line")
            if len(row) != len(RUNS_HEADER):
                raise InputError(f"{path} line {line}: {len(row)} fields, expected {len(RUNS_HEADER)}")
            arm, shape, learner, run_text = row[:4]
            if arm not in ARMS:
                raise InputError(f"{path} line {line}: arm {arm!r} is not one of {', '.join(ARMS)}")
            if shape not in SHAPES:
                raise InputError(f"{path} line {line}: shape {shape!r} is not one of {', '.join(SHAPES)}")
            if learner not in learners:
                raise InputError(f"{path} line {line}: learner {learner!r} is not one of {', '.join(learners)} "
                                 "(manifest.json)")
            if not run_text.isdigit():
                raise InputError(f"{path} line {line}: run {run_text!r} is not a non-negative integer")
            run = int(run_text)
            if run >= runs:
                raise InputError(f"{path} line {line}: run {run} out of range: manifest.json says "
                                 f"{runs} runs (0..{runs - 1})")
            key = _order_key(arm, shape, learner, learners) + (run,)
            if previous is not None and key <= previous:
                raise InputError(f"{path} line {line}: rows out of order or duplicated at "
                                 f"{arm},{shape},{learner},{run} (sort by arm, shape, learner "
                                 f"{'|'.join(learners)}, run)")
            previous = key
            entry = data.setdefault((arm, shape), {}).setdefault(
                learner, {"mean": {w: [] for w in WINDOWS}, "sd": {w: [] for w in WINDOWS}, "runs": []})
            entry["runs"].append(run)
            for w_index, w in enumerate(WINDOWS):
                col = 4 + 2 * w_index
                entry["mean"][w].append(_number(path, line, RUNS_HEADER[col], row[col], 0.0, 1.0))
                entry["sd"][w].append(_number(path, line, RUNS_HEADER[col + 1], row[col + 1], 0.0, 1.0))
    if not data:
        raise InputError(f"{path} line 2: no data rows")
    for (arm, shape), by_learner in data.items():
        for learner in learners:
            if learner not in by_learner:
                raise InputError(f"{path}: data set {arm},{shape} has no rows for learner {learner} "
                                 f"(expected {runs} runs of each of {', '.join(learners)})")
            got = by_learner[learner]["runs"]
            if got != list(range(runs)):
                missing = sorted(set(range(runs)) - set(got))
                raise InputError(f"{path}: data set {arm},{shape} learner {learner} has {len(got)} runs, "
                                 f"expected {runs} (manifest.json); missing run(s) "
                                 f"{', '.join(map(str, missing[:10]))}{' ...' if len(missing) > 10 else ''}")
            for part in ("mean", "sd"):
                for w in WINDOWS:
                    by_learner[learner][part][w] = np.array(by_learner[learner][part][w])
    return dict(sorted(data.items(), key=lambda kv: _order_key(*kv[0])))


def load_curves(path, trials, datasets, learners=LEARNERS):
    """Returns {(arm, shape): {"raw": {learner: array[T]}, "ma100": {learner: array[T]}}}."""
    header_expected = curves_header(learners)
    try:
        f = open(path, newline="", encoding="utf-8")
    except FileNotFoundError:
        raise InputError(f"{path}: missing (expected the per-trial curves written by `srl replicate`)")
    blocks = {}
    with f:
        reader = csv.reader(f)
        header = next(reader, None)
        _check_header(path, header, header_expected)
        current = None
        for row in reader:
            line = reader.line_num
            if len(row) != len(header_expected):
                raise InputError(f"{path} line {line}: {len(row)} fields, expected {len(header_expected)}")
            arm, shape, trial_text = row[:3]
            if arm not in ARMS:
                raise InputError(f"{path} line {line}: arm {arm!r} is not one of {', '.join(ARMS)}")
            if shape not in SHAPES:
                raise InputError(f"{path} line {line}: shape {shape!r} is not one of {', '.join(SHAPES)}")
            if (arm, shape) != current:
                if current is not None:
                    _close_curve_block(path, line, current, blocks[current], trials)
                if (arm, shape) in blocks:
                    raise InputError(f"{path} line {line}: data set {arm},{shape} appears again "
                                     "(rows of a data set must be contiguous)")
                if current is not None and _order_key(arm, shape) < _order_key(*current):
                    raise InputError(f"{path} line {line}: data set {arm},{shape} out of order "
                                     "(sort by arm puma|stanford, then shape 3x3|6x3|6x6)")
                current = (arm, shape)
                blocks[current] = {"rows": [], "first_line": line}
            block = blocks[current]
            expected_trial = len(block["rows"])
            if trial_text != str(expected_trial):
                raise InputError(f"{path} line {line}: data set {arm},{shape}: trial {trial_text!r}, "
                                 f"expected {expected_trial} (trials 0..{trials - 1} in order)")
            if expected_trial >= trials:
                raise InputError(f"{path} line {line}: data set {arm},{shape} has more than {trials} trials "
                                 "(manifest.json)")
            block["rows"].append([_number(path, line, header_expected[c], row[c], 0.0, 1.0)
                                  for c in range(3, len(header_expected))])
        if current is None:
            raise InputError(f"{path} line 2: no data rows")
        _close_curve_block(path, reader.line_num + 1, current, blocks[current], trials)
    present = list(blocks.keys())
    expected = list(datasets)
    if present != expected:
        missing = [f"{a},{s}" for a, s in expected if (a, s) not in blocks]
        extra = [f"{a},{s}" for a, s in present if (a, s) not in expected]
        raise InputError(f"{path}: data sets differ from runs.csv"
                         + (f"; missing {' '.join(missing)}" if missing else "")
                         + (f"; not in runs.csv {' '.join(extra)}" if extra else ""))
    out = {}
    n = len(learners)
    for key, block in blocks.items():
        m = np.array(block["rows"])
        out[key] = {"raw": {l: m[:, i] for i, l in enumerate(learners)},
                    "ma100": {l: m[:, n + i] for i, l in enumerate(learners)},
                    "first_line": block["first_line"]}
    return out


def _close_curve_block(path, line, key, block, trials):
    if len(block["rows"]) != trials:
        raise InputError(f"{path} line {line}: data set {key[0]},{key[1]} has {len(block['rows'])} trials, "
                         f"expected {trials} (manifest.json)")


def trailing_mean(x, width=100):
    """Trailing moving average over the last `width` values (fewer at the start)."""
    c = np.concatenate(([0.0], np.cumsum(x, dtype=float)))
    idx = np.arange(1, x.size + 1)
    lo = np.maximum(idx - width, 0)
    return (c[idx] - c[lo]) / (idx - lo)


def check_curves(curves_path, curves, runs_data, trials):
    """Cross-checks; returns the largest discrepancies found (raises on a failed check)."""
    worst_ma, worst_win = 0.0, 0.0
    for key, c in curves.items():
        for learner in c["raw"]:
            ma = trailing_mean(c["raw"][learner])
            dev = np.abs(ma - c["ma100"][learner])
            t = int(np.argmax(dev))
            if dev[t] > CONSISTENCY_TOL:
                raise InputError(
                    f"{curves_path} line {c['first_line'] + t}: {key[0]},{key[1]} trial {t}: "
                    f"{learner}_ma100 = {c['ma100'][learner][t]:.8g} but the trailing 100-trial mean of "
                    f"{learner} is {ma[t]:.8g}")
            worst_ma = max(worst_ma, float(dev[t]))
            for w in WINDOWS:
                lo, hi = window_bounds(w, trials)
                from_curve = float(c["raw"][learner][lo:hi].mean())
                from_runs = float(runs_data[key][learner]["mean"][w].mean())
                if abs(from_curve - from_runs) > CONSISTENCY_TOL:
                    raise InputError(
                        f"{curves_path}: {key[0]},{key[1]} {learner}: mean over trials {lo}..{hi - 1} is "
                        f"{from_curve:.8g}, but runs.csv's mean_{w} averaged over runs is {from_runs:.8g}")
                worst_win = max(worst_win, abs(from_curve - from_runs))
    return worst_ma, worst_win


def run_curve_bins(trials):
    """The bins of run_curves.csv: [(first, end)], RUN_CURVE_BIN trials each, the last the remainder."""
    return [(lo, min(lo + RUN_CURVE_BIN, trials)) for lo in range(0, trials, RUN_CURVE_BIN)]


def run_curves_header(trials):
    return RUN_CURVES_FIXED + [f"t{lo}" for lo, _ in run_curve_bins(trials)]


def load_run_curves(path, runs, trials, datasets, learners=LEARNERS):
    """Returns {(arm, shape): {"curves": {learner: array[R, bins]}, "first_line": line}}.

    Rows must be exactly the data sets of runs.csv in its order, each with every learner in the
    registry's order and runs 0..R-1: what `srl replicate` writes."""
    try:
        f = open(path, newline="", encoding="utf-8")
    except FileNotFoundError:
        raise InputError(f"{path}: missing (expected the per-run curves written by `srl replicate` and "
                         "`srl merge`; run either again on this folder to write it from the parts, or pass "
                         "--only-stats)")
    header_expected = run_curves_header(trials)
    bins = len(header_expected) - len(RUN_CURVES_FIXED)
    expected = [(arm, shape, l, k) for arm, shape in datasets for l in learners for k in range(runs)]
    values, lines = [], []
    with f:
        reader = csv.reader(f)
        header = next(reader, None)
        if header is not None and header[:len(RUN_CURVES_FIXED)] == RUN_CURVES_FIXED and header != header_expected:
            got_bins = len(header) - len(RUN_CURVES_FIXED)
            raise InputError(f"{path} line 1: bad header: {got_bins} bin column(s) "
                             f"{','.join(header[len(RUN_CURVES_FIXED):][:3])}{',...' if got_bins > 3 else ''}, "
                             f"expected {bins} (t0,t{RUN_CURVE_BIN},...,t{run_curve_bins(trials)[-1][0]}: bins of "
                             f"{RUN_CURVE_BIN} of the {trials} trials of manifest.json)")
        _check_header(path, header, header_expected)
        for i, row in enumerate(reader):
            line = reader.line_num
            if i >= len(expected):
                raise InputError(f"{path} line {line}: more rows than the {len(expected)} expected "
                                 f"({len(datasets)} data set(s) x {len(learners)} learners x {runs} runs)")
            if len(row) != len(header_expected):
                raise InputError(f"{path} line {line}: {len(row)} fields, expected {len(header_expected)}")
            arm, shape, learner, run = expected[i]
            if row[:4] != [arm, shape, learner, str(run)]:
                raise InputError(f"{path} line {line}: {','.join(row[:4])}, expected {arm},{shape},{learner},{run} "
                                 f"(the data sets of runs.csv in its order, learners {'|'.join(learners)}, "
                                 f"runs 0..{runs - 1})")
            values.append(row[4:])
            lines.append(line)
        if len(values) < len(expected):
            arm, shape, learner, run = expected[len(values)]
            raise InputError(f"{path} line {reader.line_num + 1}: ends early: no row for {arm},{shape},{learner},{run} "
                             f"(expected {len(expected)} rows)")
    try:
        m = np.array(values, dtype=float).reshape(len(values), bins)
    except ValueError:
        for line, row in zip(lines, values):
            for c, text in enumerate(row):
                _number(path, line, header_expected[4 + c], text)
        raise
    bad = ~np.isfinite(m) | (m < -1e-9) | (m > 1 + 1e-9)
    if bad.any():
        i, c = (int(v[0]) for v in np.nonzero(bad))
        _number(path, lines[i], header_expected[4 + c], values[i][c], 0.0, 1.0)  # raises, naming line and column
    out = {}
    per_dataset = len(learners) * runs
    for d_index, key in enumerate(datasets):
        block = m[d_index * per_dataset:(d_index + 1) * per_dataset].reshape(len(learners), runs, bins)
        out[key] = {"curves": {l: block[i] for i, l in enumerate(learners)},
                    "first_line": lines[d_index * per_dataset]}
    return out


def check_run_curves(path, run_curves, runs_data, curves, trials):
    """Cross-checks run_curves.csv: each run's trial-weighted bin mean against runs.csv's mean_entire,
    and (curves given) each bin's mean over runs against curves.csv. Returns the largest differences."""
    bounds = run_curve_bins(trials)
    width = np.array([hi - lo for lo, hi in bounds], dtype=float)
    worst_run, worst_bin = 0.0, 0.0
    for key, block in run_curves.items():
        runs = len(next(iter(runs_data[key].values()))["mean"]["entire"])
        for l_index, learner in enumerate(block["curves"]):
            c = block["curves"][learner]
            dev = np.abs(c @ width / trials - runs_data[key][learner]["mean"]["entire"])
            k = int(np.argmax(dev))
            if dev[k] > CONSISTENCY_TOL:
                raise InputError(f"{path} line {block['first_line'] + l_index * runs + k}: {key[0]},{key[1]} "
                                 f"{learner} run {k}: the bins average to {c[k] @ width / trials:.8g}, but runs.csv's "
                                 f"mean_entire is {runs_data[key][learner]['mean']['entire'][k]:.8g}")
            worst_run = max(worst_run, float(dev[k]))
            if curves is None:
                continue
            raw = curves[key]["raw"][learner]
            from_curves = np.array([raw[lo:hi].mean() for lo, hi in bounds])
            dev = np.abs(c.mean(axis=0) - from_curves)
            b = int(np.argmax(dev))
            if dev[b] > CONSISTENCY_TOL:
                raise InputError(f"{path}: {key[0]},{key[1]} {learner}: the mean over runs of bin t{bounds[b][0]} is "
                                 f"{c[:, b].mean():.8g}, but curves.csv's mean over trials {bounds[b][0]}.."
                                 f"{bounds[b][1] - 1} is {from_curves[b]:.8g}")
            worst_bin = max(worst_bin, float(dev[b]))
    return worst_run, worst_bin


# ----------------------------------------------------------------------------- analysis

def table1(runs_data):
    """Table 1: {(arm, shape): {learner: {window: (r, sd, between)}}}, fractions of 1.

    r and sd are the means over runs of the run's mean and within-window sd, between the
    sample sd across runs of the run means (nan for one run); summed in run order."""
    out = {}
    for key, d in runs_data.items():
        out[key] = {}
        for l in d:
            out[key][l] = {}
            for w in WINDOWS:
                means, sds = d[l]["mean"][w], d[l]["sd"][w]
                n = float(len(means))
                r = sd = 0.0
                for m, s in zip(means, sds):
                    r += float(m)
                    sd += float(s)
                r /= n
                sd /= n
                ss = 0.0
                for m in means:
                    ss += (float(m) - r) * (float(m) - r)
                between = math.sqrt(ss / (n - 1)) if len(means) > 1 else float("nan")
                out[key][l][w] = (r, sd, between)
    return out


def load_paper_table1(path=PAPER_TABLE1):
    """The paper's legible Table 1 values: {(arm, shape, learner, window): (r or None, sd or None)}, percent."""
    with open(path, newline="", encoding="utf-8") as f:
        rows = list(csv.DictReader(line for line in f if not line.startswith("#")))
    out = {}
    for row in rows:
        key = (row["arm"], row["shape"], row["learner"], row["window"])
        if key[0] not in ARMS or key[1] not in SHAPES or key[2] not in LEARNERS or key[3] not in WINDOWS:
            raise ValueError(f"{path}: unknown data set, learner or window in {row}")
        out[key] = tuple(float(row[c]) if row[c] else None for c in ("r", "sd"))
    return out


def present_pairs(learners, pairs=H1_PAIRS):
    """The pairs of `pairs` whose two learners are both among `learners`."""
    return tuple((a, b) for a, b in pairs if a in learners and b in learners)


def analyse(runs_data):
    """All tests and verdicts, per data set."""
    results = {}
    for key, d in runs_data.items():
        r = {"ttests": {}, "quade": {}, "posthoc": {}, "h1": {}, "h2": {}, "pairs": present_pairs(d),
             "quade_tested": all(l in d for l in QUADE_LEARNERS)}
        for a, b in r["pairs"]:
            for w in WINDOWS:
                res = paired_t(d[a]["mean"][w], d[b]["mean"][w])
                res["verdict"] = directional_verdict(res)
                r["ttests"][(a, b, w)] = res
            r["h1"][(a, b)] = combine_all(r["ttests"][(a, b, w)]["verdict"] for w in H1_WINDOWS)
        r["h1"]["all"] = combine_all(r["h1"][pair] for pair in r["pairs"]) if r["pairs"] else "not tested"
        for w in WINDOWS if r["quade_tested"] else ():
            x = np.column_stack([d[l]["mean"][w] for l in QUADE_LEARNERS])
            q = quade_test(x)
            r["quade"][w] = q
            ph = {(i, j): quade_posthoc(q, i, j) for (i, j) in H2_ORDERED}
            r["posthoc"][w] = ph
            r["h2"][w] = h2_verdict(q, ph)
        results[key] = r
    return results


def analyse_anova(run_curves):
    """The randomized ANOVA for every pair of ANOVA_PAIRS, per data set: {key: {(a, b): result}}.

    One set of relabelings for every test (the runs are the same in every data set)."""
    out, signs = {}, None
    for key, block in run_curves.items():
        c = block["curves"]
        if signs is None:
            signs = anova_relabelings(next(iter(c.values())).shape[0])
        out[key] = {(a, b): randomized_anova(c[a], c[b], *signs) for a, b in present_pairs(c, ANOVA_PAIRS)}
    return out


# ----------------------------------------------------------------------------- output

ANOVA_TITLE = "Randomized ANOVA over the curves (Piater, Cohen, Zhang and Atighetchi 1998)"


def anova_lines(anova, trials):
    """The stats.md section of the randomized ANOVA (anova: analyse_anova(), or None if not computed)."""
    L = ["", f"## {ANOVA_TITLE}", ""]
    add = L.append
    add("J. H. Piater, P. R. Cohen, X. Zhang and M. Atighetchi, \"A Randomized ANOVA Procedure for Comparing "
        "Performance Curves\", Proceedings of the 15th International Conference on Machine Learning (ICML), 1998. "
        "The paper under replication reports p < 0.001 for both the algorithm and the interaction, for every data "
        "set and every pairwise comparison of its Figure 1.")
    add("")
    if anova is None:
        add("Not computed: --only-stats reads runs.csv only, and the randomized ANOVA needs the per-run curves "
            "of run_curves.csv.")
        return L
    first = next(iter(anova.values()))
    if not first:
        add("Not computed: none of the pairs the paper compares (" +
            ", ".join(f"{learner_name(a)} vs {learner_name(b)}" for a, b in ANOVA_PAIRS) +
            ") has both its learners in this folder.")
        return L
    r0 = next(iter(first.values()))
    n, m, N = r0["n"], r0["m"], r0["permutations"]
    if r0["exact"]:
        how = (f"every one of the 2^{n} = {N} relabelings (the observed one among them), p = count / {N}, where "
               f"count is the relabelings whose F is at least the observed F; the smallest p possible is "
               f"{fmt_p(2 / N)} (a relabeling and its mirror image give the same F)")
    elif N:
        how = (f"{N:,} random relabelings (signs from SplitMix64, seed {ANOVA_SEED:#x}), p = (count + 1) / "
               f"({N:,} + 1), where count is the relabelings whose F is at least the observed F; the smallest p "
               f"possible is 1 / {N + 1:,} = {fmt_p(1 / (N + 1))}")
    else:
        how = "none (too few runs)"
    last = trials - (m - 1) * RUN_CURVE_BIN
    bins = f"{m} bin(s) of {RUN_CURVE_BIN} trials" + (f" (the last of {last})" if last != RUN_CURVE_BIN else "")
    add(f"Curves: each run's mean reward in {bins} (run_curves.csv; {trials} trials). "
        "Per data set and pair of learners, a two-way ANOVA, learner x bin, with the runs as blocks (run k of "
        "both learners saw the same data): the F ratio of the learner main effect, d.f. "
        f"({r0['df_main'][0]}, {r0['df_main'][1]}), and of the learner x bin interaction, d.f. "
        f"({r0['df_inter'][0]}, {r0['df_inter'][1]}), each over its interaction with the runs. The p-values come "
        "from randomization, not from the F distribution, whose assumptions the bins of a learning curve break "
        "(each depends on the ones before it): the two learners' whole curves swap labels in a subset of the "
        f"runs, and the F ratios are computed again; {how}. See report.py's header for the formulas.")
    add("")
    add("| data set | pair | mean difference | F learner | p learner | F learner x bin | p learner x bin | "
        "both p < 0.001 |")
    add("|---|---|---:|---:|---:|---:|---:|---|")
    notes, both, total, missed = [], 0, 0, []
    for key, by_pair in anova.items():
        for (a, b), r in by_pair.items():
            pair = f"{learner_name(a)} vs {learner_name(b)}"
            if r["p_main"] != r["p_main"] or r["p_inter"] != r["p_inter"]:
                verdict = "n/a"
            else:
                total += 1
                ok = r["p_main"] < ALPHA and r["p_inter"] < ALPHA
                both += ok
                verdict = "yes" if ok else "no"
                if not ok:
                    missed.append(f"{dataset_name(*key)} {pair}")
            add(f"| {dataset_name(*key)} | {pair} | {100.0 * r['mean_diff']:+.2f} | {fmt_num(r['F_main'])} | "
                f"{fmt_p(r['p_main'])} | {fmt_num(r['F_inter'])} | {fmt_p(r['p_inter'])} | {verdict} |")
            if r["note"]:
                notes.append(f"{dataset_name(*key)}, {pair}: {r['note']}")
    add("")
    add("Mean difference: first-named learner minus second, over runs and bins, in percent.")
    comparisons = sum(len(by_pair) for by_pair in anova.values())
    texts = [n.split(": ", 1)[1] for n in notes]
    for note in notes:
        text = note.split(": ", 1)[1]
        if texts.count(text) == comparisons:  # the same for every comparison: once
            if note is notes[0]:
                add("")
                add(f"Note, every comparison: {text}.")
            continue
        add("")
        add(f"Note: {note}.")
    add("")
    summary = f"Both p < {ALPHA} in {both} of {total} comparisons"
    if missed and len(missed) <= 12:
        summary += f"; not in: {'; '.join(missed)}"
    add(summary + ".")
    return L


def fmt_p(p):
    if p != p:
        return "n/a"
    if p == 0:
        return "< 1e-300"
    if p < 1e-4:
        return f"{p:.2e}"
    return f"{p:.4f}"


def fmt_num(x, digits=3):
    if x != x:
        return "n/a"
    if math.isinf(x):
        return "+inf" if x > 0 else "-inf"
    return f"{x:.{digits}f}"


def pct(x):
    return f"{100.0 * x:.2f}"


def _atomic_write(path, text):
    tmp = path + ".tmp"
    with open(tmp, "w", encoding="utf-8") as f:
        f.write(text)
    os.replace(tmp, path)


def write_table1(path, manifest, t1, paper):
    """table1.md: Table 1 (table1()) in percent, beside the paper's legible values."""
    def cell(ours, theirs):
        return "" if theirs is None else f"{theirs:.1f} ({ours - theirs:+.1f})"

    out = ["# Table 1: mean reward and mean standard deviation of reward, in percent", "",
           f"Mean over {manifest['runs']} runs of each run's mean reward (r) and of each run's sample standard "
           f"deviation of reward (sd), per window; {manifest['trials']} trials per run, scalar "
           f"{manifest['scalar']}, seed {manifest['seed']}.",
           "`sd` is the protocol's measure (docs/ALGORITHM.md): the mean over runs of each run's standard",
           "deviation of reward. `between` is the standard deviation across runs of the runs' mean reward.",
           "Where the paper's Table 1 has a legible value it is shown as `paper (ours - paper)`, the r against our r",
           "and the sd against our `between`, which the paper's sd values match (our within-run sd is several",
           "times larger than any sd the paper reports; see docs/REPLICATION.md)."]
    for (arm, shape), by_learner in t1.items():
        out += ["", f"## {arm} {shape}", ""]
        out.append("| learner |" + "".join(f" {WINDOW_NAMES[w]} r | sd | between | paper r | paper sd |"
                                           for w in WINDOWS))
        out.append("|---|" + "---:|---:|---:|---:|---:|" * len(WINDOWS))
        for l in by_learner:
            line = f"| {l} |"
            for w in WINDOWS:
                r, sd, between = by_learner[l][w]
                between = 0.0 if between != between else between  # one run: no spread
                p_r, p_sd = paper.get((arm, shape, l, w), (None, None))
                line += (f" {100 * r:.1f} | {100 * sd:.1f} | {100 * between:.1f} | {cell(100 * r, p_r)} | "
                         f"{cell(100 * between, p_sd)} |")
            out.append(line)
    _atomic_write(path, "\n".join(out) + "\n")


def write_stats(path, manifest, runs_data, t1, results, curve_check, runs, anova=None, run_curve_check=None):
    L = []
    add = L.append
    add("# Statistics of the replication")
    add("")
    add(f"Runs R = {manifest['runs']}, trials T = {manifest['trials']}, scalar {manifest['scalar']}, "
        f"seed {manifest['seed']}. Data sets: {', '.join(dataset_name(*k) for k in runs_data)}.")
    T = manifest["trials"]
    add("Windows: " + "; ".join(f"{WINDOW_NAMES[w]} = trials {window_bounds(w, T)[0]}..{window_bounds(w, T)[1] - 1}"
                                for w in WINDOWS) + ".")
    add("")
    add(f"Tests (alpha = {ALPHA}, see report.py's header for the method): paired two-sided t-tests "
        f"(scipy.stats.ttest_rel, d.f. = R - 1 = {runs - 1}) of each run's mean reward, S*RL minus "
        "REINFORCE; Quade test among SSRL, SURL, SNRL (blocks = runs, F with d.f. "
        f"(2, {2 * (runs - 1)})) and Conover's t-based post-hoc comparisons (d.f. {2 * (runs - 1)}, "
        "unadjusted, protected by the Quade test). Means are in percent; t > 0 means the first-named "
        "learner is ahead.")
    if curve_check is not None:
        add("")
        add(f"Input cross-checks passed: curves.csv's _ma100 columns match their trailing 100-trial means "
            f"(max |difference| {curve_check[0]:.1e}); curves.csv's window means match runs.csv's "
            f"(max |difference| {curve_check[1]:.1e}).")
    if run_curve_check is not None:
        add("")
        add(f"run_curves.csv's bins average to runs.csv's entire-run means (max |difference| "
            f"{run_curve_check[0]:.1e}) and, over runs, to curves.csv's means over the same trials (max |difference| "
            f"{run_curve_check[1]:.1e}).")
    if runs < 2:
        add("")
        add(f"**Note: only {runs} run(s): no test has residual degrees of freedom; every test and verdict "
            "below is `untestable`.**")

    add("")
    add("## Verdicts")
    add("")
    add("H1: each S*RL learner beats its REINFORCE SUN counterpart (paired t, p < 0.001, S*RL ahead, on "
        "the entire run and on the last 1k of the run). H2: SSRL > SURL > SNRL in the long run (Quade "
        "p < 0.001 and post-hoc SSRL > SURL and SURL > SNRL significant; judged on the last 1k of the run, "
        "the entire run shown beside it).")
    first = next(iter(results.values()))
    pairs, quade = first["pairs"], first["quade_tested"]
    learners = tuple(next(iter(runs_data.values())))
    if pairs != H1_PAIRS or not quade:
        add("")
        add(f"This folder's learners are {', '.join(learner_name(l) for l in learners)}: "
            + ("H1 is tested for " + ", ".join(f"{learner_name(a)} vs {learner_name(b)}" for a, b in pairs)
               if pairs else "H1 is not tested (it needs an S*RL learner with its REINFORCE counterpart)")
            + "; " + ("H2 is tested." if quade else "H2 is not tested (it needs SSRL, SURL and SNRL)."))
    if pairs or quade:
        add("")
        columns = [f"H1 {learner_name(a)} > {short_name(b)}" for a, b in pairs] + (["H1"] if pairs else []) + \
            (["H2 last 1k of run", "H2 entire run"] if quade else [])
        add("| data set | " + " | ".join(columns) + " |")
        add("|---|" + "---|" * len(columns))
        for key, r in results.items():
            cells = [r["h1"][p] for p in pairs] + ([r["h1"]["all"]] if pairs else []) + \
                ([r["h2"]["post"][0], r["h2"]["entire"][0]] if quade else [])
            add(f"| {dataset_name(*key)} | " + " | ".join(cells) + " |")

    for key, r in results.items():
        d = runs_data[key]
        add("")
        add(f"## {dataset_name(*key)}")
        add("")
        add("Per learner and window (Table 1, as in table1.md): mean over runs of the run's mean reward, its "
            "sample sd across runs, and the mean over runs of the run's within-window sd (Table 1's sd); percent.")
        add("")
        add("| learner | " + " | ".join(f"{WINDOW_NAMES[w]} mean | sd across runs | mean sd" for w in WINDOWS) + " |")
        add("|---|" + "---:|---:|---:|" * len(WINDOWS))
        for l in d:
            cells = []
            for w in WINDOWS:
                mean, mean_sd, between = t1[key][l][w]
                cells += [pct(mean), fmt_num(100.0 * between, 2), pct(mean_sd)]
            add(f"| {learner_name(l)} | " + " | ".join(cells) + " |")

        if r["pairs"]:
            _ttest_lines(add, key, d, r)
        if r["quade_tested"]:
            _quade_lines(add, d, r)
    L += anova_lines(anova, T)
    add("")
    _atomic_write(path, "\n".join(L))


def _ttest_lines(add, key, d, r):
    """stats.md: a data set's paired t-tests of the H1 pairs it has."""
    add("")
    add("### Paired t-tests, S*RL vs REINFORCE SUN")
    add("")
    add("| pair | window | S*RL mean | REINFORCE mean | mean difference | t | d.f. | p | result |")
    add("|---|---|---:|---:|---:|---:|---:|---:|---|")
    notes = []
    for a, b in r["pairs"]:
        for w in WINDOWS:
            res = r["ttests"][(a, b, w)]
            judged = "" if w in H1_WINDOWS else " (not judged)"
            add(f"| {learner_name(a)} vs {learner_name(b)} | {WINDOW_NAMES[w]} | "
                f"{pct(d[a]['mean'][w].mean())} | {pct(d[b]['mean'][w].mean())} | "
                f"{100.0 * res['mean_diff']:+.2f} | {fmt_num(res['t'])} | {res['df']} | {fmt_p(res['p'])} | "
                f"{res['verdict']}{judged} |")
            if res["note"]:
                notes.append(f"{learner_name(a)} vs {learner_name(b)}, {WINDOW_NAMES[w]}: {res['note']}")
    for n in notes:
        add("")
        add(f"Note: {n}.")
    add("")
    add("H1 per pair (entire run and last 1k of run): " +
        "; ".join(f"{learner_name(a)} > {learner_name(b)}: **{r['h1'][(a, b)]}**" for a, b in r["pairs"]) +
        f". H1 for {dataset_name(*key)}: **{r['h1']['all']}**.")


def _quade_lines(add, d, r):
    """stats.md: a data set's Quade test and post-hoc comparisons of SSRL, SURL and SNRL."""
    add("")
    add("### Quade test, SSRL vs SURL vs SNRL")
    add("")
    add("| window | SSRL mean | SURL mean | SNRL mean | S (SSRL, SURL, SNRL) | F | d.f. | p |")
    add("|---|---:|---:|---:|---|---:|---|---:|")
    notes = []
    for w in WINDOWS:
        q = r["quade"][w]
        S = ", ".join(fmt_num(float(s), 1) for s in q["S"])
        add(f"| {WINDOW_NAMES[w]} | " + " | ".join(pct(d[l]["mean"][w].mean()) for l in QUADE_LEARNERS) +
            f" | {S} | {fmt_num(q['F'])} | ({q['df1']}, {q['df2']}) | {fmt_p(q['p'])} |")
        if q["note"]:
            notes.append(f"{WINDOW_NAMES[w]}: {q['note']}")
    for n in notes:
        add("")
        add(f"Note: {n}.")
    add("")
    add("Post-hoc comparisons (Conover, t-based):")
    add("")
    add("| window | pair | S_i - S_j | t | d.f. | p | significant (p < 0.001) |")
    add("|---|---|---:|---:|---:|---:|---|")
    for w in WINDOWS:
        q = r["quade"][w]
        for (i, j) in H2_ORDERED:
            ph = r["posthoc"][w][(i, j)]
            sig = "n/a" if ph["p"] != ph["p"] else ("yes" if ph["p"] < ALPHA else "no")
            diff = float(q["S"][i] - q["S"][j]) if q["b"] >= 2 else float("nan")
            add(f"| {WINDOW_NAMES[w]} | {learner_name(QUADE_LEARNERS[i])} vs "
                f"{learner_name(QUADE_LEARNERS[j])} | {fmt_num(diff, 1)} | {fmt_num(ph['t'])} | {ph['df']} | "
                f"{fmt_p(ph['p'])} | {sig} |")
    add("")
    add("H2 (SSRL > SURL > SNRL): " +
        "; ".join(f"{WINDOW_NAMES[w]}: **{r['h2'][w][0]}** ({r['h2'][w][1]})" for w in ("post", "entire")) +
        f"; for information, {WINDOW_NAMES['pre']}: {r['h2']['pre'][0]} ({r['h2']['pre'][1]}).")


def _save(fig, path):
    tmp = path + ".tmp.png"
    fig.savefig(tmp, dpi=120)
    os.replace(tmp, path)


def figure1(path, key, curve, runs, trials):
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(8, 5))
    x = np.arange(trials)
    learners = tuple(curve["ma100"])
    colour = colours(learners)
    for l in figure1_order(learners):
        ax.plot(x, curve["ma100"][l], color=colour[l], lw=1.1, label=learner_name(l))
    ax.axvline(trials // 2, color="0.35", ls="--", lw=1.0, label=f"change (trial {trials // 2})")
    ax.set_xlim(0, trials - 1)
    ax.set_xlabel("trial")
    ax.set_ylabel(f"reward, mean over {runs} run{'s' if runs != 1 else ''}")
    ax.set_title(f"{dataset_name(*key)}: average reward per trial "
                 "(trailing 100-trial moving average)", fontsize=11)
    ax.grid(True, alpha=0.3)
    # below the axes, so no curve is hidden whatever the data
    ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.11), fontsize=8.5, ncol=4, frameon=False)
    fig.subplots_adjust(left=0.09, right=0.98, top=0.93, bottom=0.22)
    _save(fig, path)
    plt.close(fig)


def figure2(path, key, d, runs):
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(8, 5))
    data, positions, colours_, labels = [], [], [], []
    for w_index, w in enumerate(WINDOWS):
        for l_index, l in enumerate(("ssrl", "reinforce-s")):
            data.append(d[l]["mean"][w])
            positions.append(3 * w_index + l_index + 1)
            colours_.append(COLOURS[l])
            labels.append(short_name(l))
    bp = ax.boxplot(data, positions=positions, widths=0.7, patch_artist=True, showfliers=True,
                    medianprops={"color": "black"}, flierprops={"marker": "o", "markersize": 4})
    for patch, median, c, l in zip(bp["boxes"], bp["medians"], colours_, labels):
        patch.set_facecolor(c)
        median.set_color("white" if l == "SSRL" else "black")  # visible on the dark box too
        median.set_linewidth(1.6)
    ax.set_xticks(positions)
    ax.set_xticklabels(labels)
    for w_index, w in enumerate(WINDOWS):
        ax.text(3 * w_index + 1.5, -0.09, WINDOW_NAMES[w], transform=ax.get_xaxis_transform(),
                ha="center", va="top", fontsize=10)
    for sep in (3, 6):
        ax.axvline(sep, color="0.8", lw=0.8)
    ax.set_xlim(0, 9)
    ax.set_ylabel("run's mean reward")
    ax.set_title(f"{dataset_name(*key)}: SSRL vs REINFORCE S (R-S), mean reward per run, "
                 f"{runs} run{'s' if runs != 1 else ''}\n(box: quartiles and median; whiskers: 1.5 IQR; "
                 "circles: outliers)", fontsize=10)
    ax.grid(True, axis="y", alpha=0.3)
    fig.subplots_adjust(bottom=0.16, left=0.1, right=0.97, top=0.89)
    _save(fig, path)
    plt.close(fig)


def main(argv=None):
    parser = argparse.ArgumentParser(
        description="Table 1 (table1.md), statistics (stats.md) and figures for an `srl replicate` output folder.")
    parser.add_argument("dir", metavar="DIR", help="folder with manifest.json, runs.csv, curves.csv, run_curves.csv")
    parser.add_argument("--no-figures", action="store_true",
                        help="write table1.md and stats.md only (curves.csv and run_curves.csv still checked)")
    parser.add_argument("--only-stats", action="store_true",
                        help="write table1.md and stats.md only, from manifest.json and runs.csv (curves.csv and "
                             "run_curves.csv not read: no randomized ANOVA)")
    args = parser.parse_args(argv)
    folder = args.dir
    try:
        if not os.path.isdir(folder):
            raise InputError(f"{folder}: not a folder")
        manifest = load_manifest(os.path.join(folder, "manifest.json"))
        runs, trials, learners = manifest["runs"], manifest["trials"], manifest["learners"]
        runs_data = load_runs(os.path.join(folder, "runs.csv"), runs, learners)
        curves, curve_check = None, None
        run_curves, run_curve_check = None, None
        if not args.only_stats:
            curves_path = os.path.join(folder, "curves.csv")
            curves = load_curves(curves_path, trials, runs_data.keys(), learners)
            curve_check = check_curves(curves_path, curves, runs_data, trials)
            run_curves_path = os.path.join(folder, "run_curves.csv")
            run_curves = load_run_curves(run_curves_path, runs, trials, list(runs_data.keys()), learners)
            run_curve_check = check_run_curves(run_curves_path, run_curves, runs_data, curves, trials)
    except InputError as e:
        print(f"report.py: error: {e}", file=sys.stderr)
        return 2
    try:
        paper = load_paper_table1()
    except (OSError, ValueError) as e:
        print(f"report.py: error: the paper's Table 1: {e}", file=sys.stderr)
        return 2
    t1 = table1(runs_data)
    table1_path = os.path.join(folder, "table1.md")
    write_table1(table1_path, manifest, t1, paper)
    results = analyse(runs_data)
    stats_path = os.path.join(folder, "stats.md")
    anova = analyse_anova(run_curves) if run_curves is not None else None
    write_stats(stats_path, manifest, runs_data, t1, results, curve_check, runs, anova, run_curve_check)
    written = [table1_path, stats_path]
    if curves is not None and not args.no_figures:
        import matplotlib
        matplotlib.use("Agg")
        for key in runs_data:
            p1 = os.path.join(folder, f"figure1-{key[0]}-{key[1]}.png")
            figure1(p1, key, curves[key], runs, trials)
            written.append(p1)
            if "ssrl" in learners and "reinforce-s" in learners:  # Figure 2 is SSRL vs REINFORCE S
                p2 = os.path.join(folder, f"figure2-{key[0]}-{key[1]}.png")
                figure2(p2, key, runs_data[key], runs)
                written.append(p2)
    for p in written:
        print(f"report.py: wrote {p}")
    return 0


def run_main(main_function, name):
    """Exits with main_function()'s status; an OSError (a full disk, a read-only folder) is one line naming
    the file, exit status 1, no traceback."""
    try:
        sys.exit(main_function())
    except OSError as e:
        where = e.filename2 or e.filename or "?"  # filename2: the target of a rename
        print(f"{name}: error: {where}: {e.strerror or e}", file=sys.stderr)
        sys.exit(1)


if __name__ == "__main__":
    run_main(main, "report.py")
