#!/usr/bin/env python3
"""Builds the libFuzzer targets (clang, ASan + UBSan) and runs one over the seed corpus.

Usage: fuzz.py [--target parser|tokenizer] [--seconds N] [--build-dir DIR] [--work-dir DIR]
               [--timeout S] [-- LIBFUZZER_ARGS...]

  --seconds N   fuzz for N seconds (-max_total_time); 0: only run the seeds once
  --build-dir   the clang build folder (configured here when it is not yet)
  --work-dir    where the growing corpus is kept (kept between runs); default: a
                temporary folder, removed at the end
Findings (crash, timeout, leak, out-of-memory, sanitizer report) are written to
BUILD_DIR/artifacts/ and make the exit status 1; the fuzzer's own output says which
input it was. Seeds: every .pov and .inc under scenes/, the standard include files, the
distribution scenes of scenes/distribution.txt; the dictionary holds the scene language's
reserved words, directives and punctuation, read from the parser's keyword tables.
One process, one core. Standard library only.
"""

import argparse
import glob
import os
import re
import shutil
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
STANDARD_INCLUDES = "/usr/share/povray-3.7/include"
EXAMPLES = "/usr/share/doc/povray/examples"
PUNCTUATION = ["{", "}", "(", ")", "[", "]", "<", ">", "<=", ">=", "=", "!=", ",", ";", ".", "+", "-", "*",
               "/", "!", "?", ":", "&", "|", "#", "//", "/*", "*/", "\"", "\\n", "\\u0041", "1e300", "0.5"]


def reserved_words():
    """The supported keywords (Keywords.h) and the other POV-Ray reserved words."""
    with open(os.path.join(ROOT, "parser", "src", "Keywords.h"), encoding="utf-8") as f:
        words = re.findall(r"\bX\((\w+)\)", f.read())
    with open(os.path.join(ROOT, "parser", "src", "UnsupportedWords.inc"), encoding="utf-8") as f:
        words += re.findall(r'^"(\w+)",', f.read(), re.MULTILINE)
    return words


def write_dictionary(path):
    directives = ["declare", "local", "undef", "if", "ifdef", "ifndef", "else", "elseif", "end", "while", "for",
                  "switch", "case", "range", "break", "macro", "include", "version", "debug", "warning", "error",
                  "default"]
    entries = reserved_words() + ["#" + d for d in directives] + PUNCTUATION
    with open(path, "w", encoding="utf-8") as f:
        for e in dict.fromkeys(entries):
            f.write('"' + e.replace("\\", "\\\\").replace('"', '\\"') + '"\n')
    return len(entries)


def seed_files():
    files = glob.glob(os.path.join(ROOT, "scenes", "**", "*.pov"), recursive=True)
    files += glob.glob(os.path.join(ROOT, "scenes", "**", "*.inc"), recursive=True)
    files += glob.glob(os.path.join(STANDARD_INCLUDES, "*.inc"))
    with open(os.path.join(ROOT, "scenes", "distribution.txt"), encoding="utf-8") as f:
        for line in f:
            line = line.strip()
            if line and not line.startswith("#") and os.path.isfile(os.path.join(EXAMPLES, line)):
                files.append(os.path.join(EXAMPLES, line))
    return sorted(set(files))


def copy_seeds(folder):
    os.makedirs(folder, exist_ok=True)
    files = seed_files()
    for path in files:
        rel = os.path.relpath(path, ROOT) if path.startswith(ROOT + os.sep) else path.lstrip(os.sep)
        shutil.copyfile(path, os.path.join(folder, rel.replace(os.sep, "_")))
    return len(files)


def build(build_dir, target):
    clang = shutil.which("clang++")
    if not clang:
        sys.exit("fuzz.py: clang++ is not installed (scripts/setup.sh installs it)")
    if not os.path.isfile(os.path.join(build_dir, "build.ninja")):
        subprocess.run(["cmake", "-S", HERE, "-B", build_dir, "-G", "Ninja", "-DCMAKE_CXX_COMPILER=" + clang],
                       check=True, stdout=subprocess.DEVNULL)
    subprocess.run(["cmake", "--build", build_dir, "--target", target + "_fuzzer", "-j", str(os.cpu_count() or 1)],
                   check=True)
    return os.path.join(build_dir, target + "_fuzzer")


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--target", choices=["parser", "tokenizer"], default="parser")
    ap.add_argument("--seconds", type=int, default=60)
    ap.add_argument("--build-dir", default=os.path.join(ROOT, "build-fuzz"))
    ap.add_argument("--work-dir", default=None)
    ap.add_argument("--timeout", type=int, default=10, help="seconds one input may take")
    ap.add_argument("libfuzzer_args", nargs="*", help="passed to the fuzzer (after --)")
    opts = ap.parse_args()

    build_dir = os.path.abspath(opts.build_dir)
    fuzzer = build(build_dir, opts.target)
    artifacts = os.path.join(build_dir, "artifacts")
    os.makedirs(artifacts, exist_ok=True)
    work = os.path.abspath(opts.work_dir) if opts.work_dir else tempfile.mkdtemp(prefix="pencil-fuzz-")
    try:
        corpus = os.path.join(work, "corpus")
        os.makedirs(corpus, exist_ok=True)
        seeds = os.path.join(work, "seeds")
        n_seeds = copy_seeds(seeds)
        dictionary = os.path.join(work, "keywords.dict")
        n_words = write_dictionary(dictionary)
        print(f"fuzz.py: {n_seeds} seeds, {n_words} dictionary entries, {opts.seconds} s", flush=True)
        cmd = [fuzzer, f"-max_total_time={opts.seconds}", f"-timeout={opts.timeout}", "-rss_limit_mb=2048",
               "-max_len=65536", f"-dict={dictionary}", f"-artifact_prefix={artifacts}/", "-print_final_stats=1"]
        if opts.seconds == 0:
            cmd.append("-runs=0")
        cmd += opts.libfuzzer_args + [corpus, seeds]
        env = dict(os.environ)
        env.setdefault("ASAN_OPTIONS", "detect_leaks=1")
        env.setdefault("UBSAN_OPTIONS", "print_stacktrace=1")
        # Relative includes resolve against the working folder: the work folder holds no scenes to include.
        rc = subprocess.run(cmd, cwd=work, env=env).returncode
    finally:
        if not opts.work_dir:
            shutil.rmtree(work, ignore_errors=True)
    if rc != 0:
        print(f"fuzz.py: the fuzzer found a problem (exit {rc}); the input is in {artifacts}/")
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
