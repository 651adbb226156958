#!/usr/bin/env python3
"""Runs one hostile-input case through `dem2d run` and checks that it is refused properly.

usage: check_bad_input.py CASE --dem2d PATH [--cases cases.tsv]

CASE is a file name listed in cases.tsv (next to this script). The expectation comes from the
manifest: file, expected_line, expected_key_substring, expected_reason_substring ('-': does not apply).
Two runs are made, each in a fresh temporary folder:
  1. `dem2d run CASE --out TMP/out` with TMP/out absent;
  2. the same with TMP/out already holding a sentinel file.
Each run must exit with code 2, print on stderr the path of the file at fault (the case, or the
disc-state, clusters or contacts file its [discs_file] names), ':LINE:' when a line is expected, the key and the reason;
and leave TMP/out absent (run 1) or holding exactly the unchanged sentinel (run 2).
Cases named generated_* are built at test time in the temporary folder (files above the size
limits: sparse, so they are cheap), and must be refused within a few seconds.
Prints one line, PASS or FAIL with the reason; exit code 0 or 1.
"""
import argparse
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
SCENE_LIMIT = 4 << 20   # solver/scene/scene_loader.cpp kMaxSceneBytes
STATE_LIMIT = 256 << 20  # solver/io/disc_state_csv.cpp kMaxStateBytes
FAST_SECONDS = 5.0

MINIMAL_HEAD = """# generated: a valid scene head followed by a sparse tail of NUL bytes
[time]
dt_fraction = 0.2
duration_s = 0.01

[material]
density_kg_m3 = 2500.0
thickness_m = 0.001
kn_N_m = 1.0e5
kt_N_m = 0.8e5
friction = 0.5
damping_ratio = 0.1
"""
STATE_HEAD = "# dem2d disc state\nid,x,y,theta,vx,vy,omega,radius,cluster,sliding_work,x_image\n0,0,0,0,0,0,0,0.001,-1,0,0\n"


def load_manifest(path):
    cases = {}
    with open(path, encoding="utf-8") as f:
        for n, raw in enumerate(f, 1):
            line = raw.rstrip("\n")
            if not line.strip() or line.startswith("#"):
                continue
            cols = line.split("\t")
            if len(cols) != 4:
                raise SystemExit(f"FAIL {path}:{n}: expected 4 tab-separated columns, got {len(cols)}")
            cases[cols[0]] = cols
    return cases


def sparse_file(path, head, size):
    with open(path, "wb") as f:
        f.write(head.encode())
        f.truncate(size)


def prepare(case, tmp):
    """Returns (scene path to run, list of paths the error may name)."""
    if case == "generated_scene_too_large.toml":
        p = os.path.join(tmp, case)
        sparse_file(p, MINIMAL_HEAD, 100 << 20)  # 100 MB, well above the 4 MiB scene limit
        return p, [p]
    if case == "generated_state_too_large.toml":
        p = os.path.join(tmp, case)
        csv = os.path.join(tmp, "generated_state_too_large.csv")
        sparse_file(csv, STATE_HEAD, STATE_LIMIT + (1 << 20))
        with open(p, "w") as f:
            f.write(MINIMAL_HEAD + '\n[discs_file]\npath = "generated_state_too_large.csv"\n')
        return p, [csv]
    p = os.path.join(HERE, case)
    if not os.path.isfile(p):
        raise FileNotFoundError(f"case file {p} does not exist")
    at_fault = [p]
    with open(p, "rb") as f:
        text = f.read().decode("utf-8", "replace")
    m = re.search(r'^\[discs_file\][^\[]*?^path\s*=\s*"([^"]*)"', text, re.M | re.S)
    if m:
        at_fault.append(os.path.join(os.path.dirname(p), m.group(1)))
    for key in ("clusters_path", "contacts_path"):
        m = re.search(r'^\[discs_file\][^\[]*?^' + key + r'\s*=\s*"([^"]*)"', text, re.M | re.S)
        if m:
            at_fault.append(os.path.join(os.path.dirname(p), m.group(1)))
    return p, at_fault


