# SPDX-License-Identifier: MIT
"""The runner of the report tests: every check function in turn, a line per check, a traceback
for each failure, and exit status 1 when any failed."""

import traceback


def run(checks, cleanup=None):
    passed = failed = 0
    for fn in checks:
        try:
            fn()
            passed += 1
            print(f"ok   {fn.__name__}")
        except Exception:
            failed += 1
            print(f"FAIL {fn.__name__}")
            traceback.print_exc()
    if cleanup is not None:
        cleanup()
    print(f"{passed} passed, {failed} failed")
    return 1 if failed else 0
