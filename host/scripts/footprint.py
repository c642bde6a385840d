#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Footprint and cost of the srl firmware on the Cortex-M and RISC-V targets, as a Markdown report.

Run through host/scripts/footprint.sh (which checks the tools). Without options, for every
target and scalar type in TARGETS it builds, in <build-dir>/<cpu>, the example application
(firmware/app) for that learner and scalar in the paper's 6x7x6 shape, and the benchmark
firmware (firmware/bench), and writes the whole report (docs/FOOTPRINT.md). With any of
--shape IxHxO, --learner NAME, --scalar S, --target CPU it measures that one configuration
instead (the others at their defaults: 6x7x6, SSRL, float, cortex-m4f), in
<build-dir>/custom-<cpu>, and prints one table row (or, with --json, the measured fields).
For each configuration it
  - reads the app ELF's sections (<prefix>objdump -h, the target's binutils): flash and
    static RAM, and the size of its static Agent object (<prefix>nm -S, agent_storage);
  - runs the app under QEMU on its built-in synthetic data set: the stack peak the
    runtime's stack painting saw;
  - runs the benchmark under QEMU with -icount shift=0: ticks (Cortex-M: SysTick; RISC-V:
    instret) of a calibration loop, of N trials, of N forward passes and of N Gaussian
    draws, and the stack the trials used; ticks become instructions as 1e9 / f instructions
    per tick.
A benchmark, not a test; it fails (exit 1) only when something cannot be built or run, or
when the calibration loop does not read as its known instruction count; bad options exit 2.
Standard library only; run with /usr/bin/python3.
"""
import argparse
import datetime
import json
import os
import re
import shutil
import subprocess
import sys
import time

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.dont_write_bytecode = True
sys.path.insert(0, os.path.join(ROOT, "host", "experiment"))
import registry  # noqa: E402

# The SysTick (processor) clock of QEMU's machines: SYSCLK_FRQ of hw/arm/mps2.c (all MPS2
# FPGA images) and HCLK_FRQ of hw/arm/nrf51_soc.c. The calibration loop checks these.
MPS2_HZ = 25_000_000
MICROBIT_HZ = 16_000_000
# RISC-V's instret counter follows QEMU's virtual time under -icount: one tick per ns, i.e.
# per instruction at shift=0 (a "clock" of 1e9 ticks per second in the formula above).
INSTRET_HZ = 1_000_000_000
ICOUNT_SHIFT = 0  # -icount shift=0: 2^0 ns of virtual time per instruction

DEFAULT_SHAPE = "6x7x6"  # the paper's 6x6 network, the report's shape
OTHER_LEARNERS = [l.alias for l in registry.learners() if l.alias != "SSRL"]  # in float on the M4F
TARGETS = [
    # name, toolchain (toolchains/cortex-<cpu>.cmake), QEMU machine, SysTick Hz, variants
    ("Cortex-M0", "m0", "microbit", MICROBIT_HZ, ["SSRL:q16_16", "SSRL:q4_12"]),
    ("Cortex-M3", "m3", "mps2-an385", MPS2_HZ, ["SSRL:q16_16", "SSRL:q4_12", "SSRL:float"]),
    ("Cortex-M4F", "m4f", "mps2-an386", MPS2_HZ,
     ["SSRL:float", "SSRL:q16_16"] + [f"{l}:float" for l in OTHER_LEARNERS]),
    ("Cortex-M7", "m7", "mps2-an500", MPS2_HZ, ["SSRL:float", "SSRL:double", "SSRL:q16_16"]),
    # name, toolchain (toolchains/<cpu>.cmake), ...
    ("RV32IMAC", "rv32imac", "virt", INSTRET_HZ, ["SSRL:q16_16", "SSRL:q4_12", "SSRL:float"]),
    ("RV32IMAFC", "rv32imafc", "virt", INSTRET_HZ, ["SSRL:float"]),
]
# Also built with -O2 (CMake Release with -O2 instead of -O3): what the optimisation level costs.
O2_VARIANTS = {"m0": ["SSRL:q16_16", "SSRL:q4_12"], "m4f": ["SSRL:float", "SSRL:q16_16"]}

# The footprint targets (docs/FOOTPRINT.md, "Against the targets").
AGENT_RAM_LIMIT = 2048      # bytes, q16_16 SSRL 6x6
FLASH_LIMIT = 32 * 1024     # bytes, the whole example
TRIAL_LIMITS = {("m4f", "float"): 3000, ("m0", "q4_12"): 10000}  # instructions per trial

CALIBRATION_TOLERANCE_TICKS = 1
# ... or this many instructions, when a tick is one instruction: between the two readings lie
# the loop's argument, the call, the return and one of the readings (5 on RISC-V at -Os).
CALIBRATION_TOLERANCE_INSTRUCTIONS = 16


def is_riscv(cpu):
    return cpu.startswith("rv")


def target_name(cpu):
    """The --target spelling of a TARGETS entry: cortex-m0 ... cortex-m7, rv32imac, rv32imafc."""
    return cpu if is_riscv(cpu) else f"cortex-{cpu}"


def tools(cpu):
    """The programs a target's build and run need (footprint.sh checks cmake, ninja and python3)."""
    prefix = "riscv64-unknown-elf-" if is_riscv(cpu) else "arm-none-eabi-"
    return [prefix + "g++", prefix + "objdump", prefix + "nm",
            "qemu-system-riscv32" if is_riscv(cpu) else "qemu-system-arm"]


