#!/usr/bin/env python3
"""End-to-end test of the trade study on a tiny campaign (make_trade_scenes.TOY: 3 seeds, 8 and 16
grains, two velocities, 0.05 mm of shear, seconds of CPU): the scenes are written, every case runs through the
workflow's run_case.py (so each has its provenance.json), trade_report.py --new takes the ensembles, writes
ensembles.csv and the figure data, derives the presets into a report of its own, and reports/make_report.py
draws its figures and its page, which opens with the presets table.

    python3 -m tests.trade.toy_campaign DEM2D [--keep DIR]

    (from the repository root, with python/ on PYTHONPATH for the run-folder reader dem2d: the Makefile
    and CTest set it, docs/architecture.md "Outside the solver")

Exit 0 when every assertion holds. Needs gnuplot and the report assembler's python3-jinja2.
"""

import argparse
import csv
import json
import re
import subprocess
import sys
import tempfile
from pathlib import Path

from reports import make_report
from validation.trade import make_trade_scenes as mts
from validation.trade import trade_ensembles as te
from validation.trade import trade_stats as ts


SCENES = "validation/shear/scenes"  # relative to the toy root, as in the repository (the scenes' discs_file paths)


def fail(msg):
    print(f"toy_campaign: FAIL: {msg}", file=sys.stderr)
    sys.exit(1)


def expect(cond, msg):
    if not cond:
        fail(msg)


