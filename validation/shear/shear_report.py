#!/usr/bin/env python3
"""The interface shear test's checks and figures, added to a report's results.json.

    python3 -m validation.shear.shear_report --runs runs/quick --profile quick --report reports/latest \
        [--dem2d build/bin/dem2d]

    (from the repository root, with python/ on PYTHONPATH for the run-folder reader dem2d: the Makefile
    and CTest set it, docs/architecture.md "Outside the solver")

Reads the campaign's run folders (validation/shear/make_scenes.py wrote the scenes, the workflow ran
them), computes the checks of the shear-test issue and the paper comparisons, writes the figure data
under REPORT/shear/ and merges a section, its checks and figures into REPORT/results.json (which
reports/make_report.py then renders). Exit 0 when written and every check passed, 3 when written
with failed checks (they are in the report), 1 when the campaign's outputs are missing. Standard library only.
"""

import argparse
import os
import shutil
import sys
from pathlib import Path

from validation.shear import golden, make_scenes, paper_comparisons, report_checks, shear_checks, shear_figures
from validation.shear.report_checks import Checks
from validation.shear.shear_metrics import RATIO_FLOOR, load_runs, shear_cases

REPO = Path(__file__).resolve().parents[2]
SECTION = "shear"


def section_text(profile, runs):
    p = make_scenes.PROFILES[profile]
    c = make_scenes.COMMON
    lines = [
        f"The paper's interface shear test (section IV), profile '{profile}': {p['grains']} grains in a {p['width_m'] * 1e3:g} mm wide periodic domain, "
        f"{make_scenes.teeth(p)} sawtooth teeth at +-45 degrees, shear {p['shear_displacement_m'] * 1e3:g} mm at {c['shear_velocity_m_s']} m/s, "
        f"mu = 0.4, kn = kt = 1.2e6 N/m, damping ratio {c['damping_ratio']}, density {c['density_kg_m3']:g} kg/m^3, size scale {c['size_scale']:g}, "
        f"step {c['shear_dt_fraction']} x the critical step in the shear runs ({c['dt_fraction']} in the preparations). Scenes: validation/shear/scenes/{profile}/ (written by validation/shear/make_scenes.py); "
        f"runs: runs/{profile}/; per-case numbers: shear/cases.csv and shear/samples.csv beside this report.",
        "",
        "Preparation: random grains (seeded) consolidated by a servo-controlled top boundary until at rest (unbalanced force ratio <= 1e-3, "
        "kinetic/elastic <= 1e-5, servo force error <= 1 %) = loose; the loose sample again with friction 0 = dense. Shear: the discs touching "
        "the top are glued to it; constant stress = a dead load on a platen of the sample's mass, constant volume = the top held fixed. "
        "Shear force = -floor_fx_N, normal force = -floor_fy_N, dilation = top_dy_m; sliding work per area = the Eq. 2 sliding work "
        "(once per contact) over width x thickness. Shear stress tau and normal stress sigma_n = force / (periodic width x thickness) in kPa "
        "(the width and the thickness from the scene as the run read it, its folder's scene.toml); tau/sigma_n = shear force / normal force on the floor "
        f"(left out where the normal force is below {RATIO_FLOOR:g} x the run's peak). The tables give both beside the forces.",
        "",
        "The paper's inconsistencies and what the scenes do:",
    ]
    for text in make_scenes.INCONSISTENCIES:
        lines += ["", "- " + text]
    return "\n".join(lines)


PAPER_TEXT = (
    "Every quantitative claim of the paper (reference_data/paper_claims.csv: the sentence, the metric, the band and the words of "
    "the paper it reads) measured on this campaign's runs (validation/claims/ defines each metric), with the runs behind it. "
    "A campaign runs one sample seed per case: one realisation of a chaotic medium, so these values are information, not verdicts; "
    "the verdicts are the reproduction study's (reports/study/scorecard.csv: the 95 % interval of the seed mean against the band), "
    "shown first on this page. 'not tested' when the runs cannot test the claim (a damage run below the usable breakage, a missing case). "
    "The paper's figures are not in the text we have, so no curve is compared point by point. "
    "The breakage-vs-work figure of the shear-test section is the analogue of the paper's Figures 4, 9 and 10.")


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--runs", required=True)
    ap.add_argument("--profile", required=True, choices=sorted(make_scenes.PROFILES))
    ap.add_argument("--report", required=True)
    ap.add_argument("--dem2d", default=str(REPO / "build" / "bin" / "dem2d"))
    ap.add_argument("--w0-runs", help="the w0-sweep campaign's runs folder (optional)")
    args = ap.parse_args()
    runs = load_runs(args.runs)
    if not shear_cases(runs):
        print(f"shear_report: no shear runs in {args.runs}", file=sys.stderr)
        return 1
    report = Path(args.report)
    out = report / "shear"
    shutil.rmtree(out, ignore_errors=True)
    out.mkdir(parents=True)
    ck = Checks(SECTION, "shear test")
    prep_rows = shear_checks.check_preparation(ck, runs, args.profile)
    shear_checks.check_shear(ck, runs, args.profile)
    shear_checks.glued_discs_exact(ck, runs)
    shear_checks.velocity_study(ck, runs)
    shear_checks.throughput(ck, runs)
    shear_figures.register(ck, runs, out, report, prep_rows, args.w0_runs, args.dem2d if os.path.exists(args.dem2d) else None)
    paper = Checks("paper", "paper comparison")
    paper_comparisons.compare(paper, runs)
    regression = Checks("regression", "golden regression")
    golden.compare(regression, shear_cases(runs), args.profile)
    results_path = report / "results.json"
    if not results_path.exists():  # a report of this campaign alone (make paper-report)
        report_checks.new_results(results_path, f"dem2d shear campaign report: {args.profile}", args.profile)
    for c in ck.checks:  # properties that hold by construction: holds | violated, counted apart from the comparisons
        if c["id"].rsplit(".", 1)[-1] in shear_checks.INVARIANTS:
            ck.invariant(c)
    failed = ck.merge_into(results_path, "Interface shear test (paper section IV)", section_text(args.profile, runs))
    failed += paper.merge_into(results_path, "The paper's claims", PAPER_TEXT)
    failed += regression.merge_into(results_path, "Golden regression of the shear campaign", golden.__doc__.split("Standard library")[0].strip())
    print(f"shear_report: {len(ck.checks)} checks, {len(failed)} failed" + (": " + ", ".join(failed) if failed else ""))
    return 3 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
