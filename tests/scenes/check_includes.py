#!/usr/bin/env python3
"""Parses a scene that includes each standard POV-Ray include file the parser supports, and
checks that what the files declare is usable (a colour, a finish, a texture, a macro, a
function, a transform macro) by using it in an object."""
import argparse
import os
import subprocess
import sys
import tempfile

INCLUDE_DIR = "/usr/share/povray-3.7/include"

# Each include file with a scene fragment that uses something it declares.
CHECKS = {
    "colors.inc": "sphere { 0, 1 pigment { color MediumAquamarine } }",
    "finish.inc": "sphere { 0, 1 finish { Shiny } }",
    "metals.inc": "sphere { 0, 1 texture { T_Brass_3A } }",
    "golds.inc": "sphere { 0, 1 texture { T_Gold_5C } }",
    "glass.inc": "sphere { 0, 1 material { texture { pigment { Col_Glass_Clear } finish { F_Glass5 } } interior { I_Glass1 } } }",
    "shapes.inc": "object { Cylinder_Y scale 0.5 } object { Disk_X }",
    "consts.inc": "#if (e < 2.7 | e > 2.72) #error \"e wrong\" #end sphere { 0, 1 }",
    "math.inc": "#if (abs(sind(30) - 0.5) > 1e-12) #error \"sind wrong\" #end sphere { 0, max3(1, 2, 3) }",
    "transforms.inc": "sphere { 0, 1 transform { Axis_Rotate_Trans(<1, 1, 0>, 30) } }",
}


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--pencil", required=True)
    args = ap.parse_args()
    if not os.path.isdir(INCLUDE_DIR):
        print(f"POV-Ray's include files are missing ({INCLUDE_DIR}): install povray-includes")
        print("0 passed, 1 failed")
        return 1
    passed = failed = 0
    with tempfile.TemporaryDirectory() as tmp:
        for inc, use in CHECKS.items():
            scene = os.path.join(tmp, inc.replace(".", "_") + ".pov")
            with open(scene, "w") as f:
                f.write(f'#version 3.7;\n#include "{inc}"\n{use}\n')
            r = subprocess.run([args.pencil, "parse", scene, "--json"], capture_output=True, text=True)
            if r.returncode == 0 and '"objects":[' in r.stdout and '"objects":[]' not in r.stdout:
                passed += 1
                print(f"PASS {inc}")
            else:
                failed += 1
                print(f"FAIL {inc} (exit {r.returncode})\n{r.stderr}")
    print(f"{passed} passed, {failed} failed")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
