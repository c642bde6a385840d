#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""The precision study's statistics, verdicts and figures, for an `srl study precision` folder.

Usage: /usr/bin/python3 host/experiment/precision.py DIR [--no-figures]

Reads DIR/manifest.json (config: runs, trials, seed, bits, margin), DIR/runs.csv and
DIR/splits.csv, and writes DIR/precision.md, DIR/precision.csv, DIR/answer.csv and (unless
--no-figures) DIR/precision-<window>.png. Needs Debian's numpy, scipy and matplotlib. The
t-test, the formatting and the file helpers are report.py's.

Method
------
Per-run statistic: the run's mean reward in a window (entire run, last 1k before the change,
last 1k of the run; report.py's windows). Run k of a learner in a format sees the same data,
the same initial weights (rounded to the format) and the same noise draws z as run k in
double, so the formats are compared with double as paired samples: the reward lost by run k
is L_k = 100 (r_double,k - r_format,k), in percentage points (pp); positive is a loss.

Two tests per (learner, data set, format, window), on the R values L_k:
- difference: report.paired_t(double, format), two-sided, t > 0 a loss; it says whether the
  format differs from double at all.
- within 1 pp (non-inferiority with margin DELTA = 1 pp): H0 mean L >= 1 against H1 mean L < 1,
  t = (mean L - 1) / (sd L / sqrt(R)), p = the lower tail of Student's t with R - 1 d.f. A gain
  of any size counts as within (the question is how many bits a learner needs). Degenerate:
  R < 2 untestable; sd L = 0: p = 0 if mean L < 1, else 1.

Multiplicity: Holm's step-down adjustment (Holm 1979) within each family, a family being one
test kind for one learner and one data set: its formats x 3 windows (27 tests at nine formats).
Each verdict below is a statement about one family, so its family-wise error rate is at most
ALPHA. Adjusted p: with the m testable p-values sorted, p_(1) <= ... <= p_(m),
adj_(i) = max over j <= i of min(1, (m - j + 1) p_(j)); untestable ones stay n/a.

Verdicts, at ALPHA = 0.05 (family-wise):
- a cell (learner, data set, format, window) is `within 1 pp` when its within test's adjusted p
  is below ALPHA;
