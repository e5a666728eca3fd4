#!/usr/bin/python3
"""How much colour interpolation across pencils could save at most, measured with an oracle.

For each scene, render it in exact mode (16-bit linear PNG), cut the image into n x n blocks
and interpolate each block bilinearly from the exact colours of its four corner pixels. A
block whose every pixel then lies within T steps of its exact colour (8-bit steps of sRGB and
of linear output, the larger, as pencil's tolerance counts them) is "smooth": interpolation
with a perfect, free error bound could colour it from its corners. The rest must be shaded
pixel by pixel. The share of pixels still shaded (the corners of smooth blocks and every pixel
of the others) is a ceiling on what interpolating final colours can win over shading every
pixel: no rigorous bound can find more smooth blocks than the exact colours show.

    scripts/interpolation_headroom.py [--pencil BIN] [--size 1280x960] [--tolerances 0.5 2]
                                      [--blocks 4 8] [SCENE ...]   (default: scenes/bench/*.pov)
"""
import argparse
import glob
import os
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def steps(linear):
    """8-bit steps of both encodings: sRGB (POV-Ray's file gamma for assumed_gamma 1) and linear."""
    import numpy as np
    v = np.clip(linear, 0.0, 1.0)
    srgb = np.where(v <= 0.0031308, 12.92 * v, 1.055 * np.power(v, 1 / 2.4) - 0.055)
    return srgb * 255.0, v * 255.0


def smooth_blocks(image, n, tolerance):
    """Boolean array over the n x n blocks: within `tolerance` steps of the bilinear interpolant."""
    import numpy as np
    h, w = (image.shape[0] // n) * n, (image.shape[1] // n) * n
    worst = None
    for enc in steps(image[:h, :w]):
        b = enc.reshape(h // n, n, w // n, n, 3).transpose(0, 2, 1, 3, 4)  # (by, bx, y, x, c)
        u = np.linspace(0.0, 1.0, n)
        wy, wx = u[:, None, None], u[None, :, None]
        c00, c01 = b[:, :, :1, :1], b[:, :, :1, -1:]
        c10, c11 = b[:, :, -1:, :1], b[:, :, -1:, -1:]
        interp = (1 - wy) * (1 - wx) * c00 + (1 - wy) * wx * c01 + wy * (1 - wx) * c10 + wy * wx * c11
        e = np.abs(interp - b).max(axis=(2, 3, 4))
        worst = e if worst is None else np.maximum(worst, e)
    return worst <= tolerance


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("scenes", nargs="*")
    ap.add_argument("--pencil", default=os.path.join(ROOT, "build", "app", "pencil"))
    ap.add_argument("--size", default="1280x960")
    ap.add_argument("--tolerances", nargs="*", type=float, default=[0.5, 2.0])
    ap.add_argument("--blocks", nargs="*", type=int, default=[4, 8])
    args = ap.parse_args()
    try:
        import numpy  # noqa: F401
        import matplotlib.image as mpimg
    except ImportError:
        sys.exit("interpolation_headroom: numpy and matplotlib are needed (scripts/setup.sh installs them)")
    if any(n < 2 for n in args.blocks):
        sys.exit("interpolation_headroom: blocks must be at least 2 pixels wide")
    scenes = args.scenes or sorted(glob.glob(os.path.join(ROOT, "scenes", "bench", "*.pov")))
    w, h = args.size.lower().split("x")
    print("| scene | block | T | smooth blocks | pixels still shaded | ceiling on the gain |")
    print("|---|---|---|---|---|---|")
    with tempfile.TemporaryDirectory() as tmp:
        for scene in scenes:
            out = os.path.join(tmp, "exact.png")
            subprocess.run([args.pencil, "render", scene, "-o", out, "-W", w, "-H", h, "--mode", "exact",
                            "--bits", "16", "--linear", "--quiet"], check=True)
            image = mpimg.imread(out)[:, :, :3].astype("float64")
            name = os.path.splitext(os.path.basename(scene))[0]
            for n in args.blocks:
                for t in args.tolerances:
                    smooth = smooth_blocks(image, n, t)
                    share = smooth.mean()
                    shaded = share * 4 / (n * n) + (1 - share)
                    print(f"| {name} | {n}x{n} | {t:g} | {100 * share:.1f} % | {100 * shaded:.1f} % | "
                          f"{1 / shaded:.2f}x |")


if __name__ == "__main__":
    main()
