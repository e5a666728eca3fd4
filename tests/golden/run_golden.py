#!/usr/bin/env python3
"""Golden scene tests for `pencil parse`.

Usage: run_golden.py --pencil PATH [--povray PATH] [--dir SCENES_DIR] [--update] [files...]

Every *.pov in the scenes folder (default: ../../scenes/tests next to this
script) carries its expectations in comments:

  // args: ...                      extra pencil arguments (shlex-split)
  // expect error: F:L:C: TEXT      exit status 2; first stderr line starts with
                                    "F:L:C: error: " and contains TEXT
  // expect stderr: TEXT            some stderr line contains TEXT
  // expect: PATH = VALUE           JSON check (run with --json); PATH such as
                                    objects[0].children[1].type, camera.location,
                                    len(objects), count(sphere); VALUE is JSON
  // expect debug: TEXT             #debug output has this exact line (in order)
  // expect debug-matches-povray    the "@@" lines of pencil's #debug output
                                    equal real POV-Ray's for the same scene
  // expect warning: TEXT           some warning line contains TEXT
  // expect no-warning              no warning is printed

A scene NAME.pov with a file NAME.stderr beside it must print exactly that
text on stderr (every message in full: location, source line, caret, include
chain, suggestions, warnings). --update rewrites the .stderr file of every
scene run that has one, and creates it for scenes named on the command line,
from the current binary's output; read each rewritten text before committing.

A scene without `expect error` must exit 0. Pencil runs with the scene
folder as working directory and the file name as a relative path.
Standard library only.
"""

import argparse
import difflib
import json
import math
import os
import re
import shlex
import shutil
import subprocess
import sys
import tempfile

TOL = 1e-9
POVRAY_TOL = 1e-6
PENCIL_TIMEOUT = 60
POVRAY_TIMEOUT = 120

WARNING_RE = re.compile(r"^\S.*?:\d+:\d+: warning: ")
CARET_RE = re.compile(r"^\s*\^\s*$")
CHAIN_RE = re.compile(r"^  (included from |in macro |in function )")


class Expectations:
    def __init__(self):
        self.args = []
        self.error = None          # (location, text, lineno)
        self.stderr = []           # texts
        self.json = []             # (path, value, raw, lineno)
        self.debug = []            # exact lines
        self.warnings = []         # texts
        self.no_warning = False
        self.matches_povray = False

    def empty(self):
        return not (self.error or self.stderr or self.json or self.debug or self.warnings
                    or self.no_warning or self.matches_povray)


DIRECTIVE_RE = re.compile(r"//\s*(args|expect(?: error| stderr| debug| warning)?)\s*:\s?(.*)$")
FLAG_RE = re.compile(r"//\s*expect\s+(debug-matches-povray|no-warning)\s*$")


def parse_expectations(text):
    ex = Expectations()
    for lineno, line in enumerate(text.splitlines(), 1):
        m = FLAG_RE.search(line)
        if m:
            if m.group(1) == "debug-matches-povray":
                ex.matches_povray = True
            else:
                ex.no_warning = True
            continue
        m = DIRECTIVE_RE.search(line)
        if not m:
            continue
        kind, rest = m.group(1), m.group(2).rstrip()
        if kind == "args":
            ex.args += shlex.split(rest)
        elif kind == "expect error":
            em = re.match(r"(\S+?:\d+:\d+):\s*(.*)$", rest)
            if not em:
                raise ValueError(f"line {lineno}: bad 'expect error' (want FILE:LINE:COL: TEXT)")
            ex.error = (em.group(1), em.group(2), lineno)
        elif kind == "expect stderr":
            ex.stderr.append(rest)
        elif kind == "expect debug":
            ex.debug.append(rest)
        elif kind == "expect warning":
            ex.warnings.append(rest)
        else:
            if "=" not in rest:
                raise ValueError(f"line {lineno}: bad 'expect' (want PATH = VALUE)")
            path, value = rest.split("=", 1)
            try:
                parsed = json.loads(value.strip())
            except json.JSONDecodeError as e:
                raise ValueError(f"line {lineno}: expected value is not JSON: {value.strip()!r} ({e})")
            ex.json.append((path.strip(), parsed, value.strip(), lineno))
    return ex


