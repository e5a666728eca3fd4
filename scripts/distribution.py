#!/usr/bin/env python3
"""POV-Ray's distribution scenes (package povray-examples) against pencil's parser.

  distribution.py scan  --pencil BIN [--examples DIR] [--write LIST]
      parse every scene, report which parse and what blocks the others (by feature),
      and optionally write the list of scenes that parse with only supported features.
  distribution.py check --pencil BIN --list LIST
      parse every scene of the list; each must parse (used by the test suite).
  distribution.py render --pencil BIN --list LIST [--size WxH]
      render every scene of the list with pencil and with POV-Ray (16-bit linear, at the
      scene's header size unless --size), compare, and report how many agree: at least
      99.9 % of pixels within 4/65535.
"""
import argparse
import collections
import concurrent.futures
import os
import re
import subprocess
import sys

EXAMPLES = "/usr/share/doc/povray/examples"


SCRATCH = None  # working directory of the parses: what scenes #write lands there, not beside them


def parse(pencil, path):
    global SCRATCH
    if SCRATCH is None:
        import tempfile
        SCRATCH = tempfile.mkdtemp(prefix="pencil-distribution-")
    try:
        r = subprocess.run([pencil, "parse", os.path.abspath(path)], cwd=SCRATCH,
                           capture_output=True, text=True, timeout=120)
    except subprocess.TimeoutExpired:
        return False, "timeout after 120 s"
    if r.returncode == 0:
        return True, ""
    first = next((l for l in r.stderr.splitlines() if ": error: " in l), r.stderr.strip()[:200])
    return False, first


def reason(message):
    m = re.search(r"unsupported feature '([^']+)'", message)
    if m:
        return "unsupported: " + m.group(1).split(" in ")[0]
    m = re.search(r"error: (.*)", message)
    return "error: " + (m.group(1)[:90] if m else message[:90])


def scenes_under(root):
    found = []
    for dirpath, _, files in os.walk(root):
        for f in files:
            if f.endswith(".pov"):
                found.append(os.path.join(dirpath, f))
    return sorted(found)


def scan(args):
    if not os.path.isdir(args.examples):
        print(f"no distribution scenes at {args.examples}: install povray-examples")
        return 1
    scenes = scenes_under(args.examples)
    with concurrent.futures.ThreadPoolExecutor(max_workers=os.cpu_count() or 2) as pool:
        results = list(pool.map(lambda p: (p, *parse(args.pencil, p)), scenes))
    ok = [p for p, good, _ in results if good]
    reasons = collections.Counter(reason(msg) for _, good, msg in results if not good)
    print(f"{len(ok)} of {len(scenes)} distribution scenes parse with only supported features\n")
    print("what blocks the others (first error of each scene):")
    for r, n in reasons.most_common():
        print(f"  {n:4d}  {r}")
    if args.verbose:
        for p, good, msg in results:
            if not good:
                print(f"{os.path.relpath(p, args.examples)}: {msg}")
    if args.write:
        with open(args.write, "w") as f:
            f.write("# POV-Ray 3.7 distribution scenes (povray-examples) that use only supported features.\n")
            f.write("# Paths are relative to " + EXAMPLES + "; regenerate with scripts/distribution.py scan --write.\n")
            for p in ok:
                f.write(os.path.relpath(p, args.examples) + "\n")
    return 0


def check(args):
    with open(args.list) as f:
        names = [l.strip() for l in f if l.strip() and not l.startswith("#")]
    if not os.path.isdir(args.examples):
        print(f"no distribution scenes at {args.examples}: install povray-examples")
        print(f"0 passed, {len(names)} failed")
        return 1
    passed = failed = 0
    with concurrent.futures.ThreadPoolExecutor(max_workers=os.cpu_count() or 2) as pool:
        results = list(pool.map(lambda n: (n, *parse(args.pencil, os.path.join(args.examples, n))), names))
    for name, good, msg in results:
        if good:
            passed += 1
        else:
            failed += 1
            print(f"FAIL {name}: {msg}")
    print(f"{passed} passed, {failed} failed")
    return 1 if failed else 0


def render(args):
    import json
    import tempfile
    with open(args.list) as f:
        names = [l.strip() for l in f if l.strip() and not l.startswith("#")]
    args.pencil, args.examples = os.path.abspath(args.pencil), os.path.abspath(args.examples)
    agree = 0
    with tempfile.TemporaryDirectory(prefix="pencil-distribution-") as tmp:
        for name in names:
            scene = os.path.join(args.examples, name)
            stem = name.replace("/", "_")[:-4]
            # Ours as EXR, so that pencil mode's predicted error per pixel is part of the allowance.
            ours, ref, report = (os.path.join(tmp, stem + s) for s in ("-ours.exr", "-ref.png", ".json"))
            size = ["-W", args.size.split("x")[0], "-H", args.size.split("x")[1]] if args.size else []
            # In the scratch folder: what a scene #writes (the portfolio pages) must not land here.
            r1 = subprocess.run([args.pencil, "render", scene, "-o", ours, "--mode", args.mode, "--quiet"] + size,
                                capture_output=True, text=True, cwd=tmp)
            r2 = subprocess.run([args.pencil, "reference", scene, "-o", ref, "--bits", "16", "--linear", "--quiet"] + size,
                                capture_output=True, text=True, cwd=tmp)
            if r1.returncode or r2.returncode:
                print(f"FAIL {name}: render {r1.returncode} {r1.stderr.strip()[:200]} / reference {r2.returncode} "
                      f"{r2.stderr.strip()[:200]}")
                continue
            subprocess.run([args.pencil, "compare", ours, ref, "--floor", str(4 / 65535), "--report", report,
                            "--quiet"], capture_output=True)
            with open(report) as f:
                rep = json.load(f)
            share = rep["pixels_within"] / rep["pixels"] if "pixels_within" in rep else rep.get("share_within", 0)
            ok = share >= 0.999
            agree += ok
            print(f"{'PASS' if ok else 'FAIL'} {name}: {share * 100:.3f} % within, max diff {rep.get('max_diff')}")
    print(f"{agree} of {len(names)} listed distribution scenes agree with POV-Ray ({args.mode} mode: >= 99.9 % of "
          f"pixels within their predicted error + 4/65535)")
    return 0


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = ap.add_subparsers(dest="command", required=True)
    s = sub.add_parser("scan")
    s.add_argument("--pencil", required=True)
    s.add_argument("--examples", default=EXAMPLES)
    s.add_argument("--write")
    s.add_argument("-v", "--verbose", action="store_true")
    c = sub.add_parser("check")
    c.add_argument("--pencil", required=True)
    c.add_argument("--examples", default=EXAMPLES)
    c.add_argument("--list", required=True)
    rd = sub.add_parser("render")
    rd.add_argument("--pencil", required=True)
    rd.add_argument("--examples", default=EXAMPLES)
    rd.add_argument("--list", required=True)
    rd.add_argument("--size")
    rd.add_argument("--mode", default="pencil", choices=["pencil", "exact"])
    args = ap.parse_args()
    args.pencil = os.path.abspath(args.pencil)
    return {"scan": scan, "check": check, "render": render}[args.command](args)


if __name__ == "__main__":
    sys.exit(main())
