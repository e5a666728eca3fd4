#!/usr/bin/env python3
"""Animation frames (+KFI/+KFF/+KI/+KF, +SF/+EF): pencil's frames match POV-Ray's frames of the
same animation, a frame rendered alone (as a scheduler would, here GNU parallel) is
bit-identical to the same frame of the whole run, and the names carry padded frame numbers."""
import argparse
import filecmp
import os
import shutil
import subprocess
import sys
import tempfile

checks = []


def check(name, ok, detail=""):
    checks.append(ok)
    print(("PASS " if ok else "FAIL ") + name + ("" if ok else f": {detail}"))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--pencil", required=True)
    args = ap.parse_args()
    pencil = os.path.abspath(args.pencil)
    scene = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "scenes", "anim", "orbit.pov")
    frames = ["+KFI1", "+KFF12", "+KI0", "+KF1"]
    size = ["-W", "48", "-H", "36"]
    with tempfile.TemporaryDirectory(prefix="pencil-anim-") as tmp:
        whole = os.path.join(tmp, "whole")
        os.makedirs(whole)
        r = subprocess.run([pencil, "render", scene, "-o", os.path.join(whole, "orbit.png"), "--mode", "exact", *frames, *size,
                            "--bits", "16", "--linear", "--quiet"], capture_output=True, text=True)
        names = sorted(os.listdir(whole))
        want = [f"orbit{n:02d}.png" for n in range(1, 13)]
        check("twelve frames named orbit01.png .. orbit12.png", r.returncode == 0 and names == want,
              f"{r.returncode} {r.stderr.strip()} {names}")
        # POV-Ray renders the same animation; its frames must agree with ours.
        povray = shutil.which("povray")
        check("POV-Ray is installed", povray is not None)
        if povray:
            pov = os.path.join(tmp, "pov")
            os.makedirs(pov)
            shutil.copy(scene, pov)
            subprocess.run([povray, "+Iorbit.pov", "+Oorbit.png", *frames, "+W48", "+H36", "-A", "-D", "+WT1", "-GA",
                            "+FN16", "File_Gamma=1.0"], cwd=pov, capture_output=True)
            for n in (1, 5, 12):
                ours, ref = os.path.join(whole, f"orbit{n:02d}.png"), os.path.join(pov, f"orbit{n:02d}.png")
                c = subprocess.run([pencil, "compare", ours, ref, "--quiet"], capture_output=True, text=True)
                check(f"frame {n} agrees with POV-Ray's frame {n}", c.returncode == 0, c.stdout + c.stderr)
        # The scheduler recipe: one job per frame with +SF/+EF, run by GNU parallel.
        parallel = shutil.which("parallel")
        check("GNU parallel is installed", parallel is not None)
        if parallel:
            split = os.path.join(tmp, "split")
            os.makedirs(split)
            cmd = (f"'{pencil}' render '{scene}' -o '{split}/orbit.png' --mode exact {' '.join(frames)} +SF{{}} +EF{{}} "
                   f"{' '.join(size)} --bits 16 --linear --quiet")
            r = subprocess.run([parallel, "-j2", cmd, ":::"] + [str(n) for n in range(1, 13)], capture_output=True,
                               text=True)
            same = r.returncode == 0 and all(filecmp.cmp(os.path.join(whole, f), os.path.join(split, f), shallow=False)
                                             for f in want)
            check("frames rendered one per job by GNU parallel are bit-identical to the whole run", same,
                  r.stderr.strip()[-300:])
    passed = sum(checks)
    print(f"{passed} passed, {len(checks) - passed} failed")
    return 0 if passed == len(checks) else 1


if __name__ == "__main__":
    sys.exit(main())