def require_tools(cpus):
    missing = []
    for cpu in cpus:
        missing += [t for t in tools(cpu) if shutil.which(t) is None and t not in missing]
    if missing:
        print(f"footprint.sh: missing: {' '.join(missing)} (host/scripts/install-deps.sh installs them)",
              file=sys.stderr)
        sys.exit(1)


def binutil(cpu, tool):
    """The target's binutils program (objdump, nm, ...)."""
    return ("riscv64-unknown-elf-" if is_riscv(cpu) else "arm-none-eabi-") + tool


def toolchain_file(cpu):
    return os.path.join(ROOT, "toolchains", f"{cpu}.cmake" if is_riscv(cpu) else f"cortex-{cpu}.cmake")


def fail(message):
    print(f"footprint: error: {message}", file=sys.stderr)
    sys.exit(1)


def run(cmd, timeout=600, check=True, **kw):
    try:
        p = subprocess.run(cmd, stdin=subprocess.DEVNULL, capture_output=True, text=True, timeout=timeout, **kw)
    except subprocess.TimeoutExpired:
        fail(f"timed out after {timeout} s: {' '.join(cmd)}")
    if check and p.returncode != 0:
        fail(f"exit status {p.returncode}: {' '.join(cmd)}\n--- stdout:\n{p.stdout[-3000:]}\n--- stderr:\n{p.stderr[-3000:]}")
    return p


def build(build_dir, cpu, variants, jobs, o2=False, shape=DEFAULT_SHAPE, tree_name=None):
    tree = os.path.join(build_dir, tree_name or (cpu + ("-O2" if o2 else "")))
    build_type = ["-DCMAKE_BUILD_TYPE=Release", "-DCMAKE_CXX_FLAGS_RELEASE=-O2 -DNDEBUG"] if o2 else \
        ["-DCMAKE_BUILD_TYPE=MinSizeRel"]  # as the firmware presets
    run(["cmake", "-S", ROOT, "-B", tree, "-G", "Ninja",
         f"-DCMAKE_TOOLCHAIN_FILE={toolchain_file(cpu)}", *build_type,
         "-DSRL_BUILD_FIRMWARE=ON", "-DSRL_FW_BENCH=ON", f"-DSRL_FW_SHAPE={shape}",
         f"-DSRL_FW_BENCH_VARIANTS={';'.join(variants)}"])
    cmd = ["cmake", "--build", tree, "--target", "fw_bench_all", "--parallel", str(jobs)]
    p = run(cmd, check=False)
    overflow = re.search(r"region `(\w+)' overflowed by (\d+) bytes", p.stdout + p.stderr)
    if p.returncode != 0 and overflow:
        fail(f"{target_name(cpu)} ({cached(tree, 'SRL_QEMU_MACHINE')}): {', '.join(variants)} in shape {shape} does not "
             f"fit: the linker's {overflow.group(1)} region overflowed by {int(overflow.group(2)):,} bytes "
             "(a smaller shape, a 16-bit scalar or a target with more memory; the build log: "
             f"cmake --build {tree} --target fw_bench_all)")
    if p.returncode != 0:
        fail(f"exit status {p.returncode}: {' '.join(cmd)}\n--- stdout:\n{p.stdout[-3000:]}\n--- stderr:\n{p.stderr[-3000:]}")
    return tree