# ---------------------------------------------------------------- JSON paths

class PathError(Exception):
    pass


PATH_TOKEN_RE = re.compile(r"\s*(?:(\.)?([A-Za-z_][A-Za-z0-9_]*)|\[\s*(-?\d+)\s*\])")


def walk(doc, path):
    value = doc
    pos = 0
    first = True
    while pos < len(path):
        m = PATH_TOKEN_RE.match(path, pos)
        if not m or (m.group(2) and not first and not m.group(1)):
            raise PathError(f"bad path syntax at {path[pos:]!r}")
        pos = m.end()
        if m.group(2) is not None:
            key = m.group(2)
            if not isinstance(value, dict) or key not in value:
                raise PathError(f"no key '{key}' at {path[:pos]!r}")
            value = value[key]
        else:
            idx = int(m.group(3))
            if not isinstance(value, list) or not -len(value) <= idx < len(value):
                n = len(value) if isinstance(value, list) else "not a list"
                raise PathError(f"index {idx} out of range at {path[:pos]!r} (length {n})")
            value = value[idx]
        first = False
    return value


def count_type(objs, typ):
    n = 0
    for o in objs or []:
        if isinstance(o, dict):
            if o.get("type") == typ:
                n += 1
            n += count_type(o.get("children"), typ)
    return n


def evaluate(doc, path):
    m = re.fullmatch(r"len\((.*)\)", path)
    if m:
        v = walk(doc, m.group(1).strip())
        if not isinstance(v, (list, dict, str)):
            raise PathError(f"len() of a non-list at {m.group(1)!r}")
        return len(v)
    m = re.fullmatch(r"count\(\s*([A-Za-z_]+)\s*\)", path)
    if m:
        return count_type(doc.get("objects"), m.group(1))
    return walk(doc, path)


def close(a, b, tol=TOL):
    return abs(a - b) <= tol or abs(a - b) <= tol * max(abs(a), abs(b))


def same(actual, expected):
    if isinstance(expected, bool) or isinstance(actual, bool):
        return type(actual) is type(expected) and actual == expected
    if isinstance(expected, (int, float)) and isinstance(actual, (int, float)):
        return close(float(actual), float(expected))
    if isinstance(expected, list):
        return (isinstance(actual, list) and len(actual) == len(expected)
                and all(same(a, e) for a, e in zip(actual, expected)))
    if isinstance(expected, dict):
        return (isinstance(actual, dict) and actual.keys() == expected.keys()
                and all(same(actual[k], expected[k]) for k in expected))
    return actual == expected


# ---------------------------------------------------------------- stderr

def split_stderr(stderr):
    """Returns (debug_lines, warning_lines): warnings with their source and
    caret lines and include/macro chain lines removed from the debug text."""
    lines = stderr.splitlines()
    debug, warnings = [], []
    i = 0
    while i < len(lines):
        line = lines[i]
        if WARNING_RE.match(line):
            warnings.append(line)
            i += 1
            if i + 1 < len(lines) and CARET_RE.match(lines[i + 1]):
                i += 2
            while i < len(lines) and CHAIN_RE.match(lines[i]):
                i += 1
            continue
        debug.append(line)
        i += 1
    return debug, warnings


NUM_RE = re.compile(r"^[-+]?(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?$")
SEP_RE = re.compile(r"([,\s<>]+)")


def lines_match(a, b):
    if a == b:
        return True
    if a.startswith("@@") and b.startswith("@@"):
        a, b = a[2:], b[2:]
    ta, tb = SEP_RE.split(a), SEP_RE.split(b)
    if len(ta) != len(tb):
        return False
    for x, y in zip(ta, tb):
        if x == y:
            continue
        if NUM_RE.match(x) and NUM_RE.match(y) and close(float(x), float(y), POVRAY_TOL):
            continue
        return False
    return True


def at_lines(text):
    return [l for l in text.splitlines() if l.startswith("@@")]


# ---------------------------------------------------------------- runs

