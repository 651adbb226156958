#!/usr/bin/env python3
"""The reproduction study's scorecard and report (issue 17 item 5).

    python3 -m validation.study.study_report --runs runs/study --report reports/study \
        [--scenes validation/shear/scenes/study] [--configuration base]

    (from the repository root, with python/ on PYTHONPATH for the run-folder reader dem2d: the Makefile
    and CTest set it, docs/architecture.md "Outside the solver")

Reads the study campaign's shear runs, groups them by configuration and sample seed (the scenes'
`# study.` lines: validation/study/study_cases.py), measures every claim of
reference_data/paper_claims.csv on each group (validation/shear/paper_comparisons.py) and writes

  REPORT/scorecard.csv   claim,configuration,seeds,mean,low,high,band_low,band_high,verdict: one row
                         per claim (and per-state CV/CS ratio) and configuration; seeds = the seeds
                         that tested it, mean/low/high over them; verdict `reproduced` only if every
                         seed of the configuration tested it inside the band (a sign claim: holds
                         for every seed), `differs` if a seed is outside, else `not tested`
  REPORT/per_seed.csv    the metric of every claim, configuration and seed, with its runs and notes
  REPORT/choice.csv      per configuration: claims reproduced / differing / not tested, whether it is
                         consistent with the paper's stated numbers (and with which not), the chosen one
                         (validation/study/study_choice.py)
  REPORT/runs.csv        per configuration and role: B, the sliding work per area, peak and steady
                         shear, the floor normal force at the end over its peak, seed mean/low/high
  REPORT/provenance.csv  every case's provenance (commit, binary and scene hashes, CPU s, status)
  REPORT/claims_table.md the README's table of the claims: the chosen configuration's verdicts and
                         where each claim is reproduced (tests/study/test_readme_table.py)
  REPORT/index.html      the scorecard as a coloured matrix (claims x configurations), the analogues
                         of the paper's Figures 4, 5-8, 9 and 10 for one configuration with seed
                         bands (gnuplot: validation/study/figures/), then what each factor does

Exit 0 when written, 1 when the runs are missing. Standard library + gnuplot.
"""

import argparse
import csv
import math
import statistics
import sys
from pathlib import Path

from validation.shear import make_scenes
from validation.shear import paper_comparisons as pc
from validation.shear.shear_metrics import Run, read_meta
from validation.study import study_cases, study_choice, study_figures, study_html
from workflow import provenance_table  # a campaign's provenance.csv
from workflow.provenance_table import fmt  # re-exported: tests format numbers as the CSV does

HERE = Path(__file__).resolve().parent
REPO = HERE.parents[1]

HEADER = ["claim", "configuration", "seeds", "mean", "low", "high", "band_low", "band_high", "verdict"]


def load_run(folder):
    if (folder / "summary.json").exists() and (folder / "timeseries.csv").exists():
        return Run(folder)
    return None


def score(values, seeds, claim):
    """values: {seed: Metric}; the scorecard row's numbers and verdict."""
    low_b, high_b = float(claim["low"]), float(claim["high"])
    tested = {s: m.value for s, m in values.items() if m.tested}
    nums = list(tested.values())
    row = {"seeds": len(tested), "mean": statistics.fmean(nums) if nums and all(map(math.isfinite, nums)) else (max(nums) if nums else None),
           "low": min(nums) if nums else None, "high": max(nums) if nums else None, "band_low": low_b, "band_high": high_b}
    if any(not (low_b <= v <= high_b) for v in nums):
        row["verdict"] = "differs"
    elif len(tested) < len(seeds) or not nums:
        row["verdict"] = "not tested"
    else:
        row["verdict"] = "reproduced"
    return row


def evaluate(configurations, groups, claims):
    """{(configuration, metric id): {seed: Metric}} and the seeds of each configuration."""
    per, seeds = {}, {}
    for (config, seed), runs in sorted(groups.items(), key=lambda kv: (kv[0][0], kv[0][1])):
        seeds.setdefault(config, []).append(seed)
        for m in pc.evaluate(runs, claims):
            per.setdefault((config, m.id), {})[seed] = m
    return per, seeds


def scorecard(per, seeds, claims, order):
    rows = []
    metric_ids = list(dict.fromkeys(mid for (_, mid) in per))
    for mid in metric_ids:
        for config in order:
            values = per.get((config, mid))
            if values is None:
                continue
            r = score(values, seeds[config], claims[values[next(iter(values))].claim])
            rows.append({"claim": mid, "configuration": config, **r})
    return rows


def write_csv(path, rows):
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(HEADER)
        for r in rows:
            w.writerow([r["claim"], r["configuration"], r["seeds"]] + [fmt(r[k]) for k in ("mean", "low", "high", "band_low", "band_high")] + [r["verdict"]])


def write_per_seed(path, per):
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["claim", "configuration", "seed", "value", "runs", "tested", "notes"])
        for (config, mid), values in per.items():
            for seed, m in sorted(values.items()):
                w.writerow([mid, config, seed, fmt(m.value), m.runs, "yes" if m.tested else "no: " + m.untested, m.notes])