def sections(cpu, elf):
    """(flash bytes, static RAM bytes) from the allocated sections of `elf`."""
    out = run([binutil(cpu, "objdump"), "-h", elf]).stdout.splitlines()
    flash = ram = 0
    for i, line in enumerate(out):
        m = re.match(r"\s*\d+\s+(\S+)\s+([0-9a-f]+)\s+([0-9a-f]+)\s+([0-9a-f]+)\s", line)
        if not m or i + 1 >= len(out):
            continue
        flags = out[i + 1]
        if "ALLOC" not in flags:
            continue
        size = int(m.group(2), 16)
        if "READONLY" not in flags:
            ram += size             # .data, .bss (and the small data on RISC-V)
        if "LOAD" in flags:
            flash += size           # vectors, code + read-only data, .data's initial values
    return flash, ram


def symbol_size(cpu, elf, name):
    for line in run([binutil(cpu, "nm"), "-S", "-C", elf]).stdout.splitlines():
        parts = line.split()
        if len(parts) >= 4 and re.search(rf"(^|::){re.escape(name)}$", " ".join(parts[3:])):
            return int(parts[1], 16)
    fail(f"no symbol {name} in {elf}")


def cached(tree, name):
    """A variable of the build tree's CMakeCache.txt."""
    with open(os.path.join(tree, "CMakeCache.txt")) as f:
        for line in f:
            m = re.match(rf"{re.escape(name)}:[A-Z]+=(.*)$", line.rstrip("\n"))
            if m:
                return m.group(1)
    fail(f"{tree}: no {name} in CMakeCache.txt")


def qemu(tree, machine, elf, icount, append=None):
    # The build tree's QEMU program and options (firmware/CMakeLists.txt: SRL_QEMU_SYSTEM, SRL_QEMU_OPTIONS).
    options = [o for o in cached(tree, "SRL_QEMU_OPTIONS").split(";") if o]
    cmd = [cached(tree, "SRL_QEMU_SYSTEM"), "-M", machine, *options, "-nographic",
           "-semihosting-config", "enable=on,target=native"]
    if icount:
        cmd += ["-icount", f"shift={ICOUNT_SHIFT},align=off"]
    cmd += ["-kernel", elf]
    if append:
        cmd += ["-append", append]
    return run(cmd, timeout=300)


def fields(text, record):
    for line in text.splitlines():
        if line.startswith(record + " "):
            return {k: v for k, v in re.findall(r"(\w+)=(\S+)", line)}
    fail(f"no '{record}' record in the benchmark output:\n{text}")


def measure(tree, cpu, machine, hz, variant):
    learner, scalar = variant.split(":")
    bench_dir = os.path.join(tree, "firmware", "bench")
    app = os.path.join(bench_dir, f"fw_bench_app_{learner}_{scalar}.elf")
    bench = os.path.join(bench_dir, f"fw_bench_{learner}_{scalar}.elf")
    r = {"cpu": cpu, "learner": learner, "scalar": scalar}
    r["flash"], r["ram"] = sections(cpu, app)
    r["agent"] = symbol_size(cpu, app, "agent_storage")

    p = qemu(tree, machine, app, icount=False)
    m = re.search(r"(\d+) trials; Agent (\d+) B, static RAM (\d+) B, stack peak (\d+) B", p.stderr)
    if not m:
        fail(f"{app}: no summary line on standard error:\n{p.stderr}")
    r["app_rows"], agent, static_ram, r["app_stack"] = (int(g) for g in m.groups())
    if agent != r["agent"] or static_ram != r["ram"]:
        fail(f"{app}: sizeof(Agent) {agent} / static RAM {static_ram} from the firmware disagree with "
             f"the ELF ({r['agent']} / {r['ram']})")

    p = qemu(tree, machine, bench, icount=True)
    r["shape"] = fields(p.stdout, "fw_bench")["shape"]
    instr_per_tick = 1e9 / hz / (1 << ICOUNT_SHIFT)
    cal = fields(p.stdout, "calibration")
    expected, ticks = int(cal["instructions"]), int(cal["ticks"])
    r["cal_expected"], r["cal_measured"] = expected, ticks * instr_per_tick
    if abs(r["cal_measured"] - expected) > max(CALIBRATION_TOLERANCE_TICKS * instr_per_tick,
                                               CALIBRATION_TOLERANCE_INSTRUCTIONS):
        fail(f"{bench} on {machine}: the calibration loop of {expected} instructions read as {ticks} "
             f"ticks = {r['cal_measured']:.0f} instructions at {instr_per_tick} instructions per tick: "
             "the tick-to-instruction conversion (counter clock or -icount) is not what this script assumes")
    sizes = fields(p.stdout, "sizes")
    r["snapshot"] = int(sizes["snapshot"])
    if int(sizes["agent"]) != r["agent"]:
        fail(f"{bench}: sizeof(Agent) {sizes['agent']} differs from the app's {r['agent']}")
    t = fields(p.stdout, "trials")
    if int(t["rejected"]) != 0:
        fail(f"{bench}: {t['rejected']} of {t['n']} trials were rejected")
    r["trials"] = int(t["n"])
    r["per_trial"] = int(t["ticks"]) * instr_per_tick / r["trials"]
    r["learner_stack"] = int(t["stack"])
    a = fields(p.stdout, "act")
    r["per_act"] = int(a["ticks"]) * instr_per_tick / int(a["n"])
    n = fields(p.stdout, "normals")
    r["normals"] = int(n["n"])
    r["per_normal"] = (int(n["ticks"]) - int(n["loop_ticks"])) * instr_per_tick / r["normals"]
    r["loop_per_normal"] = int(n["loop_ticks"]) * instr_per_tick / r["normals"]
    return r