def run_pencil(pencil, scene_dir, name, args, as_json):
    cmd = [pencil, "parse", name] + (["--json"] if as_json else []) + args
    try:
        p = subprocess.run(cmd, cwd=scene_dir, capture_output=True, timeout=PENCIL_TIMEOUT)
    except subprocess.TimeoutExpired:
        return None, "", f"pencil timed out after {PENCIL_TIMEOUT}s"
    except OSError as e:
        return None, "", f"cannot run pencil: {e}"
    return p.returncode, p.stdout.decode("utf-8", "replace"), p.stderr.decode("utf-8", "replace")


def povray_args(args):
    """Translates pencil's -D/-I arguments into POV-Ray options."""
    out = []
    i = 0
    while i < len(args):
        a = args[i]
        if a in ("-D", "-I") and i + 1 < len(args):
            v = args[i + 1]
            i += 2
        elif (a.startswith("-D") or a.startswith("-I")) and len(a) > 2:
            v = a[2:]
            i += 1
        else:
            i += 1
            continue
        if a.startswith("-D"):
            out.append("Declare=" + v)
        else:
            # the scene folder's sub-folders are copied beside the scene
            out.append("+L" + v)
    return out


def run_povray(povray, scene_dir, name, args):
    with tempfile.TemporaryDirectory(prefix="golden-pov-") as tmp:
        for f in os.listdir(scene_dir):
            src = os.path.join(scene_dir, f)
            if f == name or (f.endswith(".inc") and os.path.isfile(src)):
                shutil.copy(src, tmp)
            elif os.path.isdir(src):
                shutil.copytree(src, os.path.join(tmp, f))
        cmd = [povray, "+I" + name, "+O/dev/null", "-F", "+W8", "+H8", "-D", "-A",
               "+GD", "-GR", "-GS", "-GW", "+GF"] + povray_args(args)
        env = dict(os.environ)
        env.setdefault("HOME", tmp)
        try:
            p = subprocess.run(cmd, cwd=tmp, capture_output=True, timeout=POVRAY_TIMEOUT,
                               stdin=subprocess.DEVNULL, env=env)
        except subprocess.TimeoutExpired:
            return None, "", f"povray timed out after {POVRAY_TIMEOUT}s"
        except OSError as e:
            return None, "", f"cannot run povray: {e}"
        return p.returncode, p.stdout.decode("utf-8", "replace"), p.stderr.decode("utf-8", "replace")


def short(s, n=160):
    s = s.replace("\n", "\\n")
    return s if len(s) <= n else s[: n - 3] + "..."


def stderr_path(path):
    return os.path.splitext(path)[0] + ".stderr"


def check_exact_stderr(path, err, update):
    """Compares stderr with NAME.stderr (or rewrites it with --update)."""
    golden = stderr_path(path)
    if update:
        with open(golden, "w", encoding="utf-8", newline="") as f:
            f.write(err)
        return []
    with open(golden, encoding="utf-8", newline="") as f:
        want = f.read()
    if err == want:
        return []
    diff = difflib.unified_diff(want.splitlines(keepends=True), err.splitlines(keepends=True),
                                os.path.basename(golden), "stderr")
    return ["stderr differs from " + os.path.basename(golden) + ":\n" + "".join(diff).rstrip("\n")]


