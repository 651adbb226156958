#!/usr/bin/env python3
"""The speed/accuracy trade study's section, checks and figures, added to a report's results.json.

    python3 -m validation.trade.trade_report --runs runs/trade-study --report reports/latest
            [--scenes validation/shear/scenes/trade-study] [--new TITLE]

    (from the repository root, with python/ on PYTHONPATH for the run-folder reader dem2d: the Makefile
    and CTest set it, docs/architecture.md "Outside the solver")

Reads the campaign's scenes (their factors: make_trade_scenes.py) and runs, takes the seed ensembles
of every knob setting (trade_ensembles.py, statistics in trade_stats.py), derives the step presets
(trade_presets.py), writes REPORT/trade/ensembles.csv, the figure data (REPORT/trade/<knob>/shift.csv,
REPORT/trade/order/order.csv) and merges the section "Speed and accuracy" into REPORT/results.json
(reports/make_report.py renders it and its figures) with two tables: the presets (the first screen of a
report of the trade study alone, --new) and the shifts. Prints the preset table. Exit 0 when written and
every check passed (among them: solver/scene/step_presets.hpp agrees with the derived presets), 3
when written with failed checks, 1 when the campaign has no completed case or there is no results.json.
Standard library only.
"""

import argparse
import json
import math
import shutil
import sys
from pathlib import Path

from validation.shear.report_checks import Checks, new_results
from validation.trade import make_trade_scenes as mts
from validation.trade import trade_metrics as tm
from validation.trade import trade_presets as tp
from validation.trade import trade_stats as ts
from validation.trade.trade_cases import campaign_cpu, load_cases
from validation.trade.trade_ensembles import ensembles, incomplete, write_csv

SECTION = "trade"
ORDER_SERIES = [("cs.dt", "energy_residual"), ("cv.dt", "energy_residual"), ("short120.dt", "divergence"),
                ("short1200.dt", "divergence")]
# docs/scene_reference.md "Time step": keep dt_fraction at 0.1-0.2; a blow-up above is an outcome
DOCUMENTED_DT = 0.2
ENERGY_BOUND = 1e-3  # the shear-test issue's check 4: the energy audit below 1e-3 of the input


def nan_if_bad(v):
    return v if v is not None and math.isfinite(v) and v != 0 else math.nan


def write_figure_data(rows, out):
    """REPORT/trade/<knob>/shift.csv + band.csv per knob with macroscopic rows; order/order.csv."""
    folders = {}
    for knob in dict.fromkeys(r.knob for r in rows if r.kind == "macroscopic"):
        mine = [r for r in rows if r.knob == knob and r.kind == "macroscopic"]
        folder = out / knob
        folder.mkdir(parents=True)
        settings = list(dict.fromkeys(r.setting for r in mine))
        with open(folder / "shift.csv", "w") as f:
            f.write("# setting,cost_s," + ",".join(f"{m},{m}_low,{m}_high" for m in tm.MACROSCOPIC) + "\n")
            for s in settings:
                by_m = {r.measure: r for r in mine if r.setting == s}
                cells = []
                for m in tm.MACROSCOPIC:
                    r = by_m.get(m)
                    sd = r.spread if r and r.spread and math.isfinite(r.spread) and r.spread > 0 else None
                    cells += [v / sd if sd else math.nan for v in ((r.shift, r.shift_ci_low, r.shift_ci_high) if r else (0, 0, 0))]
                f.write(f"{s},{by_m[next(iter(by_m))].cost_s:.6g}," + ",".join(f"{v:.6g}" for v in cells) + "\n")
        costs = [r.cost_s for r in mine if math.isfinite(r.cost_s) and r.cost_s > 0]
        with open(folder / "band.csv", "w") as f:
            f.write("# cost_s,fraction\n")
            for x in ((min(costs) / 1.5, max(costs) * 1.5) if costs else ()):
                f.write(f"{x:.6g},{ts.FRACTION}\n")
        folders[knob] = folder
    folder = out / "order"
    folder.mkdir(parents=True)
    steps = sorted({r.setting for r in rows if r.knob in {k for k, _ in ORDER_SERIES}})
    with open(folder / "order.csv", "w") as f:
        f.write("# dt_fraction," + ",".join(f"{k}:{m},low,high" for k, m in ORDER_SERIES) + "\n")
        for s in steps:
            cells = []
            for k, m in ORDER_SERIES:
                r = next((r for r in rows if r.knob == k and r.measure == m and r.setting == s), None)
                cells += [nan_if_bad(v) for v in ((r.mean, r.ci_low, r.ci_high) if r else (math.nan,) * 3)]
            f.write(f"{s}," + ",".join(f"{v:.6g}" for v in cells) + "\n")
    return folders, folder