def version(cmd):
    try:
        return subprocess.run(cmd, capture_output=True, text=True).stdout.splitlines()[0].strip()
    except (OSError, IndexError):
        return "unknown"


def kib(b):
    return f"{b / 1024:.1f} KiB"


def scalar_label(r):
    s, cpu = r["scalar"], r["cpu"]
    if s not in ("float", "double"):
        return s
    hardware = cpu == "m7" or (cpu in ("m4f", "rv32imafc") and s == "float")  # fpv5-d16 / fpv4-sp-d16 / F
    return f"{s} ({'FPU' if hardware else 'soft'})"


def table(rows, names, learner_column):
    head = ["target"] + (["learner"] if learner_column else []) + [
        "scalar", "flash (B)", "static RAM (B)", "Agent (B)", "Agent::Snapshot (B)", "stack, app (B)",
        "stack, trial (B)", "instr/trial", "of which act()", "instr/normal draw"]
    out = ["| " + " | ".join(head) + " |", "|" + "|".join(["---"] + ["---:" if i > (1 + learner_column) else "---"
                                                            for i in range(1, len(head))]) + "|"]
    for r in rows:
        cells = [names[r["cpu"]]] + ([r["learner"]] if learner_column else []) + [
            scalar_label(r), f"{r['flash']:,}", f"{r['ram']:,}", f"{r['agent']:,}", f"{r['snapshot']:,}",
            f"{r['app_stack']:,}", f"{r['learner_stack']:,}", f"{r['per_trial']:,.0f}", f"{r['per_act']:,.0f}",
            f"{r['per_normal']:.1f}"]
        out.append("| " + " | ".join(cells) + " |")
    return "\n".join(out)


def verdict(ok):
    return "**met**" if ok else "**NOT met**"


def o2_table(results, o2_results, names):
    head = ["target", "scalar", "flash -Os (B)", "flash -O2 (B)", "instr/trial -Os", "instr/trial -O2",
            "act() -O2", "normal draw -O2", "stack, trial -O2 (B)"]
    out = ["| " + " | ".join(head) + " |", "|---|---|" + "---:|" * (len(head) - 2)]
    for q in o2_results:
        r = next(x for x in results if all(x[k] == q[k] for k in ("cpu", "learner", "scalar")))
        out.append("| " + " | ".join([
            names[q["cpu"]], scalar_label(q), f"{r['flash']:,}", f"{q['flash']:,}", f"{r['per_trial']:,.0f}",
            f"{q['per_trial']:,.0f}", f"{q['per_act']:,.0f}", f"{q['per_normal']:.1f}", f"{q['learner_stack']:,}"]) + " |")
    return "\n".join(out)


