#!/usr/bin/env python3
"""pencil reference: runs the real POV-Ray deterministically, writes the PNG it was asked for,
caches by the content of the scene and its includes, and says what to install when POV-Ray is
missing."""
import argparse
import os
import shutil
import struct
import subprocess
import sys
import tempfile

checks = []


def check(name, ok, detail=""):
    checks.append(ok)
    print(("PASS " if ok else "FAIL ") + name + ("" if ok else f": {detail}"))


def png_header(path):
    with open(path, "rb") as f:
        data = f.read(33)
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        return None
    width, height, depth, colour = struct.unpack(">IIBB", data[16:26])
    return width, height, depth, colour


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--pencil", required=True)
    pencil = os.path.abspath(ap.parse_args().pencil)
    with tempfile.TemporaryDirectory() as tmp:
        # A scene outside POV-Ray's readable folders (here: the working folder, the build tree
        # under ctest) would be refused by its restricted mode; pencil must cope.
        scene_dir = tempfile.mkdtemp(prefix="pencil-ref-scene-", dir=os.getcwd())
        with open(os.path.join(scene_dir, "part.inc"), "w") as f:
            f.write("#declare Col = rgb <1, 0.5, 0.2>;\n")
        scene = os.path.join(scene_dir, "ball.pov")
        with open(scene, "w") as f:
            f.write("// -w24 -h18\n#version 3.7;\n#include \"part.inc\"\nglobal_settings { assumed_gamma 1.0 }\n"
                    "camera { location <0, 0, -3> look_at 0 }\nlight_source { <2, 3, -4> rgb 1 }\n"
                    "sphere { 0, 1 pigment { color Col } }\n")
        cache = os.path.join(tmp, "cache")
        out = os.path.join(tmp, "ref.png")

        def run(*extra, env=None):
            return subprocess.run([pencil, "reference", scene, "-o", out, "--cache-dir", cache, *extra],
                                  capture_output=True, text=True, env=env)

        r = run("--bits", "16", "--linear")
        check("renders a 16-bit linear PNG at the header size", r.returncode == 0 and png_header(out) == (24, 18, 16, 2),
              f"exit {r.returncode}, {r.stderr.strip()}, header {png_header(out) if os.path.exists(out) else None}")
        r = run("--bits", "16", "--linear")
        check("a second run comes from the cache", r.returncode == 0 and "cached" in r.stderr, r.stderr)
        with open(os.path.join(scene_dir, "part.inc"), "w") as f:
            f.write("#declare Col = rgb <0.2, 0.5, 1>;\n")
        r = run("--bits", "16", "--linear")
        check("changing an included file invalidates the cache", r.returncode == 0 and "cached" not in r.stderr,
              r.stderr)
        r = run("-W", "8", "-H", "6")
        check("an 8-bit sRGB PNG at an explicit size", r.returncode == 0 and png_header(out) == (8, 6, 8, 2),
              f"{r.stderr.strip()} {png_header(out) if os.path.exists(out) else None}")
        # Without POV-Ray on PATH: a clear message and status 2, no output file.
        os.remove(out)
        bare = os.path.join(tmp, "bin")
        os.makedirs(bare)
        env = dict(os.environ, PATH=bare)
        r = run("--no-cache", env=env)
        check("says what to install when POV-Ray is missing",
              r.returncode == 2 and "apt-get install povray" in r.stderr and not os.path.exists(out), r.stderr)
        with open(scene, "a") as f:
            f.write("sphere { 0, }\n")
        r = run("--no-cache")
        check("a scene POV-Ray rejects gives status 2 and POV-Ray's message",
              r.returncode == 2 and "POV-Ray failed" in r.stderr and not os.path.exists(out), r.stderr)
        shutil.rmtree(scene_dir, ignore_errors=True)
    passed = sum(checks)
    print(f"{passed} passed, {len(checks) - passed} failed")
    return 0 if passed == len(checks) else 1


if __name__ == "__main__":
    sys.exit(main())