PRESET_MEANING = {
    "fast": "the largest step free in every macroscopic measure; it may trade the energy audit's precision",
    "balanced": "the largest step free in every macroscopic measure whose energy audit stays within the shear campaigns' check: "
                "the step the campaigns may use",
    "reference": "the smallest step of the study: the one the others are measured against",
}


def presets_table(derived, rows, knobs, solver, why):
    """The first screen of the trade report: each derived preset, its step beside step_presets.hpp's, its
    cost, how far its macroscopic measures moved (the largest |shift| over the seed spread) and its energy audit."""
    columns = (["preset", "dt / dt_crit", "in step_presets.hpp"] + [f"CPU s per run, {k}" for k in knobs]
               + ["macroscopic measures against the reference (verdicts of the pairs)", "largest |shift| / seed spread"]
               + [f"energy audit {k}: upper 95 % bound" for k in knobs] + ["what it is"])
    table = []
    for name in ("fast", "balanced", "reference"):
        step = derived[name]
        mine = [r for r in rows if r.knob in knobs and r.setting == step]
        macro = [r for r in mine if r.kind == "macroscopic"]
        verdicts = [r.verdict or "no interval" for r in macro]
        moved = [(abs(r.shift) / r.spread, f"{r.knob} {r.measure}") for r in macro if r.spread and math.isfinite(r.spread)]
        largest = max(moved, default=None)
        audit = {r.knob: r.ci_high for r in mine if r.measure == "energy_residual"}
        table.append([name, step, solver.get(name)] + [next((r.cost_s for r in mine if r.knob == k), None) for k in knobs]
                     + [", ".join(f"{verdicts.count(v)} {v}" for v in dict.fromkeys(verdicts)) or "none",
                        f"{largest[0]:.2f} ({largest[1]})" if largest else "-"]
                     + [audit.get(k) for k in knobs] + [PRESET_MEANING[name]])
    notes = "; ".join(f"{s} is not free: " + "; ".join(r) for s, r in why.items())
    return {"id": "presets", "title": "Step presets derived from the seed ensembles (validation/trade/trade_presets.py)", "columns": columns,
            "rows": table, "notes": (notes + ". " if notes else "") + "The rule and the ensembles: the section \"Speed and accuracy\"."}


def shifts_table(rows):
    """Per knob setting, each measure's shift against the knob's reference: shift [95 % interval] verdict (shift / seed spread)."""
    measures = [m for m in tm.MACROSCOPIC + tm.DETERMINISTIC if any(r.measure == m for r in rows)]
    table = []
    for knob in dict.fromkeys(r.knob for r in rows):
        for s in dict.fromkeys(r.setting for r in rows if r.knob == knob):
            mine = {r.measure: r for r in rows if r.knob == knob and r.setting == s and r.setting != r.reference}
            if not mine:
                continue
            first = next(iter(mine.values()))
            cells = []
            for m in measures:
                r = mine.get(m)
                cells.append("" if r is None else f"{r.shift:+.3g} [{r.shift_ci_low:+.3g}, {r.shift_ci_high:+.3g}] {r.verdict or ''}"
                             + (f" ({r.shift / r.spread:+.2f} spread)" if r.kind == "macroscopic" and r.spread else ""))
            table.append([knob, s, first.reference, first.seeds, "paired" if first.paired else "unpaired, Welch", first.cost_s,
                          "yes" if all(r.complete for r in mine.values()) else "no"] + cells)
    return {"id": "shifts", "title": "Shifts against the reference setting: shift [95 % interval] verdict (shift / seed spread)",
            "columns": ["knob", "setting", "reference", "seeds", "pairs", "CPU s per run", "every seed completed"] + [tm.TEXT[m] for m in measures],
            "rows": table}


