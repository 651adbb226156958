#!/usr/bin/env python3
"""The reproduction study's scorecard and report (issue 27).

    python3 -m validation.study.study_report --runs runs/study --report reports/study \
        [--scenes validation/shear/scenes/study] [--configuration base]

    (from the repository root, with python/ on PYTHONPATH for the run-folder reader dem2d: the Makefile
    and CTest set it, docs/architecture.md "Outside the solver")

Reads the study campaign's shear runs, groups them by configuration and sample seed (their factors:
validation/study/study_cases.py), derives from all of them the thresholds above which a damage run
tests a damage claim (validation/claims/usability.py: twin noise), measures every claim of
reference_data/paper_claims.csv on each group (validation/claims/) and decides each claim per
configuration from the seed ensemble's interval (validation/study/verdicts.py, scorecard.py):

  REPORT/scorecard.csv   claim,configuration,seeds,mean,ci_low,ci_high,band_low,band_high,band_source,verdict
  REPORT/per_seed.csv    the metric of every claim, configuration and seed, the runs behind it, why not
                         tested, and whose runs a shared measurement is
  REPORT/thresholds.csv  the usable-damage-run thresholds and what they were derived from
  REPORT/choice.csv      per configuration: claims reproduced / differing / inconclusive / not tested
                         (one count per claim), its inconsistencies with the paper's stated numbers, the chosen one
  REPORT/mechanisms.csv  the measurements behind the argument (validation/study/mechanisms.py): how close
                         the discs came to their Eq. 1 threshold, broken fractions beside B - 1 per grain
                         type at equal work, the loose CV beds' unloading with and without damage
  REPORT/runs.csv        per configuration and role: B, the sliding work per area, peak and steady
                         shear, the floor normal force at the end over its peak, seed mean/low/high
  REPORT/provenance.csv  every case's provenance (commit, binary and scene hashes, CPU s, status)
  REPORT/claims_table.md the README's table of the claims at the chosen configuration
  REPORT/index.html      the claims table first, then the scorecard matrix, the choice, the argument,
                         the analogues of the paper's figures with seed bands, what each factor does

Exit 0 when written, 1 when the runs are missing. Standard library + gnuplot.
"""

import argparse
import csv
import dataclasses
import math
import statistics
import sys
from pathlib import Path

from validation.claims import curves
from validation.claims.claim_table import load_claims
from validation.claims.evaluate import evaluate as evaluate_group
from validation.claims.usability import derive
from validation.shear.shear_cases import PAPER
from validation.shear.shear_metrics import Run, read_meta
from validation.study import mechanisms, scorecard, study_cases, study_choice, study_figures, study_html
from workflow import provenance_table  # a campaign's provenance.csv
from workflow.provenance_table import fmt  # re-exported: tests format numbers as the CSV does

HERE = Path(__file__).resolve().parent
REPO = HERE.parents[1]

HEADER = scorecard.HEADER


def load_run(folder):
    if (folder / "summary.json").exists() and (folder / "timeseries.csv").exists():
        return Run(folder)
    return None


def evaluate(groups, claims, thresholds):
    """{(configuration, metric id): {seed: Metric}}."""
    per = {}
    for (config, seed), runs in sorted(groups.items(), key=lambda kv: (kv[0][0], kv[0][1])):
        for m in evaluate_group(runs, thresholds, claims):
            # the run folders, not the roles: two configurations share a measurement only through the same runs
            m = dataclasses.replace(m, sources=tuple(sorted(runs[r].name if r in runs else r for r in m.sources)))
            per.setdefault((config, m.id), {})[seed] = m
    return per


def write_csv(path, rows):
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(HEADER)
        for r in rows:
            w.writerow([r["claim"], r["configuration"], r["seeds"]] + [fmt(r[k]) for k in ("mean", "ci_low", "ci_high", "band_low", "band_high")]
                       + [r["band_source"], r["verdict"]])


def write_per_seed(path, per, rows):
    same = {(r["claim"], r["configuration"]): r["same_runs_as"] for r in rows}
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["claim", "configuration", "seed", "value", "runs", "tested", "same_runs_as", "sources", "notes"])
        for (config, mid), values in per.items():
            for seed, m in sorted(values.items()):
                w.writerow([mid, config, seed, fmt(m.value), m.runs, "yes" if m.tested else "no: " + m.untested,
                            same.get((mid, config), ""), " ".join(m.sources), m.notes])


