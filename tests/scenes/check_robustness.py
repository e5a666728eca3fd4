#!/usr/bin/env python3
"""Every input the fuzzer found that once crashed, hung or overflowed the parser
(scenes/fuzz-findings/) must now end within the time limit with status 0, or with status 2 and
a located message (FILE:LINE:COL: error: ...) on the first line of stderr."""
import argparse
import glob
import os
import re
import subprocess
import sys


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--pencil", required=True)
    ap.add_argument("--dir", default=os.path.join(os.path.dirname(__file__), "..", "..", "scenes", "fuzz-findings"))
    ap.add_argument("--timeout", type=float, default=30)
    args = ap.parse_args()
    pencil = os.path.abspath(args.pencil)
    files = sorted(glob.glob(os.path.join(args.dir, "*.pov")))
    passed = failed = 0
    for path in files:
        name = os.path.basename(path)
        try:
            r = subprocess.run([pencil, "parse", name], cwd=os.path.dirname(path), capture_output=True,
                               text=True, errors="replace", timeout=args.timeout)
        except subprocess.TimeoutExpired:
            failed += 1
            print(f"FAIL {name}: no exit within {args.timeout:.0f} s")
            continue
        first = next((l for l in r.stderr.splitlines() if ": error: " in l), "")
        ok = r.returncode == 0 or (r.returncode == 2 and re.match(r"^[^:\s]+:\d+:\d+: error: ", first))
        if ok:
            passed += 1
            print(f"PASS {name} (exit {r.returncode})")
        else:
            failed += 1
            print(f"FAIL {name}: exit {r.returncode}, first error line {first!r}")
    if not files:
        print("no fuzz findings found")
        failed += 1
    print(f"{passed} passed, {failed} failed")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