def order_lines(rows):
    """The observed order (log-log least-squares slope over the non-reference steps) of each deterministic series."""
    lines = []
    for knob, m in ORDER_SERIES:
        pts = [(r.setting, r.mean) for r in rows if r.knob == knob and r.measure == m and r.mean > 0]
        if len(pts) >= 2:
            lines.append(f"{knob} {tm.TEXT[m]}: " + ", ".join(f"{x:g}: {y:.3g}" for x, y in pts)
                         + f"; observed order {ts.loglog_slope(*zip(*pts)):.2f}")
    return lines


def inertial_lines(cases, runs):
    """The inertial number of each velocity and mass setting (make_trade_scenes.inertial_number), from
    the measured bed of the sample of the first seed that has one."""
    lines = []
    for knob in ("velocity", "mass"):
        found = {}
        for c in sorted(cases.values(), key=lambda c: c.seed):
            prep = Path(runs) / c.sample
            if c.family != "cs" or knob not in c.member_of or c.knobs[knob] in found or not (prep / "state_final.csv").exists():
                continue
            h, d = tm.bed(prep)
            stress = c.factors["load_N"] / (c.factors["width_m"] * mts.ms.COMMON["thickness_m"])
            found[c.knobs[knob]] = mts.inertial_number(mts.velocity_m_s(c.knobs["velocity"]), h, d, stress,
                                                       mts.ms.COMMON["density_kg_m3"] * c.knobs["mass"])
        if found:
            lines.append(f"cs.{knob}: inertial number I = gamma_dot d sqrt(rho / p) (measured bed): "
                         + ", ".join(f"{k:g}: {v:.2g}" for k, v in sorted(found.items())))
    return lines


def analytic_lines(report):
    """The analytic integrator cases' orders from the report's own results.json, when present."""
    results = json.loads((report / "results.json").read_text())
    found = [c for c in results.get("checks", []) if str(c.get("id", "")).startswith("analytic.convergence.")]
    return [f"{c['id']}: {c['title']} = {c['measured']:.3g}" for c in found if isinstance(c.get("measured"), (int, float))]


def preset_checks(ck, rows, derived, solver, knobs):
    step = tp.ms.COMMON["shear_dt_fraction"]
    ck.absolute("presets", "campaign_step", "the shear campaigns' step (make_scenes.COMMON shear_dt_fraction) against the derived balanced preset",
                step, derived["balanced"], 1e-12, "-", "trade_presets.derive: balanced = the cheapest step the ensembles and the audit allow",
                "the campaigns use the cheapest step the evidence allows (issue 19)")
    for name, step in derived.items():
        ck.absolute("presets", f"preset_{name}", f"preset \"{name}\": dt_fraction in solver/scene/step_presets.hpp against the one derived from the ensembles",
                    solver.get(name, math.nan), step, 1e-12, "-", "trade_presets.derive (validation/trade/trade_presets.py)",
                    "the presets are derived, not chosen (issue 19)")
        for knob in knobs:
            r = next((r for r in rows if r.knob == knob and r.setting == step and r.measure == "energy_residual"), None)
            title = f"preset \"{name}\" (dt {step}), {knob}: ensemble mean of the largest |energy audit residual| (upper 95 % bound {r.ci_high:.3g})" if r else ""
            if r and name == "fast":  # derived from the macroscopic measures alone: it may trade the audit
                ck.info("presets", f"energy_{name}_{knob}", title, r.mean, "-",
                        f"fast is free in the macroscopic measures only; the shear campaigns' audit tolerance is {ENERGY_BOUND:g}"
                        + (" (within)" if r.ci_high <= ENERGY_BOUND else " (above: fast trades the audit's precision)"))
            elif r:
                ck.at_most("presets", f"energy_{name}_{knob}", title, r.ci_high, ENERGY_BOUND, "-",
                           "kinetic + elastic + dissipated = initial + external work",
                           "shear-test issue check 4: below 1e-3 of the input (balanced is derived to meet it: trade_presets.audit_within)")


