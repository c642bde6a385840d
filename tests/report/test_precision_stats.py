#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""The precision study's statistics (host/experiment/precision.py) on known answers.

- holm(): hand-derived adjusted p-values, NaN left out of m, the cap at 1, and on random
  p-values the equivalence with Holm's step-down rejection rule (reject H_(1..i) while
  p_(j) <= alpha / (m - j + 1)) at several alphas;
- within_test(): a hand-computed t (mean 0.6, sd sqrt(0.05), n 5: t = -4 exactly) and p against
  scipy's one-sample t-test, the degenerate cases;
- smallest_within(): the smallest format from which every wider one holds;
- analyse() and overall() on a synthetic study whose answers are known by construction.
Exit status 0 when every check passes.
"""
import math
import os
import sys

sys.dont_write_bytecode = True
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "host", "experiment"))
import numpy as np  # noqa: E402
from scipy import stats  # noqa: E402

import precision  # noqa: E402

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "replicate"))
import check_replicate as harness  # noqa: E402  (its check and the counts)

check = harness.check


def close(a, b, tol=1e-12):
    return abs(a - b) <= tol


def test_holm():
    adj = precision.holm([0.01, 0.04, 0.03, 0.005])
    # sorted 0.005, 0.01, 0.03, 0.04 -> 4 x 0.005, 3 x 0.01, 2 x 0.03, max(0.06, 1 x 0.04)
    check(np.allclose(adj, [0.03, 0.06, 0.06, 0.02], rtol=0, atol=1e-15), f"holm hand values: {adj}")
    adj = precision.holm([float("nan"), 0.01, 0.02])
    check(math.isnan(adj[0]) and np.allclose(adj[1:], [0.02, 0.02], rtol=0, atol=1e-15),
          f"holm leaves NaN out of m: {adj}")
    check(np.array_equal(precision.holm([0.5, 0.6]), [1.0, 1.0]), "holm caps at 1")
    check(precision.holm([]).size == 0, "holm of nothing")
    rng = np.random.default_rng(1979)
    agree = True
    for _ in range(300):
        m = int(rng.integers(1, 30))
        p = rng.uniform(0, 0.2, m) ** 2
        adj = precision.holm(p)
        for alpha in (0.001, 0.01, 0.05, 0.1):
            order = np.argsort(p, kind="stable")
            rejected = np.zeros(m, dtype=bool)
            for j, i in enumerate(order):
                if p[i] <= alpha / (m - j):
                    rejected[i] = True
                else:
                    break
            # adjusted p <= alpha exactly when the step-down procedure rejects at alpha
            if not np.array_equal(adj <= alpha, rejected):
                agree = False
    check(agree, "holm adjusted p <= alpha is Holm's step-down rejection, on 300 random families")


def test_within():
    lost = [0.5, 0.7, 0.3, 0.9, 0.6]
    r = precision.within_test(lost)
    check(close(r["t"], -4.0), f"within t = -4: {r['t']}")
    ref = stats.ttest_1samp(lost, 1.0, alternative="less")
    check(close(r["p"], float(ref.pvalue), 1e-12), f"within p {r['p']} vs scipy {ref.pvalue}")
    check(close(r["p"], float(stats.t.cdf(-4.0, 4)), 1e-15), "within p is the lower tail of t(4)")
    check(precision.within_test([0.5] * 5)["p"] == 0.0, "every run loses 0.5 pp: within, p 0")
    check(precision.within_test([1.5] * 5)["p"] == 1.0, "every run loses 1.5 pp: p 1")
    check(precision.within_test([-3.0] * 5)["p"] == 0.0, "a gain counts as within")
    check(math.isnan(precision.within_test([0.1])["p"]), "one run: untestable")
    lo, hi = precision.ci95(lost)
    half = stats.t.ppf(0.975, 4) * math.sqrt(0.05) / math.sqrt(5)
    check(close(lo, 0.6 - half, 1e-12) and close(hi, 0.6 + half, 1e-12), "95% interval")


def test_smallest():
    bits = [8, 9, 10, 11]
    check(precision.smallest_within(bits, {8: False, 9: True, 10: False, 11: True}) == 11, "a gap: 11")
    check(precision.smallest_within(bits, {b: True for b in bits}) == 8, "all: 8")
    check(precision.smallest_within(bits, {8: True, 9: True, 10: True, 11: False}) is None, "widest fails: none")


def synthetic(runs=50):
    """Two data sets; per learner: 8 bits loses 3 pp, 10 bits 0.5 pp (noisy), 12 bits nothing.
    On the second data set 10 bits loses 2 pp, so its answer is 12 and the overall answer 12."""
    rng = np.random.default_rng(7)
    data = {}
    for d, key in enumerate((("puma", "3x3"), ("stanford", "6x6"))):
        by_learner = {}
        for learner in precision.LEARNERS:
            ref = {w: rng.uniform(0.7, 0.9, runs) for w in precision.WINDOWS}
            cells = {"double": {"mean": ref}}
            loss10 = 0.005 if d == 0 else 0.02
            cells[8] = {"mean": {w: ref[w] - 0.03 + rng.normal(0, 0.002, runs) for w in precision.WINDOWS}}
            cells[10] = {"mean": {w: ref[w] - loss10 + rng.normal(0, 0.005, runs) for w in precision.WINDOWS}}
            cells[12] = {"mean": {w: ref[w].copy() for w in precision.WINDOWS}}
            by_learner[learner] = cells
        data[key] = by_learner
    return data


def test_analyse():
    bits = [8, 10, 12]
    data = synthetic()
    results = precision.analyse(data, bits)
    datasets = list(data)
    for learner in precision.LEARNERS:
        a = results[("puma", "3x3", learner)]
        b = results[("stanford", "6x6", learner)]
        check(a["answer"] == 10 and a["estimate"] == 10, f"{learner} data set 1: 10 bits ({a['answer']})")
        check(b["answer"] == 12 and b["estimate"] == 12, f"{learner} data set 2: 12 bits ({b['answer']})")
        check(precision.overall(results, datasets, learner) == (12, 12), f"{learner} overall 12")
        c = a["cells"][(8, "entire")]
        check(abs(c["lost"] - 3.0) < 0.1 and c["p_holm"] < 1e-6 and not c["within"], f"{learner} 8 bits loses 3 pp")
        c = a["cells"][(12, "post")]
        check(c["lost"] == 0.0 and c["p"] == 1.0 and c["within"], f"{learner} 12 bits: no loss, within")
        # Holm within the family: every adjusted p at least the raw one
        cells = a["cells"].values()
        check(all(x["p_holm"] >= x["p"] - 1e-15 and x["within_p_holm"] >= x["within_p"] - 1e-15 for x in cells),
              f"{learner}: adjusted >= raw")
    check(precision.bits_text(None, bits) == "> 12", "none is shown as > the widest")


def main():
    test_holm()
    test_within()
    test_smallest()
    test_analyse()
    print(f"test_precision_stats: {harness.passed} passed, {harness.failed} failed")
    return 0 if harness.failed == 0 else 1


if __name__ == "__main__":
    sys.exit(main())
