#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""Self-checking tests of the randomized ANOVA in host/experiment/report.py (CTest: report:randomized_anova).

Run: /usr/bin/python3 tests/report/test_anova.py     (prints 'N passed, M failed'; exit 1 on failure)

Independent truth used:
- Two 3-run examples derived by hand below: the F ratios from the sums of squares, the p-values
  by listing the 8 relabelings.
- A textbook repeated-measures ANOVA written out here (learner x run x bin, every marginal mean
  and interaction sum of squares of the three-way table) with the F distribution's p from scipy,
  and a brute-force randomization that swaps the curves themselves and recomputes it.
- scipy's paired t-test: the learner main effect's F is t^2 on the runs' mean differences.
- SplitMix64's published first output for seed 0, and the algorithm in plain Python integers.
- Known answers: two learners with the same distribution give uniform p-values (200 simulated
  data sets, Kolmogorov-Smirnov against U(0, 1), rejection rate at 0.05); a shift gives the
  smallest p; curves crossing with equal means give a small interaction p and a large main-effect p;
  on normal data the randomization p agrees with the F test's p within the Monte Carlo error.
"""

import math
import os
import sys

import numpy as np
from scipy import stats

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.normpath(os.path.join(HERE, "..", "..", "host", "experiment")))
sys.dont_write_bytecode = True  # leave no __pycache__ in the source tree
import checks  # noqa: E402  (this folder: the runner)
import report  # noqa: E402

CHECKS = []


def check(fn):
    CHECKS.append(fn)
    return fn


def textbook_anova(Y):
    """Repeated-measures ANOVA of Y[learner, run, bin] (2 x n x m), from the three-way table's means.

    Returns (F_learner, p_learner, F_interaction, p_interaction), p from the F distribution."""
    _, n, m = Y.shape
    g = Y.mean()
    A, K, T = Y.mean(axis=(1, 2)), Y.mean(axis=(0, 2)), Y.mean(axis=(0, 1))
    AK, AT, KT = Y.mean(axis=2), Y.mean(axis=1), Y.mean(axis=0)
    ss_a = n * m * ((A - g) ** 2).sum()
    ss_ak = m * ((AK - A[:, None] - K[None, :] + g) ** 2).sum()
    ss_at = n * ((AT - A[:, None] - T[None, :] + g) ** 2).sum()
    resid = (Y - AK[:, :, None] - AT[:, None, :] - KT[None, :, :]
             + A[:, None, None] + K[None, :, None] + T[None, None, :] - g)
    ss_akt = (resid ** 2).sum()
    f_a = ss_a / (ss_ak / (n - 1))
    f_at = (ss_at / (m - 1)) / (ss_akt / ((m - 1) * (n - 1)))
    return f_a, float(stats.f.sf(f_a, 1, n - 1)), f_at, float(stats.f.sf(f_at, m - 1, (m - 1) * (n - 1)))


def brute_force_p(a, b, signs, exact):
    """The randomization p by swapping the two learners' curves in the runs where the sign is -1
    and recomputing textbook_anova, one relabeling at a time."""
    f_a0, _, f_at0, _ = textbook_anova(np.stack([a, b]))
    count_a = count_at = 0
    for s in signs:
        swap = s < 0
        x, y = a.copy(), b.copy()
        x[swap], y[swap] = b[swap], a[swap]
        f_a, _, f_at, _ = textbook_anova(np.stack([x, y]))
        count_a += f_a >= f_a0 * (1 - 1e-9)
        count_at += f_at >= f_at0 * (1 - 1e-9)
    if exact:
        return count_a / len(signs), count_at / len(signs)
    return (count_a + 1) / (len(signs) + 1), (count_at + 1) / (len(signs) + 1)


# --------------------------------------------------------------------------- by hand

@check
def hand_derived_three_runs():
    # D = a - b = [[2, 0], [1, 3], [0, 1]]: d = (1, 2, 1/2), dbar = 7/6,
    #   SS_L = 3 (7/6)^2 = 49/12, SS_LR = (1/6)^2 + (5/6)^2 + (2/3)^2 = 7/6, F = 2 (49/12) / (7/6) = 7.
    #   (s . d)^2 over s in {+-1}^3: 12.25, 2.25, 0.25, 6.25, each twice; observed 12.25 -> p = 2/8.
    # E = D - d = [[1, -1], [-1, 1], [-1/2, 1/2]], e = (-1/6, 1/6): SS_LT = 3 (2/36) = 1/6,
    #   SS_E = 2 (49 + 25 + 4) / 36 = 13/3, F = 2 (1/6) / (13/3) = 1/13.
    #   |s^T E|^2 = 2 (s1 - s2 - s3/2)^2: 0.5, 12.5, 4.5, 0.5, each twice; observed 0.5 -> p = 8/8.
    a = np.array([[2.0, 0.0], [1.0, 3.0], [0.0, 1.0]]) + 0.25
    b = np.full((3, 2), 0.25)
    r = report.randomized_anova(a, b)
    assert r["exact"] and r["permutations"] == 8, r
    assert math.isclose(r["F_main"], 7.0, rel_tol=1e-12) and r["df_main"] == (1, 2), r
    assert math.isclose(r["F_inter"], 1 / 13, rel_tol=1e-12) and r["df_inter"] == (1, 2), r
    assert r["p_main"] == 0.25 and r["p_inter"] == 1.0, r
    assert math.isclose(r["mean_diff"], 7 / 6, rel_tol=1e-12) and r["note"] == "", r


@check
def hand_derived_interaction_only():
    # D = [[1, -1], [1, -1], [0, 0]]: d = 0, no main effect at all (0 / 0: p = 1).
    # E = D, e = (2/3, -2/3): SS_LT = 3 (8/9) = 8/3, SS_E = 2 (1 + 1 + 4) / 9 = 4/3, F = 2 (8/3) / (4/3) = 4.
    # |s^T E|^2 = 2 (s1 + s2)^2: 8 for s1 = s2 (4 of 8), else 0; observed 8 -> p = 4/8.
    a = np.array([[1.0, -1.0], [1.0, -1.0], [0.0, 0.0]])
    r = report.randomized_anova(a, np.zeros((3, 2)))
    assert math.isnan(r["F_main"]) and r["p_main"] == 1.0 and "undefined" in r["note"], r
    assert math.isclose(r["F_inter"], 4.0, rel_tol=1e-12) and r["p_inter"] == 0.5, r


@check
def degenerate_inputs_give_notes_not_crashes():
    rng = np.random.default_rng(3)
    a = rng.integers(2, 8, (6, 5)) / 8.0  # eighths: a - 1/8 is exact
    r = report.randomized_anova(a, a)  # a learner against itself
    assert r["p_main"] == 1.0 and r["p_inter"] == 1.0, r
    assert math.isnan(r["F_main"]) and math.isnan(r["F_inter"]) and "undefined" in r["note"], r
    r = report.randomized_anova(a, a - 0.125)  # the same constant shift in every run and bin
    assert r["F_main"] == math.inf and "infinite" in r["note"], r
    assert r["p_main"] == 2 / 64 and r["p_inter"] == 1.0, r  # only s = +-1 reach it; no interaction
    r = report.randomized_anova(a[:1], a[:1] - 0.125)  # one run
    assert math.isnan(r["p_main"]) and math.isnan(r["p_inter"]) and "untestable" in r["note"], r
    r = report.randomized_anova(a[:, :1], a[:, :1] * 0.5)  # one bin
    assert r["p_main"] == r["p_main"] and math.isnan(r["p_inter"]) and "one bin" in r["note"], r


# --------------------------------------------------------------------------- against independent computations

@check
def f_ratios_match_the_textbook_anova_and_the_paired_t():
    rng = np.random.default_rng(11)
    for n, m in ((3, 2), (7, 13), (50, 200)):
        a = rng.uniform(0.3, 0.9, (n, m))
        b = a - rng.normal(0.01, 0.05, (n, m))
        r = report.randomized_anova(a, b)
        f_a, _, f_at, _ = textbook_anova(np.stack([a, b]))
        assert math.isclose(r["F_main"], f_a, rel_tol=1e-9), (n, m, r["F_main"], f_a)
        assert math.isclose(r["F_inter"], f_at, rel_tol=1e-9), (n, m, r["F_inter"], f_at)
        t = stats.ttest_rel(a.mean(axis=1), b.mean(axis=1)).statistic
        assert math.isclose(r["F_main"], t * t, rel_tol=1e-9), (r["F_main"], t)
        assert r["df_main"] == (1, n - 1) and r["df_inter"] == (m - 1, (m - 1) * (n - 1))


@check
def exact_p_matches_brute_force_relabeling():
    rng = np.random.default_rng(5)
    a = rng.uniform(0.4, 0.9, (5, 4))
    b = a + rng.normal(-0.05, 0.05, (5, 4))
    signs, exact = report.anova_relabelings(5)
    assert exact and signs.shape == (32, 5)
    assert len({tuple(s) for s in signs}) == 32, "every relabeling once"
    r = report.randomized_anova(a, b)
    p_a, p_at = brute_force_p(a, b, signs, True)
    assert r["p_main"] == p_a and r["p_inter"] == p_at, (r, p_a, p_at)


@check
def monte_carlo_p_matches_brute_force_relabeling():
    rng = np.random.default_rng(6)
    n, m = 16, 6
    a = rng.uniform(0.4, 0.9, (n, m))
    b = a + rng.normal(-0.01, 0.05, (n, m)) + 0.02 * np.sin(np.arange(m))
    signs, exact = report.anova_relabelings(n, permutations=400)
    assert not exact and signs.shape == (400, n)
    r = report.randomized_anova(a, b, signs, exact)
    p_a, p_at = brute_force_p(a, b, signs, False)
    assert r["permutations"] == 400
    assert math.isclose(r["p_main"], p_a, rel_tol=1e-12) and math.isclose(r["p_inter"], p_at, rel_tol=1e-12), \
        (r, p_a, p_at)


@check
def relabelings_come_from_splitmix64():
    def splitmix(seed, count):  # the published algorithm, in Python integers
        out, state = [], seed
        for _ in range(count):
            state = (state + 0x9E3779B97F4A7C15) % 2 ** 64
            z = state
            z = ((z ^ (z >> 30)) * 0xBF58476D1CE4E5B9) % 2 ** 64
            z = ((z ^ (z >> 27)) * 0x94D049BB133111EB) % 2 ** 64
            out.append(z ^ (z >> 31))
        return out
    assert splitmix(0, 1)[0] == 0xE220A8397B1DCDAF  # the published first output for seed 0
    assert [int(v) for v in report.splitmix64(np.arange(5, dtype=np.uint64), 0)] == splitmix(0, 5)
    n, N = 50, report.ANOVA_PERMUTATIONS
    signs, exact = report.anova_relabelings(n)
    assert not exact and signs.shape == (N, n) and set(np.unique(signs)) == {-1.0, 1.0}
    reference = splitmix(report.ANOVA_SEED, 3 * n)
    for i in range(3):
        for k in range(n):
            assert signs[i, k] == (-1.0 if reference[i * n + k] >> 63 else 1.0), (i, k)
    again, _ = report.anova_relabelings(n)
    assert np.array_equal(signs, again)
    assert abs(float(signs.mean())) < 0.01  # balanced


# --------------------------------------------------------------------------- known answers

def learning_curves(rng, n, m, shared, step=0.02):
    """n runs of a learning curve over m bins: the run's shared part (the data both learners see)
    plus the learner's own random walk, so every bin depends on the ones before it."""
    return shared + step * np.cumsum(rng.normal(0.0, 1.0, (n, m)), axis=1)


