#!/usr/bin/env python3
"""A campaign's provenance as one table: every case of its scene folder (preparations and shear runs)
as its provenance.json records it (workflow/run_case.py): status, exit code, attempt, solver commit,
binary and scene hashes, CPU and wall time, host; `missing` for a case without one. Committed beside a
campaign's report (reports/study, reports/paper), so every number there names the binary and scene
it came from.

  python3 -m workflow.provenance_table --scenes validation/shear/scenes/paper --runs runs/paper --out reports/paper/provenance.csv

  (from the repository root, or with it on PYTHONPATH: docs/architecture.md "Outside the solver")

Prints the campaign's CPU total. Standard library only.
"""
import argparse
import csv
import json
import math
from pathlib import Path

HEADER = ["case", "status", "exit_code", "attempt", "git_commit", "git_dirty", "binary_sha256", "scene_sha256",
          "cpu_s_all_segments", "wall_s", "finished", "host"]


def fmt(v):
    """A number as the campaign tables (provenance.csv, the study's CSV files) write it: six significant
    digits, inf as inf, None as an empty cell."""
    if v is None:
        return ""
    if isinstance(v, float) and math.isinf(v):
        return "inf" if v > 0 else "-inf"
    return f"{v + 0.0:.6g}"


def write(scenes, runs_dir, path):
    """Writes the table; returns (CPU s of all cases, cases completed, cases)."""
    total, ran, cases = 0.0, 0, sorted(p.stem for p in Path(scenes).glob("*.toml"))
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(HEADER)
        for case in cases:
            p = Path(runs_dir) / case / "provenance.json"
            if not p.exists():
                w.writerow([case, "missing"] + [""] * (len(HEADER) - 2))
                continue
            d = json.loads(p.read_text())
            solver = d.get("solver", {})
            cpu = d.get("cpu_s_all_segments") or 0.0
            total += cpu
            ran += d.get("status") == "completed"
            w.writerow([case, d.get("status"), d.get("exit_code"), d.get("attempt"), solver.get("git_commit"), solver.get("git_dirty"),
                        solver.get("binary_sha256"), d.get("scene_sha256"), fmt(cpu), fmt(d.get("wall_s")), d.get("finished"), d.get("host")])
    return total, ran, len(cases)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--scenes", required=True)
    ap.add_argument("--runs", required=True)
    ap.add_argument("--out", required=True)
    a = ap.parse_args()
    cpu, ran, cases = write(a.scenes, a.runs, a.out)
    print(f"provenance_table: {a.out}: {ran} of {cases} cases completed, {cpu:.0f} s CPU ({cpu / 3600:.2f} CPU-hours)")


if __name__ == "__main__":
    main()
