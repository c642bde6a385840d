#!/usr/bin/env bash
# README command 2: install what is missing (Debian packages), then run every test:
# the host suite in Debug and under AddressSanitizer + UndefinedBehaviorSanitizer,
# the firmware under QEMU for every firmware preset (Cortex-M, RISC-V), and the bounded fuzz run.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
cd "$root"
bash host/scripts/install-deps.sh test
start=$SECONDS
workflows=(host-debug host-asan)
# every other workflow preset of CMakePresets.json that belongs to the test matrix
mapfile -t extra < <(/usr/bin/python3 -c '
import json
names = [w["name"] for w in json.load(open("CMakePresets.json"))["workflowPresets"]]
print("\n".join(n for n in names if n.startswith("firmware-") or n == "fuzz"))')
workflows+=("${extra[@]}")
# The firmware parity tests compare with host programs (srl, srl_trace): build them once
# here rather than once per firmware preset.
if [ "${#extra[@]}" -gt 0 ]; then
  echo "==== host tools for the firmware parity tests"
  cmake --preset host-release >/dev/null
  cmake --build --preset host-release --target srl_cli srl_trace
  export SRL_HOST_SRL_TOOL="$root/build/host-release/host/cli/srl"
  export SRL_HOST_TRACE_TOOL="$root/build/host-release/host/srl_trace"
fi
log="$(mktemp)"
trap 'rm -f "$log"' EXIT
for w in "${workflows[@]}"; do
  echo "==== workflow $w ($((SECONDS - start)) s so far)"
  cmake --workflow --preset "$w" 2>&1 | tee -a "$log"
done
# one closing line over every workflow's CTest summary ("N% tests passed, F tests failed out of T")
total=$(sed -n 's/.*tests passed, \([0-9]*\) tests failed out of \([0-9]*\).*/\1 \2/p' "$log" |
        awk '{f += $1; t += $2} END {print t - f, f}')
echo "==== all ${#workflows[@]} workflows passed in $((SECONDS - start)) s: ${workflows[*]}"
echo "total: ${total% *} passed, ${total#* } failed"
