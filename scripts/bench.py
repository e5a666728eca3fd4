#!/usr/bin/python3
"""Run time against error: pencil mode over a tolerance sweep, exact mode and the real POV-Ray 3.7.

  scripts/bench.py [--quick] [--out DIR] [--scenes A.pov ...] [--sizes 1280x960 ...]
                   [--tolerances 0.125 0.25 ...] [--threads N] [--repeat R]
  scripts/bench.py --scaling [--quick] [--out DIR] [--scenes A.pov] [--sizes ...]
  scripts/bench.py --parse [--quick] [--out DIR] [--repeat R]

--scaling measures instead how the median wall time of POV-Ray, exact and pencil mode grows with
the image size (320x240 to 3840x2880 on one scene) and with the object count (100 to 100,000
spheres on a floor, generated, at 640x480), and fits the exponent of each power law; and times a
matte scene with and without glass materials and objects declared but never placed (a renderer
should not pay for them), and the parse time of macro-heavy scenes (10,000 to 400,000 macro
calls) against the parse time POV-Ray reports (DIR/scaling.md and DIR/scaling.csv).
--parse runs only the parse timings: the macro scenes and nested #for/#while loops writing and
reading a 2-D array (10,000 to 360,000 elements), each program's own reported parse time,
interleaved, median of R (at least 5) (DIR/parse.md).

For each scene (default: scenes/bench/*.pov) and size, POV-Ray, pencil's exact mode and pencil
mode at each tolerance run interleaved, R times each, with the same number of threads, each
writing a 16-bit linear PNG; the median wall time is reported, with the peak memory of the
process. Errors are measured against POV-Ray's 16-bit linear reference (`pencil reference`,
deterministic, cached) from one more render of each configuration to EXR with its predicted
error channels, through `pencil compare`: max, mean and 99.9th percentile of the difference, the
share of pixels within the predicted bound plus 4 quanta, and the distribution of |pencil -
exact| / bound. Rays per pixel: the nearest-hit searches through the whole scene (camera,
reflected, refracted and shadow rays), and apart from them the searches through only the
objects a pencil proved are the only ones in reach.

Writes DIR/bench.csv, DIR/bench.md and DIR/bench.png (time against error per scene). A render
that fails is reported as failed in the table. Without POV-Ray the script says how to install
it and measures pencil alone. The binary is $PENCIL when set, else build/app/pencil.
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
from check_pencil_bound import compare  # noqa: E402  (pencil compare with a parsed JSON report)
TOLERANCES = [0.125, 0.25, 0.5, 1, 2, 4]
FIELDS = ["scene", "width", "height", "renderer", "tolerance", "threads", "seconds", "peak_mib", "rays",
          "rays_per_pixel", "proven_per_pixel", "max_error", "p999_error", "mean_error", "within_bound", "bound_ratio_p99",
          "bound_ratio_max", "status"]


def timed(cmd, cwd=None):
    """Wall seconds and peak resident MiB of one run (rusage of that child alone)."""
    # stderr goes to a file: a pipe read only after the end would stall a chatty renderer.
    with tempfile.TemporaryFile() as log:
        start = time.perf_counter()
        proc = subprocess.Popen(cmd, cwd=cwd, stdout=subprocess.DEVNULL, stderr=log)
        _, status, usage = os.wait4(proc.pid, 0)
        elapsed = time.perf_counter() - start
        log.seek(0)
        err = log.read().decode(errors="replace")
    code = os.waitstatus_to_exitcode(status)
    if code != 0:
        raise RuntimeError(f"{os.path.basename(cmd[0])} exited {code}: {err.strip()[-300:]}")
    return elapsed, usage.ru_maxrss / 1024.0


def configurations(tolerances):
    yield ("exact", "", ["--mode", "exact"])
    for t in tolerances:
        yield ("pencil", t, ["--mode", "pencil", "--tolerance", repr(t)])


def measure(scene, size, args, pencil, povray, tmp):
    name = os.path.splitext(os.path.basename(scene))[0]
    w, h = size.lower().split("x")
    dims = ["-W", w, "-H", h, "--threads", str(args.threads), "--quiet"]
    rows = []
    ref = None
    if povray:
        ref = os.path.join(tmp, f"{name}-{size}-ref.png")
        subprocess.run([pencil, "reference", scene, "-o", ref, "-W", w, "-H", h, "--bits", "16", "--linear", "--quiet"],
                       check=True)
    # POV-Ray's restricted file access reads /tmp: give it a copy of the scene's folder.
    pov_dir = os.path.join(tmp, name)
    shutil.copytree(os.path.dirname(scene), pov_dir, dirs_exist_ok=True)
    runs = {}
    if povray:
        runs[("povray", "")] = [povray, "+I" + os.path.basename(scene), "+O" + os.path.join(tmp, "pov.png"), "+W" + w,
                                "+H" + h, "-A", "-D", f"+WT{args.threads}", "-GA", "+FN16", "File_Gamma=1.0"]
    for renderer, tol, extra in configurations(args.tolerances):
        runs[(renderer, tol)] = [pencil, "render", scene, "-o", os.path.join(tmp, "timed.png"), "--bits", "16",
                                 "--linear"] + dims + extra
    times = {k: [] for k in runs}
    peaks = {k: 0.0 for k in runs}
    failed = {}
    for _ in range(args.repeat):  # interleaved, so all see the same machine state
        for key, cmd in runs.items():
            if key in failed:
                continue
            try:
                t, m = timed(cmd, cwd=pov_dir if key[0] == "povray" else None)
                times[key].append(t)
                peaks[key] = max(peaks[key], m)
            except RuntimeError as exc:
                failed[key] = str(exc)
    pixels = int(w) * int(h)
    for key in runs:
        renderer, tol = key
        row = {"scene": name, "width": w, "height": h, "renderer": renderer, "tolerance": tol, "threads": args.threads,
               "status": "ok"}
        if key in failed:
            row["status"] = "failed: " + failed[key].replace("|", "/").replace("\n", " ")[:120]
            rows.append(row)
            continue
        row["seconds"] = f"{statistics.median(times[key]):.4f}"
        row["peak_mib"] = f"{peaks[key]:.0f}"
        if renderer == "povray":
            row.update({"max_error": "0", "p999_error": "0", "mean_error": "0", "within_bound": "1"})
            rows.append(row)
            continue
        # One more render, untimed, to EXR with the error channels, for the error analysis.
        exr = os.path.join(tmp, f"{name}-{size}-{renderer}-{tol}.exr")
        stats = os.path.join(tmp, "stats.json")
        extra = runs[key][runs[key].index("--quiet") + 1:]
        try:
            subprocess.run([pencil, "render", scene, "-o", exr, "--stats-json", stats] + dims + extra, check=True,
                           capture_output=True)
        except subprocess.CalledProcessError as exc:
            row["status"] = "failed: " + exc.stderr.decode(errors="replace").strip()[-120:]
            rows.append(row)
            continue
        with open(stats) as f:
            s = json.load(f)
        # Rays that searched the scene, and rays that only met the objects a pencil proved
        # were the only ones in reach (a far cheaper test).
        row["rays"] = s["searches"]["scene"]
        row["rays_per_pixel"] = f"{s['searches']['scene'] / pixels:.3f}"
        row["proven_per_pixel"] = f"{s['searches']['list'] / pixels:.3f}"
        if ref:
            r = compare(pencil, exr, ref, os.path.join(tmp, "report.json"))
            row.update({"max_error": f"{r['max_diff']:.3g}", "p999_error": f"{r['p999_diff']:.3g}",
                        "mean_error": f"{r['mean_diff']:.3g}", "within_bound": f"{r['share_within']:.5f}"})
        if renderer == "pencil":
            exact_exr = os.path.join(tmp, f"{name}-{size}-exact-.exr")
            b = compare(pencil, exr, exact_exr, os.path.join(tmp, "bound.json"))["bound_ratio"]
            row["bound_ratio_p99"] = f"{b['p99'] or 0:.3g}"
            row["bound_ratio_max"] = f"{b['max'] or 0:.3g}"
        rows.append(row)
    return rows


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--quick", action="store_true", help="small sizes, one repetition, two tolerances (< 5 minutes)")
    ap.add_argument("--out", default=os.path.join(ROOT, "out", "bench"))
    ap.add_argument("--scenes", nargs="*")
    ap.add_argument("--sizes", nargs="*")
    ap.add_argument("--tolerances", nargs="*", type=float)
    ap.add_argument("--threads", type=int, default=os.cpu_count() or 1)
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--scaling", action="store_true",
                    help="instead: time against image size (to 3840x2880) and object count (to 100,000 spheres), "
                         "and a matte scene with and without unused glass declarations")
    ap.add_argument("--parse", action="store_true",
                    help="instead: only the parse times of macro- and loop-heavy scenes against POV-Ray's (DIR/parse.md)")
    args = ap.parse_args()
    pencil = os.path.abspath(os.environ.get("PENCIL", os.path.join(ROOT, "build", "app", "pencil")))
    if not os.access(pencil, os.X_OK):
        sys.exit(f"bench: no pencil binary at {pencil} (build it with scripts/setup.sh, or set PENCIL)")
    povray = shutil.which("povray")
    if not povray:
        print("bench: POV-Ray 3.7 is not installed (run scripts/setup.sh, or apt-get install povray "
              "povray-includes); measuring pencil alone, without errors against it")
    if args.scaling:
        return scaling(args, pencil, povray)
    if args.parse:
        return parse_only(args, pencil, povray)
    scenes = [os.path.abspath(s) for s in (args.scenes or sorted(glob.glob(os.path.join(ROOT, "scenes", "bench", "*.pov"))))]
    args.sizes = args.sizes or (["320x240"] if args.quick else ["1280x960"])
    args.tolerances = args.tolerances or ([0.5, 2] if args.quick else TOLERANCES)
    if args.quick:
        args.repeat = 1
    os.makedirs(args.out, exist_ok=True)
    rows = []
    with tempfile.TemporaryDirectory(prefix="pencil-bench-") as tmp:
        for scene in scenes:
            for size in args.sizes:
                for r in measure(scene, size, args, pencil, povray, tmp):
                    rows.append(r)
                    print(f"{r['scene']:14s} {size:>9s} {r['renderer']:7s} {str(r['tolerance']):>6s} "
                          f"{r.get('seconds', '-'):>8s} s  rays/px {r.get('rays_per_pixel', '-'):>6s}  "
                          f"max error {r.get('max_error', '-'):>9s}  within {r.get('within_bound', '-'):>8s}  "
                          f"{r['status'] if r['status'] != 'ok' else ''}", flush=True)
    with open(os.path.join(args.out, "bench.csv"), "w", newline="") as f:
        wr = csv.DictWriter(f, fieldnames=FIELDS)
        wr.writeheader()
        wr.writerows(rows)
    write_table(rows, os.path.join(args.out, "bench.md"))
    plot(rows, os.path.join(args.out, "bench.png"))
    print(f"wrote {os.path.join(args.out, 'bench.csv')}, bench.md and bench.png")


SPHERES = """// {n} spheres on a checker floor, generated by scripts/bench.py --scaling.
#version 3.7;
global_settings {{ assumed_gamma 1.0 }}
camera {{ location <0, {h}, -{d}> look_at <0, 0, 0> angle 50 }}
light_source {{ <-{d}, {d}, -{d}> color rgb 1 }}
background {{ color rgb <0.3, 0.4, 0.5> }}
plane {{ y, 0 pigment {{ checker color rgb 0.9, color rgb 0.5 scale {s} }} }}
#declare R = seed(5);
#for (I, 0, {k} - 1)
  #for (J, 0, {k} - 1)
    sphere {{ <(I - {k} / 2) * {s}, 0.4 * {s}, (J - {k} / 2) * {s}>, 0.3 * {s}
             pigment {{ color rgb <rand(R), rand(R), rand(R)> }} finish {{ phong 0.4 }} }}
  #end