def report(results, o2_results, names, machines, elapsed):
    def get(cpu, scalar, learner="SSRL"):
        return next((r for r in results if r["cpu"] == cpu and r["scalar"] == scalar and r["learner"] == learner), None)

    ssrl = [r for r in results if r["learner"] == "SSRL"]
    others = [r for r in results if r["cpu"] == "m4f" and r["scalar"] == "float"]
    shape = DEFAULT_SHAPE
    L = []
    L.append("# srl firmware: footprint and cost per trial (measured)")
    L.append("")
    riscv = any(is_riscv(r["cpu"]) for r in results)
    riscv_tools = (f"{version(['riscv64-unknown-elf-g++', '--version'])}, " if riscv else "")
    L.append(f"Generated by `host/scripts/footprint.sh` on {datetime.date.today().isoformat()} "
             f"({elapsed:.0f} s): {version(['arm-none-eabi-g++', '--version'])}, {riscv_tools}"
             f"{version(['qemu-system-arm', '--version'])}; build type MinSizeRel (`-Os`, as the firmware presets), "
             f"shape {shape} (the paper's 6x6 network: 6 inputs, 7 hidden units, 6 outputs), default `srl::Params`.")
    L.append("")
    L.append("## SSRL 6x6 on every target")
    L.append("")
    L.append(table(ssrl, names, learner_column=False))
    L.append("")
    L.append("## The six learners on the Cortex-M4F, float")
    L.append("")
    L.append(table(others, names, learner_column=True))
    L.append("")
    if o2_results:
        L.append("## -Os against -O2 (SSRL 6x6)")
        L.append("")
        L.append("The tables above are `-Os` (MinSizeRel, as the firmware presets). The same code built with "
                 "`-O2` (Release, `-O2 -DNDEBUG`):")
        L.append("")
        L.append(o2_table(results, o2_results, names))
        L.append("")
    L.append("## Against the targets")
    L.append("")
    q16 = [r for r in ssrl if r["scalar"] == "q16_16"]
    worst = max(q16, key=lambda r: r["agent"])
    L.append(f"- Agent RAM, SSRL 6x6 in q16_16, under {AGENT_RAM_LIMIT:,} B: "
             + ", ".join(f"{names[r['cpu']]} {r['agent']:,} B" for r in q16)
             + f" ({verdict(worst['agent'] < AGENT_RAM_LIMIT)}).")
    big = max(results, key=lambda r: r["flash"])
    L.append(f"- Flash of the whole example under {kib(FLASH_LIMIT)}: largest {big['flash']:,} B "
             f"({names[big['cpu']]}, {big['learner']} {big['scalar']}); every configuration "
             f"{verdict(all(r['flash'] < FLASH_LIMIT for r in results))}"
             + ("" if all(r["flash"] < FLASH_LIMIT for r in results) else
                " (over: " + ", ".join(f"{names[r['cpu']]} {r['learner']} {r['scalar']} {r['flash']:,} B"
                                       for r in results if r["flash"] >= FLASH_LIMIT) + ")") + ".")
    for (cpu, scalar), limit in TRIAL_LIMITS.items():
        r = get(cpu, scalar)
        if r:
            L.append(f"- {names[cpu]} {scalar}, at most {limit:,} instructions per trial: {r['per_trial']:,.0f} "
                     f"({r['per_trial'] / limit:.2f}x the target; {verdict(r['per_trial'] <= limit)}).")
    for cpu, scalar in (("m0", "q4_12"), ("m0", "q16_16"), ("m4f", "float")):
        r = get(cpu, scalar)
        if r:
            S = 42  # SSRL 6x7x6 draws H*J = 42 normals per trial
            L.append(f"- Gaussian draw, {names[cpu]} {scalar}: {r['per_normal']:.1f} instructions "
                     f"({S} per SSRL trial = {S * r['per_normal']:,.0f}, {S * r['per_normal'] / r['per_trial']:.0%} "
                     f"of the trial).")
    L.append("")
    L.append("## Fixed point against floating point")
    L.append("")
    f4, q4 = get("m4f", "float"), get("m4f", "q16_16")
    if f4 and q4:
        L.append(f"On the Cortex-M4F, float (hardware FPU) takes {f4['per_trial']:,.0f} instructions per trial "
                 f"({f4['per_act']:,.0f} in act()) and q16_16 {q4['per_trial']:,.0f} ({q4['per_act']:,.0f}): "
                 f"q16_16 costs {q4['per_trial'] / f4['per_trial']:.2f}x float's instructions. A normal draw is "
                 f"{f4['per_normal']:.1f} instructions in float, {q4['per_normal']:.1f} in q16_16 (the integer "
                 f"ziggurat). q16_16 saves RAM: the Agent is {q4['agent']:,} B against {f4['agent']:,} B (float "
                 f"writes every update into a second bank of the weights and switches to it only when all are finite; fixed point "
                 f"saturates and updates in place), static RAM {q4['ram']:,} B against {f4['ram']:,} B; flash is "
                 f"{q4['flash']:,} B against {f4['flash']:,} B.")
        L.append("")
    a, b = get("m0", "q16_16"), get("m0", "q4_12")
    if a and b:
        L.append(f"On the Cortex-M0 (no FPU, no 32x32->64 multiply instruction), q16_16 takes {a['per_trial']:,.0f} "
                 f"instructions per trial ({a['per_act']:,.0f} in act()) and q4_12 {b['per_trial']:,.0f} "
                 f"({b['per_act']:,.0f}): q4_12 costs {b['per_trial'] / a['per_trial']:.2f}x q16_16's. "
                 f"The Agent is {b['agent']:,} B in q4_12 against {a['agent']:,} B in q16_16 (16-bit values); "
                 f"q16_16 is slower because every product is a 32 x 32 -> 64-bit multiply, which the M0 has no "
                 f"instruction for: srl forms it from four 16 x 16 -> 32-bit `muls` on 32-bit words "
                 f"(`SRL_NO_LONG_MULTIPLY`, docs/FIXED_POINT.md; a libgcc `__aeabi_lmul` call would be ~60 "
                 f"instructions), where q4_12's is one `muls`. Flash {b['flash']:,} B against {a['flash']:,} B, "
                 f"static RAM {b['ram']:,} B against {a['ram']:,} B. "
                 f"A normal draw costs {b['per_normal']:.1f} and {a['per_normal']:.1f} instructions "
                 f"(the same integer ziggurat; its fast path is one word, one compare, the four-`muls` product "
                 f"and one rounding to the format).")
        L.append("")
    rv_a, rv_b, rv_f = get("rv32imac", "q16_16"), get("rv32imac", "q4_12"), get("rv32imafc", "float")
    m3_a, m3_b = get("m3", "q16_16"), get("m3", "q4_12")
    if rv_a and rv_b and m3_a and m3_b:
        L.append("## RISC-V against Cortex-M")
        L.append("")
        text = (f"On the RV32IMAC (no FPU; the M extension forms a 32 x 32 -> 64-bit product with `mul` and "
                f"`mulh`, so srl uses the native product there, `SRL_NO_LONG_MULTIPLY` = 0), q16_16 takes "
                f"{rv_a['per_trial']:,.0f} instructions per trial ({rv_a['per_act']:,.0f} in act()) and q4_12 "
                f"{rv_b['per_trial']:,.0f} ({rv_b['per_act']:,.0f}), against {m3_a['per_trial']:,.0f} and "
                f"{m3_b['per_trial']:,.0f} on the Cortex-M3 (`smull`). The Agent is the same size on both "
                f"({rv_a['agent']:,} B and {rv_b['agent']:,} B); flash is {rv_a['flash']:,} B and "
                f"{rv_b['flash']:,} B against {m3_a['flash']:,} B and {m3_b['flash']:,} B.")
        rv_s = get("rv32imac", "float")
        if rv_s:
            text += f" Float in software (libgcc) costs {rv_s['per_trial']:,.0f} instructions per trial there."
        if rv_f:
            text += (f" On the RV32IMAFC (single-precision F extension) float takes {rv_f['per_trial']:,.0f} "
                     f"({rv_f['per_act']:,.0f} in act())")
            f4 = get("m4f", "float")
            text += f", against {f4['per_trial']:,.0f} on the Cortex-M4F." if f4 else "."
        L.append(text)
        L.append("")
    L.append("## How these were measured")
    L.append("")
    L.append("- **Flash, static RAM**: the allocated sections of the example application's ELF "
             "(`arm-none-eabi-objdump -h`): flash = vector table + `.text` (code and read-only data) + "
             "`.ARM.exidx` + the initial values of `.data`; static RAM = `.data` + `.bss` (RISC-V: "
             "`riscv64-unknown-elf-objdump -h`, no `.ARM.exidx`, the small data `.sdata`/`.sbss` within "
             "`.data`/`.bss`). The ELF is "
             "firmware/app built for that learner and scalar (`fw_bench_app_<learner>_<scalar>`, srl_app's "
             "sources and compile definitions; for the preset's own choice it is byte-identical to srl_app). "
             "It includes the semihosting runtime, the CSV parser (soft double on every target but the M7) "
             "and the trace printer, not only the learner.")
    L.append("- **Agent**: `sizeof(Agent)`, the size of the app's static `agent_storage` (`arm-none-eabi-nm -S`, "
             "`riscv64-unknown-elf-nm -S`), "
             "also printed by the firmware; **Agent::Snapshot** is what `snapshot()`/`restore()` hold: "
             "weights, sigmas, this trial's noise, r_hat, the generators and the trial count (a checkpoint, `<srl/checkpoint.hpp>`, is those values plus a 48-byte header and a CRC: docs/RELIABILITY.md).")
    L.append("- **Stack, app**: the deepest stack the example application used over a run of its built-in "
             "200-row synthetic data set, from the startup code's stack painting (free RAM filled with a "
             "pattern at reset, scanned at the end). It includes main()'s I/O buffers (command line 512 B, "
             "file buffers 2 x 256 B). **Stack, trial**: the benchmark repaints the free RAM and reports the "
             "deepest stack that act() + reward() + learn() reached below the caller's frame. Both are the "
             "peaks of these runs (no recursion in the learner, so the path is the same on every trial).")
    cal = ", ".join(f"{machines[cpu] + (f' ({names[cpu]})' if is_riscv(cpu) else '')} "
                    f"{next(r['cal_measured'] for r in results if r['cpu'] == cpu):,.0f}"
                    for cpu in names if any(r["cpu"] == cpu for r in results))
    L.append(f"- **Instructions**: QEMU runs the benchmark firmware (firmware/bench) with `-icount shift=0`, so "
             "virtual time advances exactly 1 ns per executed guest instruction, and the firmware reads the "
             "SysTick counter (processor clock, 24 bits, counting down; QEMU clocks it at 25 MHz on the MPS2 "
             "boards and 16 MHz on the micro:bit) before and after the code under test: instructions = ticks x "
             "1e9 / f, i.e. 40 per tick on MPS2 and 62.5 on the micro:bit, to +-1 tick per reading. The DWT "
             "cycle counter is no use: QEMU 7.2 does not implement the DWT (DWT_CTRL and DWT_CYCCNT read 0 "
             "even with DEMCR.TRCENA set), and the M0 has none. On RISC-V the firmware reads the `instret` "
             "counter (`rdinstret`), which QEMU derives from the same virtual time under `-icount`: one tick per "
             "instruction, exact. Check: a loop of exactly 10,000 x (100 `nop` + `subs` + `bne`; RISC-V: "
             f"`addi` + `bnez`) = 1,020,000 instructions reads as {cal} instructions"
             + (" (on RISC-V the count is exact: the excess is the loop's argument, call and return, and one "
                "of the two readings)." if riscv else "."))
    L.append(f"- **Per trial**: {results[0]['trials']:,} trials of `act()` + `srl::reward()` + `learn()` (the "
             "app's loop without the CSV parsing and trace printing) over 128 rows of the synthetic data "
             "(values k/10000 of the Park-Miller sequence of firmware/cmake/synthetic_csv.cmake, seed 12345) "
             "used cyclically, Agent seed 1; divided by the trial count, including the loop's few instructions. "
             "**of which act()**: the same rows through act() alone. The cost depends little on the data (the "
             "ziggurat's rare slow path and the fixed-point saturation branches are the data-dependent paths).")
    L.append(f"- **Normal draw**: {results[0]['normals']:,} draws of `scalar_traits<T>::standard_normal` "
             "(the ziggurat the Agent uses for its noise), minus the same loop without the draw "
             f"(about {results[0]['loop_per_normal']:.0f} instructions per iteration).")
    L.append("- The SysTick method was also checked once by hand against QEMU's own instruction trace "
             "(`-singlestep -d exec,nochain`, one log line per executed instruction, runs with trials=128 and "
             "trials=256 differenced): the two agreed to 0.1% (M0 q16_16 and M4F float).")
    L.append("- These are executed instructions (QEMU's count), not cycles: on real cores loads, stores, taken "
             "branches and (M4F) `vdiv`/`vsqrt` take several cycles, so cycles exceed these counts by a "
             "core-dependent factor. The counts also move by about 1% with the compiler's inlining choices "
             "(the benchmark's translation unit is not the app's).")
    return "\n".join(L) + "\n"