def check(path, pencil, povray, update=False):
    scene_dir, name = os.path.split(os.path.abspath(path))
    with open(path, encoding="utf-8", errors="replace") as f:
        text = f.read()
    try:
        ex = parse_expectations(text)
    except ValueError as e:
        return [f"bad expectation: {e}"]
    exact = update or os.path.exists(stderr_path(path))
    if ex.empty() and not exact:
        return ["no expectations in file"]

    problems = []
    rc, out, err = run_pencil(pencil, scene_dir, name, ex.args, bool(ex.json))
    if rc is None:
        return [err]
    if exact:
        problems += check_exact_stderr(path, err, update)
    err_lines = err.splitlines()
    debug, warnings = split_stderr(err)

    if ex.error:
        loc, txt, _ = ex.error
        prefix = f"{loc}: error: "
        first = err_lines[0] if err_lines else ""
        if rc != 2:
            problems.append(f"exit status {rc}, expected 2")
        if not first.startswith(prefix) or txt not in first[len(prefix):]:
            problems.append(f"first stderr line {short(first)!r}, expected '{prefix}...{txt}...'")
    elif rc != 0:
        first = next((l for l in err_lines if ": error: " in l), err_lines[0] if err_lines else "")
        problems.append(f"exit status {rc}: {short(first)}")

    for txt in ex.stderr:
        if not any(txt in l for l in err_lines):
            problems.append(f"no stderr line contains {txt!r}")

    for txt in ex.warnings:
        if not any(txt in l for l in warnings):
            problems.append(f"no warning contains {txt!r}")
    if ex.no_warning and warnings:
        problems.append(f"unexpected warning {short(warnings[0])!r}")

    pos = 0
    for want in ex.debug:
        try:
            pos = debug.index(want, pos) + 1
        except ValueError:
            where = "at all" if want not in debug else "in the expected order"
            problems.append(f"debug line {want!r} not printed {where}")

    if ex.json:
        doc = None
        if rc == 0:
            try:
                doc = json.loads(out)
            except json.JSONDecodeError as e:
                problems.append(f"stdout is not JSON: {e}")
        if doc is not None:
            for p, want, raw, lineno in ex.json:
                try:
                    got = evaluate(doc, p)
                except PathError as e:
                    problems.append(f"line {lineno}: {p}: {e}")
                    continue
                if not same(got, want):
                    problems.append(f"line {lineno}: {p} = {short(json.dumps(got), 200)}, expected {raw}")

    if ex.matches_povray:
        if not povray:
            problems.append("povray is not installed (needed for debug-matches-povray)")
        else:
            prc, pout, perr = run_povray(povray, scene_dir, name, ex.args)
            if prc is None:
                problems.append(perr)
            else:
                theirs = at_lines(perr + "\n" + pout)
                ours = at_lines("\n".join(debug))
                if prc != 0:
                    msg = next((l for l in perr.splitlines() if "Error" in l), "")
                    problems.append(f"povray exit status {prc} {short(msg)}")
                if not theirs:
                    problems.append("povray printed no @@ lines")
                for i in range(max(len(ours), len(theirs))):
                    a = ours[i] if i < len(ours) else "<missing>"
                    b = theirs[i] if i < len(theirs) else "<missing>"
                    if not lines_match(a, b):
                        problems.append(f"@@ line {i + 1}: pencil {a!r}, povray {b!r}")
                        break
                if len(ours) != len(theirs):
                    problems.append(f"pencil printed {len(ours)} @@ lines, povray {len(theirs)}")
    return problems


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--pencil", required=True, help="path to the pencil binary")
    ap.add_argument("--povray", default=None, help="path to povray (default: from PATH)")
    ap.add_argument("--dir", default=os.path.join(here, "..", "..", "scenes", "tests"),
                    help="folder of scenes")
    ap.add_argument("-v", "--verbose", action="store_true", help="list every problem of a failing file")
    ap.add_argument("--update", action="store_true",
                    help="rewrite NAME.stderr from this binary's output (scenes that have one, and the named files)")
    ap.add_argument("files", nargs="*", help="scenes to run (default: every *.pov in --dir)")
    opts = ap.parse_args()

    pencil = os.path.abspath(opts.pencil)
    povray = shutil.which(opts.povray) if opts.povray else shutil.which("povray")
    if povray:
        povray = os.path.abspath(povray)
    if opts.files:
        files = [f if os.path.exists(f) else os.path.join(opts.dir, f) for f in opts.files]
    else:
        files = sorted(os.path.join(opts.dir, f) for f in os.listdir(opts.dir) if f.endswith(".pov"))
    # Without named files, --update only rewrites the .stderr files that exist.
    update = set(files if opts.files else [f for f in files if os.path.exists(stderr_path(f))]) if opts.update else set()

    passed = failed = 0
    for f in files:
        name = os.path.basename(f)
        if not os.path.exists(f):
            problems = ["no such file"]
        else:
            problems = check(f, pencil, povray, f in update)
            if f in update:
                print(f"UPDATED {os.path.basename(stderr_path(f))}")
        if problems:
            failed += 1
            shown = problems if opts.verbose else problems[:3]
            more = "" if len(shown) == len(problems) else f" (+{len(problems) - len(shown)} more)"
            print(f"FAIL {name}: " + "; ".join(shown) + more)
        else:
            passed += 1
            print(f"PASS {name}")
        sys.stdout.flush()
    print(f"{passed} passed, {failed} failed")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
