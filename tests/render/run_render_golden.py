#!/usr/bin/env python3
"""Render regression tests: pencil's exact renderer (--mode exact) against the real POV-Ray 3.7.

For every scene (default: every *.pov in scenes/render/), render it with `pencil render` and
with POV-Ray (through `pencil reference`), both 16-bit linear at the same size, and assert:

  1. at least 99.9 % of the pixels are within 4/65535 of the reference in every channel, and
  2. every pixel outside lies on an edge of the reference image (a silhouette or a shadow
     terminator): some 8-neighbour of it in the reference differs from it by more than 0.05 in
     some channel.

One line per scene, then `N passed, M failed`; exit status 1 if any failed. Heatmaps and JSON
reports of the failures (from `pencil compare`) stay in a temporary folder whose path is printed.

Python 3 standard library only.
"""
import argparse
import concurrent.futures
import os
import re
import shutil
import struct
import subprocess
import sys
import tempfile
import zlib

FLOOR_QUANTA = 4                  # in 16-bit quanta
FLOOR = FLOOR_QUANTA / 65535.0    # the same in linear light
MIN_SHARE = 0.999                 # share of pixels that must be within FLOOR
EDGE_STEP = 0.05                  # a reference neighbour this different marks an edge
EDGE_RATIO = 10                   # ... or this many times the pixel's own difference
MAX_WORKERS = 2
SHOW_COORDS = 16                  # failing coordinates printed per scene
SHOW_WORST = 3                    # worst pixels printed per scene


# --------------------------------------------------------------------------------------------
# PNG reading (non-interlaced, 8 or 16 bits, grey/RGB with or without alpha)

def read_png(path):
    """Return (width, height, maxval, pixels) with pixels a list of rows of (r, g, b) integers."""
    with open(path, 'rb') as f:
        data = f.read()
    if data[:8] != b'\x89PNG\r\n\x1a\n':
        raise ValueError('%s: not a PNG file' % path)
    pos = 8
    idat = []
    header = None
    while pos < len(data):
        length, kind = struct.unpack('>I4s', data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + length]
        pos += 12 + length
        if kind == b'IHDR':
            header = struct.unpack('>IIBBBBB', body)
        elif kind == b'IDAT':
            idat.append(body)
        elif kind == b'IEND':
            break
    if header is None:
        raise ValueError('%s: no IHDR' % path)
    width, height, depth, colour_type, _, _, interlace = header
    if interlace != 0 or depth not in (8, 16) or colour_type not in (0, 2, 4, 6):
        raise ValueError('%s: unsupported PNG layout (depth %d, colour type %d, interlace %d)'
                         % (path, depth, colour_type, interlace))
    channels = {0: 1, 2: 3, 4: 2, 6: 4}[colour_type]
    bpp = channels * depth // 8
    stride = width * bpp
    raw = zlib.decompress(b''.join(idat))
    rows = []
    prev = bytearray(stride)
    pos = 0
    for _ in range(height):
        ftype = raw[pos]
        line = bytearray(raw[pos + 1:pos + 1 + stride])
        pos += 1 + stride
        if ftype == 1:
            for i in range(bpp, stride):
                line[i] = (line[i] + line[i - bpp]) & 0xFF
        elif ftype == 2:
            for i in range(stride):
                line[i] = (line[i] + prev[i]) & 0xFF
        elif ftype == 3:
            for i in range(stride):
                left = line[i - bpp] if i >= bpp else 0
                line[i] = (line[i] + ((left + prev[i]) >> 1)) & 0xFF
        elif ftype == 4:
            for i in range(stride):
                a = line[i - bpp] if i >= bpp else 0
                b = prev[i]
                c = prev[i - bpp] if i >= bpp else 0
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                pred = a if (pa <= pb and pa <= pc) else (b if pb <= pc else c)
                line[i] = (line[i] + pred) & 0xFF
        elif ftype != 0:
            raise ValueError('%s: bad PNG filter %d' % (path, ftype))
        prev = line
        if depth == 16:
            vals = struct.unpack('>%dH' % (width * channels), bytes(line))
        else:
            vals = tuple(line)
        row = []
        for x in range(width):
            px = vals[x * channels:(x + 1) * channels]
            row.append((px[0], px[0], px[0]) if channels <= 2 else tuple(px[:3]))
        rows.append(row)
    return width, height, (1 << depth) - 1, rows


# --------------------------------------------------------------------------------------------
# One scene

