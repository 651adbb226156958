"""Golden regression of a shear campaign: a few metrics per run kept in reference_data/golden/ and
compared with every new report. A REGRESSION check, not a validation: the golden values are this
code's own earlier output (the commit that blessed them is in the file), so a change means the
solver's results changed -- intended (then `make bless` after reviewing the report) or not.

    python3 -m validation.shear.golden --bless --runs runs/quick --profile quick

Tolerance: 1e-9 relative (absolute 1e-15 near zero). Runs of one scene with one binary are
bit-identical; another compiler or CPU may change the last bits, and a granular shear run is
chaotic, so such a change can grow to any size -- the golden file then needs blessing on that
platform. Standard library only.
"""

import argparse
import csv
import subprocess
import sys
from pathlib import Path

from validation.shear.shear_metrics import load_runs, shear_cases

REPO = Path(__file__).resolve().parents[2]
GOLDEN = REPO / "reference_data" / "golden"
METRICS = ["peak_shear_N", "steady_shear_N", "peak_normal_N", "final_dilation_m", "final_breakage_factor", "sliding_work_per_area_J_m2", "steps"]
RELATIVE = 1e-9


def metrics(run):
    b = run.column("breakage_factor_paper_d50")[-1] if run.has("breakage_factor_paper_d50") else 1.0
    return {"peak_shear_N": run.peak_shear_force(), "steady_shear_N": run.steady_mean(run.shear_force()),
            "peak_normal_N": run.peak_normal_force(), "final_dilation_m": run.dilation()[-1], "final_breakage_factor": b,
            "sliding_work_per_area_J_m2": run.column("sliding_work_per_area_J_m2")[-1], "steps": float(run.summary["steps_done"])}


def golden_path(profile):
    return GOLDEN / f"{profile}_shear_metrics.csv"


def read_golden(profile):
    path = golden_path(profile)
    if not path.exists():
        return {}
    with open(path) as f:
        return {r["case"]: {k: float(r[k]) for k in METRICS} for r in csv.DictReader(line for line in f if not line.startswith("#"))}


def compare(ck, runs, profile):
    gold = read_golden(profile)
    path = golden_path(profile).relative_to(REPO)
    if not gold:
        ck.info("golden", "missing", f"no golden file {path}: run `make bless` to create it", float("nan"), "-")
        return
    for name, run in runs.items():
        if name not in gold:
            ck.info(name, "golden_missing", f"{name}: not in {path} (make bless adds it)", float("nan"), "-")
            continue
        now = metrics(run)
        worst = max(METRICS, key=lambda k: abs(now[k] - gold[name][k]) / max(abs(gold[name][k]), 1e-15))
        err = abs(now[worst] - gold[name][worst]) / max(abs(gold[name][worst]), 1e-15)
        ck.at_most(name, "golden", f"{name}: largest relative change of its metrics vs the golden file (regression)", err, RELATIVE, "-",
                   f"golden regression: this code's earlier output, {path}", "runs are bit-identical on one platform; 1e-9 allows a last-bit change",
                   notes=f"worst metric {worst}: now {now[worst]:.10g}, golden {gold[name][worst]:.10g}")


def bless(runs, profile):
    GOLDEN.mkdir(parents=True, exist_ok=True)
    commit = subprocess.run(["git", "-C", str(REPO), "rev-parse", "--short", "HEAD"], capture_output=True, text=True).stdout.strip() or "unknown"
    path = golden_path(profile)
    with open(path, "w") as f:
        f.write(f"# dem2d golden regression values of the '{profile}' shear campaign (validation/shear/golden.py).\n"
                f"# Blessed from runs/{profile} at commit {commit} with `make bless`; a regression reference, not a validation.\n")
        w = csv.writer(f, lineterminator="\n")
        w.writerow(["case"] + METRICS)
        for name, run in sorted(runs.items()):
            m = metrics(run)
            w.writerow([name] + [repr(m[k]) for k in METRICS])
    print(f"golden: wrote {path} ({len(runs)} runs)")


def main():
    ap = argparse.ArgumentParser(description="bless the golden regression values of a shear campaign")
    ap.add_argument("--bless", action="store_true", required=True)
    ap.add_argument("--runs", required=True)
    ap.add_argument("--profile", required=True)
    args = ap.parse_args()
    runs = shear_cases(load_runs(args.runs))
    if not runs:
        print(f"golden: no shear runs in {args.runs}", file=sys.stderr)
        return 1
    bless(runs, args.profile)
    return 0


if __name__ == "__main__":
    sys.exit(main())
