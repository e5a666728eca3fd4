#!/usr/bin/python3
"""Run time against error: pencil (exact mode) and the real POV-Ray 3.7, side by side.

  scripts/bench.py [--quick] [--out DIR] [--scenes A.pov ...] [--sizes 1280x960 ...]
                   [--threads N] [--repeat R]

For each scene (default: scenes/bench/*.pov) and size, the renderers run interleaved, R times
each, with the same number of threads; the median wall time is reported. pencil's error is
measured against POV-Ray's 16-bit linear reference (from `pencil reference`, deterministic,
cached): max, mean, 99.9th percentile, and the share of pixels within 4 quanta. Writes
DIR/bench.csv and DIR/bench.md. The binary is $PENCIL when set, else build/app/pencil.
"""
import argparse
import csv
import glob
import json
import os
import shutil
import statistics
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, "tests", "render"))
from run_render_golden import read_png  # noqa: E402  (the project's 16-bit PNG reader)

FLOOR = 4  # quanta of the 16-bit reference


def timed(cmd, cwd=None):
    start = time.perf_counter()
    r = subprocess.run(cmd, cwd=cwd, capture_output=True, text=True)
    elapsed = time.perf_counter() - start
    if r.returncode != 0:
        raise RuntimeError(f"{' '.join(cmd)} failed ({r.returncode}): {r.stderr[-500:]}")
    return elapsed