def write_thresholds(path, thresholds):
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["bc", "b_minus_1_min", "slope_per_unit_b_minus_1", "twin_noise", "pairs", "measure"])
        for t in thresholds.by_bc.values():
            w.writerow([t.bc, fmt(t.b_min), fmt(t.slope), fmt(t.noise), t.pairs, t.measure])


RUN_MEASURES = [  # (column, what, function of a run)
    ("B_final", "breakage factor B at the end (paper D50)", lambda r: curves.final_breakage(r)),
    ("breaks", "discs broken off by the end", lambda r: curves.final_breaks(r)),
    ("W_A_J_m2", "sliding work per unit area at the end, J/m^2 (Eq. 2)", lambda r: curves.curve(r)[0][-1]),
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


def write_mechanisms_csv(path, rows):
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["configuration", "measure", "of", "seeds", "mean", "low", "high"])
        for config, measure, what, n, mean, lo, hi in rows:
            w.writerow([config, measure, what, n, fmt(mean), fmt(lo), fmt(hi)])


def bed_heights(preparations):
    """{configuration: [top boundary y (m) of each preparation's final state]}."""
    return {c: [float(read_meta(f / "state_final.csv")["wall top y_m"]) for f in folders] for c, folders in preparations.items()}


def write_choice_csv(path, table, chosen, partial=()):
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["configuration", "reproduced", "differs", "inconclusive", "not_tested", "inconsistencies", "ensemble", "chosen", "inconsistent_with"])
        for c, t, bad, checks in table:
            w.writerow([c, t["reproduced"], t["differs"], t["inconclusive"], t["not tested"], bad, "partial" if c in partial else "complete", "yes" if c == chosen else "no",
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
    claims = load_claims()
    order = sorted(configurations, key=lambda c: (bool(configurations[c].get("varies")), c))  # the base first
    thresholds = derive(groups.values())
    per = evaluate(groups, claims, thresholds)
    rows = scorecard.rows_of(per, order, claims)
    report = Path(args.report)
    report.mkdir(parents=True, exist_ok=True)
    write_csv(report / "scorecard.csv", rows)
    write_per_seed(report / "per_seed.csv", per, rows)
    write_thresholds(report / "thresholds.csv", thresholds)
    stated = study_choice.stated_numbers(PAPER)
    heights = bed_heights(study_cases.preparations(scenes, runs_dir))
    checks = {c: study_choice.consistency(configurations[c], heights.get(c, []), stated) for c in order}
    partial = study_cases.incomplete(scenes, runs_dir, missing)
    chosen, table = study_choice.choose(rows, order, checks, partial)
    classes = study_choice.classify(rows, order)
    write_choice_csv(report / "choice.csv", table, chosen, partial)
    (report / "claims_table.md").write_text(study_choice.claims_table(rows, order, chosen, claims))
    cpu, ran, cases = provenance_table.write(scenes, runs_dir, report / "provenance.csv")
    table_of_runs = runs_table(groups, order)
    write_runs_csv(report / "runs.csv", table_of_runs)
    mechanism_rows = mechanisms.table(groups, order)
    write_mechanisms_csv(report / "mechanisms.csv", mechanism_rows)
    config = args.configuration if args.configuration in configurations else chosen or order[0]
    figures = study_figures.paper_figures(groups, config, report)
    study_html.write_html(report / "index.html", rows, order, claims, configurations, figures, config, missing, runs_dir,
                          study_html.choice_html(table, chosen, classes, configurations, partial) + study_html.mechanisms_html(mechanism_rows)
                          + study_html.runs_html(table_of_runs, RUN_MEASURES),
                          f"The campaign: {ran} of {cases} cases completed, {cpu / 3600:.2f} CPU-hours of dem2d processes "
                          f"(every case's provenance, with the solver's commit and binary hash: provenance.csv).",
                          chosen=chosen, thresholds=thresholds)
    counts = {v: sum(r["verdict"] == v for r in rows if r["role"] == "claim") for v in ("reproduced", "differs", "inconclusive", "not tested")}
    print(f"study_report: {len(rows)} scorecard rows; the counted claims over {len(order)} configurations: "
          f"{', '.join(f'{n} {v}' for v, n in counts.items())}; {len(groups)} configuration-seeds; {len(missing)} shear cases without outputs; "
          f"chosen configuration {chosen}; thresholds {thresholds.describe()}; {ran} of {cases} cases completed, "
          f"{cpu / 3600:.2f} CPU-hours (provenance.csv); {report}/index.html")
    return 0


if __name__ == "__main__":
    sys.exit(main())