#end
"""


GLASS = """#declare Lens = material { texture { pigment { color rgbf <1, 1, 1, 0.95> } finish { F_Glass4 } }
                            interior { ior 1.5 } }
#declare Unused = sphere { 0, 1 material { Lens } }
#declare Cluster = union { #for (I, 0, 99) object { Unused translate <I, 0, 0> } #end }
"""


MACROS = """// Macro calls in a loop, generated by scripts/bench.py --scaling.
#version 3.7;
#macro Bump(A, B) #local C = A * 2 + B; C #end
#declare S = 0;
#for (I, 0, {n} - 1)
  #declare S = S + Bump(I, 1) - Bump(I, 0);
#end
camera {{ location <0, 0, -5> look_at 0 }}
sphere {{ 0, 1 pigment {{ rgb S / {n} }} }}
"""


LOOPS = """// Nested loops over a 2-D array, generated by scripts/bench.py --parse.
#version 3.7;
#declare N = {n};
#declare A = array[N][N];
#for (I, 0, N - 1)
  #for (J, 0, N - 1)
    #declare A[I][J] = mod(I * 7 + J * 3, 11) + 0.5 * J;
  #end
#end
#declare S = 0;
#declare I = 0;
#while (I < N)
  #declare J = 0;
  #while (J < N)
    #if (A[I][J] > 5) #declare S = S + A[I][J]; #else #declare S = S - 1; #end
    #declare J = J + 1;
  #end
  #declare I = I + 1;
