#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""The statistics of host/experiment/study.py against known answers (Debian's python3 with numpy and scipy).

Holm's adjustment on hand examples; the paired test on identical inputs (no effect) and on shifted
ones (a clear one); the Wilcoxon signed-rank p and the t interval against values derived by hand;
the ablation's contrasts on synthetic variants whose only effect is known; the hybrid study's
windows and the criterion that chooses the switch trial.
Usage: test_study.py
"""
import math
import os
import sys

sys.dont_write_bytecode = True
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "host", "experiment"))
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "replicate"))
import numpy as np  # noqa: E402

import check_replicate as harness  # noqa: E402  (its check and the counts)
import study  # noqa: E402

check = harness.check


def close(a, b, tol=1e-12):
    return abs(a - b) <= tol * max(1.0, abs(b))


def test_holm_by_hand():
    # sorted 0.005, 0.01, 0.03, 0.04 times 4, 3, 2, 1: 0.02, 0.03, 0.06, 0.04 -> running max 0.02, 0.03, 0.06, 0.06
    got = study.holm([0.01, 0.04, 0.03, 0.005])
    check(np.allclose(got, [0.03, 0.06, 0.06, 0.02], rtol=0, atol=1e-15), f"Holm of the hand example: {got}")
    # an untestable comparison is left out of the family: m = 2
    got = study.holm([0.01, float("nan"), 0.04])
    check(close(got[0], 0.02) and math.isnan(got[1]) and close(got[2], 0.04), f"Holm with a nan: {got}")
    # capped at 1, and monotone in the sorted order
    check(np.allclose(study.holm([0.5, 0.6]), [1.0, 1.0]), "Holm capped at 1")
    check(np.allclose(study.holm([0.2]), [0.2]), "a family of one is not adjusted")
    # ties keep their order and get the same adjusted value
    check(np.allclose(study.holm([0.01, 0.01, 0.5]), [0.03, 0.03, 0.5]), "Holm with tied p-values")


def test_identical_inputs_give_no_effect():
    rng = np.random.default_rng(1)
    b = rng.uniform(0.6, 0.9, 50)
    x = study.paired_test(b.copy(), b)
    check(x["mean_diff"] == 0 and x["p_t"] == 1.0 and x["p_w"] == 1.0, f"identical: {x}")
    check(x["ci_low"] == 0 and x["ci_high"] == 0, "identical: the interval is [0, 0]")
    study.adjust([x])
    check(x["sign"] == 0 and study.verdict(x, "a", "b") == "no significant difference", "identical: no verdict")


def test_shifted_inputs_give_a_clear_effect():
    rng = np.random.default_rng(2)
    b = rng.uniform(0.6, 0.9, 50)
    a = b + 0.05 + rng.normal(0, 0.01, 50)
    x = study.paired_test(a, b)
    check(x["p_t"] < 1e-20 and x["p_w"] < 1e-10, f"shifted: p {x['p_t']}, {x['p_w']}")
    check(x["ci_low"] < 0.05 < x["ci_high"] and x["ci_low"] > 0, "shifted: the interval holds the shift, not 0")
    family = [x] + [study.paired_test(b + rng.normal(0, 0.01, 50), b) for _ in range(9)]
    study.adjust(family)
    check(x["sign"] == 1 and x["p_t_holm"] <= 10 * x["p_t"], "shifted: significant after Holm over 10 tests")
    check(study.verdict(x, "a ahead", "b ahead") == "a ahead", "shifted: the verdict names the learner ahead")
    y = study.paired_test(b, a)
    study.adjust([y])
    check(y["sign"] == -1, "shifted the other way: significantly negative")


def test_wilcoxon_and_interval_by_hand():
    # all 5 differences positive: the exact two-sided p is 2 / 2^5
    check(close(study.wilcoxon_p([1.0, 2.0, 3.0, 4.0, 5.0]), 2 / 32, 1e-9), "Wilcoxon, 5 positive differences")
    check(close(study.wilcoxon_p(np.arange(1.0, 11.0)), 2 / 1024, 1e-9), "Wilcoxon, 10 positive differences")
    # d = 1, 2, 3: mean 2, sd 1; with 2 d.f. F(t) = 1/2 + t / (2 sqrt(2 + t^2)), so t(0.975, 2) = sqrt(2 0.95^2 /
    # (1 - 0.95^2)) (scipy's quantile agrees to 4e-11)
    low, high = study.ci95([1.0, 2.0, 3.0])
    half = math.sqrt(2 * 0.95 ** 2 / (1 - 0.95 ** 2)) / math.sqrt(3)
    check(close(low, 2 - half, 1e-9) and close(high, 2 + half, 1e-9), f"t interval: {low}, {high}")
    check(all(math.isnan(v) for v in study.ci95([1.0])), "one value: no interval")


def synthetic_variants(effect, noisy, runs=40, seed=3):
    """runs_data of one data set: the 24 variants, reward = base_k + effect(w, s, g) + noise, the noise a draw
    per run and setting of the terms in `noisy` only, so that the other terms have exactly no effect."""
    rng = np.random.default_rng(seed)
    base = rng.uniform(0.6, 0.9, runs)
    noise = {}
    d = {}
    for level, _ in study.LEVELS:
        for w in "y1":
            for s in "aq":
                for g in "y1":
                    which = (level,) + tuple(v for t, v in zip("wsg", (w, s, g)) if t in noisy)
                    m = {}
                    for win in ("entire", "pre", "post"):
                        if (which, win) not in noise:
                            noise[(which, win)] = rng.normal(0, 0.002, runs)
                        m[win] = base + effect(w, s, g) + noise[(which, win)]
                    d[study.variant(level, w, s, g)] = {"mean": m}
    return {("puma", "3x3"): d}


def test_ablation_finds_the_one_term_with_an_effect():
    with_, without, contexts = study.term_sets("u", "s")
    check(with_ == ["v-u-yay", "v-u-ya1", "v-u-1ay", "v-u-1a1"] and
          without == ["v-u-yqy", "v-u-yq1", "v-u-1qy", "v-u-1q1"], f"term (s) at unit level: {with_}, {without}")
    check(contexts == ["w=y, g=y", "w=y, g=1", "w=1, g=y", "w=1, g=1"], f"contexts: {contexts}")
    r = study.ablation_analysis(synthetic_variants(lambda w, s, g: 0.03 if s == "a" else 0.0, "s"))
    for window in study.ANSWER_WINDOWS:
        for _, level, tests in r["answer"][window]:
            check(tests["s"]["sign"] == 1 and close(tests["s"]["mean_diff"], 0.03, 0.05), f"{level}: (s) helps")
            check(tests["w"]["sign"] == 0 and tests["g"]["sign"] == 0, f"{level}: (w), (g) no effect")
            check(tests["advantage"]["sign"] == 1, f"{level}: S*RL ahead of REINFORCE")
            check(study.credit(tests) == "(s)", f"{level}: credit to (s): {study.credit(tests)}")
    # a term that works against S*RL is named as such
    r = study.ablation_analysis(synthetic_variants(lambda w, s, g: (0.03 if s == "a" else 0) - (0.01 if w == "y" else 0),
                                                   "ws"))
    tests = r["answer"]["entire"][0][2]
    check(study.credit(tests) == "(s); against: (w)", f"credit with a term against: {study.credit(tests)}")
    # no difference at all: no advantage to explain
    r = study.ablation_analysis(synthetic_variants(lambda w, s, g: 0.0, ""))
    tests = r["answer"]["entire"][0][2]
    check(study.credit(tests).startswith("no advantage to explain"), f"no effect: {study.credit(tests)}")
    detail = r["detail"][(("puma", "3x3"), "entire")]
    check(len(detail) == 36 and all(x[5]["family"] == 36 for x in detail), "36 context tests per table")


def test_hybrid_windows_and_criterion():
    check(study.hybrid_windows(20000) == {"first 2k": (0, 2000), "entire run": (0, 20000),
                                          "first 2k after change": (10000, 12000), "last 1k of run": (19000, 20000)},
          f"windows of 20,000 trials: {study.hybrid_windows(20000)}")
    check(study.hybrid_windows(400)["first 2k"] == (0, 200) and study.hybrid_windows(400)["last 1k of run"] == (200, 400),
          f"windows of 400 trials: {study.hybrid_windows(400)}")
    # bins of 100 over 400 trials; run k's mean over trials 0..199 is the mean of its first two bins
    curves = np.array([[0.1, 0.3, 0.5, 0.7], [0.2, 0.2, 0.2, 0.2]])
    check(np.allclose(study.window_means(curves, 400, 0, 200), [0.2, 0.2]), "window mean over whole bins")
    # the criterion picks the switch trial whose mean entire-run reward over data sets and hybrids is largest
    rng = np.random.default_rng(4)
    level = {0: 0.80, 100: 0.83, 300: 0.81}
    learners = ["ssrl", "surl", "snrl"] + [f"{h}@{s}" for s in level for h in ("hybrid-u2s", "hybrid-n2s")]
    base = rng.uniform(0.6, 0.9, (30, 4))
    run_curves = {}
    for key in (("puma", "3x3"), ("stanford", "6x6")):
        c = {l: base + rng.normal(0, 0.001, base.shape) for l in learners[:3]}
        for s, v in level.items():
            for h in ("hybrid-u2s", "hybrid-n2s"):
                c[f"{h}@{s}"] = base - base.mean() + v + rng.normal(0, 0.001, base.shape)
        run_curves[key] = {"curves": c}
    manifest = {"trials": 400, "default_switch_at": 300, "learners": tuple(learners)}
    r = study.hybrid_analysis(manifest, run_curves)
    check(r["best"] == 100 and r["switches"] == [0, 100, 300], f"criterion: best {r['best']} of {r['switches']}")
    check(all(x["sign"] == 1 for _, x in r["against"]), "the best is significantly ahead of the others")
    check(len(r["main"]["entire run"]) == 2 * 2 * 3, "6 pairs per data set at the default switch")


def main():
    for name, f in sorted(globals().items()):
        if name.startswith("test_") and callable(f):
            before = harness.failed
            f()
            print(("ok  " if harness.failed == before else "FAIL"), name[5:])
    print(f"{harness.passed} passed, {harness.failed} failed")
    return 1 if harness.failed or not harness.passed else 0


if __name__ == "__main__":
    sys.exit(main())
