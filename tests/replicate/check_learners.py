#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""`srl replicate --learners`, `--switch-at` and `srl study` end to end, on a reduced grid.

  - the six corners of the rule variants (v-s-yay, ..., v-n-1q1) give byte for byte the runs.csv,
    curves.csv and run_curves.csv of the paper's six, the learner names mapped; in double and q4_12;
  - a hybrid schedule before its switch is its coarse learner (hybrid-u2s = SURL), and --switch-at
    keys the parts (a different switch trial is computed again);
  - the report of a folder of other learners has their Table 1 and says which tests it leaves out;
  - a bad --learners (unknown name, a variant in a scalar it is not built for, a duplicate) fails
    with exit status 2 and a message naming the learner;
  - `srl study ablation` and `srl study hybrid` write their report, CSVs and figures; shards of the
    hybrid study merged by `srl merge` give the unsharded run's files, its report included.
Runs 3 runs x 400 trials (the learners' code paths, not their learning).
Usage: check_learners.py SRL_EXECUTABLE WORK_DIR
"""
import csv
import json
import os
import shutil
import sys

sys.dont_write_bytecode = True
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import check_replicate as base  # noqa: E402  (its check, run and read, and their counts)

check, run = base.check, base.run


def text(path):
    return base.read(path).decode("utf-8")

RUNS, TRIALS = "3", "400"
CORNERS = {"v-s-yay": "ssrl", "v-u-yay": "surl", "v-n-yay": "snrl",
           "v-s-1q1": "reinforce-s", "v-u-1q1": "reinforce-u", "v-n-1q1": "reinforce-n"}
OUTPUTS = ("runs.csv", "curves.csv", "run_curves.csv")


def renamed(text, names):
    """The CSV with learner names replaced: in the header's columns and in the learner column."""
    lines = text.split("\n")
    header = lines[0].split(",")
    header = [names.get(c, names.get(c[:-len("_ma100")], None) and names[c[:-len("_ma100")]] + "_ma100"
                        if c.endswith("_ma100") else c) or c for c in header]
    out = [",".join(header)]
    column = header.index("learner") if "learner" in header else None
    for line in lines[1:]:
        if column is not None and line:
            fields = line.split(",")
            fields[column] = names.get(fields[column], fields[column])
            line = ",".join(fields)
        out.append(line)
    return "\n".join(out)


def main():
    srl, work = sys.argv[1], sys.argv[2]
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    grid = ["--runs", RUNS, "--trials", TRIALS, "--seed", "5", "--threads", "2"]

    # the corners are the paper's learners, in double and in a fixed-point scalar
    for scalar in ("double", "q4_12"):
        paper = os.path.join(work, f"paper-{scalar}")
        corners = os.path.join(work, f"corners-{scalar}")
        run([srl, "replicate", *grid, "--scalar", scalar, "--no-report", "--out", paper])
        # the report on a folder of other learners (double): Table 1 for them, no H1 or H2 tests
        report = ["--no-figures"] if scalar == "double" else ["--no-report"]
        run([srl, "replicate", *grid, "--scalar", scalar, *report, "--out", corners, "--learners", ",".join(CORNERS)])
        if scalar == "double":
            stats = text(os.path.join(corners, "stats.md"))
            check("H1 is not tested" in stats and "H2 is not tested" in stats, "stats.md: no pair of the paper's")
            check(all(f"| {v} |" in text(os.path.join(corners, "table1.md")) for v in CORNERS), "table1.md: the corners")
        for name in OUTPUTS:
            check(renamed(text(os.path.join(corners, name)), CORNERS) == text(os.path.join(paper, name)),
                  f"{scalar}: the corners' {name} is the paper learners', names mapped")
        config = json.load(open(os.path.join(corners, "manifest.json")))["config"]
        check(config.get("learners") == list(CORNERS) and "switch_at" not in config, f"manifest config {config}")
        check("learners" not in json.load(open(os.path.join(paper, "manifest.json")))["config"],
              "the default set is not written into the manifest")

    # a hybrid before its switch is SURL; the switch trial keys the parts
    hyb = os.path.join(work, "hybrid")
    run([srl, "replicate", *grid, "--no-report", "--out", hyb, "--learners", "surl,hybrid-u2s,hybrid-u2s@100",
         "--switch-at", TRIALS])
    with open(os.path.join(hyb, "runs.csv"), newline="") as f:
        rows = list(csv.DictReader(f))
    by = {}
    for r in rows:
        by.setdefault(r["learner"], []).append([r[k] for k in r if k.startswith(("mean_", "sd_"))])
    check(by["hybrid-u2s"] == by["surl"], "hybrid-u2s never switching is SURL number for number")
    check(by["hybrid-u2s@100"] != by["surl"], "hybrid-u2s@100 switches")
    config = json.load(open(os.path.join(hyb, "manifest.json")))["config"]
    check(config.get("switch_at") == int(TRIALS), f"switch_at in the manifest: {config}")
    p = run([srl, "replicate", *grid, "--no-report", "--out", hyb, "--learners", "surl,hybrid-u2s,hybrid-u2s@100",
             "--switch-at", "50"])
    check("another configuration" in p.stderr and "resuming" not in p.stderr,
          "another --switch-at: the parts are computed again")

    # bad --learners: exit 2, the learner named
    out = os.path.join(work, "bad")
    p = run([srl, "replicate", "--out", out, "--scalar", "q4_12", "--learners", "ssrl,v-s-1a1"], expect=2)
    check("v-s-1a1" in p.stderr and "double" in p.stderr and "q4_12" in p.stderr, f"not built: {p.stderr}")
    p = run([srl, "replicate", "--out", out, "--learners", "ssrl,v-x-yay"], expect=2)
    check("'v-x-yay'" in p.stderr and "v-n-1q1" in p.stderr and "hybrid-n2s" in p.stderr, f"unknown: {p.stderr}")
    p = run([srl, "replicate", "--out", out, "--learners", "surl,surl"], expect=2)
    check("twice" in p.stderr, f"duplicate: {p.stderr}")
    p = run([srl, "replicate", "--out", out, "--learners", "ssrl@10"], expect=2)
    check("hybrid" in p.stderr, f"@ on a learner that does not switch: {p.stderr}")
    p = run([srl, "replicate", "--out", out, "--switch-at", "1e3"], expect=2)
    check("--switch-at" in p.stderr, f"--switch-at is read strictly: {p.stderr}")
    check(not os.path.exists(out), "nothing is written on a bad command line")

    # the studies end to end: the ablation with its figures
    abl = os.path.join(work, "ablation")
    run([srl, "study", "ablation", *grid, "--out", abl])
    md = text(os.path.join(abl, "ablation.md"))
    check("## The answer, entire run" in md and "## The terms in each context" in md, "ablation.md's sections")
    check(text(os.path.join(abl, "ablation-tests.csv")).startswith("table,arm,shape,window,comparison,"),
          "ablation-tests.csv")
    pngs = [f for f in os.listdir(abl) if f.startswith("ablation-") and f.endswith(".png")]
    check(len(pngs) == 12, f"ablation figures: {len(pngs)}")
    check(json.load(open(os.path.join(abl, "manifest.json"))).get("study") == "ablation", "the manifest names the study")

    # the hybrid study: unsharded, and in two shards merged
    hyb = os.path.join(work, "hybrid-study")
    study = [srl, "study", "hybrid", *grid, "--switch-at", "0,100"]
    run(study + ["--out", hyb])
    md = text(os.path.join(hyb, "hybrid.md"))
    check("## The switch trial: the sweep and the default" in md and "By the criterion the best switch trial" in md,
          "hybrid.md's sections")
    pngs = [f for f in os.listdir(hyb) if f.startswith("hybrid") and f.endswith(".png")]
    check(len(pngs) == 7, f"hybrid figures: {len(pngs)}")
    learners = json.load(open(os.path.join(hyb, "manifest.json")))["config"]["learners"]
    check(learners[:3] == ["ssrl", "surl", "snrl"] and "hybrid-u2s@0" in learners and "hybrid-n2s@100" in learners,
          f"the hybrid study's learners: {learners}")
    shards = [os.path.join(work, f"hybrid-shard{i}") for i in (0, 1)]
    for i, d in enumerate(shards):
        run(study + ["--shard", f"{i}/2", "--out", d])
    merged = os.path.join(work, "hybrid-merged")
    run([srl, "merge", "--out", merged, *shards])
    for name in OUTPUTS + ("hybrid.md", "hybrid-tests.csv", "hybrid-sweep.csv"):
        check(text(os.path.join(merged, name)) == text(os.path.join(hyb, name)), f"merged shards: {name} as unsharded")
    p = run([srl, "merge", "--out", os.path.join(work, "mixed"), shards[0], os.path.join(work, "paper-double")],
            expect=1)
    check("study" in p.stderr or "config" in p.stderr, f"a study shard and a replication do not merge: {p.stderr}")

    print(f"{base.passed} passed, {base.failed} failed")
    return 1 if base.failed or not base.passed else 0


if __name__ == "__main__":
    sys.exit(main())