def run_once(dem2d, scene, at_fault, out, exp_line, exp_key, exp_reason):
    t0 = time.monotonic()
    try:
        r = subprocess.run([dem2d, "run", scene, "--out", out], stdout=subprocess.PIPE,
                           stderr=subprocess.PIPE, timeout=60)
    except subprocess.TimeoutExpired:
        return "dem2d did not finish within 60 s"
    elapsed = time.monotonic() - t0
    err = r.stderr.decode("utf-8", "replace")
    short = " | ".join(err.strip().splitlines()[:3])[:400]
    if r.returncode != 2:
        return f"exit code {r.returncode}, expected 2; stderr: {short!r}"
    named = [f for f in at_fault if f in err]
    if not named:
        return f"stderr does not name the file ({at_fault[-1]}): {short!r}"
    if exp_line not in ("-", "0"):
        if not any(f"{f}:{exp_line}:" in err for f in named):
            return f"stderr does not name line {exp_line} as '{named[0]}:{exp_line}:': {short!r}"
    if exp_key != "-" and exp_key not in err:
        return f"stderr does not name the key '{exp_key}': {short!r}"
    if exp_reason != "-" and exp_reason not in err:
        return f"stderr does not give the reason '{exp_reason}': {short!r}"
    if os.path.basename(scene).startswith("generated_") and elapsed > FAST_SECONDS:
        return f"the refusal took {elapsed:.1f} s (more than {FAST_SECONDS} s)"
    return None


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("case")
    ap.add_argument("--dem2d", required=True)
    ap.add_argument("--cases", default=os.path.join(HERE, "cases.tsv"))
    a = ap.parse_args()
    case = os.path.basename(a.case)
    try:
        cases = load_manifest(a.cases)
        if case not in cases:
            print(f"FAIL {case}: not listed in {a.cases}")
            return 1
        _, exp_line, exp_key, exp_reason = cases[case]
        dem2d = os.path.abspath(a.dem2d)
        with tempfile.TemporaryDirectory(prefix="dem2d_bad_") as tmp:
            scene, at_fault = prepare(case, tmp)
            # 1. no output folder beforehand: none afterwards
            out = os.path.join(tmp, "out")
            why = run_once(dem2d, scene, at_fault, out, exp_line, exp_key, exp_reason)
            if why is None and os.path.lexists(out):
                why = f"the refused run created the output folder {out}: {sorted(os.listdir(out)) if os.path.isdir(out) else 'a file'}"
            if why:
                print(f"FAIL {case}: {why}")
                return 1
            # 2. an existing output folder with a sentinel: left exactly as it was
            out2 = os.path.join(tmp, "out2")
            os.mkdir(out2)
            sentinel = os.path.join(out2, "sentinel.txt")
            content = b"sentinel: must survive a refused run\n"
            with open(sentinel, "wb") as f:
                f.write(content)
            os.utime(sentinel, (1_000_000_000, 1_000_000_000))
            before = os.stat(sentinel)
            why = run_once(dem2d, scene, at_fault, out2, exp_line, exp_key, exp_reason)
            if why is None:
                names = sorted(os.listdir(out2))
                if names != ["sentinel.txt"]:
                    why = f"the refused run changed the existing output folder: it now holds {names}"
                else:
                    after = os.stat(sentinel)
                    with open(sentinel, "rb") as f:
                        same = f.read() == content
                    if not same or after.st_mtime_ns != before.st_mtime_ns or after.st_ino != before.st_ino:
                        why = "the refused run modified the sentinel file in the existing output folder"
            if why:
                print(f"FAIL {case} (existing output folder): {why}")
                return 1
            shutil.rmtree(out2, ignore_errors=True)
    except Exception as e:  # a broken case or checker: report, do not traceback
        print(f"FAIL {case}: checker error: {type(e).__name__}: {e}")
        return 1
    line_note = f" line {exp_line}" if exp_line not in ("-", "0") else ""
    print(f"PASS {case}: exit 2{line_note}, key {exp_key!r}, reason {exp_reason!r}, no output written")
    return 0


if __name__ == "__main__":
    sys.exit(main())
