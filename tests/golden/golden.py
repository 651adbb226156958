#!/usr/bin/env python3
"""Golden-output regression of the small scenes in reference_data/golden/scenes/.

    golden.py check --dem2d BIN --scene NAME     run NAME, compare with reference_data/golden/NAME/
    golden.py bless --dem2d BIN [--scene NAME]   rewrite the golden files, print what changed

Files compared: timeseries.csv, state_final.csv, layers_final.csv (when the scene writes it), column
by column with reference_data/golden/tolerances.csv; comment lines ('#', which hold paths and times)
are not compared. Exit 0 pass, 1 fail (the first differing rows are printed). Standard library only.
"""

import argparse
import csv
import fnmatch
import re
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]
GOLDEN = REPO / "reference_data" / "golden"
FILES = ["timeseries.csv", "state_final.csv", "layers_final.csv"]


def tolerances():
    with open(GOLDEN / "tolerances.csv") as f:
        return list(csv.DictReader(line for line in f if not line.startswith("#")))


def tolerance(rules, file, column):
    for r in rules:
        if r["file"] == file and fnmatch.fnmatch(column, r["column"]):
            return float(r["abs"]), float(r["rel"])
    raise SystemExit(f"golden: no tolerance for {file} column {column} in tolerances.csv")


def table(path):
    with open(path) as f:
        rows = list(csv.reader(line for line in f if not line.startswith("#")))
    return rows[0], rows[1:]


def prerequisites(scene):
    """Scenes whose outputs this scene reads: its paths name `../out/<scene>/` (a shear run that starts from
    the golden preparation of its grain type)."""
    text = (GOLDEN / "scenes" / f"{scene}.toml").read_text()
    return sorted(set(re.findall(r'"\.\./out/([A-Za-z0-9_]+)/', text)))


def run(dem2d, scene, out):
    """Runs a copy of the scene in <tmp>/scenes/, its outputs in <tmp>/out/<scene> (= out), after the scenes
    it reads from (their outputs in <tmp>/out/ too)."""
    tmp = out.parent.parent
    (tmp / "scenes").mkdir(parents=True, exist_ok=True)
    for dep in prerequisites(scene):
        if not (tmp / "out" / dep / "summary.json").exists():
            run(dem2d, dep, tmp / "out" / dep)
    copy = tmp / "scenes" / f"{scene}.toml"
    shutil.copyfile(GOLDEN / "scenes" / f"{scene}.toml", copy)
    r = subprocess.run([dem2d, "run", str(copy), "--out", str(out), "--quiet"], capture_output=True, text=True)
    if r.returncode != 0:
        raise SystemExit(f"golden: {scene} exited {r.returncode}: {r.stderr.strip()}")


def compare(rules, file, now_path, gold_path, show=5):
    """List of differences (strings); empty when within tolerance."""
    h1, now = table(now_path)
    h0, gold = table(gold_path)
    if h1 != h0:
        return [f"{file}: columns differ: now {h1}, golden {h0}"]
    if len(now) != len(gold):
        return [f"{file}: {len(now)} rows now, {len(gold)} golden"]
    diffs = []
    for k, (a, b) in enumerate(zip(now, gold)):
        for col, x, y in zip(h0, a, b):
            abs_tol, rel_tol = tolerance(rules, file, col)
            xv, yv = float(x), float(y)
            if not abs(xv - yv) <= abs_tol + rel_tol * abs(yv):
                diffs.append(f"{file} row {k + 1} ({h0[0]} = {b[0]}), column {col}: now {x}, golden {y}")
                break
        if len(diffs) >= show:
            break
    return diffs


def check(dem2d, scene):
    rules = tolerances()
    with tempfile.TemporaryDirectory() as tmp:
        out = Path(tmp) / "out" / scene
        run(dem2d, scene, out)
        diffs = []
        for f in FILES:
            if (GOLDEN / scene / f).exists() or (out / f).exists():
                if not (GOLDEN / scene / f).exists():
                    diffs.append(f"{f}: written now, not in the golden files (make bless)")
                elif not (out / f).exists():
                    diffs.append(f"{f}: in the golden files, not written now")
                else:
                    diffs += compare(rules, f, out / f, GOLDEN / scene / f)
    if diffs:
        print(f"FAIL golden.{scene}: the first differing rows (a regression: review, then `make bless` if intended):")
        print("\n".join("  " + d for d in diffs))
        return 1
    print(f"PASS golden.{scene}")
    return 0


def bless(dem2d, scenes):
    rules = tolerances()
    for scene in scenes:
        with tempfile.TemporaryDirectory() as tmp:
            out = Path(tmp) / "out" / scene
            run(dem2d, scene, out)
            target = GOLDEN / scene
            changed = []
            target.mkdir(parents=True, exist_ok=True)
            for f in FILES:
                if not (out / f).exists():
                    continue
                if not (target / f).exists():
                    changed.append(f"{f}: new")
                else:
                    d = compare(rules, f, out / f, target / f, show=1)
                    if not d:
                        continue  # within tolerance: the blessed file stays as it is
                    changed.append(d[0])
                shutil.copyfile(out / f, target / f)
            print(f"bless {scene}: " + ("unchanged" if not changed else "; ".join(changed)))
    return 0


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("action", choices=["check", "bless"])
    ap.add_argument("--dem2d", required=True)
    ap.add_argument("--scene")
    a = ap.parse_args()
    if a.action == "check":
        return check(a.dem2d, a.scene)
    scenes = [a.scene] if a.scene else sorted(p.stem for p in (GOLDEN / "scenes").glob("*.toml"))
    return bless(a.dem2d, scenes)


if __name__ == "__main__":
    sys.exit(main())