def parse_shape(text):
    """(inputs, hidden, outputs) of IxHxO, each a positive integer; None if malformed."""
    m = re.fullmatch(r"([1-9][0-9]{0,4})x([1-9][0-9]{0,4})x([1-9][0-9]{0,4})", text)
    return tuple(int(g) for g in m.groups()) if m else None


def one_configuration(args, ap):
    """--shape/--learner/--scalar/--target: build, run and print that one configuration."""
    by_name = {target_name(cpu): (name, cpu, machine, hz) for name, cpu, machine, hz, _ in TARGETS}
    learners = [l.alias for l in registry.learners()]
    scalars = [s.name for s in registry.scalars()]
    shape = args.shape or DEFAULT_SHAPE
    if parse_shape(shape) is None:
        ap.error(f"--shape {shape!r}: expected <inputs>x<hidden>x<outputs>, positive integers (e.g. 6x7x6)")
    learner = args.learner or "SSRL"
    if learner not in learners:
        ap.error(f"--learner {learner!r}: not a learner of include/srl/learners.def ({', '.join(learners)})")
    scalar = args.scalar or "float"
    if scalar not in scalars:
        ap.error(f"--scalar {scalar!r}: not a scalar of host/experiment/include/srl/host/scalars.def "
                 f"({', '.join(scalars)})")
    target = (args.target or "cortex-m4f").lower()
    if target not in by_name:
        ap.error(f"--target {args.target!r}: not one of {', '.join(by_name)}")
    name, cpu, machine, hz = by_name[target]
    require_tools([cpu])
    variant = f"{learner}:{scalar}"
    print(f"footprint: {name} ({machine}): building {variant} {shape}", file=sys.stderr, flush=True)
    start = time.monotonic()
    tree = build(args.build_dir, cpu, [variant], args.jobs, shape=shape, tree_name=f"custom-{cpu}")
    r = measure(tree, cpu, machine, hz, variant)
    if r["shape"] != shape:
        fail(f"the benchmark firmware reports shape {r['shape']}, not the requested {shape}")
    elapsed = time.monotonic() - start
    if args.json:
        text = json.dumps(dict(r, target=target, machine=machine), indent=2, sort_keys=True) + "\n"
    else:
        text = (f"{learner} {shape} in {scalar} on the {name} ({machine}), MinSizeRel (`-Os`), default "
                f"`srl::Params`, measured by `host/scripts/footprint.sh` in {elapsed:.0f} s "
                "(the columns: docs/FOOTPRINT.md, \"How these were measured\"):\n\n"
                + table([r], {cpu: name}, learner_column=True) + "\n")
    if args.out:
        out = os.path.abspath(args.out)
        os.makedirs(os.path.dirname(out), exist_ok=True)
        with open(out, "w") as f:
            f.write(text)
    sys.stdout.write(text)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("out", nargs="?", help="the Markdown report to write (default <build-dir>/FOOTPRINT.md; "
                    "with a configuration option: nothing is written unless given)")
    ap.add_argument("--build-dir", default=os.environ.get("SRL_FOOTPRINT_BUILD_DIR", os.path.join(ROOT, "build", "footprint")))
    ap.add_argument("--jobs", type=int, default=int(os.environ.get("SRL_FOOTPRINT_JOBS", "2")))
    one = ap.add_argument_group("one configuration (any of these: measure it alone instead of the report)")
    one.add_argument("--shape", help=f"<inputs>x<hidden>x<outputs> (default {DEFAULT_SHAPE})")
    one.add_argument("--learner", help="an alias of include/srl/learners.def (default SSRL)")
    one.add_argument("--scalar", help="float, double, q16_16 or q4_12 (default float)")
    one.add_argument("--target", help="cortex-m0, cortex-m3, cortex-m4f, cortex-m7, rv32imac or rv32imafc "
                     "(default cortex-m4f)")
    one.add_argument("--json", action="store_true", help="print the measured fields as JSON instead of a table row")
    args = ap.parse_args()
    if args.jobs < 1:
        ap.error(f"--jobs {args.jobs}: must be at least 1")
    if args.shape or args.learner or args.scalar or args.target or args.json:
        one_configuration(args, ap)
        return
    require_tools([cpu for _, cpu, *_ in TARGETS])
    out = os.path.abspath(args.out or os.path.join(args.build_dir, "FOOTPRINT.md"))
    start = time.monotonic()
    names = {cpu: name for name, cpu, *_ in TARGETS}
    machines = {cpu: machine for _, cpu, machine, *_ in TARGETS}
    results = []
    o2_results = []
    for name, cpu, machine, hz, variants in TARGETS:
        print(f"footprint: {name} ({machine}): building {', '.join(variants)}", file=sys.stderr, flush=True)
        tree = build(args.build_dir, cpu, variants, args.jobs)
        for v in variants:
            results.append(measure(tree, cpu, machine, hz, v))
        if cpu in O2_VARIANTS:
            print(f"footprint: {name} ({machine}): building {', '.join(O2_VARIANTS[cpu])} with -O2",
                  file=sys.stderr, flush=True)
            tree = build(args.build_dir, cpu, O2_VARIANTS[cpu], args.jobs, o2=True)
            for v in O2_VARIANTS[cpu]:
                o2_results.append(measure(tree, cpu, machine, hz, v))
    text = report(results, o2_results, names, machines, time.monotonic() - start)
    os.makedirs(os.path.dirname(out), exist_ok=True)
    with open(out, "w") as f:
        f.write(text)
    sys.stdout.write(text)
    print(f"footprint: wrote {out}", file=sys.stderr)


if __name__ == "__main__":
    main()
