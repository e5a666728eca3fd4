#!/usr/bin/env python3
"""Stress renders from the shell: pencil mode's fallback is counted and every pixel is within its bound.

Each scene of scenes/stress is rendered by `pencil render` in pencil mode (EXR with the error
channels, `--stats-json`) and in exact mode, at each size. Asserted:

  1. `paraxial_fallbacks` of the statistics is positive (the scene is made to force the
     fallback: predicted hits whose sub-pencil cannot share one shading are hit exactly);
  2. every channel of every pixel lies within its predicted bound of the exact render (plus the
     float floor): `pencil compare pencil.exr exact.exr`, as the `pencil` label checks it;
  3. no NaN or infinite pixel in either render.

Prints one line per scene and size with the statistics and the largest |pencil - exact| / bound.
Python 3 standard library only.
"""
import argparse
import json
import os
import shutil
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, '..', 'render'))
from check_pencil_bound import compare  # noqa: E402
from run_render_golden import run  # noqa: E402

TIMEOUT = 300  # seconds per command


def check(pencil, scene, size, workdir):
    name = '%s@%dx%d' % (os.path.basename(scene), size[0], size[1])
    dims = ['-W', str(size[0]), '-H', str(size[1]), '--quiet']
    pencil_exr, exact_exr = os.path.join(workdir, 'pencil.exr'), os.path.join(workdir, 'exact.exr')
    stats_pencil, stats_exact = os.path.join(workdir, 'pencil.json'), os.path.join(workdir, 'exact.json')
    for cmd in ([pencil, 'render', scene, '-o', pencil_exr, '--mode', 'pencil', '--stats-json', stats_pencil] + dims,
                [pencil, 'render', scene, '-o', exact_exr, '--mode', 'exact', '--stats-json', stats_exact] + dims):
        rc, text = run(cmd, TIMEOUT)
        if rc != 0:
            return False, 'FAIL %s: render failed (exit %d): %s' % (name, rc, text[-300:])
    with open(stats_pencil) as f:
        stats = json.load(f)
    with open(stats_exact) as f:
        exact_stats = json.load(f)
    p = stats['pencil']
    bound = compare(pencil, pencil_exr, exact_exr, os.path.join(workdir, 'bound.json'))
    ratio = bound['bound_ratio']
    failures = []
    if not p['paraxial_fallbacks'] > 0:
        failures.append('no fallback counted')
    if not bound['passed']:
        failures.append('bound broken (%d of %d pixels within)' % (bound['pixels_within'], bound['pixels']))
    if stats['non_finite_pixels'] or exact_stats['non_finite_pixels']:
        failures.append('non-finite pixels %d / %d' % (stats['non_finite_pixels'], exact_stats['non_finite_pixels']))
    line = '%s %s: paraxial hits %d, fallbacks %d, surface hits %d; |pencil - exact| max %.3g, ' \
           '/ bound median %.3g max %.3g over %d bounded channels%s' % (
               'FAIL' if failures else 'PASS', name, p['paraxial_hits'], p['paraxial_fallbacks'], p['surface_hits'],
               bound['max_diff'], ratio['median'] or 0, ratio['max'] or 0, ratio['channels'],
               ('; ' + ', '.join(failures)) if failures else '')
    return not failures, line


def main():
    parser = argparse.ArgumentParser(description=__doc__.split('\n\n')[0])
    parser.add_argument('--pencil', required=True, help='the pencil executable')
    parser.add_argument('--sizes', default='200x150,320x240', help='comma-separated WxH list')
    parser.add_argument('files', nargs='*', help='scenes instead of scenes/stress')
    args = parser.parse_args()
    pencil = os.path.abspath(args.pencil)
    sizes = [tuple(int(v) for v in s.lower().split('x')) for s in args.sizes.split(',')]
    folder = os.path.abspath(os.path.join(HERE, '..', '..', 'scenes', 'stress'))
    scenes = [os.path.abspath(f) for f in args.files] or \
        [os.path.join(folder, f) for f in sorted(os.listdir(folder)) if f.endswith('.pov')]
    failed = 0
    for scene in scenes:
        for size in sizes:
            workdir = tempfile.mkdtemp(prefix='pencil-stress-')
            try:
                ok, line = check(pencil, scene, size, workdir)
            except Exception as exc:  # one scene's crash is that scene's failure
                ok, line = False, 'FAIL %s: %s: %s' % (os.path.basename(scene), type(exc).__name__, exc)
            print('[stress] render ' + line, flush=True)
            failed += not ok
            if ok:
                shutil.rmtree(workdir, ignore_errors=True)
            else:
                print('  files kept in %s' % workdir)
    print('%d passed, %d failed' % (len(scenes) * len(sizes) - failed, failed))
    return 1 if failed else 0


if __name__ == '__main__':
    sys.exit(main())
