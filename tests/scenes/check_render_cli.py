#!/usr/bin/env python3
"""pencil render's pencil-mode options from the shell: the error map and the EXR error channels
are written, the statistics report pencil mode, and bad values are refused with a clear message
and exit status 2, writing nothing.

Python 3 standard library only.
"""
import argparse
import json
import os
import subprocess
import sys
import tempfile

SCENE = """#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1, -4> look_at <0, 0.5, 0> }
light_source { <-3, 5, -4> color rgb 1 }
plane { y, 0 pigment { checker color rgb 0.8, color rgb 0.3 } }
sphere { <0, 0.6, 0>, 0.6 pigment { color rgb <0.8, 0.4, 0.2> } finish { phong 0.5 } }
"""


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--pencil", required=True)
    args = ap.parse_args()
    failures = []

    def check(name, ok, detail=""):
        print(("PASS " if ok else "FAIL ") + name + ("" if ok else ": " + detail))
        if not ok:
            failures.append(name)

    with tempfile.TemporaryDirectory(prefix="pencil-cli-") as tmp:
        scene = os.path.join(tmp, "s.pov")
        with open(scene, "w") as f:
            f.write(SCENE)
        exr, png, emap, stats = (os.path.join(tmp, n) for n in ("o.exr", "o.png", "map.png", "stats.json"))
        r = subprocess.run([args.pencil, "render", scene, "-o", exr, "-W", "64", "-H", "48", "--error-map", emap,
                            "--tolerance", "2", "--stats-json", stats, "--quiet"], capture_output=True, text=True)
        check("pencil mode renders with an error map and statistics", r.returncode == 0, r.stderr)
        with open(emap, "rb") as f:
            check("the error map is a PNG", f.read(8) == b"\x89PNG\r\n\x1a\n")
        with open(exr, "rb") as f:
            head = f.read(4096)
        check("the EXR carries the error channels", b"error.R" in head and b"error.G" in head and b"error.B" in head)
        with open(stats) as f:
            s = json.load(f)
        check("the statistics say pencil mode at the given tolerance",
              s.get("mode") == "pencil" and s.get("tolerance") == 2 and s["pencil"]["pencils"] > 0, json.dumps(s)[:300])
        r = subprocess.run([args.pencil, "render", scene, "-o", exr, "-W", "64", "-H", "48", "--mode", "exact",
                            "--stats-json", stats, "--quiet"], capture_output=True, text=True)
        with open(stats) as f:
            check("exact mode is available", r.returncode == 0 and json.load(f).get("mode") == "exact", r.stderr)
        r = subprocess.run([args.pencil, "render", "--help"], capture_output=True, text=True)
        check("render --help prints the usage", r.returncode == 0 and "--tolerance" in r.stdout, r.stderr)
        for bad, words in ((["--tolerance", "-1"], "--tolerance"), (["--tolerance", "abc"], "--tolerance"),
                           (["--mode", "fast"], "--mode"), (["--error-map", os.path.join(tmp, "m.jpg")], ".png")):
            out = os.path.join(tmp, "bad.png")
            r = subprocess.run([args.pencil, "render", scene, "-o", out, "-W", "16", "-H", "12"] + bad,
                               capture_output=True, text=True)
            check(f"refused: {' '.join(bad[:1] + [os.path.basename(bad[1])])}",
                  r.returncode == 2 and words in r.stderr and not os.path.exists(out), r.stderr.strip())
        # Outputs that would fail or destroy an input are refused before any work, leaving
        # every file as it was; a statistics file that cannot be written takes the frame's
        # image with it.
        with open(scene) as f:
            scene_text = f.read()
        img = os.path.join(tmp, "img.png")
        for name, extra, words in (
                ("--stats-json over the scene", ["-o", img, "--stats-json", scene], "same file"),
                ("--stats-json over the image", ["-o", os.path.join(tmp, "s.pov.png"), "--error-map", img,
                                                 "--stats-json", os.path.join(tmp, "s.pov.png")], "same file"),
                ("--error-map over the image", ["-o", img, "--error-map", img], "same file"),
                ("--stats-json in a missing folder", ["-o", img, "--stats-json", os.path.join(tmp, "none", "s.json")],
                 "does not exist"),
                ("--stats-json on a folder", ["-o", img, "--stats-json", tmp], "is a folder"),
                ("an unwritable --stats-json", ["-o", img, "--stats-json", "/proc/pencil-stats.json"], "statistics"),
                ("a negative limit", ["-o", img, "--max-iterations", "-1"], "--max-iterations")):
            r = subprocess.run([args.pencil, "render", scene, "-W", "16", "-H", "12", "--quiet"] + extra,
                               capture_output=True, text=True)
            with open(scene) as f:
                intact = f.read() == scene_text
            left = [n for n in os.listdir(tmp) if n in ("img.png", "s.pov.png")]
            check(f"refused: {name}", r.returncode == 2 and words in r.stderr and intact and not left,
                  f"exit {r.returncode}, {r.stderr.strip()!r}, scene intact {intact}, left {left}")
        r = subprocess.run([args.pencil, "render", scene, "-o", img, "-W", "16", "-H", "12", "--quiet",
                            "--region", "1,1,1e10,1e10"], capture_output=True, text=True)
        check("a region bound past the image is clamped to it", r.returncode == 0, r.stderr.strip())
        r = subprocess.run([args.pencil, "compare", img, img, "--report", img], capture_output=True, text=True)
        check("refused: compare --report over an input", r.returncode == 2 and "same file" in r.stderr and
              open(img, "rb").read(8) == b"\x89PNG\r\n\x1a\n", r.stderr.strip())
        r = subprocess.run([args.pencil, "parse", "/dev/zero"], capture_output=True, text=True, timeout=30)
        check("refused: a device for a scene", r.returncode == 2 and "regular file" in r.stderr, r.stderr.strip())
    print(f"{len(failures)} failed")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