def run(cmd, timeout):
    proc = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                          universal_newlines=True, timeout=timeout)
    # One line per scene: fold the command's (possibly multi-line) message.
    return proc.returncode, ' | '.join(l.strip() for l in proc.stdout.splitlines() if l.strip())


def on_edge(ref, x, y, width, height, maxval, error=None):
    """True if some 8-neighbour of (x, y) in the reference differs by more than EDGE_STEP, or,
    for a small difference, by more than EDGE_RATIO times that difference: a faint terminator
    (a light grazing the surface) is still an edge of the image relative to the error there."""
    step = EDGE_STEP * maxval
    if error is not None:
        step = min(step, EDGE_RATIO * error)
    here = ref[y][x]
    for dy in (-1, 0, 1):
        for dx in (-1, 0, 1):
            if dx == 0 and dy == 0:
                continue
            nx, ny = x + dx, y + dy
            if 0 <= nx < width and 0 <= ny < height:
                there = ref[ny][nx]
                if any(abs(here[c] - there[c]) > step for c in range(3)):
                    return True
    return False


def fmt_px(v, maxval):
    return '(%s)' % ','.join('%.5f' % (c / maxval) for c in v)


def renderable(pencil, path):
    """A parser-golden folder also holds error and command-line cases: keep the scenes that
    parse as they are and contain something to see."""
    text = open(path, errors='replace').read()
    if '// expect error' in text or '// args:' in text or '// render: skip' in text:
        return False
    r = subprocess.run([pencil, 'parse', os.path.basename(path), '--json'], cwd=os.path.dirname(path),
                       capture_output=True, text=True)
    return r.returncode == 0 and '"objects":[]' not in r.stdout


def check_scene(scene, args, workdir):
    name = os.path.basename(scene)
    stem = os.path.splitext(name)[0]
    out_dir = os.path.join(workdir, stem)
    os.makedirs(out_dir, exist_ok=True)
    ours = os.path.join(out_dir, 'ours.png')
    ref = os.path.join(out_dir, 'ref.png')
    size = ['-W', str(args.width), '-H', str(args.height), '--bits', '16', '--linear', '--quiet']

    rc, text = run([args.pencil, 'render', scene, '-o', ours, '--mode', 'exact'] + size, args.timeout)
    if rc != 0:
        return False, '%s: pencil render failed (exit %d): %s' % (name, rc, text.strip()[-400:])
    cache = ['--cache-dir', args.cache_dir] if args.cache_dir else []
    rc, text = run([args.pencil, 'reference', scene, '-o', ref] + size + cache, args.timeout)
    if rc != 0:
        return False, '%s: pencil reference failed (exit %d): %s' % (name, rc, text.strip()[-400:])

    w1, h1, m1, a = read_png(ours)
    w2, h2, m2, b = read_png(ref)
    if (w1, h1) != (w2, h2) or m1 != 65535 or m2 != 65535:
        return False, '%s: images differ in size or depth: ours %dx%d/%d, ref %dx%d/%d' % (
            name, w1, h1, m1, w2, h2, m2)

    outside = []           # (excess quanta, x, y)
    max_diff = 0
    for y in range(h2):
        ra, rb = a[y], b[y]
        for x in range(w2):
            d = max(abs(ra[x][c] - rb[x][c]) for c in range(3))
            if d > max_diff:
                max_diff = d
            if d > FLOOR_QUANTA:
                outside.append((d, x, y))
    pixels = w2 * h2
    share = (pixels - len(outside)) / pixels
    # A scene may name single pixels where POV-Ray's own output depends on its render order
    # (its per-thread shadow-blocker cache), each with the reason: "// allow pixel X,Y: why".
    # Such a pixel is still held to 1/255.
    allowed = set()
    with open(scene) as f:
        for line in f:
            m = re.match(r'\s*//\s*allow pixel (\d+),(\d+):', line)
            if m:
                allowed.add((int(m.group(1)), int(m.group(2))))
    off_edge = [(d, x, y) for (d, x, y) in outside
                if not on_edge(b, x, y, w2, h2, m2, d) and not ((x, y) in allowed and d <= m2 / 255.0)]
    passed = share >= MIN_SHARE and not off_edge

    status = 'PASS' if passed else 'FAIL'
    line = '%s %-36s within %8.4f%%  max diff %.6f  outside %d' % (
        status, name, 100.0 * share, max_diff / 65535.0, len(outside))
    if outside:
        coords = sorted((x, y) for (_, x, y) in outside)
        shown = ' '.join('%d,%d' % c for c in coords[:SHOW_COORDS])
        more = ' +%d more' % (len(coords) - SHOW_COORDS) if len(coords) > SHOW_COORDS else ''
        line += ' [%s%s]' % (shown, more)
    if off_edge:
        coords = sorted((x, y) for (_, x, y) in off_edge)
        shown = ' '.join('%d,%d' % c for c in coords[:SHOW_COORDS])
        more = ' +%d more' % (len(coords) - SHOW_COORDS) if len(coords) > SHOW_COORDS else ''
        line += '  NOT ON AN EDGE: %d [%s%s]' % (len(off_edge), shown, more)
    if share < MIN_SHARE:
        line += '  share below %.1f%%' % (100.0 * MIN_SHARE)
    if outside:
        worst = sorted(outside, reverse=True)[:SHOW_WORST]
        line += '  worst: ' + '; '.join(
            '%d,%d ours %s ref %s' % (x, y, fmt_px(a[y][x], 65535), fmt_px(b[y][x], 65535))
            for (_, x, y) in worst)

    if passed:
        for f in (ours, ref):
            os.remove(f)
        try:
            os.rmdir(out_dir)
        except OSError:
            pass
    else:
        # The heatmap and JSON report for people to look at.
        run([args.pencil, 'compare', ours, ref, '--floor', repr(FLOOR),
             '--report', os.path.join(out_dir, 'report.json'),
             '--heatmap', os.path.join(out_dir, 'heatmap.png')], args.timeout)
    return passed, line