#end
camera {{ location <0, 0, -5> look_at 0 }}
sphere {{ 0, 1 pigment {{ rgb S / (N * N * 100) }} }}
"""


def parse_scenes(quick):
    """(workload, size, scene text): macro calls (2 per loop iteration) and array elements
    written and read by nested #for and #while loops."""
    calls = [10000, 50000] if quick else [10000, 50000, 200000]
    sides = [100, 200] if quick else [100, 300, 600]
    return ([("macro calls", 2 * n, MACROS.format(n=n)) for n in calls] +
            [("array elements (nested loops)", k * k, LOOPS.format(n=k)) for k in sides])


def parse_times(pencil, povray, tmp, scenes, repeat):
    """The parse time each program reports for itself, interleaved, median of `repeat`."""
    import re
    rows = []
    for i, (what, size, text) in enumerate(scenes):
        path = os.path.join(tmp, f"parse{i}.pov")
        with open(path, "w") as f:
            f.write(text)
        ours, theirs = [], []
        for _ in range(repeat):
            r = subprocess.run([pencil, "parse", path], capture_output=True, text=True)
            m = re.search(r"parsed in ([0-9.]+) ms", r.stdout)
            ours.append(float(m.group(1)) / 1000 if m else timed([pencil, "parse", path])[0])
            if povray:
                r = subprocess.run([povray, "+I" + os.path.basename(path), "+O" + os.path.join(tmp, "m.png"), "+W8", "+H8",
                                    "-D", "-A", "+WT1"], cwd=tmp, capture_output=True, text=True)
                m = re.search(r"Parse Time:.*\(([0-9.]+) seconds\)", r.stderr + r.stdout)
                if m:
                    theirs.append(float(m.group(1)))
        rows.append((what, size, statistics.median(ours), statistics.median(theirs) if theirs else None))
        print(f"parse {what} {size:>8}: pencil {rows[-1][2]:.3f} s, POV-Ray {rows[-1][3]} s", flush=True)
    return rows