- a format is within 1 pp for (learner, data set) when all three windows are;
- the answer for (learner, data set) is the smallest format B such that B and every wider
  format of the grid are within 1 pp ("none" if the widest is not); overall, per learner, the
  smallest B that is the answer's bound on every data set, i.e. the largest of the six answers
  (an intersection-union test: each data set's verdict at level ALPHA, so is the conjunction).
- beside it, the estimate alone: the smallest B from which every wider format's mean L is below
  1 pp in all three windows (no test).

Input checks (exit status 2, naming the file and line): the manifest's keys; runs.csv's header,
known arms, shapes and learners, formats double or a --bits value, runs 0..R-1, rewards in [0, 1],
every (data set, learner, format) complete; splits.csv's header and one row per data set,
learner and format.

Figures: precision-<window>.png, one panel per learner, the mean reward lost (pp) against the
total bits, one line per data set with its 95% confidence interval (t, R - 1 d.f.), the 1 pp
line dashed.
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

import report  # noqa: E402
from report import InputError, fmt_p, paired_t  # noqa: E402
from study import ci95, holm  # noqa: E402  (Holm's adjustment and the t interval, shared)

ALPHA = 0.05
DELTA = 1.0  # pp: the margin of "within 1 pp of double"
WINDOWS = report.WINDOWS
WINDOW_NAMES = report.WINDOW_NAMES
LEARNERS = report.LEARNERS
LEARNER_NAMES = report.LEARNER_NAMES
ARMS = report.ARMS
SHAPES = report.SHAPES
QUANTITIES = ("v", "w", "sigma", "eps")
RUNS_HEADER = (["arm", "shape", "learner", "bits", "run"] +
               [f"{k}_{w}" for w in WINDOWS for k in ("mean", "sd")] +
               [f"{p}_{q}" for p in ("max", "saturated", "rounded") for q in QUANTITIES] +
               ["eps_bounded", "sigma_zero", "sigmas"])
SPLITS_HEADER = (["arm", "shape", "learner"] + [f"max_{q}" for q in QUANTITIES] + ["margin", "bits"] +
                 [f"{k}_{q}" for q in QUANTITIES for k in ("int", "frac")])
PRECISION_HEADER = ["arm", "shape", "learner", "bits", "window", "runs", "double", "format", "lost_pp",
                    "sd_pp", "ci95_low", "ci95_high", "t", "p", "p_holm", "within_t", "within_p",
                    "within_p_holm", "within"]


# ----------------------------------------------------------------------------- statistics

def within_test(lost, delta=DELTA):
    """One-sided test of H0: mean(lost) >= delta against mean(lost) < delta. dict(t, df, p, note)."""
    lost = np.asarray(lost, dtype=float)
    n = lost.size
    if n < 2:
        return {"t": float("nan"), "df": n - 1, "p": float("nan"),
                "note": f"untestable: {n} run(s), a t-test needs at least 2"}
    mean = float(lost.mean())
    sd = float(lost.std(ddof=1))
    if sd == 0:
        below = mean < delta
        return {"t": -math.inf if below else (math.inf if mean > delta else float("nan")), "df": n - 1,
                "p": 0.0 if below else 1.0,
                "note": "degenerate: every run loses the same; p taken as " + ("0" if below else "1")}
    t = (mean - delta) / (sd / math.sqrt(n))
    return {"t": t, "df": n - 1, "p": float(stats.t.cdf(t, n - 1)), "note": ""}


def smallest_within(bits, ok):
    """The smallest b of `bits` (ascending) from which ok[b] holds for every wider format, or None."""
    answer = None
    for b in reversed(bits):
        if not ok[b]:
            break
        answer = b
    return answer


# ----------------------------------------------------------------------------- input

def load_manifest(path):
    try:
        with open(path, encoding="utf-8") as f:
            m = json.load(f)
    except FileNotFoundError:
        raise InputError(f"{path}: missing (expected the manifest written by `srl study precision`)")
    except json.JSONDecodeError as e:
        raise InputError(f"{path} line {e.lineno}: not valid JSON: {e.msg}")
    config = m.get("config") if isinstance(m, dict) else None
    if not isinstance(config, dict):
        raise InputError(f"{path}: no \"config\" object (not an `srl study precision` manifest)")
    for key in ("runs", "trials", "seed", "bits", "margin"):
        if key not in config:
            raise InputError(f"{path}: \"config\" has no \"{key}\"")
    for key in ("runs", "trials", "seed"):
        v = config[key]
        if not isinstance(v, int) or isinstance(v, bool) or v < 0:
            raise InputError(f"{path}: \"config\".\"{key}\" must be a non-negative integer, got {v!r}")
    if config["runs"] < 1 or config["trials"] < 2:
        raise InputError(f"{path}: \"config\" needs runs >= 1 and trials >= 2")
    bits = config["bits"]
    if (not isinstance(bits, list) or not bits or
            any(not isinstance(b, int) or isinstance(b, bool) or b < 1 for b in bits) or bits != sorted(set(bits))):
        raise InputError(f"{path}: \"config\".\"bits\" must be an ascending list of positive integers, got {bits!r}")
    if isinstance(config["margin"], bool) or not isinstance(config["margin"], (int, float)) or not config["margin"] > 0:
        raise InputError(f"{path}: \"config\".\"margin\" must be a positive number, got {config['margin']!r}")
    return config


def _row_key(path, line, row, formats):
    arm, shape, learner, bits = row[:4]
    if arm not in ARMS:
        raise InputError(f"{path} line {line}: arm {arm!r} is not one of {', '.join(ARMS)}")
    if shape not in SHAPES:
        raise InputError(f"{path} line {line}: shape {shape!r} is not one of {', '.join(SHAPES)}")
    if learner not in LEARNERS:
        raise InputError(f"{path} line {line}: learner {learner!r} is not one of {', '.join(LEARNERS)}")
    if bits != "double" and (not bits.isdigit() or int(bits) not in formats):
        raise InputError(f"{path} line {line}: bits {bits!r} is neither double nor one of the manifest's "
                         f"{', '.join(map(str, formats))}")
    return arm, shape, learner, ("double" if bits == "double" else int(bits))


def load_runs(path, config):
    """{(arm, shape): {learner: {format: {"mean": {w: array[R]}, "row": [dict per run]}}}}."""
    runs, formats = config["runs"], config["bits"]
    try:
        f = open(path, newline="", encoding="utf-8")
    except FileNotFoundError:
        raise InputError(f"{path}: missing (expected the per-run table written by `srl study precision`)")
    data = {}
    with f:
        reader = csv.reader(f)
        header = next(reader, None)
        report._check_header(path, header, RUNS_HEADER)
        for row in reader:
            line = reader.line_num
            if len(row) != len(RUNS_HEADER):
                raise InputError(f"{path} line {line}: {len(row)} fields, expected {len(RUNS_HEADER)}")
            arm, shape, learner, fmt = _row_key(path, line, row, formats)
            if not row[4].isdigit() or int(row[4]) >= runs:
                raise InputError(f"{path} line {line}: run {row[4]!r} is not one of 0..{runs - 1} (manifest.json)")
            cell = data.setdefault((arm, shape), {}).setdefault(learner, {}).setdefault(
                fmt, {"mean": {w: [] for w in WINDOWS}, "runs": [], "extra": []})
            run = int(row[4])
            if run != len(cell["runs"]):
                raise InputError(f"{path} line {line}: run {run} out of order or duplicated for "
                                 f"{arm},{shape},{learner},{row[3]} (expected run {len(cell['runs'])})")
            cell["runs"].append(run)
            for i, w in enumerate(WINDOWS):
                col = 5 + 2 * i
                cell["mean"][w].append(report._number(path, line, RUNS_HEADER[col], row[col], 0.0, 1.0))
            extra = {}
            for col in range(11, len(RUNS_HEADER)):
                extra[RUNS_HEADER[col]] = report._number(path, line, RUNS_HEADER[col], row[col], 0.0)
            cell["extra"].append(extra)
    if not data:
        raise InputError(f"{path} line 2: no data rows")
    for (arm, shape), by_learner in data.items():
        for learner in LEARNERS:
            for fmt in ["double"] + list(formats):
                cell = by_learner.get(learner, {}).get(fmt)
                got = 0 if cell is None else len(cell["runs"])
                if got != runs:
                    raise InputError(f"{path}: {arm},{shape} {learner} bits {fmt} has {got} runs, expected {runs} "
                                     "(manifest.json)")
                for w in WINDOWS:
                    cell["mean"][w] = np.array(cell["mean"][w])
    return dict(sorted(data.items(), key=lambda kv: report._order_key(*kv[0])))


def load_splits(path, config, datasets):
    """{(arm, shape, learner, bits): {"int": {q: i}, "frac": {q: f}, "max": {q: x}}}."""
    try:
        f = open(path, newline="", encoding="utf-8")
    except FileNotFoundError:
        raise InputError(f"{path}: missing (expected the formats written by `srl study precision`)")
    out = {}
    with f:
        reader = csv.reader(f)
        report._check_header(path, next(reader, None), SPLITS_HEADER)
        for row in reader:
            line = reader.line_num
            if len(row) != len(SPLITS_HEADER):
                raise InputError(f"{path} line {line}: {len(row)} fields, expected {len(SPLITS_HEADER)}")
            arm, shape, learner, _ = _row_key(path, line, row[:3] + ["double"], config["bits"])
            if not row[8].isdigit() or int(row[8]) not in config["bits"]:
                raise InputError(f"{path} line {line}: bits {row[8]!r} is not one of the manifest's")
            entry = {"max": {}, "int": {}, "frac": {}}
            for i, q in enumerate(QUANTITIES):
                entry["max"][q] = report._number(path, line, f"max_{q}", row[3 + i], 0.0)
                entry["int"][q] = int(report._number(path, line, f"int_{q}", row[9 + 2 * i], 0.0))
                entry["frac"][q] = int(report._number(path, line, f"frac_{q}", row[10 + 2 * i], 0.0))
            out[(arm, shape, learner, int(row[8]))] = entry
    for arm, shape in datasets:
        for learner in LEARNERS:
            for b in config["bits"]:
                if (arm, shape, learner, b) not in out:
                    raise InputError(f"{path}: no row for {arm},{shape} {learner} bits {b}")
    return out


# ----------------------------------------------------------------------------- analysis

def analyse(data, bits):
    """{(arm, shape, learner): {"cells": {(b, w): cell}, "answer": b|None, "estimate": b|None}}."""
    out = {}
    for (arm, shape), by_learner in data.items():
        for learner in LEARNERS:
            ref = by_learner[learner]["double"]["mean"]
            cells = {}
            for b in bits:
                for w in WINDOWS:
                    q = by_learner[learner][b]["mean"][w]
                    lost = 100.0 * (ref[w] - q)
                    diff = paired_t(ref[w], q)
                    within = within_test(lost)
                    lo, hi = ci95(lost)
                    cells[(b, w)] = {"runs": int(lost.size), "double": 100.0 * float(ref[w].mean()), "format": 100.0 * float(q.mean()),
                                     "lost": float(lost.mean()),
                                     "sd": float(lost.std(ddof=1)) if lost.size > 1 else float("nan"),
                                     "ci": (lo, hi), "t": diff["t"], "p": diff["p"],
                                     "within_t": within["t"], "within_p": within["p"]}
            keys = list(cells)
            for name, src in (("p_holm", "p"), ("within_p_holm", "within_p")):
                for k, adj in zip(keys, holm([cells[k][src] for k in keys])):
                    cells[k][name] = float(adj)
            for k in keys:
                cells[k]["within"] = cells[k]["within_p_holm"] < ALPHA
            ok = {b: all(cells[(b, w)]["within"] for w in WINDOWS) for b in bits}
            close = {b: all(cells[(b, w)]["lost"] < DELTA for w in WINDOWS) for b in bits}
            out[(arm, shape, learner)] = {"cells": cells, "answer": smallest_within(bits, ok),
                                          "estimate": smallest_within(bits, close)}
    return out


def overall(results, datasets, learner):
    """The largest of the per-data-set answers (None if any is None), for the test and the estimate."""
    def worst(key):
        values = [results[(a, s, learner)][key] for a, s in datasets]
        return None if any(v is None for v in values) else max(values)
    return worst("answer"), worst("estimate")


# ----------------------------------------------------------------------------- output

def bits_text(b, bits):
    return f"> {bits[-1]}" if b is None else str(b)


def write_precision_csv(path, results, bits):
    rows = [",".join(PRECISION_HEADER)]
    for (arm, shape, learner), r in results.items():
        for b in bits:
            for w in WINDOWS:
                c = r["cells"][(b, w)]
                vals = [arm, shape, learner, str(b), w, str(c["runs"]), f"{c['double']:.6f}", f"{c['format']:.6f}",
                        f"{c['lost']:.6f}", f"{c['sd']:.6f}", f"{c['ci'][0]:.6f}", f"{c['ci'][1]:.6f}",
                        f"{c['t']:.6g}", f"{c['p']:.6g}", f"{c['p_holm']:.6g}", f"{c['within_t']:.6g}",
                        f"{c['within_p']:.6g}", f"{c['within_p_holm']:.6g}", "yes" if c["within"] else "no"]
                rows.append(",".join(vals))
    report._atomic_write(path, "\n".join(rows) + "\n")


def write_answer_csv(path, results, datasets, bits):
    rows = ["learner,arm,shape,smallest_bits_tested,smallest_bits_estimate"]
    for learner in LEARNERS:
        for arm, shape in datasets:
            r = results[(arm, shape, learner)]
            rows.append(f"{learner},{arm},{shape},{bits_text(r['answer'], bits)},{bits_text(r['estimate'], bits)}")
        a, e = overall(results, datasets, learner)
        rows.append(f"{learner},all,all,{bits_text(a, bits)},{bits_text(e, bits)}")
    report._atomic_write(path, "\n".join(rows) + "\n")


def write_md(path, config, data, splits, results, datasets):
    bits = config["bits"]
    runs = config["runs"]
    L = []
    add = L.append
    add("# Precision: how many bits a stochastic synapse needs")
    add("")
    add(f"{runs} runs x {config['trials']} trials per data set, seed {config['seed']}; every learner in double "
        f"and with v, w, sigma and eps stored in fixed formats of {', '.join(map(str, bits))} total bits (the "
        f"integer bits of each quantity the fewest that hold {config['margin']:g} x the largest |value| of the "
        "double runs on that data set, the rest fraction bits; stochastic rounding, saturation). Reward lost = "
        "double - format, per run, in percentage points (pp), positive a loss. Method: docs/STUDIES.md, "
        "\"Precision\"; the formulas: host/experiment/precision.py.")
    if config.get("int_bits"):
        add("")
        add("Integer bits given instead of measured (--int-bits): " +
            ", ".join(f"{q} {i}" for q, i in config["int_bits"].items()) + ".")
    add("")
    add(f"Tests: per learner, data set, format and window, a paired t-test of the loss against 0 (two-sided) and "
        f"a one-sided paired t-test of `loss < {DELTA:g} pp` (within), each Holm-corrected within its family "
        f"(one learner and data set: {len(bits)} formats x {len(WINDOWS)} windows); `within 1 pp` at family-wise "
        f"alpha = {ALPHA}.")
    add("")
    add("## The answer: the smallest total bits within 1 pp of double")
    add("")
    add("The smallest format from which every wider format of the grid is shown within 1 pp of double in all three "
        "windows (Holm-corrected within test, alpha 0.05); in brackets the same judged on the mean loss alone. "
        f"`> {bits[-1]}`: not even the widest format.")
    add("")
    names = [report.dataset_name(a, s) for a, s in datasets]
    add("| learner | " + " | ".join(names) + " | all six |")
    add("|---|" + "---:|" * (len(names) + 1))
    for learner in LEARNERS:
        cells = []
        for a, s in datasets:
            r = results[(a, s, learner)]
            cells.append(f"{bits_text(r['answer'], bits)} ({bits_text(r['estimate'], bits)})")
        o = overall(results, datasets, learner)
        cells.append(f"**{bits_text(o[0], bits)}** ({bits_text(o[1], bits)})")
        add(f"| {LEARNER_NAMES[learner]} | " + " | ".join(cells) + " |")
    add("")
    add("## Reward lost against double (pp), per learner")
    add("")
    add("Mean over runs of double - format. `*`: the difference from 0 is significant (two-sided, Holm, alpha "
        "0.05); `!`: not shown within 1 pp (Holm, alpha 0.05).")
    for learner in LEARNERS:
        add("")
        add(f"### {LEARNER_NAMES[learner]}")
        for w in WINDOWS:
            add("")
            add(f"{WINDOW_NAMES[w]}:")
            add("")
            add("| data set | double r (%) | " + " | ".join(f"{b} bits" for b in bits) + " |")
            add("|---|---:|" + "---:|" * len(bits))
            for (a, s) in datasets:
                r = results[(a, s, learner)]
                line = f"| {report.dataset_name(a, s)} | {r['cells'][(bits[0], w)]['double']:.2f} |"
                for b in bits:
                    c = r["cells"][(b, w)]
                    mark = ("*" if c["p_holm"] < ALPHA else "") + ("" if c["within"] else "!")
                    line += f" {c['lost']:+.2f}{mark} |"
                add(line)
    add("")
    add("## SSRL in detail")
    add("")
    add("Per data set and format: the loss (pp) with its 95% confidence interval, and the Holm-adjusted p-values of "
        "the difference test and of the within test, per window.")
    for (a, s) in datasets:
        r = results[(a, s, "ssrl")]
        add("")
        add(f"### {report.dataset_name(a, s)}")
        add("")
        add("| bits | " + " | ".join(f"{WINDOW_NAMES[w]}: lost [95% CI] | p | p within" for w in WINDOWS) + " |")
        add("|---:|" + "---|---:|---:|" * len(WINDOWS))
        for b in bits:
            line = f"| {b} |"
            for w in WINDOWS:
                c = r["cells"][(b, w)]
                line += (f" {c['lost']:+.2f} [{c['ci'][0]:+.2f}, {c['ci'][1]:+.2f}] | {fmt_p(c['p_holm'])} | "
                         f"{fmt_p(c['within_p_holm'])} |")
            add(line)
    add("")
    add("## The formats: integer bits per quantity")
    add("")
    add("Integer bits i of v, w, sigma and eps (the format of B total bits is Q(i).(B - 1 - i)), from the largest "
        "|value| of the double runs (in brackets).")
    add("")
    add("| data set | learner | v | w | sigma | eps |")
    add("|---|---|---:|---:|---:|---:|")
    for (a, s) in datasets:
        for learner in LEARNERS:
            e = splits[(a, s, learner, bits[-1])]
            add(f"| {report.dataset_name(a, s)} | {LEARNER_NAMES[learner]} | " +
                " | ".join(f"{e['int'][q]} ({e['max'][q]:.3g})" for q in QUANTITIES) + " |")
    add("")
    add("## What the formats do to the learners")
    add("")
    add("Per learner and format, over every data set and run: the share of stored values that saturated, per "
        "quantity (percent of roundings), and the share of sigmas that are exactly 0 at the end of a run (noise "
        "switched off for good; double in the first column).")
    add("")
    add("| learner | quantity | double | " + " | ".join(f"{b} bits" for b in bits) + " |")
    add("|---|---|---:|" + "---:|" * len(bits))
    for learner in LEARNERS:
        for q in QUANTITIES + ("sigma = 0 at end",):
            line = f"| {LEARNER_NAMES[learner]} | {q} |"
            for fmt in ["double"] + list(bits):
                num = den = 0.0
                for (a, s) in datasets:
                    for x in data[(a, s)][learner][fmt]["extra"]:
                        if q in QUANTITIES:
                            num += x[f"saturated_{q}"]
                            den += x[f"rounded_{q}"]
                        else:
                            num += x["sigma_zero"]
                            den += x["sigmas"]
                line += " - |" if den == 0 else f" {100.0 * num / den:.3g} |"
            add(line)
    add("")
    report._atomic_write(path, "\n".join(L))


def figure(path, w, results, datasets, bits, runs):
    import matplotlib.pyplot as plt
    cols = 3
    rows = (len(LEARNERS) + cols - 1) // cols
    fig, axes = plt.subplots(rows, cols, figsize=(12, 3.6 * rows), sharex=True, squeeze=False)
    colours = ("#0b3d91", "#74b3f0", "#0a6b1f", "#8fd68a", "#9e0f0f", "#f28b82")
    for i, learner in enumerate(LEARNERS):
        ax = axes[i // cols][i % cols]
        for d, (a, s) in enumerate(datasets):
            r = results[(a, s, learner)]["cells"]
            y = np.array([r[(b, w)]["lost"] for b in bits])
            lo = np.array([r[(b, w)]["ci"][0] for b in bits])
            hi = np.array([r[(b, w)]["ci"][1] for b in bits])
            x = np.array(bits) + (d - (len(datasets) - 1) / 2) * 0.06
            yerr = None if np.isnan(lo).any() else np.vstack([y - lo, hi - y])
            ax.errorbar(x, y, yerr=yerr, color=colours[d % len(colours)], lw=1.1, marker="o", ms=3, capsize=2,
                        label=report.dataset_name(a, s))
        ax.axhline(DELTA, color="0.35", ls="--", lw=1.0)
        ax.axhline(0.0, color="0.6", lw=0.8)
        ax.set_title(LEARNER_NAMES[learner], fontsize=10)
        ax.grid(True, alpha=0.3)
        ax.set_xticks(bits)
        if i % cols == 0:
            ax.set_ylabel("reward lost vs double (pp)")
        if i // cols == rows - 1:
            ax.set_xlabel("total bits per value")
    handles, labels = axes[0][0].get_legend_handles_labels()
    fig.legend(handles, labels, loc="lower center", ncol=len(datasets), fontsize=8.5, frameon=False)
    fig.suptitle(f"Reward lost against double, {WINDOW_NAMES[w]} (mean over {runs} runs, 95% CI; dashed: 1 pp)",
                 fontsize=11)
    fig.subplots_adjust(left=0.07, right=0.98, top=0.91, bottom=0.13, hspace=0.25, wspace=0.2)
    report._save(fig, path)
    plt.close(fig)


def main(argv=None):
    parser = argparse.ArgumentParser(
        description="Statistics (precision.md, precision.csv, answer.csv) and figures for an `srl study precision` "
                    "output folder.")
    parser.add_argument("dir", metavar="DIR", help="folder with manifest.json, runs.csv and splits.csv")
    parser.add_argument("--no-figures", action="store_true", help="write precision.md and the CSVs only")
    args = parser.parse_args(argv)
    folder = args.dir
    try:
        if not os.path.isdir(folder):
            raise InputError(f"{folder}: not a folder")
        config = load_manifest(os.path.join(folder, "manifest.json"))
        data = load_runs(os.path.join(folder, "runs.csv"), config)
        splits = load_splits(os.path.join(folder, "splits.csv"), config, list(data))
    except InputError as e:
        print(f"precision.py: error: {e}", file=sys.stderr)
        return 2
    datasets = list(data)
    results = analyse(data, config["bits"])
    written = [os.path.join(folder, n) for n in ("precision.md", "precision.csv", "answer.csv")]
    write_md(written[0], config, data, splits, results, datasets)
    write_precision_csv(written[1], results, config["bits"])
    write_answer_csv(written[2], results, datasets, config["bits"])
    if not args.no_figures:
        import matplotlib
        matplotlib.use("Agg")
        for w in WINDOWS:
            p = os.path.join(folder, f"precision-{w}.png")
            figure(p, w, results, datasets, config["bits"], config["runs"])
            written.append(p)
    for p in written:
        print(f"precision.py: wrote {p}")
    return 0


if __name__ == "__main__":
    try:
        sys.exit(main())
    except OSError as e:  # a full disk, a read-only folder: one line naming the file, no traceback
        where = e.filename2 or e.filename or "?"
        print(f"precision.py: error: {where}: {e.strerror or e}", file=sys.stderr)
        sys.exit(1)