def shared_part(rng, n, m):
    rise = 0.5 * (1 - np.exp(-np.arange(m) / 5.0))
    return 0.3 + rng.normal(0.0, 0.05, (n, 1)) + rise[None, :] + 0.02 * np.cumsum(rng.normal(0, 1, (n, m)), axis=1)


@check
def identical_algorithms_give_uniform_p_values():
    # 200 data sets of two learners with the same distribution (20 runs x 20 bins, curves with
    # carryover, paired by run). Both p-values should be U(0, 1) (their resolution 1/10,000 aside).
    rng = np.random.default_rng(1998)
    n, m, datasets = 20, 20, 200
    signs = report.anova_relabelings(n)
    p = np.empty((datasets, 2))
    p_f = np.empty((datasets, 2))
    for i in range(datasets):
        shared = shared_part(rng, n, m)
        a, b = learning_curves(rng, n, m, shared), learning_curves(rng, n, m, shared)
        r = report.randomized_anova(a, b, *signs)
        p[i] = r["p_main"], r["p_inter"]
        _, pa, _, pi = textbook_anova(np.stack([a, b]))
        p_f[i] = pa, pi
    for j, name in enumerate(("learner", "interaction")):
        ks = stats.kstest(p[:, j], "uniform").pvalue
        rate = float((p[:, j] < 0.05).mean())
        assert ks > 0.01, (name, ks)
        # binomial(200, 0.05): mean 10, sd 3.1
        assert 0.01 <= rate <= 0.10, (name, rate)
    # The reason for the randomization (the cited paper's point): along such curves the parametric
    # interaction F test rejects far more often than it should; the main effect's F (a paired t
    # on the runs' means) does not suffer.
    assert float((p_f[:, 1] < 0.05).mean()) > 0.10, p_f[:, 1]
    assert stats.kstest(p_f[:, 1], "uniform").pvalue < 1e-4


