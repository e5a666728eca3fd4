#!/usr/bin/env python3
"""Pencil mode's predicted error is a bound: checked against exact ray tracing and POV-Ray 3.7.

For every scene (default: scenes/render, the renderable scenes of scenes/tests, scenes/bench)
and every size, render it in pencil mode (EXR with the error channels) and in exact mode, and
assert:

  1. bound: every channel of every pixel of the pencil render lies within its predicted error
     bound of the exact render (plus the float floor): `pencil compare pencil.exr exact.exr`;
  2. POV-Ray: against `pencil reference`, the pencil render (allowance: its error channels plus
     4 quanta) has no more pixels outside the allowance than the exact render has (exact mode's
     own differences are edge pixels, checked by the render goldens).

It prints one line per scene and size, the distribution of |pencil - exact| / bound over all
bounded channels, then `N passed, M failed`; exit status 1 if any failed.

Python 3 standard library only.
"""
import argparse
import concurrent.futures
import json
import os
import shutil
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from run_render_golden import renderable, run  # noqa: E402

TIMEOUT = 600  # seconds per command


def compare(pencil, ours, ref, report):
    """`pencil compare` with a JSON report, returned parsed (exit 1, some pixels outside, is a result)."""
    rc, text = run([pencil, 'compare', ours, ref, '--report', report, '--quiet'], TIMEOUT)
    if rc not in (0, 1):
        raise RuntimeError('pencil compare failed (exit %d): %s' % (rc, text.strip()[-300:]))
    with open(report) as f:
        return json.load(f)


def check(scene, size, args, workdir):
    name = '%s@%dx%d' % (os.path.basename(scene), size[0], size[1])
    out = os.path.join(workdir, name)
    os.makedirs(out, exist_ok=True)
    dims = ['-W', str(size[0]), '-H', str(size[1]), '--quiet']
    pencil_exr, exact_exr = os.path.join(out, 'pencil.exr'), os.path.join(out, 'exact.exr')
    ref = os.path.join(out, 'ref.png')
    for cmd in ([args.pencil, 'render', scene, '-o', pencil_exr, '--mode', 'pencil'] + dims,
                [args.pencil, 'render', scene, '-o', exact_exr, '--mode', 'exact'] + dims,
                [args.pencil, 'reference', scene, '-o', ref, '--bits', '16', '--linear'] + dims):
        rc, text = run(cmd, TIMEOUT)
        if rc != 0:
            return False, 'FAIL %s: %s failed (exit %d): %s' % (name, cmd[1], rc, text.strip()[-300:]), None
    bound = compare(args.pencil, pencil_exr, exact_exr, os.path.join(out, 'bound.json'))
    pov_pencil = compare(args.pencil, pencil_exr, ref, os.path.join(out, 'pencil-povray.json'))
    pov_exact = compare(args.pencil, exact_exr, ref, os.path.join(out, 'exact-povray.json'))
    ok_bound = bound['passed']
    ok_pov = pov_pencil['pixels_within'] >= pov_exact['pixels_within']
    ratio = bound['bound_ratio']
    line = '%s %-44s bound %s (diff/bound median %.3g p99 %.3g max %.3g over %d)  POV-Ray: %d vs exact %d of %d within' % (
        'PASS' if ok_bound and ok_pov else 'FAIL', name, 'held' if ok_bound else 'BROKEN', ratio['median'] or 0,
        ratio['p99'] or 0, ratio['max'] or 0, ratio['channels'], pov_pencil['pixels_within'],
        pov_exact['pixels_within'], pov_pencil['pixels'])
    if ok_bound and ok_pov:
        shutil.rmtree(out, ignore_errors=True)
    return ok_bound and ok_pov, line, ratio


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    root = os.path.join(here, '..', '..')
    parser = argparse.ArgumentParser(description=__doc__.split('\n\n')[0])
    parser.add_argument('--pencil', required=True, help='the pencil executable')
    parser.add_argument('--sizes', default='64x48,96x72', help='comma-separated WxH list')
    parser.add_argument('--jobs', type=int, default=2)
    parser.add_argument('files', nargs='*', help='scenes instead of the default folders')
    args = parser.parse_args()
    args.pencil = os.path.abspath(args.pencil)
    sizes = [tuple(int(v) for v in s.lower().split('x')) for s in args.sizes.split(',')]
    if args.files:
        scenes = [os.path.abspath(f) for f in args.files]
    else:
        scenes = []
        for folder, filtered in (('render', False), ('tests', True), ('bench', False)):
            d = os.path.abspath(os.path.join(root, 'scenes', folder))
            for f in sorted(os.listdir(d)):
                p = os.path.join(d, f)
                if f.endswith('.pov') and (not filtered or renderable(args.pencil, p)):
                    scenes.append(p)
    workdir = tempfile.mkdtemp(prefix='pencil-bound-')
    results = []
    with concurrent.futures.ThreadPoolExecutor(max_workers=max(1, args.jobs)) as pool:
        futures = [pool.submit(check, s, size, args, workdir) for s in scenes for size in sizes]
        for fut in concurrent.futures.as_completed(futures):
            try:
                ok, line, ratio = fut.result()
            except Exception as exc:  # one scene's crash is that scene's failure
                ok, line, ratio = False, 'FAIL %s: %s' % (type(exc).__name__, exc), None
            results.append((ok, ratio))
            print(line, flush=True)
    passed = sum(1 for ok, _ in results if ok)
    worst = max((r['max'] or 0 for _, r in results if r), default=0)
    print('largest |pencil - exact| / bound over all scenes: %.3g' % worst)
    print('%d passed, %d failed' % (passed, len(results) - passed))
    if passed != len(results):
        print('reports of the failures: %s' % workdir)
    else:
        shutil.rmtree(workdir, ignore_errors=True)
    return 0 if passed == len(results) else 1


if __name__ == '__main__':
    sys.exit(main())
