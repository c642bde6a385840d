#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""End to end test of `srl study precision` on a reduced grid (standard library only, besides
the report, which needs numpy and scipy).

Checks, against the files themselves and `srl replicate`:
  - runs.csv and splits.csv with the documented headers and row counts, manifest.json with their
    SHA-256;
  - the double rows equal `srl replicate`'s runs.csv rows (same seed, runs, trials) digit for digit;
  - splits.csv's ranges are the largest |value| of the double rows, its integer bits the fewest
    that hold them, its fraction bits the rest; no quantized value exceeds its format's range;
  - --threads 1 and 2, a resumed run, and two shards combined with --from give byte-identical
    runs.csv and splits.csv, and the combining run and the resumed one compute nothing;
  - --from reuses another folder's double pass (another --margin), noting its other parts once;
  - a corrupt and a deleted part are computed again, with the same results;
  - precision.md, precision.csv and answer.csv are written (with --with-report);
  - bad --bits, --margin and --int-bits fail with exit status 2 naming the option.
With SRL_TEST_SIZE=reduced the grid is 2 runs x 100 trials; else 3 runs x 300 trials.
Usage: check_precision.py SRL_EXECUTABLE WORK_DIR [--with-report]
"""
import csv
import hashlib
import json
import math
import os
import shutil
import subprocess
import sys

sys.dont_write_bytecode = True
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "host", "experiment"))
import registry  # noqa: E402

LEARNERS = [l.slug for l in registry.learners()]
DATASETS = [(a.id, s.data) for a in registry.arms() for s in registry.shapes()]
QUANTITIES = ("v", "w", "sigma", "eps")
SIZE = os.environ.get("SRL_TEST_SIZE") or "full"
if SIZE not in ("full", "reduced"):
    sys.exit(f"SRL_TEST_SIZE={SIZE}: expected full or reduced")
RUNS, TRIALS = (3, 300) if SIZE == "full" else (2, 100)
BITS = (8, 16)
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import check_replicate as harness  # noqa: E402  (its check, run and read, and the counts)

check, run, read = harness.check, harness.run, harness.read


def rows(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def main():
    srl, work = sys.argv[1], sys.argv[2]
    with_report = "--with-report" in sys.argv
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    base = [srl, "study", "precision", "--runs", str(RUNS), "--trials", str(TRIALS), "--seed", "5",
            "--bits", ",".join(map(str, BITS))]
    a = os.path.join(work, "a")
    run(base + ["--threads", "2", "--out", a] + ([] if with_report else ["--no-report"]) + ["--no-figures"])

    runs_rows = rows(os.path.join(a, "runs.csv"))
    with open(os.path.join(a, "runs.csv")) as f:
        header = f.readline().strip().split(",")
    check(header[:11] == ["arm", "shape", "learner", "bits", "run", "mean_entire", "sd_entire", "mean_pre", "sd_pre",
                          "mean_post", "sd_post"] and header[-3:] == ["eps_bounded", "sigma_zero", "sigmas"],
          "runs.csv header")
    check(len(runs_rows) == len(DATASETS) * len(LEARNERS) * (1 + len(BITS)) * RUNS, f"runs.csv: {len(runs_rows)} rows")
    splits = rows(os.path.join(a, "splits.csv"))
    check(len(splits) == len(DATASETS) * len(LEARNERS) * len(BITS), f"splits.csv: {len(splits)} rows")
    manifest = json.loads(read(os.path.join(a, "manifest.json")))
    for name in ("runs.csv", "splits.csv"):
        check(manifest["outputs"][name]["sha256"] == hashlib.sha256(read(os.path.join(a, name))).hexdigest(),
              f"manifest.json has {name}'s SHA-256")
    check(manifest["config"] == {"runs": RUNS, "trials": TRIALS, "seed": 5, "bits": list(BITS), "margin": 1.0},
          f"manifest config {manifest['config']}")

    # the double pass is srl replicate's run
    r = os.path.join(work, "replicate")
    run([srl, "replicate", "--runs", str(RUNS), "--trials", str(TRIALS), "--seed", "5", "--out", r, "--no-report"])
    windows = ("mean_entire", "sd_entire", "mean_pre", "sd_pre", "mean_post", "sd_post")
    rep = {(x["arm"], x["shape"], x["learner"], x["run"]): [x[k] for k in windows] for x in rows(os.path.join(r, "runs.csv"))}
    ours = {(x["arm"], x["shape"], x["learner"], x["run"]): [x[k] for k in windows] for x in runs_rows
            if x["bits"] == "double"}
    check(ours == rep, "the double rows equal srl replicate's runs.csv")

    # the formats from the ranges, and the quantized values inside them
    ok_ranges = ok_bits = ok_sat = True
    for s in splits:
        key = (s["arm"], s["shape"], s["learner"])
        doubles = [x for x in runs_rows if (x["arm"], x["shape"], x["learner"]) == key and x["bits"] == "double"]
        quantized = [x for x in runs_rows if (x["arm"], x["shape"], x["learner"]) == key and x["bits"] == s["bits"]]
        for q in QUANTITIES:
            top = max(float(x[f"max_{q}"]) for x in doubles)
            ok_ranges &= float(s[f"max_{q}"]) == top
            i, fr, b = int(s[f"int_{q}"]), int(s[f"frac_{q}"]), int(s["bits"])
            fewest = next(k for k in range(64) if top < 2.0 ** k)
            ok_bits &= i == min(fewest, b - 1) and i + fr + 1 == b
            ok_sat &= all(float(x[f"max_{q}"]) <= 2.0 ** i for x in quantized)
    check(ok_ranges, "splits.csv's ranges are the double runs' largest |value|")
    check(ok_bits, "integer bits the fewest that hold the range, fraction bits the rest")
    check(ok_sat, "no quantized value outside its format")
    check(all(x["rounded_v"] == "0" for x in runs_rows if x["bits"] == "double"), "double rounds nothing")
    check(all(int(x["rounded_v"]) > 0 for x in runs_rows if x["bits"] != "double"), "the formats round")
    check(any(x["mean_entire"] != ours[(x["arm"], x["shape"], x["learner"], x["run"])][0] for x in runs_rows
              if x["bits"] == "8"), "8 bits differ from double")

    outputs = {n: read(os.path.join(a, n)) for n in ("runs.csv", "splits.csv")}

    def same(folder, what):
        check(all(read(os.path.join(folder, n)) == outputs[n] for n in outputs), f"{what}: identical runs.csv, splits.csv")

    # resumed: nothing computed
    p = run(base + ["--threads", "2", "--out", a, "--no-report"])
    check("benchmark: 0 trials" in p.stdout, "a finished folder is not computed again")
    same(a, "resumed")
    # one thread
    b = os.path.join(work, "b")
    run(base + ["--threads", "1", "--out", b, "--no-report"])
    same(b, "--threads 1")
    # shards, combined with --from
    s0, s1, m = (os.path.join(work, n) for n in ("s0", "s1", "m"))
    run(base + ["--shard", "0/2", "--out", s0, "--no-report"])
    run(base + ["--shard", "1/2", "--out", s1, "--no-report"])
    check(not os.path.exists(os.path.join(s0, "runs.csv")), "a shard writes parts only")
    p = run(base + ["--out", m, "--from", s0, "--from", s1, "--no-report"])
    check("benchmark: 0 trials" in p.stdout, "combining the shards computes nothing")
    same(m, "two shards combined")
    # another margin from the same double pass: only the quantized runs are computed, and the
    # --from folder's parts of the other splits are counted, not listed
    m2 = os.path.join(work, "margin2")
    p = run(base + ["--margin", "2", "--out", m2, "--from", a, "--no-report"])
    check(f"benchmark: {len(BITS) * len(DATASETS) * RUNS * len(LEARNERS) * TRIALS} trials" in p.stdout,
          "--from reuses the double pass")
    check("parts in the --from folders are of another configuration" in p.stderr and "recomputing" not in p.stderr,
          f"one note for the --from folder's other parts: {p.stderr!r}")
    check(read(os.path.join(m2, "runs.csv")) != outputs["runs.csv"], "another margin, other results")
    # damaged parts
    parts = os.path.join(a, "parts")
    names = sorted(os.listdir(parts))
    check(len(names) == len(DATASETS) * RUNS * (1 + len(BITS)), f"{len(names)} parts")
    os.remove(os.path.join(parts, "b08-puma-6x3-run1.part"))
    with open(os.path.join(parts, "b16-stanford-3x3-run0.part"), "r+b") as f:
        f.seek(60)
        f.write(b"\x00\x01")
    p = run(base + ["--out", a, "--no-report"])
    check("checksum" in p.stderr and "b16-stanford-3x3-run0.part" in p.stderr, "a corrupt part is named")
    check(f"benchmark: {2 * len(LEARNERS) * TRIALS} trials" in p.stdout, "the two damaged parts computed again")
    same(a, "after recomputing damaged parts")

    if with_report:
        for name in ("precision.md", "precision.csv", "answer.csv"):
            check(os.path.getsize(os.path.join(a, name)) > 0, f"{name} written")
        answer = rows(os.path.join(a, "answer.csv"))
        check(len(answer) == len(LEARNERS) * (len(DATASETS) + 1), "answer.csv: a row per learner and data set, and all")
        md = read(os.path.join(a, "precision.md")).decode()
        check("## The answer: the smallest total bits within 1 pp of double" in md, "precision.md has the answer")
        table = rows(os.path.join(a, "precision.csv"))
        check(len(table) == len(DATASETS) * len(LEARNERS) * len(BITS) * 3, "precision.csv: a row per cell")
        check(all(math.isfinite(float(x["lost_pp"])) for x in table), "finite losses")

    # bad command lines
    for opt, value in (("--bits", "3"), ("--bits", "9-8"), ("--bits", "8,x"), ("--margin", "0.1"), ("--margin", "1e3"), ("--margin", "2048"),
                       ("--int-bits", "x=1"), ("--int-bits", "v=1,v=2"), ("--int-bits", "w=40")):
        p = run(base[:3] + ["--out", os.path.join(work, "bad"), opt, value], expect=2)
        check(opt in p.stderr, f"{opt} {value}: the option is named ({p.stderr.strip()!r})")

    print(f"check_precision: {harness.passed} passed, {harness.failed} failed")
    return 0 if harness.failed == 0 else 1


if __name__ == "__main__":
    sys.exit(main())