def parse_table(rows):
    lines = ["| workload | count | pencil parse time (s) | POV-Ray parse time (s) | ratio |", "|---|---|---|---|---|"]
    for what, size, ours, theirs in rows:
        ratio = f"{theirs / ours:.2f}x" if theirs else ""
        lines.append(f"| {what} | {size} | {ours:.3f} | {theirs if theirs else 'n/a'} | {ratio} |")
    return lines


def parse_only(args, pencil, povray):
    os.makedirs(args.out, exist_ok=True)
    with tempfile.TemporaryDirectory(prefix="pencil-parse-") as tmp:
        rows = parse_times(pencil, povray, tmp, parse_scenes(args.quick), 1 if args.quick else max(args.repeat, 5))
    lines = parse_table(rows)
    with open(os.path.join(args.out, "parse.md"), "w") as f:
        f.write("\n".join(lines) + "\n")
    print("\n".join(lines))
    print(f"wrote {os.path.join(args.out, 'parse.md')}")
    return 0


def slope(xs, ys):
    """Least-squares exponent of y ~ x^a over the points (log-log)."""
    import math
    lx, ly = [math.log(x) for x in xs], [math.log(y) for y in ys]
    mx, my = sum(lx) / len(lx), sum(ly) / len(ly)
    den = sum((a - mx) ** 2 for a in lx)
    return sum((a - mx) * (b - my) for a, b in zip(lx, ly)) / den if den else float("nan")