def errors(ours, ref):
    w1, h1, m1, a = read_png(ours)
    w2, h2, m2, b = read_png(ref)
    assert (w1, h1) == (w2, h2)
    diffs = []
    for y in range(h2):
        for x in range(w2):
            diffs.append(max(abs(a[y][x][c] - b[y][x][c]) for c in range(3)))
    diffs.sort()
    n = len(diffs)
    p999 = diffs[min(n - 1, int(0.999 * n))]
    within = sum(1 for d in diffs if d <= FLOOR) / n
    return diffs[-1] / m2, p999 / m2, sum(diffs) / n / m2, within


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--quick", action="store_true", help="small sizes, one repetition")
    ap.add_argument("--out", default=os.path.join(ROOT, "out", "bench"))
    ap.add_argument("--scenes", nargs="*")
    ap.add_argument("--sizes", nargs="*")
    ap.add_argument("--threads", type=int, default=os.cpu_count() or 1)
    ap.add_argument("--repeat", type=int, default=3)
    args = ap.parse_args()
    pencil = os.path.abspath(os.environ.get("PENCIL", os.path.join(ROOT, "build", "app", "pencil")))
    povray = shutil.which("povray")
    if not povray:
        sys.exit("bench: POV-Ray is not installed (scripts/setup.sh installs it)")
    scenes = args.scenes or sorted(glob.glob(os.path.join(ROOT, "scenes", "bench", "*.pov")))
    sizes = args.sizes or (["320x240"] if args.quick else ["1280x960"])
    repeat = 1 if args.quick else args.repeat
    os.makedirs(args.out, exist_ok=True)
    rows = []
    with tempfile.TemporaryDirectory(prefix="pencil-bench-") as tmp:
        for scene in scenes:
            scene = os.path.abspath(scene)
            name = os.path.splitext(os.path.basename(scene))[0]
            # POV-Ray's restricted file access reads /tmp: give it a copy of the scene's folder.
            pov_dir = os.path.join(tmp, name)
            shutil.copytree(os.path.dirname(scene), pov_dir, dirs_exist_ok=True)
            for size in sizes:
                w, h = size.lower().split("x")
                ref = os.path.join(tmp, f"{name}-{size}-ref.png")
                subprocess.run([pencil, "reference", scene, "-o", ref, "-W", w, "-H", h, "--bits", "16", "--linear",
                                "--quiet"], check=True)
                ours = os.path.join(tmp, f"{name}-{size}-ours.png")
                stats = os.path.join(tmp, f"{name}-{size}-stats.json")
                pencil_cmd = [pencil, "render", scene, "-o", ours, "-W", w, "-H", h, "--bits", "16", "--linear",
                              "--threads", str(args.threads), "--quiet", "--stats-json", stats]
                pov_cmd = [povray, "+I" + os.path.basename(scene), "+O" + os.path.join(tmp, "pov.png"), "+W" + w,
                           "+H" + h, "-A", "-D", f"+WT{args.threads}", "-GA", "+FN16", "File_Gamma=1.0"]
                times = {"exact": [], "povray": []}
                for _ in range(repeat):  # interleaved, so both see the same machine state
                    times["exact"].append(timed(pencil_cmd))
                    times["povray"].append(timed(pov_cmd, cwd=pov_dir))
                with open(stats) as f:
                    s = json.load(f)
                rays = sum(s["rays"].values())
                mx, p999, mean, within = errors(ours, ref)
                for renderer in ("exact", "povray"):
                    rows.append({
                        "scene": name, "width": w, "height": h, "renderer": renderer, "tolerance": "",
                        "threads": args.threads, "seconds": f"{statistics.median(times[renderer]):.4f}",
                        "rays": rays if renderer == "exact" else "",
                        "max_error": f"{mx:.3g}" if renderer == "exact" else "0",
                        "p999_error": f"{p999:.3g}" if renderer == "exact" else "0",
                        "mean_error": f"{mean:.3g}" if renderer == "exact" else "0",
                        "within_bound": f"{within:.5f}" if renderer == "exact" else "1",
                    })
                ratio = statistics.median(times["povray"]) / statistics.median(times["exact"])
                print(f"{name:14s} {size:>9s}  exact {statistics.median(times['exact']):7.3f} s  povray "
                      f"{statistics.median(times['povray']):7.3f} s  ({ratio:.2f}x)  max error {mx:.3g}  "
                      f"within {within * 100:.3f} %")
    fields = ["scene", "width", "height", "renderer", "tolerance", "threads", "seconds", "rays", "max_error",
              "p999_error", "mean_error", "within_bound"]
    with open(os.path.join(args.out, "bench.csv"), "w", newline="") as f:
        wr = csv.DictWriter(f, fieldnames=fields)
        wr.writeheader()
        wr.writerows(rows)
    with open(os.path.join(args.out, "bench.md"), "w") as f:
        f.write("| scene | size | threads | pencil exact (s) | POV-Ray 3.7 (s) | speed-up | max error | within 4/65535 |\n")
        f.write("|---|---|---|---|---|---|---|---|\n")
        for i in range(0, len(rows), 2):
            e, p = rows[i], rows[i + 1]
            f.write(f"| {e['scene']} | {e['width']}x{e['height']} | {e['threads']} | {e['seconds']} | {p['seconds']} | "
                    f"{float(p['seconds']) / float(e['seconds']):.2f}x | {e['max_error']} | "
                    f"{float(e['within_bound']) * 100:.3f} % |\n")
    plot(rows, os.path.join(args.out, "bench.png"))
    print(f"wrote {os.path.join(args.out, 'bench.csv')}, bench.md and bench.png")


def plot(rows, path):
    """Time against error per scene: one point per renderer and size (POV-Ray at zero error)."""
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("bench: matplotlib is missing (scripts/setup.sh installs python3-matplotlib); no plot written")
        return
    fig, ax = plt.subplots(figsize=(7, 4.5))
    scenes = sorted({r["scene"] for r in rows})
    for i, scene in enumerate(scenes):
        colour = f"C{i}"
        for r in (r for r in rows if r["scene"] == scene):
            err = max(float(r["max_error"]), 1e-6)  # POV-Ray is the reference: drawn at the floor
            marker = "s" if r["renderer"] == "povray" else "o"
            ax.loglog(float(r["seconds"]), err, marker, color=colour, markersize=8,
                      label=f"{scene} ({r['renderer']}, {r['width']}x{r['height']})")
    ax.set_xlabel("wall time (s, median)")
    ax.set_ylabel("max error against POV-Ray 3.7 (linear)")
    ax.set_title("pencil exact mode (circles) and POV-Ray 3.7 (squares)")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=110)


if __name__ == "__main__":
    main()
