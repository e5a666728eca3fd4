#!/usr/bin/env python3
"""Regions: parts of an image rendered as separate jobs (here by GNU parallel, with POV-Ray's
+SR/+ER options and with --region fractions) and put together by `pencil assemble` give a
file byte-identical to the whole render."""
import argparse
import filecmp
import os
import shutil
import subprocess
import sys
import tempfile


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--pencil", required=True)
    pencil = os.path.abspath(ap.parse_args().pencil)
    scene = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "scenes", "default.pov")
    results = []
    with tempfile.TemporaryDirectory(prefix="pencil-regions-") as tmp:
        size = ["-W", "80", "-H", "60"]
        whole = os.path.join(tmp, "whole.png")
        subprocess.run([pencil, "render", scene, "-o", whole, *size, "--quiet"], check=True)
        parallel = shutil.which("parallel")
        if not parallel:
            print("FAIL GNU parallel is not installed (scripts/setup.sh installs it)")
            results.append(False)
        else:
            # Four bands of 15 rows, one job each: +SR{first} +ER{last}.
            cmd = (f"'{pencil}' render '{scene}' -o '{tmp}/band{{1}}.png' -W 80 -H 60 +SR{{1}} +ER{{2}} --quiet")
            subprocess.run([parallel, "-j2", "--link", cmd, ":::", "1", "16", "31", "46", ":::", "15", "30", "45", "60"],
                           check=True)
            parts = [os.path.join(tmp, f"band{r}.png") for r in (1, 16, 31, 46)]
            joined = os.path.join(tmp, "joined.png")
            subprocess.run([pencil, "assemble", joined, *parts, "--quiet"], check=True)
            ok = filecmp.cmp(whole, joined, shallow=False)
            print(("PASS" if ok else "FAIL") + " four row bands rendered by GNU parallel assemble to the whole image")
            results.append(ok)
        # Quadrants with --region fractions.
        quads = []
        for i, (x0, y0, x1, y1) in enumerate([(0, 0, .5, .5), (.5, 0, 1, .5), (0, .5, .5, 1), (.5, .5, 1, 1)]):
            out = os.path.join(tmp, f"quad{i}.png")
            subprocess.run([pencil, "render", scene, "-o", out, *size, "--region", f"{x0:.1f},{y0:.1f},{x1:.1f},{y1:.1f}",
                            "--quiet"], check=True)
            quads.append(out)
        joined = os.path.join(tmp, "quads.png")
        subprocess.run([pencil, "assemble", joined, *quads, "--quiet"], check=True)
        ok = filecmp.cmp(whole, joined, shallow=False)
        print(("PASS" if ok else "FAIL") + " four --region quadrants assemble to the whole image")
        results.append(ok)
    print(f"{sum(results)} passed, {len(results) - sum(results)} failed")
    return 0 if all(results) else 1


if __name__ == "__main__":
    sys.exit(main())