@check
def shifted_curves_give_the_smallest_p():
    rng = np.random.default_rng(21)
    n, m = 50, 200
    shared = shared_part(rng, n, m)
    a = learning_curves(rng, n, m, shared, step=0.002) + 0.05  # the walk's sd reaches 0.03 at bin 200
    b = learning_curves(rng, n, m, shared, step=0.002)
    r = report.randomized_anova(a, b)
    assert r["p_main"] == 1 / (report.ANOVA_PERMUTATIONS + 1), r  # no relabeling comes close
    assert r["F_main"] > 100, r


@check
def crossing_curves_with_equal_means_give_interaction_not_main_effect():
    # a rises where b falls, by the same amount: mean difference 0 in every run by construction
    # (the noise of runs n/2.. mirrors that of runs 0..n/2), a strong learner x bin interaction.
    rng = np.random.default_rng(22)
    n, m = 50, 40
    slope = 0.002 * (np.arange(m) - (m - 1) / 2.0)
    noise = rng.normal(0.0, 0.02, (n // 2, m))
    noise = np.vstack([noise, -noise])
    base = 0.7 + rng.normal(0.0, 0.05, (n, 1))
    a = base + slope + noise
    b = base - slope
    r = report.randomized_anova(a, b)
    assert abs(r["mean_diff"]) < 1e-12 and r["F_main"] < 1e-20, r
    assert r["p_main"] > 0.5, r
    assert r["p_inter"] == 1 / (report.ANOVA_PERMUTATIONS + 1) and r["F_inter"] > 10, r


@check
def randomization_agrees_with_the_f_test_where_its_assumptions_hold():
    # Normal, independent errors with equal variances (sphericity holds): the F test is exact,
    # and the randomization p (9,999 relabelings) should agree with it within the Monte Carlo
    # error sqrt(p (1 - p) / 9,999), here allowed 4 standard errors plus 0.002 for the
    # randomization distribution's own departure from F at 50 runs.
    rng = np.random.default_rng(31)
    n, m = 50, 20
    signs = report.anova_relabelings(n)
    N = report.ANOVA_PERMUTATIONS
    z2 = []
    for _ in range(20):
        Y = rng.normal(0.0, 1.0, (2, n, m)) + rng.normal(0.0, 1.0, (1, n, 1)) + np.linspace(0, 1, m)
        Y[0] += rng.uniform(0.0, 0.15) + rng.uniform(0.0, 0.1) * np.sin(np.arange(m))
        r = report.randomized_anova(Y[0], Y[1], *signs)
        _, p_a, _, p_at = textbook_anova(Y)
        for ours, theirs in ((r["p_main"], p_a), (r["p_inter"], p_at)):
            se = math.sqrt(max(theirs * (1 - theirs), 1e-4) / N)
            assert abs(ours - theirs) <= 4 * se + 0.002, (ours, theirs, se)
            z2.append(((ours - theirs) / se) ** 2)
    assert float(np.mean(z2)) < 2.5, np.mean(z2)


def main():
    return checks.run(CHECKS)


if __name__ == "__main__":
    sys.exit(main())
