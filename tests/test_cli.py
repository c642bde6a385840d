#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""The srl tool at its edges: bad command lines, bad files, full disks, locks, Ctrl-C, memory.

Each group is one CTest test (cli:<group>); every check runs the real programs and judges them
by their exit status, their messages and the files they leave (docs/RELIABILITY.md, "Files and
the command line", lists the promise each group proves):
  options    every number option strict (--threads, --seed, --shard, --runs, --trials), --out ""
             refused, and the exit status 0 / 1 / 2 of every subcommand, CLI11's parse errors included
  trace      srl_trace: CR, CRLF and LF data give one trace; an empty file, a header only and a
             folder are errors naming the file and line
  lock       a second run into a folder in use is refused and names the holder's pid; a lock left
             by a process that died is taken over
  disk       a full disk (a small tmpfs in a user namespace, or a file-size limit) names the real
             file and the errno, leaves no manifest.json, and resumes; a folder or a 3 GB file
             where a part should be; a read-only --out; the outputs' SHA-256 checked on resume
  merge      merge names a corrupt, truncated or missing part, and a bad manifest field
  interrupt  the first Ctrl-C says what it waits for, the second stops at once; the parts on
             disk resume
  report     SRL_PYTHON chooses the interpreter; a failing report prints one line and a hint
  memory     an exception in a worker (out of memory) is reported, exit 1; threads that cannot
             start (their stacks beyond an address-space limit) leave the work to the others
             (not under AddressSanitizer)
Usage: test_cli.py --srl SRL --trace SRL_TRACE --work DIR --group GROUP
Standard library only. SRL_TEST_SIZE=reduced (the host-asan preset) checks fewer values per
option and shorter runs in the disk group; --sanitized (from CMake) sizes the runs that must
last (lock, interrupt) for the slower build.
"""
import argparse
import fcntl
import hashlib
import json
import os
import resource
import shutil
import signal
import subprocess
import sys
import threading
import time

SIZE = os.environ.get("SRL_TEST_SIZE") or "full"
passed = failed = 0
SRL = TRACE = WORK = None
PART = "puma-3x3-run0.part"


def check(cond, what):
    global passed, failed
    if cond:
        passed += 1
    else:
        failed += 1
        print("FAILED:", what, flush=True)
    return cond


def run(args, expect=None, what=None, **kw):
    p = subprocess.run([str(a) for a in args], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, **kw)
    if expect is not None:
        if not check(p.returncode == expect, f"{what or ' '.join(map(str, args[1:4]))}: exit {p.returncode}, "
                     f"expected {expect}"):
            print("  command:", " ".join(map(str, args)), "\n  stdout:", p.stdout[-2000:], "\n  stderr:",
                  p.stderr[-2000:])
    return p


def path(*names):
    return os.path.join(WORK, *names)


def read(p):
    with open(p, "rb") as f:
        return f.read()


def load_json(p):
    try:
        with open(p) as f:
            return json.load(f)
    except (OSError, ValueError) as e:
        check(False, f"{p}: {e}")
        return {}


def fresh(name):
    d = path(name)
    shutil.rmtree(d, ignore_errors=True)
    return d


def replicate(out, runs=1, trials=200, seed=1, extra=(), expect=0, **kw):
    return run([SRL, "replicate", "--runs", runs, "--trials", trials, "--seed", seed, "--out", out, "--no-report",
                *extra], expect=expect, what=f"replicate into {os.path.basename(out)}", **kw)


def limits(address_space=None, file_size=None, stack=None):
    def apply():
        if stack is not None:  # glibc's default thread stack size
            resource.setrlimit(resource.RLIMIT_STACK, (stack, stack))
        if address_space is not None:
            resource.setrlimit(resource.RLIMIT_AS, (address_space, address_space))
        if file_size is not None:
            signal.signal(signal.SIGXFSZ, signal.SIG_IGN)  # write() then fails with EFBIG
            resource.setrlimit(resource.RLIMIT_FSIZE, (file_size, file_size))
    return apply


# ------------------------------------------------------------------------------------ options
def group_options():
    out = path("o")
    base = [SRL, "replicate", "--runs", "1", "--trials", "2", "--no-report", "--out", out]
    # reduced: one value of each kind (a sign, an overflow, a fraction or exponent, out of range)
    some = (lambda values: values) if SIZE == "full" else (lambda values: values[:4])
    for v in some(["-1", "18446744073709551615", "1e23", "5000", "1025", "2.5", "abc", "", " 3"]):
        p = run(base + ["--threads", v], expect=2, what=f"--threads {v!r}")
        check("--threads" in p.stderr and "0..1024" in p.stderr, f"--threads {v!r} is named with its range")
    for v in some(["-1", "1e23", "18446744073709551616", "1.5", "+3", "0x10", ""]):
        p = run(base + ["--seed", v], expect=2, what=f"--seed {v!r}")
        check("--seed" in p.stderr, f"--seed {v!r} is named")
    for v in some(["1/-4", "-1/4", "1/18446744073709551617", "1/0", "1/4x", "4/4", "a/b", "1", " 1/4", "1/+4"]):
        p = run(base + ["--shard", v], expect=2, what=f"--shard {v!r}")
        check("--shard" in p.stderr, f"--shard {v!r} is named")
    for opt, v in [("--runs", "-1"), ("--runs", "0"), ("--runs", "100001"), ("--trials", "1e3"), ("--trials", "1")]:
        p = run(base + [opt, v], expect=2, what=f"{opt} {v!r}")
        check(opt in p.stderr, f"{opt} {v!r} is named")
    # the extremes are accepted as written
    run(base + ["--seed", "18446744073709551615", "--threads", "1024"], expect=0, what="largest seed, 1024 threads")
    m = load_json(os.path.join(out, "manifest.json")).get("config", {})
    check(m.get("seed") == 18446744073709551615, f"manifest seed {m.get('seed')}")
    # --out "" refused by every subcommand, nothing written into the current folder
    cwd = fresh("cwd")
    os.makedirs(cwd)
    for cmd in ([SRL, "replicate", "--runs", "1", "--trials", "2", "--no-report"],
                [SRL, "merge", out, "--no-report"],
                [SRL, "dataset", "--arm", "puma", "--shape", "3x3", "--runs", "1", "--trials", "5"]):
        p = run(cmd + ["--out", ""], expect=2, what=f"{cmd[1]} --out ''", cwd=cwd)
        check("--out" in p.stderr, f"{cmd[1]} --out '' is named")
    check(os.listdir(cwd) == [], f"--out '' wrote nothing into the current folder: {os.listdir(cwd)}")
    # one exit status table: 2 for every bad command line, CLI11's own parse errors included
    for args in ([], ["nope"], ["replicate"], ["replicate", "--out", out, "--runs"],
                 ["replicate", "--out", out, "--bogus"], ["replicate", "--out", out, "--scalar", "quad"],
                 ["dataset", "--arm", "scara", "--shape", "3x3", "--out", out],
                 ["dataset", "--arm", "puma", "--shape", "3x3", "--out", out, "--seed", "-1"],
                 ["accuracy", "--format", "nope"], ["accuracy", "--seed", "-1"], ["accuracy", "--samples", "1e9"],
                 ["merge", "--out", out, path("absent")], ["merge", "--out", out]):
        run([SRL] + args, expect=2, what="srl " + " ".join(args))
    for args in (["--help"], ["replicate", "--help"], ["merge", "--help"], ["--version"]):
        p = run([SRL] + args, expect=0, what="srl " + " ".join(args))
    check("130" in run([SRL, "replicate", "--help"]).stdout, "replicate --help gives the exit status")


# ------------------------------------------------------------------------------------ trace
def group_trace():
    ds = fresh("ds")
    run([SRL, "dataset", "--arm", "puma", "--shape", "3x3", "--runs", "1", "--trials", "60", "--seed", "2",
         "--out", ds], expect=0)
    lf = os.path.join(ds, "puma-3x3-run0.csv")
    text = read(lf)
    variants = {"cr.csv": text.replace(b"\n", b"\r"), "crlf.csv": text.replace(b"\n", b"\r\n"),
                "empty.csv": b"", "header.csv": text.split(b"\n")[0] + b"\n",
                "header-blank.csv": text.split(b"\n")[0] + b"\r\r\n\n"}
    for name, data in variants.items():
        with open(os.path.join(ds, name), "wb") as f:
            f.write(data)
    os.makedirs(os.path.join(ds, "folder.csv"))
    trace = [TRACE, "--learner", "SSRL", "--scalar", "double", "--shape", "3x20x3", "--seed", "1", "--data"]
    for args in (["--seed", "-1"], ["--trials", "1e3"], ["--data", ""]):
        run(trace + [lf] + args, expect=2, what="srl_trace " + " ".join(args))
    ref = run(trace + [lf], expect=0, what="srl_trace on LF")
    check(ref.stdout.endswith("end trials=60 learned=60 rejected=0\n"), "60 trials from the LF file")
    for name in ("cr.csv", "crlf.csv"):
        p = run(trace + [os.path.join(ds, name)], expect=0, what=f"srl_trace on {name}")
        check(p.stdout == ref.stdout, f"{name}: the same trace as LF line ends")
    for name, line, what in (("empty.csv", 1, "no data rows"), ("header.csv", 2, "no data rows"),
                             ("header-blank.csv", 4, "no data rows"),
                             ("folder.csv", 1, "Is a directory")):
        f = os.path.join(ds, name)
        p = run(trace + [f], expect=1, what=f"srl_trace on {name}")
        check(f"{f}: line {line}," in p.stderr and what in p.stderr, f"{name} named with line {line}: {p.stderr!r}")


# ------------------------------------------------------------------------------------ lock
def hold_lock(folder, pid_text):
    os.makedirs(folder, exist_ok=True)
    fd = os.open(os.path.join(folder, ".srl-lock"), os.O_RDWR | os.O_CREAT, 0o666)
    fcntl.flock(fd, fcntl.LOCK_EX)
    os.ftruncate(fd, 0)
    os.write(fd, pid_text.encode())
    return fd


def group_lock():
    d = fresh("locked")
    tiny = fresh("tiny")
    replicate(tiny, trials=2)
    fd = hold_lock(d, f"pid {os.getpid()}\ncommand test_cli.py\nsince now\n")
    me = f"pid {os.getpid()}"
    p = replicate(d, expect=1)
    check(me in p.stderr and "in use" in p.stderr, f"replicate names the holder: {p.stderr!r}")
    p = run([SRL, "merge", "--out", d, tiny, "--no-report"], expect=1, what="merge into a locked folder")
    check(me in p.stderr, f"merge --out names the holder: {p.stderr!r}")
    check(not os.path.exists(os.path.join(d, "parts")), "the refused run wrote nothing")
    os.close(fd)
    fd = hold_lock(tiny, f"pid {os.getpid()}\ncommand test_cli.py\n")
    p = run([SRL, "merge", "--out", path("merged"), tiny, "--no-report"], expect=1, what="merge of a folder in use")
    check(me in p.stderr, f"merge names the holder of its input: {p.stderr!r}")
    os.close(fd)

    # two real runs into one folder: the second (other trials) is refused while the first runs,
    # and the folder holds the first run's outputs alone
    trials_a = 2000 if SANITIZED else 20000  # the first run must outlast the second's start
    trials_b = trials_a - 1000
    both = fresh("both")
    a = subprocess.Popen([SRL, "replicate", "--runs", "1", "--trials", str(trials_a), "--threads", "1",
                          "--no-report", "--out", both], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    lock_file = os.path.join(both, ".srl-lock")
    deadline = time.time() + 60
    while time.time() < deadline and a.poll() is None:
        if os.path.exists(lock_file) and f"pid {a.pid}\n" in open(lock_file).read():
            break
        time.sleep(0.005)
    p = replicate(both, trials=trials_b, extra=["--threads", "1"], expect=1)
    check(a.poll() is None, "the first run was still running when the second was refused (sizes too small?)")
    check(f"pid {a.pid}" in p.stderr and "in use" in p.stderr, f"the second run names the first's pid: {p.stderr!r}")
    out_a, err_a = a.communicate(timeout=600)
    check(a.returncode == 0, f"the first run finished: {a.returncode} {err_a}")
    m = load_json(os.path.join(both, "manifest.json")).get("config", {})
    check(m.get("trials") == trials_a, f"manifest.json is the first run's: {m}")
    with open(os.path.join(both, "curves.csv")) as f:
        rows = sum(1 for _ in f) - 1
    check(rows == 6 * trials_a, f"curves.csv is the first run's: {rows} rows")
    check(os.path.exists(lock_file) and os.path.getsize(lock_file) == 0, "the lock is released in order at the end")

    # a lock file left by a process that died (no flock held) is taken over, with a note
    with open(lock_file, "w") as f:
        f.write("pid 999999999\ncommand srl replicate\nsince 2000-01-01T00:00:00Z\n")
    p = replicate(both, trials=trials_a, extra=["--threads", "1"], expect=0)
    check("999999999" in p.stderr and "ended without finishing" in p.stderr, f"the stale lock is noted: {p.stderr!r}")
    check("resuming: 6 of 6" in p.stderr, "its parts are reused")


# ------------------------------------------------------------------------------------ disk
def sha256(p):
    return hashlib.sha256(read(p)).hexdigest()


def pages(folder):
    total = 0
    for root, _, files in os.walk(folder):
        for name in files:
            total += (os.path.getsize(os.path.join(root, name)) + 4095) // 4096 * 4096
    return total


def have_namespace():
    """Whether this machine lets the test mount a tmpfs of its own (a user and mount namespace)."""
    if not shutil.which("unshare"):
        return False
    probe = fresh("probe")
    os.makedirs(probe)
    return subprocess.run(["unshare", "-rm", "sh", "-c", 'mount -t tmpfs -o size=64k tmpfs "$0"', probe],
                          stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL).returncode == 0


# Runs `script` (sh) in a user and mount namespace, so it may mount a tmpfs of its own.
def in_namespace(script, **env):
    return subprocess.run(["unshare", "-rm", "sh", "-c", script], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                          text=True, env={**os.environ, **{k: str(v) for k, v in env.items()}})


def group_disk():
    trials = 2000 if SIZE == "full" else 400
    ref4 = fresh("ref4")
    old3 = fresh("old3")
    replicate(ref4, trials=trials, seed=4)
    replicate(old3, trials=trials, seed=3)
    outputs = ("runs.csv", "curves.csv")

    # the manifest's SHA-256 are those of the files; a changed output is found on resume
    m = load_json(os.path.join(ref4, "manifest.json"))
    for name in outputs:
        entry = m.get("outputs", {}).get(name, {})
        check(entry.get("sha256") == sha256(os.path.join(ref4, name)), f"manifest sha256 of {name}")
        check(entry.get("bytes") == os.path.getsize(os.path.join(ref4, name)), f"manifest bytes of {name}")
    check(len(m.get("source_hash", "")) == 16, "manifest.json names the source hash")
    changed = fresh("changed")
    shutil.copytree(ref4, changed)
    with open(os.path.join(changed, "runs.csv"), "ab") as f:
        f.write(b"x")
    p = run([SRL, "merge", "--out", path("merged-changed"), changed, "--no-report"], expect=1,
            what="merge of a folder whose runs.csv changed")
    check("runs.csv" in p.stderr and "SHA-256" in p.stderr, f"merge names the changed output: {p.stderr!r}")
    p = replicate(changed, trials=trials, seed=4)
    check("runs.csv" in p.stderr and "does not match its SHA-256" in p.stderr, f"resume notes it: {p.stderr!r}")
    check(read(os.path.join(changed, "runs.csv")) == read(os.path.join(ref4, "runs.csv")), "and writes it again")

    # a folder where a part should be: refused, naming it
    blocked = fresh("blocked")
    shutil.copytree(ref4, blocked)
    os.remove(os.path.join(blocked, "parts", PART))
    os.makedirs(os.path.join(blocked, "parts", PART))
    p = replicate(blocked, trials=trials, seed=4, expect=1)
    check(os.path.join(blocked, "parts", PART) in p.stderr and "folder" in p.stderr, f"the folder is named: {p.stderr!r}")
    # a 3 GB (sparse) file where a part should be: recomputed from its size, without reading it
    # (under a 1 GiB address-space limit where the build allows one)
    huge = fresh("huge")
    shutil.copytree(ref4, huge)
    with open(os.path.join(huge, "parts", PART), "r+b") as f:
        f.truncate(3 << 30)
    p = replicate(huge, trials=trials, seed=4, preexec_fn=None if SANITIZED else limits(address_space=1 << 30))
    check(os.path.join(huge, "parts", PART) in p.stderr and "3221225472 bytes" in p.stderr,
          f"the huge part is named with its size: {p.stderr!r}")
    for name in outputs:
        check(read(os.path.join(huge, name)) == read(os.path.join(ref4, name)), f"{name} after the huge part")

    namespace = have_namespace()
    print("full disk:", "a tmpfs in a user namespace (ENOSPC)" if namespace else "a file-size limit (EFBIG)")
    # A full disk while writing curves.csv, in a folder holding older complete outputs (seed 3):
    # the message names curves.csv and the errno; no manifest.json is left beside older files; no
    # temporary file; after room is made, the same command resumes from the parts.
    full = fresh("full")
    if namespace:
        os.makedirs(full)
        script = r'''
set -e
mount -t tmpfs -o size="$SIZE" tmpfs "$D"
cp -a "$OLD"/. "$D"/
set +e
"$SRL" replicate --runs 1 --trials "$T" --seed 4 --no-report --out "$D" > "$X/out1" 2> "$X/err1"; echo $? > "$X/rc1"
ls -a "$D" > "$X/ls1"; ls -a "$D/parts" > "$X/ls1-parts"
mount -o remount,size=64m "$D"
"$SRL" replicate --runs 1 --trials "$T" --seed 4 --no-report --out "$D" > "$X/out2" 2> "$X/err2"; echo $? > "$X/rc2"
mkdir "$X/after"; cp -a "$D"/. "$X/after"/
'''
        x = fresh("full-x")
        os.makedirs(x)
        # room for a new part and runs.csv beside the old files, not for curves.csv
        ns = in_namespace(script, D=full, OLD=old3, X=x, SRL=SRL, T=trials, SIZE=pages(old3) + 40 * 4096)
        check(ns.returncode == 0, f"namespace script: {ns.stderr}")
        rc1, err1 = int(read(os.path.join(x, "rc1"))), read(os.path.join(x, "err1")).decode()
        listing = read(os.path.join(x, "ls1")).decode().split() + read(os.path.join(x, "ls1-parts")).decode().split()
        rc2, err2, after = int(read(os.path.join(x, "rc2"))), read(os.path.join(x, "err2")).decode(), os.path.join(x, "after")
        errno_text = "No space left on device (ENOSPC)"
    else:
        shutil.copytree(old3, full)
        p = replicate(full, trials=trials, seed=4, expect=None, preexec_fn=limits(file_size=160 << 10))
        rc1, err1 = p.returncode, p.stderr
        listing = os.listdir(full) + os.listdir(os.path.join(full, "parts"))
        p = replicate(full, trials=trials, seed=4, expect=None)
        rc2, err2, after = p.returncode, p.stderr, full
        errno_text = "File too large (EFBIG)"
    check(rc1 == 1, f"full disk: exit {rc1}")
    check(os.path.join(full, "curves.csv") in err1 and errno_text in err1, f"full disk names the file: {err1!r}")
    check(".tmp" not in err1, f"no temporary name in the message: {err1!r}")
    check("manifest.json" not in listing, f"no manifest.json beside the older outputs: {listing}")
    check(not any(n.startswith(".tmp") for n in listing), f"no temporary file left: {listing}")
    check(rc2 == 0 and "resuming: 6 of 6" in err2, f"resumed after the disk was freed: {rc2} {err2!r}")
    for name in outputs + ("manifest.json",):
        check(os.path.exists(os.path.join(after, name)), f"{name} after the resume")
    for name in outputs:
        check(read(os.path.join(after, name)) == read(os.path.join(ref4, name)), f"{name} after the full disk")

    if namespace:
        # A full disk while the report draws its figures: one line from the report, a hint from
        # srl, no traceback; the CSVs and the manifest are complete.
        report = fresh("report-full")
        os.makedirs(report)
        x = fresh("report-x")
        os.makedirs(x)
        script = r'''
set -e
mount -t tmpfs -o size="$SIZE" tmpfs "$D"
set +e
"$SRL" replicate --runs 1 --trials "$T" --seed 4 --out "$D" > "$X/out" 2> "$X/err"; echo $? > "$X/rc"
mkdir "$X/after"; cp -a "$D"/. "$X/after"/
'''
        # room for the CSVs and the manifest, not for the twelve figures
        ns = in_namespace(script, D=report, X=x, SRL=SRL, T=trials, SIZE=pages(ref4) + 48 * 4096)
        check(ns.returncode == 0, f"namespace script: {ns.stderr}")
        rc, err = int(read(os.path.join(x, "rc"))), read(os.path.join(x, "err")).decode()
        check(rc == 1, f"report on a full disk: exit {rc}")
        check("Traceback" not in err and len(err.splitlines()) <= 4, f"a few lines, no traceback: {err!r}")
        check("report.py: error:" in err and "No space left on device" in err, f"the report's one line: {err!r}")
        check("hint:" in err and "SRL_PYTHON" in err, f"srl's hint: {err!r}")
        m = load_json(os.path.join(x, "after", "manifest.json"))
        for name in outputs:
            check(m.get("outputs", {}).get(name, {}).get("sha256") == sha256(os.path.join(x, "after", name)),
                  f"{name} complete")

    # a read-only --out: merge names the folder and the errno
    s0, s1 = fresh("ro-s0"), fresh("ro-s1")
    replicate(s0, extra=["--shard", "0/2"])
    replicate(s1, extra=["--shard", "1/2"])
    ro = fresh("ro-out")
    os.makedirs(ro)
    if namespace:
        ns = in_namespace('mount -t tmpfs -o ro tmpfs "$D" && exec "$SRL" merge --out "$D" "$S0" "$S1" --no-report',
                          D=ro, S0=s0, S1=s1, SRL=SRL)
        rc, err, errno_text = ns.returncode, ns.stderr, "Read-only file system (EROFS)"
    elif os.geteuid() != 0:
        os.chmod(ro, 0o555)
        p = run([SRL, "merge", "--out", ro, s0, s1, "--no-report"])
        rc, err, errno_text = p.returncode, p.stderr, "Permission denied (EACCES)"
    else:  # root without namespaces: a folder below a regular file cannot be created either
        with open(path("plain"), "w") as f:
            f.write("x")
        ro = os.path.join(path("plain"), "out")
        p = run([SRL, "merge", "--out", ro, s0, s1, "--no-report"])
        rc, err, errno_text = p.returncode, p.stderr, "Not a directory"
    check(rc == 1, f"merge into a read-only folder: exit {rc}")
    check(ro in err and errno_text in err, f"merge names the folder and the errno: {err!r}")


# ------------------------------------------------------------------------------------ merge
def group_merge():
    s0, s1 = fresh("s0"), fresh("s1")
    replicate(s0, seed=5, extra=["--shard", "0/2"])
    replicate(s1, seed=5, extra=["--shard", "1/2"])
    merged = fresh("merged")
    merge = [SRL, "merge", "--out", merged, s0, s1, "--no-report"]
    run(merge, expect=0, what="merge of two shards")
    part = os.path.join(s1, "parts", sorted(os.listdir(os.path.join(s1, "parts")))[0])
    good = read(part)

    bad = bytearray(good)
    bad[100] ^= 0xFF
    with open(part, "wb") as f:
        f.write(bad)
    p = run(merge, expect=1, what="merge with a corrupt part")
    check(part in p.stderr and "checksum" in p.stderr, f"the corrupt part is named: {p.stderr!r}")
    check("finish every shard" not in p.stderr, f"a corrupt part is not called missing: {p.stderr!r}")
    with open(part, "wb") as f:
        f.write(good[:50])
    p = run(merge, expect=1, what="merge with a truncated part")
    check(part in p.stderr and "wrong size" in p.stderr, f"the truncated part is named: {p.stderr!r}")
    os.remove(part)
    p = run(merge, expect=1, what="merge with a missing part")
    check("missing" in p.stderr and "finish every shard" in p.stderr, f"a missing part is called missing: {p.stderr!r}")
    with open(part, "wb") as f:
        f.write(good)
    run(merge, expect=0, what="merge after the part is restored")

    manifest = os.path.join(s0, "manifest.json")
    original = read(manifest)
    m = json.loads(original)
    for field, value, name in (("runs", -1, "config.runs"), ("runs", 10 ** 12, "config.runs"),
                               ("trials", 1e23, "config.trials"), ("trials", "2000", "config.trials"),
                               ("seed", -5, "config.seed"), ("scalar", "quad", "config.scalar")):
        edited = json.loads(original)
        edited["config"][field] = value
        with open(manifest, "w") as f:
            json.dump(edited, f)
        p = run(merge, expect=1, what=f"merge with {name} = {value!r}")
        check(manifest in p.stderr and name in p.stderr and "bad_alloc" not in p.stderr,
              f"{name} = {value!r} is named: {p.stderr!r}")
    with open(manifest, "w") as f:
        f.write('{"config": ')
    p = run(merge, expect=1, what="merge with a truncated manifest")
    check(manifest in p.stderr and "JSON" in p.stderr, f"the bad manifest is named: {p.stderr!r}")
    edited = dict(m, source_hash="0000000000000000")
    with open(manifest, "w") as f:
        json.dump(edited, f)
    p = run(merge, expect=1, what="merge of shards of other code")
    check("other code" in p.stderr, f"shards of other code are refused: {p.stderr!r}")
    with open(manifest, "wb") as f:
        f.write(original)
    run(merge, expect=0, what="merge after the manifest is restored")


# ------------------------------------------------------------------------------------ interrupt
class Watched:
    """A process whose standard error is collected line by line while it runs."""

    def __init__(self, args):
        self.p = subprocess.Popen([str(a) for a in args], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        self.lines = []
        self.reader = threading.Thread(target=self._read, daemon=True)
        self.reader.start()

    def _read(self):
        for line in self.p.stderr:
            self.lines.append(line)

    def wait_for_line(self, text, timeout=120):
        deadline = time.time() + timeout
        while time.time() < deadline:
            if any(text in l for l in self.lines):
                return True
            if self.p.poll() is not None:
                self.reader.join(5)
                return any(text in l for l in self.lines)
            time.sleep(0.002)
        return False

    def finish(self, timeout=300):
        self.p.wait(timeout=timeout)
        self.reader.join(10)
        self.p.stdout.close()
        return self.p.returncode, "".join(self.lines)


def count_parts(folder):
    d = os.path.join(folder, "parts")
    return len([n for n in os.listdir(d) if n.endswith(".part")]) if os.path.isdir(d) else 0


def wait_for_parts(folder, n, proc, timeout=300):
    deadline = time.time() + timeout
    while time.time() < deadline and proc.poll() is None:
        if count_parts(folder) >= n:
            return True
        time.sleep(0.002)
    return count_parts(folder) >= n


def group_interrupt():
    # srl replicate computes the runs of one network shape in batches of up to 16 (both arms):
    # 9 runs per data set make 18 per shape, two batches of 16 and 2, six in all. A batch of about
    # 0.3 s in release builds (a second under the sanitizers, with fewer trials): the second Ctrl-C
    # must come while one is still running
    trials = 600 if SANITIZED else 20000
    d = fresh("interrupt")
    cmd = [SRL, "replicate", "--runs", "9", "--trials", trials, "--threads", "1", "--no-report", "--out", d]
    ends = [16, 18, 34, 36, 52, 54]  # the part counts at the end of each batch

    # one Ctrl-C: the running batch is finished and kept, and the line says which runs it holds
    a = Watched(cmd)
    check(wait_for_parts(d, 1, a.p), "a first part was written")
    a.p.send_signal(signal.SIGINT)
    rc, err = a.finish()
    check(rc == 130, f"one Ctrl-C: exit {rc}")
    waited = "waiting for the running runs to finish (" in err and " more runs)" in err
    check(waited or "waiting for the workers to stop" in err, f"the line says what it waits for: {err!r}")
    check("Ctrl-C again" in err, f"and how to stop at once: {err!r}")
    k = count_parts(d)
    check(k in ends[:-1], f"{k} parts after one Ctrl-C (whole batches: {ends})")
    check(f"interrupted: {k} of 54 runs are complete" in err, f"the count of complete runs: {err!r}")

    # two Ctrl-C: the second stops at once, without the running batch
    b = Watched(cmd)
    check(wait_for_parts(d, k + 1, b.p), "one more part was written")
    b.p.send_signal(signal.SIGINT)
    said = b.wait_for_line("Ctrl-C again")
    check(said, "the first Ctrl-C is answered")
    # the parts of the batches completed before it may still be landing (the background writer
    # puts them one by one): count once they are all there, while the next batch still runs
    deadline = time.time() + 5
    while count_parts(d) not in ends and time.time() < deadline and b.p.poll() is None:
        time.sleep(0.002)
    at_second = count_parts(d)
    check(at_second in ends, f"{at_second} parts at the second Ctrl-C (whole batches: {ends})")
    b.p.send_signal(signal.SIGINT)
    rc, err = b.finish()
    check(rc == 130, f"two Ctrl-C: exit {rc}")
    check("stopped at once" in err, f"the second Ctrl-C says it stopped: {err!r}")
    check(count_parts(d) == at_second, f"the running batch was not waited for: {count_parts(d)} parts, {at_second} before")

    # every part on disk is valid: the same command resumes from all of them and recomputes none
    p = run(cmd[:7] + ["2"] + cmd[8:], expect=0, what="resume after the interrupts")
    check(f"resuming: {at_second} of 54" in p.stderr and "recomputing" not in p.stderr,
          f"every part on disk is reused: {p.stderr!r}")


# ------------------------------------------------------------------------------------ report
def group_report():
    d = fresh("report")
    base = [SRL, "replicate", "--runs", "1", "--trials", "200", "--seed", "6", "--no-figures", "--out", d]
    marker = path("interpreter-used")
    wrapper = path("python-wrapper.sh")
    with open(wrapper, "w") as f:
        f.write(f'#!/bin/sh\necho "$@" > "{marker}"\nexec /usr/bin/python3 "$@"\n')
    os.chmod(wrapper, 0o755)
    if os.path.exists(marker):
        os.remove(marker)
    run(base, expect=0, what="the report through SRL_PYTHON", env={**os.environ, "SRL_PYTHON": wrapper})
    check(os.path.exists(marker) and "report.py" in open(marker).read(), "SRL_PYTHON ran the report")
    check(os.path.exists(os.path.join(d, "table1.md")), "table1.md written")

    p = run(base, expect=1, what="a missing interpreter", env={**os.environ, "SRL_PYTHON": "/nonexistent/python3"})
    check("/nonexistent/python3" in p.stderr and "SRL_PYTHON" in p.stderr and "hint:" in p.stderr,
          f"the interpreter is named, with a hint: {p.stderr!r}")
    check(os.path.exists(os.path.join(d, "manifest.json")), "the CSVs and the manifest are complete")

    os.remove(os.path.join(d, "table1.md"))
    os.makedirs(os.path.join(d, "table1.md"))  # the report cannot write it
    p = run(base, expect=1, what="a report that fails")
    check("Traceback" not in p.stderr and len(p.stderr.splitlines()) <= 4, f"a few lines, no traceback: {p.stderr!r}")
    check("report.py: error:" in p.stderr and "table1.md" in p.stderr, f"the report's one line: {p.stderr!r}")
    check("hint:" in p.stderr, f"srl's hint: {p.stderr!r}")


# ------------------------------------------------------------------------------------ memory
def group_memory():
    # an out-of-memory exception in the workers: reported with the run it hit, exit 1, no abort
    d = fresh("oom")
    p = replicate(d, trials=100000000, extra=["--threads", "2"], expect=1, preexec_fn=limits(address_space=1 << 30))
    check("out of memory" in p.stderr and "run 0" in p.stderr, f"out of memory is reported: {p.stderr!r}")
    # threads that cannot start (24 stacks of 256 MiB do not fit in 2 GiB): the others do the work
    # (64 runs per data set: 128 per network shape, 24 batches of 16, one per thread asked for)
    d = fresh("threads")
    p = replicate(d, runs=64, trials=2, extra=["--threads", "24"], expect=0,
                  preexec_fn=limits(address_space=2 << 30, stack=256 << 20))
    check("cannot start worker thread" in p.stderr, f"the missing threads are noted: {p.stderr!r}")
    threads = load_json(os.path.join(d, "manifest.json")).get("options", {}).get("threads", 0)
    check(1 <= threads < 24, f"manifest threads {threads}")


GROUPS = {"options": group_options, "trace": group_trace, "lock": group_lock, "disk": group_disk,
          "merge": group_merge, "interrupt": group_interrupt, "report": group_report, "memory": group_memory}
SANITIZED = False


def main():
    global SRL, TRACE, WORK, SANITIZED
    ap = argparse.ArgumentParser()
    ap.add_argument("--srl", required=True)
    ap.add_argument("--trace")
    ap.add_argument("--work", required=True)
    ap.add_argument("--group", required=True, choices=sorted(GROUPS))
    ap.add_argument("--sanitized", action="store_true", help="the programs are built with AddressSanitizer")
    a = ap.parse_args()
    SRL, TRACE, WORK, SANITIZED = os.path.abspath(a.srl), a.trace and os.path.abspath(a.trace), \
        os.path.abspath(a.work), a.sanitized
    if SIZE not in ("full", "reduced"):
        sys.exit(f"SRL_TEST_SIZE={SIZE}: expected full or reduced")
    if a.group == "trace" and not (TRACE and os.path.exists(TRACE)):
        sys.exit(f"--trace {TRACE}: srl_trace is not built (cmake --build --preset host-release builds it)")
    shutil.rmtree(WORK, ignore_errors=True)
    os.makedirs(WORK)
    start = time.time()
    GROUPS[a.group]()
    print(f"cli:{a.group}: {passed} passed, {failed} failed in {time.time() - start:.1f} s")
    return 1 if failed or passed == 0 else 0


if __name__ == "__main__":
    sys.exit(main())