def section_text(cases, rows, derived, solver, runs, report, scenes, knobs):
    seeds = sorted({c.seed for c in cases.values()})
    cpu, wall, n = campaign_cpu(scenes, runs)
    text = [
        f"What a user trades, measured above the chaos: seed ensembles of one-knob-at-a-time variants of the quick profile's C5A dense "
        f"shear cases (validation/trade/make_trade_scenes.py; {len(cases)} runs on {len(seeds)} sample seeds {', '.join(map(str, seeds))}, "
        "plus their preparations). Families: cs = constant stress, no damage; cv = constant volume with damage W0 = 1e7 J/m^3 "
        "(it breaks; the constant-stress damage case does not); short120 / short1200 = the cs centre for 120 / 1200 dt_crit only. "
        "Seed k of every setting starts from the same prepared sample (paired), except the number of grains (another sample: unpaired, Welch).",
        f"Statistics (validation/trade/trade_stats.py): per setting and measure the mean over the seeds with its {ts.LEVEL:.0%} Student t "
        "interval; the shift of the mean against the knob's reference setting (paired: the mean of the per-seed differences) with its "
        f"interval; the seed spread = the standard deviation over the seeds of the reference setting. Verdict: indistinguishable when the "
        f"shift interval contains 0 and its half-width is at most {ts.FRACTION} x the seed spread (a bias of half the spread makes one run's "
        "error at most 12 % larger than the sample-to-sample spread); biased when it excludes 0; inconclusive when it contains 0 but is "
        "wider: ten seeds cannot tell. On a chaotic measure the pairs decorrelate and the paired half-width is about one seed spread, "
        "so a step can only be shown free through the trend: the rows <family>.<knob>.trend give, for each numeric paired knob, the shift "
        "that a straight line in the setting, fitted to every run from the reference to that setting and blocked by seed, predicts at it "
        "(trade_stats.trend_shift: all those runs at once, so its interval is narrower), with the same verdict rule. A preset step must be "
        "indistinguishable by its pairs, or inconclusive by its pairs and indistinguishable by the trend; biased by its pairs it is never free. "
        "Data: trade/ensembles.csv beside this report.",
        f"Campaign CPU time, measured (the runs' provenance.json, all segments, {n} cases with a result): {cpu:.0f} s CPU "
        f"({cpu / 3600:.2f} CPU-hours), {wall:.0f} s summed wall time.",
    ]
    if Path(scenes).resolve() == mts.STUDY.folder.resolve():
        est = sum(mts.estimated_cpu_s().values())
        text[-1] += f" Estimated before running (make_trade_scenes.py --cost): {est:.0f} s."
    bad = incomplete(cases)
    if bad:
        text.append(f"Runs without a result ({len(bad)}): " + ", ".join(f"{n} ({s}{': ' + r if r else ''})" for n, s, r in bad[:30])
                    + (" ..." if len(bad) > 30 else ""))
    text += inertial_lines(cases, runs)
    text.append("Shifts against the reference setting: the table \"Shifts against the reference setting\" above (every knob, setting and measure).")
    order = order_lines(rows)
    analytic = analytic_lines(report)
    text.append("What the step changes: the deterministic measures (ensemble means) against dt / dt_crit, with the observed order:\n"
                + "\n".join(f"- {line}" for line in order or ["no data"])
                + ("\nThe analytic integrator cases of this report: " + "; ".join(analytic) if analytic else ""))
    text.append("Presets (the table \"Step presets\" above and on the report's first screen; validation/trade/trade_presets.py): reference = "
                "the smallest step; fast = the largest step such that it and every smaller step completed on every seed and are "
                f"indistinguishable from the reference in every macroscopic measure of {', '.join(knobs)} (the paired shift, or, where ten "
                "seeds' pairs are too wide to tell, the trend pooled over the steps, knob <family>.dt.trend, and no bias shown by its pairs at "
                f"5 % / measures); balanced = the largest of those steps whose energy audit also stays within {ENERGY_BOUND:g} in every family "
                "(upper 95 % bound of the ensemble mean of the runs' largest residual).")
    now, saved = tp.paper_saving(derived["fast"])
    step = tp.ms.COMMON['shear_dt_fraction']
    text[-1] += (f" The shear campaigns (validation/shear/make_scenes.py) run at dt_fraction {step}"
                 + (" = balanced: the cheapest step free in every macroscopic measure that also keeps the energy audit within the "
                    "campaigns' own check" if step == derived["balanced"] else f", not the derived balanced step {derived['balanced']}")
                 + f". The paper matrix's shear runs there (workflow/costs.json): {now:.0f} s CPU; at fast ({derived['fast']}) they would take "
                 f"{now - saved:.0f} s ({saved:.0f} s less) with the audit above that check under constant volume.")
    diff = tp.disagreement(derived, solver)
    text.append("solver/scene/step_presets.hpp: " + ("agrees with the derivation." if not diff else "disagrees: " + "; ".join(diff)))
    return text


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--runs", required=True)
    ap.add_argument("--report", required=True)
    ap.add_argument("--scenes", default=str(mts.STUDY.folder))
    ap.add_argument("--presets-header", default=str(tp.HEADER), help=argparse.SUPPRESS)
    ap.add_argument("--new", metavar="TITLE", help="start REPORT/results.json: a report of the trade study alone, whose first screen "
                                                   "is the presets table (reports/trade)")
    args = ap.parse_args()
    report, runs = Path(args.report), Path(args.runs)
    if args.new:
        report.mkdir(parents=True, exist_ok=True)
        new_results(report / "results.json", args.new, "trade-study", first_screen=[f"{SECTION}.presets"])
    if not (report / "results.json").exists():
        print(f"trade_report: no {report}/results.json to add the section to (make report writes it)", file=sys.stderr)
        return 1
    cases = load_cases(args.scenes, runs)
    if not any(c.completed for c in cases.values()):
        print(f"trade_report: no completed case of {args.scenes} in {runs}", file=sys.stderr)
        return 1
    out = report / SECTION
    shutil.rmtree(out, ignore_errors=True)
    out.mkdir(parents=True)
    rows = ensembles(cases)
    write_csv(rows, out / "ensembles.csv")
    ck = Checks(SECTION, "trade study")
    knob_folders, order_folder = write_figure_data(rows, out)
    for knob, folder in knob_folders.items():
        ref = next(r.reference for r in rows if r.knob == knob)
        ck.figure(f"trade.{knob}", "shift_vs_cost", f"Shift with interval vs cost: {knob}",
                  ("The trend shift (a line in the setting fitted to every run from the reference to the setting, blocked by seed) "
                   if knob.endswith(".trend") else "Paired shift ")
                  + f"of the ensemble mean of each macroscopic measure against {knob.removesuffix('.trend')} = {ref}, with its {ts.LEVEL:.0%} "
                  f"interval, over the seed spread (the standard deviation over the seeds of {ref}), vs the mean CPU time of a run; "
                  f"labels: the setting. Shaded: +-{ts.FRACTION} seed spread: a setting is indistinguishable when its interval contains 0 and "
                  "is no longer than the band is tall (biased when it excludes 0); dotted: one seed spread.",
                  "reports/figures/trade_shift_cost.gp", str(folder.relative_to(report)))
    ck.figure("trade.order", "order", "What the step changes: the deterministic measures against the step",
              "Ensemble means (95 % interval) of the largest |energy audit residual| and of the distance of the final positions to the "
              "reference step's run after 120 and 1200 dt_crit, against dt / dt_crit, log-log.",
              "reports/figures/trade_order.gp", str(order_folder.relative_to(report)))
    bad = [(n, s, r) for n, s, r in incomplete(cases) if cases[n].knobs["dt"] <= DOCUMENTED_DT]
    ck.at_most("trade.campaign", "completed", f"cases not completed at steps within the documented {DOCUMENTED_DT} dt_crit", len(bad), 0, "cases",
               "every case within the documented steps completes", "exactly none", notes=", ".join(f"{n} ({s}: {r})" for n, s, r in bad))
    # the step's families that the campaign has (the toy of tests/trade has no constant-volume case)
    knobs = [k for k in tp.PRESET_KNOBS if any(f"{c.family}.dt" == k for c in cases.values())]
    derived, why = tp.derive(rows, sorted({r.setting for r in rows if r.knob in knobs}) or None, knobs)
    solver = tp.solver_presets(args.presets_header)
    preset_checks(ck, rows, derived, solver, knobs)
    text = section_text(cases, rows, derived, solver, runs, report, args.scenes, knobs)
    tables = [presets_table(derived, rows, knobs, solver, why), shifts_table(rows)]
    failed = ck.merge_into(report / "results.json", "Speed and accuracy", "\n\n".join(text), tables)
    print("trade_report: derived presets (validation/trade/trade_presets.py):")
    for line in tp.table(derived, rows, knobs):
        print("  " + line)
    for line in tp.disagreement(derived, solver):
        print("  step_presets.hpp DISAGREES: " + line)
    print(f"trade_report: {len(rows)} ensemble rows in {out / 'ensembles.csv'}; {len(ck.checks)} checks, {len(failed)} failed"
          + (": " + ", ".join(failed) if failed else ""))
    return 3 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