RUN_MEASURES = [  # (column, what, function of a run)
    ("B_final", "breakage factor B at the end (paper D50)", lambda r: pc.final_breakage(r)),
    ("W_A_J_m2", "sliding work per unit area at the end, J/m^2 (Eq. 2)", lambda r: pc.curve(r)[0][-1]),
    ("peak_shear_N", "peak shear force, N", lambda r: r.peak_shear_force()),
    ("steady_shear_N", "mean shear force over the last two thirds, N", lambda r: r.steady_mean(r.shear_force())),
    ("peak_floor_normal_N", "peak normal force on the floor, N", lambda r: max(r.floor_normal_force())),
    ("floor_normal_end_over_peak", "floor normal force at the end over its peak (0: the top lost contact)",
     lambda r: (lambda fn: fn[-1] / max(fn) if max(fn) > 0 else 0.0)(r.floor_normal_force())),
]


def runs_table(groups, order):
    """[(configuration, role, seeds, {column: (mean, low, high)})]: every role of every configuration."""
    out = []
    for config in order:
        roles = sorted({role for (c, _), runs in groups.items() if c == config for role in runs})
        for role in roles:
            runs = study_figures.role_runs(groups, config, role)
            vals = {}
            for col, _, f in RUN_MEASURES:
                xs = [f(r) for r in runs]
                vals[col] = (statistics.fmean(xs), min(xs), max(xs))
            out.append((config, role, len(runs), vals))
    return out


def write_runs_csv(path, table):
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["configuration", "role", "seeds"] + [f"{c}_{k}" for c, _, _ in RUN_MEASURES for k in ("mean", "low", "high")])
        for config, role, n, vals in table:
            w.writerow([config, role, n] + [fmt(v) for c, _, _ in RUN_MEASURES for v in vals[c]])


def bed_heights(preparations):
    """{configuration: [top boundary y (m) of each preparation's final state]}."""
    return {c: [float(read_meta(f / "state_final.csv")["wall top y_m"]) for f in folders] for c, folders in preparations.items()}


def write_choice_csv(path, table, chosen):
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["configuration", "reproduced", "differs", "not_tested", "consistent_with_stated_numbers", "chosen", "inconsistent_with"])
        for c, t, ok, checks in table:
            w.writerow([c, t["reproduced"], t["differs"], t["not tested"], "yes" if ok else "no", "yes" if c == chosen else "no",
                        "; ".join(text for _, good, text in checks if not good)])


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--runs", required=True)
    ap.add_argument("--report", required=True)
    ap.add_argument("--scenes", help="default validation/shear/scenes/<name of the runs folder>")
    ap.add_argument("--configuration", help="the configuration whose figures are shown (default: the chosen one)")
    args = ap.parse_args()
    runs_dir = Path(args.runs)
    scenes = Path(args.scenes) if args.scenes else REPO / "validation" / "shear" / "scenes" / runs_dir.name
    configurations, groups, missing = study_cases.load(scenes, runs_dir, load_run)
    if not groups:
        print(f"study_report: no shear runs of {scenes} in {runs_dir}", file=sys.stderr)
        return 1
    claims = pc.load_claims()
    order = sorted(configurations, key=lambda c: (bool(configurations[c].get("varies")), c))  # the base first
    per, seeds = evaluate(configurations, groups, claims)
    rows = scorecard(per, seeds, claims, order)
    report = Path(args.report)
    report.mkdir(parents=True, exist_ok=True)
    write_csv(report / "scorecard.csv", rows)
    write_per_seed(report / "per_seed.csv", per)
    stated = study_choice.stated_numbers(make_scenes.PAPER)
    heights = bed_heights(study_cases.preparations(scenes, runs_dir))
    checks = {c: study_choice.consistency(configurations[c], heights.get(c, []), stated) for c in order}
    chosen, table = study_choice.choose(rows, order, checks)
    classes = study_choice.classify(rows, order)
    write_choice_csv(report / "choice.csv", table, chosen)
    (report / "claims_table.md").write_text(study_choice.claims_table(rows, order, chosen))
    cpu, ran, cases = provenance_table.write(scenes, runs_dir, report / "provenance.csv")
    table_of_runs = runs_table(groups, order)
    write_runs_csv(report / "runs.csv", table_of_runs)
    config = args.configuration if args.configuration in configurations else chosen or order[0]
    figures = study_figures.paper_figures(groups, config, report)
    study_html.write_html(report / "index.html", rows, order, claims, configurations, figures, config, missing, runs_dir,
               study_html.choice_html(table, chosen, classes, configurations) + study_html.runs_html(table_of_runs, RUN_MEASURES),
               f"The campaign: {ran} of {cases} cases completed, {cpu / 3600:.2f} CPU-hours of dem2d processes "
               f"(every case's provenance, with the solver's commit and binary hash: provenance.csv).")
    counts = {v: sum(r["verdict"] == v for r in rows) for v in pc.VERDICTS}
    print(f"study_report: {len(rows)} scorecard rows ({', '.join(f'{n} {v}' for v, n in counts.items())}) over "
          f"{len(order)} configurations, {len(groups)} configuration-seeds; {len(missing)} shear cases without outputs; "
          f"chosen configuration {chosen}; {ran} of {cases} cases completed, {cpu / 3600:.2f} CPU-hours (provenance.csv); {report}/index.html")
    return 0


if __name__ == "__main__":
    sys.exit(main())