def scaling(args, pencil, povray):
    """Median wall time against pixel count and against object count, per renderer, and the
    exponents of the fitted power laws (1 = proportional)."""
    scene = os.path.abspath((args.scenes or [os.path.join(ROOT, "scenes", "bench", "glass_metal.pov")])[0])
    sizes = args.sizes or (["160x120", "320x240", "640x480"] if args.quick else
                           ["320x240", "640x480", "1280x960", "2560x1920", "3840x2880"])
    counts = [100, 1000, 10000] if args.quick else [100, 1000, 10000, 100000]
    repeat = 1 if args.quick else args.repeat
    renderers = [("exact", ["--mode", "exact"]), ("pencil", ["--mode", "pencil"])]
    rows = []
    os.makedirs(args.out, exist_ok=True)
    with tempfile.TemporaryDirectory(prefix="pencil-scaling-") as tmp:
        def time_all(scene_path, w, h, what, value):
            runs = {}
            if povray:
                runs["povray"] = ([povray, "+I" + os.path.basename(scene_path), "+O" + os.path.join(tmp, "pov.png"),
                                   "+W" + w, "+H" + h, "-A", "-D", f"+WT{args.threads}", "-GA"], os.path.dirname(scene_path))
            for name, extra in renderers:
                runs[name] = ([pencil, "render", scene_path, "-o", os.path.join(tmp, "out.png"), "-W", w, "-H", h,
                               "--threads", str(args.threads), "--quiet"] + extra, None)
            times = {k: [] for k in runs}
            for _ in range(repeat):
                for k, (cmd, cwd) in runs.items():
                    try:
                        times[k].append(timed(cmd, cwd=cwd)[0])
                    except RuntimeError as exc:
                        print(f"bench: {k} failed for {what} {value}: {exc}")
            for k, v in times.items():
                if v:
                    rows.append({"what": what, "value": value, "renderer": k, "seconds": statistics.median(v)})
                    print(f"{what:8s} {value:>10} {k:7s} {statistics.median(v):8.3f} s", flush=True)

        pov_dir = os.path.join(tmp, "scene")
        shutil.copytree(os.path.dirname(scene), pov_dir, dirs_exist_ok=True)
        local = os.path.join(pov_dir, os.path.basename(scene))
        for size in sizes:
            w, h = size.lower().split("x")
            time_all(local, w, h, "pixels", int(w) * int(h))
        for n in counts:
            k = int(round(n ** 0.5))
            path = os.path.join(tmp, f"spheres{n}.pov")
            with open(path, "w") as f:
                f.write(SPHERES.format(n=k * k, k=k, s=1.0, h=0.35 * k, d=0.7 * k))
            time_all(path, "640", "480", "objects", k * k)
        # Skip what a scene does not need: the matte scene with glass declared (never placed)
        # against the same scene without it.
        k = 30
        matte = SPHERES.format(n=k * k, k=k, s=1.0, h=0.35 * k, d=0.7 * k)
        glassy = matte.replace("#version 3.7;\n", '#version 3.7;\n#include "glass.inc"\n' + GLASS, 1)
        for label, text in (("without", matte), ("with", glassy)):
            path = os.path.join(tmp, f"matte-{label}-glass.pov")
            with open(path, "w") as f:
                f.write(text)
            time_all(path, "1280", "960", "glass declared", label)
        # Parse time of a macro-heavy scene: the parse time each program reports for itself.
        parse_rows = parse_times(pencil, povray, tmp, parse_scenes(args.quick), repeat)
    lines = ["| measure | renderer | points | exponent (time ~ x^a) |", "|---|---|---|---|"]
    for what in ("pixels", "objects"):
        for renderer in ("povray", "exact", "pencil"):
            pts = [(r["value"], r["seconds"]) for r in rows if r["what"] == what and r["renderer"] == renderer]
            if len(pts) >= 2:
                a = slope([p[0] for p in pts], [p[1] for p in pts])
                pts_text = ", ".join(f"{v}: {t:.3f} s" for v, t in pts)
                lines.append(f"| {what} | {renderer} | {pts_text} | {a:.2f} |")
    lines += ["", "| matte scene, 900 spheres, 1280x960 | renderer | without glass declared | with glass declared |",
              "|---|---|---|---|"]
    for renderer in ("povray", "exact", "pencil"):
        t = {r["value"]: r["seconds"] for r in rows if r["what"] == "glass declared" and r["renderer"] == renderer}
        if len(t) == 2:
            lines.append(f"| | {renderer} | {t['without']:.3f} s | {t['with']:.3f} s |")
    lines += [""] + parse_table(parse_rows)
    with open(os.path.join(args.out, "scaling.md"), "w") as f:
        f.write("\n".join(lines) + "\n")
    with open(os.path.join(args.out, "scaling.csv"), "w", newline="") as f:
        wr = csv.DictWriter(f, fieldnames=["what", "value", "renderer", "seconds"])
        wr.writeheader()
        wr.writerows(rows)
    print("\n".join(lines))
    print(f"wrote {os.path.join(args.out, 'scaling.csv')} and scaling.md")
    return 0