def run_cases(root, dem2d):
    folder = root / SCENES / mts.TOY.campaign
    names = sorted(p.stem for p in folder.glob("*.toml"))
    # the preparations first (loose, then dense), then the shear cases that start from them
    order = [n for n in names if n.endswith("_loose")] + [n for n in names if n.endswith("_dense")]
    order += [n for n in names if n not in order]
    for name in order:
        run = subprocess.run([sys.executable, "-m", "workflow.run_case", "--root", str(root), "--scenes", SCENES,
                              "--runs", str(root / "runs"), "--campaign", mts.TOY.campaign, "--case", name, "--dem2d", dem2d,
                              "--attempt", "1", "--attempts", "1"], cwd=root, capture_output=True, text=True)
        expect(run.returncode == 0, f"run_case {name}: exit {run.returncode}: {run.stderr}")
        prov = json.loads((root / "runs" / mts.TOY.campaign / name / "provenance.json").read_text())
        expect(prov["status"] == "completed", f"{name}: {prov['status']} {prov.get('reason', '')}")
    return len(order)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("dem2d")
    ap.add_argument("--keep", help="build the toy in this folder and keep it")
    args = ap.parse_args()
    with tempfile.TemporaryDirectory(prefix="trade_toy_") as tmp:
        root = Path(args.keep or tmp).resolve()
        scenes = root / SCENES / mts.TOY.campaign
        mts.write(mts.TOY, scenes, False)
        n = run_cases(root, str(Path(args.dem2d).resolve()))
        report = root / "report"
        report.mkdir(exist_ok=True)
        run = subprocess.run([sys.executable, "-m", "validation.trade.trade_report", "--runs", str(root / "runs" / mts.TOY.campaign),
                              "--report", str(report), "--scenes", str(scenes), "--new", "trade toy report"], capture_output=True, text=True)
        print(run.stdout, end="")
        # 3: written with failed checks (the toy's steps are not the solver's presets)
        expect(run.returncode in (0, 3), f"trade_report exit {run.returncode}: {run.stderr}")
        expect("derived presets" in run.stdout and "fast: dt_fraction" in run.stdout, "no preset table printed")

        text = (report / "trade" / "ensembles.csv").read_text().splitlines()
        expect(text[0] == te.HEADER, f"ensembles.csv header: {text[0]}")
        rows = list(csv.DictReader(text))
        knobs = {r["knob"] for r in rows}
        # the trend rows of the paired numeric knobs with macroscopic measures (not the grain count: other samples)
        expect(knobs == {"cs.dt", "cs.grains", "cs.velocity", "short120.dt", "cs.dt.trend", "cs.velocity.trend"}, f"knobs {knobs}")
        for r in rows:
            expect(r["verdict"] in ts.VERDICTS, f"verdict {r['verdict']!r} of {r}")
            expect(int(r["seeds"]) == len(mts.TOY.seeds), f"seeds of {r}")
            expect(float(r["ci_low"]) <= float(r["mean"]) <= float(r["ci_high"]), f"mean outside its interval: {r}")
            if r["setting"] == str(mts.TOY.knobs[r["knob"].split(".")[1]][0]) and r["knob"] != "cs.grains":
                # the reference against itself, paired: shift 0 with a zero-width interval
                expect(float(r["shift"]) == 0 and float(r["shift_ci_low"]) == 0 and r["verdict"] == "indistinguishable", f"reference row {r}")
        measures = {r["measure"] for r in rows if r["knob"] == "cs.dt"}
        expect({"peak", "steady", "profile", "dilation", "energy_residual"} <= measures, f"cs.dt measures {measures}")
        div = {float(r["setting"]): float(r["mean"]) for r in rows if r["knob"] == "short120.dt" and r["measure"] == "divergence"}
        # the step's own error after 120 dt_crit grows with the step (deterministic, measured order ~1)
        expect(div[0.05] == 0 < div[0.1] < div[0.2], f"divergence against the step: {div}")
        cpu_sum = sum(json.loads(p.read_text())["cpu_s_all_segments"] for p in (root / "runs" / mts.TOY.campaign).glob("*/provenance.json"))

        results = json.loads((report / "results.json").read_text())
        section = next(s for s in results["sections"] if s["id"] == "trade")
        expect(f"{cpu_sum:.0f} s CPU" in section["text"], "the section does not state the measured CPU time")
        expect("cs.velocity: inertial number" in section["text"], "the section does not give the inertial numbers")
        ids = {c["id"] for c in results["checks"]}
        expect({"presets.preset_fast", "presets.preset_balanced", "presets.preset_reference"} <= ids, f"preset checks: {ids}")
        figs = [f for f in results["figures"] if f["section"] == "trade"]
        expect({f["id"] for f in figs} == {"trade.cs.dt.shift_vs_cost", "trade.cs.grains.shift_vs_cost", "trade.cs.velocity.shift_vs_cost",
                                           "trade.cs.dt.trend.shift_vs_cost", "trade.cs.velocity.trend.shift_vs_cost", "trade.order.order"},
               f"figures {[f['id'] for f in figs]}")
        # a report of the trade study alone opens with its presets table, and says nothing of the paper's claims
        expect(results["first_screen"] == ["trade.presets"], f"first_screen {results.get('first_screen')}")
        tables = {t["id"]: t for t in section.get("tables", [])}
        expect(set(tables) == {"presets", "shifts"}, f"tables {sorted(tables)}")
        expect([r[0] for r in tables["presets"]["rows"]] == ["fast", "balanced", "reference"], f"presets {tables['presets']['rows']}")
        expect("fast: dt_fraction" not in section["text"], "the presets are listed in the text as well as in their table")
        page = subprocess.run([sys.executable, "-m", "reports.make_report", str(report)], capture_output=True, text=True)
        expect(page.returncode == 0, f"make_report: {page.stderr}")
        body = (report / "index.html").read_text().split("<body>", 1)[1].lstrip()
        expect(body.startswith('<h2 id="first-table-trade-presets" class="first">Step presets'), f"the page opens with {body[:120]}")
        expect(not re.search(r"\bdiffers?\b", body) and "The paper's claims" not in body, "the trade report speaks of the paper's claims")
        for f in figs:
            png = report / "figures" / (make_report.file_safe(f["id"]) + ".png")
            expect(png.is_file() and png.stat().st_size > 0, f"figure {f['id']} not drawn")
        print(f"toy_campaign: {n} cases, {len(rows)} ensemble rows, {len(figs)} figures, {cpu_sum:.1f} s CPU: ok")
    return 0


if __name__ == "__main__":
    sys.exit(main())