# --------------------------------------------------------------------------------------------

def main():
    here = os.path.dirname(os.path.abspath(__file__))
    parser = argparse.ArgumentParser(description=__doc__.split('\n\n')[0])
    parser.add_argument('--pencil', required=True, help='the pencil executable')
    parser.add_argument('--dir', default=os.path.join(here, '..', '..', 'scenes', 'render'),
                        help='folder of *.pov scenes (default: scenes/render)')
    parser.add_argument('--size', default='96x72', help='WxH (default 96x72)')
    parser.add_argument('--cache-dir', default=None, help='cache folder for pencil reference')
    parser.add_argument('--jobs', type=int, default=MAX_WORKERS,
                        help='parallel scenes (at most %d)' % MAX_WORKERS)
    parser.add_argument('--timeout', type=float, default=600.0, help='seconds per command')
    parser.add_argument('files', nargs='*', help='scenes to run instead of the whole folder')
    parser.add_argument('--renderable-only', action='store_true',
                        help='skip scenes that are error cases, need arguments, or have no objects')
    args = parser.parse_args()

    try:
        w, h = args.size.lower().split('x')
        args.width, args.height = int(w), int(h)
    except ValueError:
        parser.error('--size must look like 96x72')
    args.pencil = os.path.abspath(args.pencil)
    if args.files:
        scenes = [os.path.abspath(f) for f in args.files]
    else:
        folder = os.path.abspath(args.dir)
        scenes = sorted(os.path.join(folder, f) for f in os.listdir(folder) if f.endswith('.pov'))
    if args.renderable_only:
        scenes = [s for s in scenes if renderable(args.pencil, s)]
    if not scenes:
        print('no scenes found')
        return 1

    workdir = tempfile.mkdtemp(prefix='pencil-render-golden-')
    # Run a snapshot of the executable, so that a rebuild during the run cannot disturb it.
    snapshot = os.path.join(workdir, 'pencil')
    shutil.copy2(args.pencil, snapshot)
    args.pencil = snapshot
    jobs = max(1, min(MAX_WORKERS, args.jobs))
    results = {}
    with concurrent.futures.ThreadPoolExecutor(max_workers=jobs) as pool:
        futures = {pool.submit(check_scene, s, args, workdir): s for s in scenes}
        for fut in concurrent.futures.as_completed(futures):
            scene = futures[fut]
            try:
                results[scene] = fut.result()
            except Exception as exc:  # a crash in one scene is that scene's failure
                results[scene] = (False, 'FAIL %s: %s: %s' % (os.path.basename(scene),
                                                              type(exc).__name__, exc))
            ok, line = results[scene]
            if not line.startswith(('PASS', 'FAIL')):
                line = 'FAIL ' + line
                results[scene] = (ok, line)
            print(line, flush=True)

    passed = sum(1 for ok, _ in results.values() if ok)
    failed = len(results) - passed
    os.remove(snapshot)
    if failed:
        print('heatmaps and reports of the failures: %s' % workdir)
    else:
        try:
            os.rmdir(workdir)
        except OSError:
            pass
    print('%d passed, %d failed' % (passed, failed))
    return 1 if failed else 0


if __name__ == '__main__':
    sys.exit(main())