def write_table(rows, path):
    def pov_seconds(r):
        for p in rows:
            if p["scene"] == r["scene"] and p["width"] == r["width"] and p["renderer"] == "povray" and "seconds" in p:
                return float(p["seconds"])
        return None

    def exact_seconds(r):
        for p in rows:
            if p["scene"] == r["scene"] and p["width"] == r["width"] and p["renderer"] == "exact" and "seconds" in p:
                return float(p["seconds"])
        return None

    with open(path, "w") as f:
        f.write("| scene | size | renderer | tolerance | seconds | vs POV-Ray | vs exact | rays/pixel (proven) | "
                "peak MiB | max error | p99.9 error | within bound | diff/bound p99, max |\n")
        f.write("|---|---|---|---|---|---|---|---|---|---|---|---|---|\n")
        for r in rows:
            if r["status"] != "ok":
                f.write(f"| {r['scene']} | {r['width']}x{r['height']} | {r['renderer']} | {r['tolerance']} | "
                        f"{r['status']} | | | | | | | | |\n")
                continue
            s = float(r["seconds"])
            pov, ex = pov_seconds(r), exact_seconds(r)
            vs_pov = f"{pov / s:.2f}x" if pov and r["renderer"] != "povray" else ""
            vs_exact = f"{ex / s:.2f}x" if ex and r["renderer"] == "pencil" else ""
            within = f"{float(r['within_bound']) * 100:.3f} %" if r.get("within_bound") else ""
            ratio = f"{r['bound_ratio_p99']}, {r['bound_ratio_max']}" if r.get("bound_ratio_max") else ""
            rays = f"{r['rays_per_pixel']} ({r['proven_per_pixel']})" if r.get("rays_per_pixel") else ""
            f.write(f"| {r['scene']} | {r['width']}x{r['height']} | {r['renderer']} | {r['tolerance']} | {s:.3f} | "
                    f"{vs_pov} | {vs_exact} | {rays} | "
                    f"{r.get('peak_mib', '')} | "
                    f"{r.get('max_error', '')} | {r.get('p999_error', '')} | {within} | {ratio} |\n")


def plot(rows, path):
    """Time against error per scene: pencil's tolerance sweep as a line, exact mode and POV-Ray as markers."""
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("bench: matplotlib is missing (scripts/setup.sh installs python3-matplotlib); no plot written")
        return
    ok = [r for r in rows if r["status"] == "ok" and r.get("max_error")]
    keys = sorted({(r["scene"], r["width"], r["height"]) for r in ok})
    if not keys:
        return
    fig, axes = plt.subplots(1, len(keys), figsize=(4.2 * len(keys), 4), squeeze=False)
    floor = 1e-6  # POV-Ray is the reference: drawn at the floor
    for ax, (scene, w, h) in zip(axes[0], keys):
        mine = [r for r in ok if (r["scene"], r["width"], r["height"]) == (scene, w, h)]
        sweep = sorted((r for r in mine if r["renderer"] == "pencil"), key=lambda r: float(r["tolerance"]))
        ax.semilogy([float(r["seconds"]) for r in sweep], [max(float(r["p999_error"]), floor) for r in sweep], "o-",
                  color="C0", label="pencil (tolerance sweep)")
        for r in sweep:
            ax.annotate(f"T={r['tolerance']}", (float(r["seconds"]), max(float(r["p999_error"]), floor)), fontsize=7,
                        xytext=(3, 3), textcoords="offset points")
        for r in mine:
            if r["renderer"] == "exact":
                ax.semilogy(float(r["seconds"]), max(float(r["p999_error"]), floor), "s", color="C1", label="exact mode")
            if r["renderer"] == "povray":
                ax.semilogy(float(r["seconds"]), floor, "^", color="C2", label="POV-Ray 3.7")
        ax.set_title(f"{scene} {w}x{h}", fontsize=9)
        ax.set_xlabel("wall time (s, median)")
        ax.set_ylabel("p99.9 |diff| against POV-Ray (linear)")
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=100)


if __name__ == "__main__":
    main()
