#!/usr/bin/env python3
"""The reproduction study's scorecard and report (issue 17 item 5).

    python3 validation/study/study_report.py --runs runs/study --report reports/study \
        [--scenes validation/shear/scenes/study] [--configuration base]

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
  REPORT/index.html      the scorecard as a coloured matrix (claims x configurations), the analogues
                         of the paper's Figures 4, 5-8, 9 and 10 for one configuration with seed
                         bands (gnuplot: validation/study/figures/), then what each factor does

Exit 0 when written, 1 when the runs are missing. Standard library + gnuplot.
"""

import argparse
import csv
import html
import math
import statistics
import sys
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
REPO = HERE.parents[1]
sys.path.insert(0, str(REPO / "validation" / "shear"))
sys.path.insert(0, str(REPO / "reports"))
sys.path.insert(0, str(HERE))
import make_scenes  # noqa: E402
import paper_comparisons as pc  # noqa: E402
import study_cases  # noqa: E402
import study_choice  # noqa: E402
from shear_metrics import Run, read_meta  # noqa: E402

ARGUMENT = HERE / "argument.md"   # the written argument (mechanisms), shown after the choice

FIGURES = HERE / "figures"
HEADER = ["claim", "configuration", "seeds", "mean", "low", "high", "band_low", "band_high", "verdict"]
COLOURS = {"reproduced": "#c8ecc9", "differs": "#fde2b0", "not tested": "#e4e4e4"}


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


def fmt(v):
    if v is None:
        return ""
    if isinstance(v, float) and math.isinf(v):
        return "inf" if v > 0 else "-inf"
    return f"{v + 0.0:.6g}"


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


# --- figures: seed bands
def grid_band(curves, n=60):
    """mean, min, max over curves (x, y) on a common x grid up to the smallest final x."""
    hi = min(c[0][-1] for c in curves)
    lo = max(c[0][0] for c in curves)
    if not hi > lo:
        return []
    out = []
    for k in range(n + 1):
        x = lo + (hi - lo) * k / n
        ys = [pc.interp(cx, cy, x) for cx, cy in curves]
        out.append((x, statistics.fmean(ys), min(ys), max(ys)))
    return out


def write_band(path, rows, header):
    with open(path, "w") as f:
        f.write(f"# {header}\n")
        for r in rows:
            f.write(",".join(f"{v:.8g}" for v in r) + "\n")


def role_runs(groups, config, role):
    return [runs[role] for (c, _), runs in sorted(groups.items()) if c == config and role in runs]


def breakage_figure(groups, config, folder, roles):
    folder.mkdir(parents=True, exist_ok=True)
    series = []
    for role in roles:
        runs = role_runs(groups, config, role)
        rows = grid_band([pc.curve(r) for r in runs]) if runs else []
        if rows:
            write_band(folder / f"{role}.csv", rows, "sliding_work_per_area_J_m2,B_mean,B_min,B_max (over seeds)")
            series.append(role)
    (folder / "series.txt").write_text(" ".join(series) + "\n")
    return bool(series)


def montage_figure(groups, config, folder, bc, damage):
    folder.mkdir(parents=True, exist_ok=True)
    series = []
    for grain in pc.GRAINS:
        for state in pc.STATES:
            role = f"{grain}_{state}_{bc}_{damage}"
            runs = role_runs(groups, config, role)
            if not runs:
                continue
            x = lambda r: [v * 1e3 for v in r.shear_displacement()]  # noqa: E731
            third = (lambda r: [v * 1e3 for v in r.dilation()]) if bc == "cs" else (lambda r: r.floor_normal_force())  # noqa: E731
            write_band(folder / f"{role}_shear.csv", grid_band([(x(r), r.shear_force()) for r in runs]), "shear_mm,mean,min,max")
            write_band(folder / f"{role}_third.csv", grid_band([(x(r), third(r)) for r in runs]), "shear_mm,mean,min,max")
            layers = []
            for k in range(min(len(r.layers) for r in runs)):
                y = statistics.fmean(0.5 * (r.layers[k]["y_low_m"] + r.layers[k]["y_high_m"]) for r in runs) * 1e3
                dx = [r.layers[k]["mean_dx_m"] * 1e3 for r in runs]
                rot = [r.layers[k]["mean_rotation_rad"] for r in runs]
                layers.append((y, statistics.fmean(dx), min(dx), max(dx), statistics.fmean(rot), min(rot), max(rot)))
            write_band(folder / f"{role}_layers.csv", layers, "layer_mid_mm,dx_mean_mm,dx_min,dx_max,rot_mean_rad,rot_min,rot_max")
            series.append(role)
    (folder / "series.txt").write_text(" ".join(series) + "\n")
    (folder / "mode.txt").write_text(bc + "\n")
    return bool(series)


def render(figs, report):
    import make_report  # reports/make_report.py: gnuplot with the report preamble
    out = report / "figures"
    out.mkdir(exist_ok=True)
    done = []
    for fid, title, caption, script, data in figs:
        png = (out / f"{fid}.png").resolve()
        make_report.render_figure({"id": fid, "script": str(script), "data": str(data.relative_to(report))}, report.resolve(), png)
        done.append((fid, title, caption))
    return done


# --- HTML
def cell(r):
    if r is None:
        return "<td></td>"
    nums = "" if r["mean"] is None else f"<br><small>{fmt(r['mean'])} [{fmt(r['low'])}, {fmt(r['high'])}] ({r['seeds']} seeds)</small>"
    return f'<td style="background:{COLOURS[r["verdict"]]}">{html.escape(r["verdict"])}{nums}</td>'


def matrix_html(rows, order, claims):
    by = {(r["claim"], r["configuration"]): r for r in rows}
    ids = list(dict.fromkeys(r["claim"] for r in rows))
    out = ["<table><tr><th>claim</th><th>band</th>" + "".join(f"<th>{html.escape(c)}</th>" for c in order) + "</tr>"]
    for mid in ids:
        any_row = next(r for r in rows if r["claim"] == mid)
        claim = claims[mid.split("[")[0]]
        title = html.escape(claim["metric"])
        out.append(f'<tr><th title="{title}">{html.escape(mid)}</th><td>[{fmt(any_row["band_low"])}, {fmt(any_row["band_high"])}]</td>'
                   + "".join(cell(by.get((mid, c))) for c in order) + "</tr>")
    out.append("</table>")
    return "\n".join(out)


def factors_html(rows, configurations, base="base"):
    """Per varied factor: each metric's base value beside its value at the factor's other levels."""
    by = {(r["claim"], r["configuration"]): r for r in rows}
    ids = list(dict.fromkeys(r["claim"] for r in rows))
    groups = {}
    for name, levels in configurations.items():
        if levels.get("varies"):
            groups.setdefault(", ".join(levels["varies"]), []).append(name)
    out = []
    for factor, names in groups.items():
        levels = lambda n: ", ".join(f"{k} = {configurations[n][k]}" for k in configurations[n]["varies"])  # noqa: E731
        base_level = ", ".join(f"{k} = {configurations[base][k]}" for k in configurations[names[0]]["varies"]) if base in configurations else "-"
        out.append(f"<h3>{html.escape(factor)}</h3><table><tr><th>metric</th><th>{html.escape(base)} ({html.escape(base_level)})</th>"
                   + "".join(f"<th>{html.escape(n)} ({html.escape(levels(n))})</th>" for n in names) + "</tr>")
        for mid in ids:
            b = by.get((mid, base))
            cells = []
            for n in names:
                r = by.get((mid, n))
                if r is None or r["mean"] is None:
                    cells.append("<td></td>")
                    continue
                change = f"; change {fmt(r['mean'] - b['mean'])}" if b and b["mean"] is not None and math.isfinite(r["mean"] - b["mean"]) else ""
                cells.append(f'<td style="background:{COLOURS[r["verdict"]]}">{fmt(r["mean"])} [{fmt(r["low"])}, {fmt(r["high"])}]{change}</td>')
            if all(c == "<td></td>" for c in cells):
                continue
            bcell = f"<td>{fmt(b['mean'])} [{fmt(b['low'])}, {fmt(b['high'])}]</td>" if b and b["mean"] is not None else "<td></td>"
            out.append(f"<tr><th>{html.escape(mid)}</th>{bcell}{''.join(cells)}</tr>")
        out.append("</table>")
    return "\n".join(out) or "<p>No configuration varies a factor.</p>"


def bed_heights(preparations):
    """{configuration: [top boundary y (m) of each dense preparation's final state]}."""
    return {c: [float(read_meta(f / "state_final.csv")["wall top y_m"]) for f in folders] for c, folders in preparations.items()}


def write_choice_csv(path, table, chosen):
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["configuration", "reproduced", "differs", "not_tested", "consistent_with_stated_numbers", "chosen", "inconsistent_with"])
        for c, t, ok, checks in table:
            w.writerow([c, t["reproduced"], t["differs"], t["not tested"], "yes" if ok else "no", "yes" if c == chosen else "no",
                        "; ".join(text for _, good, text in checks if not good)])


def choice_html(table, chosen, classes, configurations):
    out = ["<table><tr><th>configuration</th><th>factors varied</th><th>reproduced</th><th>differs</th><th>not tested</th>"
           "<th>consistent with the paper's stated numbers</th></tr>"]
    for c, t, ok, checks in table:
        varied = ", ".join(f"{k} = {configurations[c][k]}" for k in configurations[c].get("varies", [])) or "(the base)"
        why = "yes" if ok else "no: " + "; ".join(text for _, good, text in checks if not good)
        mark = " <b>(chosen)</b>" if c == chosen else ""
        out.append(f"<tr><th>{html.escape(c)}{mark}</th><td>{html.escape(varied)}</td><td>{t['reproduced']}</td><td>{t['differs']}</td>"
                   f"<td>{t['not tested']}</td><td>{html.escape(why)}</td></tr>")
    out.append("</table>")
    out.append(f"<p>Rule (validation/study/study_choice.py): among the configurations consistent with the paper's stated numbers, the one "
               f"with the most claims reproduced; a tie keeps the base. Chosen: <b>{html.escape(str(chosen))}</b>.</p>")
    names = {"every reading": "Reproduced under every reading that tests it", "hinges": "Hinges on the reading (reproduced in some configurations, differs in others)",
             "none": "Reproduced under no reading", "untested": "Tested under no reading"}
    for cat, title in names.items():
        mine = [(k, v) for k, v in classes.items() if v[0] == cat]
        if not mine:
            continue
        out.append(f"<h3>{html.escape(title)} ({len(mine)})</h3><ul>")
        for k, (_, rep, dif, unt) in mine:
            bits = []
            if rep:
                bits.append("reproduced: " + ", ".join(rep))
            if dif:
                bits.append("differs: " + ", ".join(dif))
            if unt:
                bits.append("not tested: " + ", ".join(unt))
            out.append(f"<li><b>{html.escape(k)}</b>: {html.escape('; '.join(bits))}</li>")
        out.append("</ul>")
    return "\n".join(out)


def markdown_html(text):
    """The argument file's small markdown: '## ' headings, '- ' items, blank-line paragraphs, `code`."""
    import re
    out, items, para = [], [], []

    def inline(t):
        return re.sub(r"`([^`]+)`", r"<code>\1</code>", re.sub(r"\*\*([^*]+)\*\*", r"<b>\1</b>", html.escape(t)))

    def flush():
        if para:
            out.append("<p>" + inline(" ".join(para)) + "</p>")
            para.clear()
        if items:
            out.append("<ul>" + "".join(f"<li>{inline(i)}</li>" for i in items) + "</ul>")
            items.clear()
    for line in text.splitlines():
        if line.startswith("#"):
            flush()
            level = min(len(line) - len(line.lstrip("#")) + 1, 4)
            out.append(f"<h{level}>{inline(line.lstrip('#').strip())}</h{level}>")
        elif line.startswith("- "):
            if para:
                flush()
            items.append(line[2:])
        elif line.startswith("  ") and items:
            items[-1] += " " + line.strip()
        elif not line.strip():
            flush()
        else:
            if items:
                flush()
            para.append(line.strip())
    flush()
    return "\n".join(out)


def write_html(path, rows, order, claims, configurations, figures, config, missing, runs_dir, choice=""):
    levels = configurations.get(config, {})
    parts = [f"""<!DOCTYPE html><html><head><meta charset="utf-8"><title>dem2d reproduction study</title>
<style>body{{font-family:sans-serif;max-width:1400px;margin:1em auto}} table{{border-collapse:collapse;margin:1em 0}}
td,th{{border:1px solid #bbb;padding:3px 6px;font-size:90%;text-align:left;vertical-align:top}} img{{max-width:100%}}</style></head><body>
<h1>Reproduction study of Jensen et al. (2001): the scorecard</h1>
<p>Generated {time.strftime('%Y-%m-%d %H:%M UTC', time.gmtime())} from {html.escape(str(runs_dir))} by validation/study/study_report.py.
Each cell: the verdict over the configuration's sample seeds, the seed mean of the claim's metric [lowest, highest seed] and the
number of seeds that tested it. <b>reproduced</b>: every seed inside the band (reference_data/paper_claims.csv);
<b>differs</b>: a seed outside it; <b>not tested</b>: a seed's runs cannot test it (a damage run that broke nothing or equals its
no-damage twin, a case the configuration does not run). Metric definitions: validation/shear/paper_comparisons.py.
The same numbers: scorecard.csv; per seed: per_seed.csv.</p>""",
             "<h2>Scorecard</h2>", matrix_html(rows, order, claims)]
    if choice:
        parts.append("<h2>The choice of the paper profile, and what holds under which reading</h2>")
        parts.append(choice)
    if ARGUMENT.exists():
        parts.append(markdown_html(ARGUMENT.read_text(encoding="utf-8")))
    if missing:
        parts.append(f"<p><b>Shear cases without outputs ({len(missing)}):</b> {html.escape(', '.join(missing))}</p>")
    parts.append(f"<h2>The paper's figures for configuration {html.escape(config)}</h2><p>Factors: "
                 + html.escape(", ".join(f"{k} = {v}" for k, v in levels.items() if k != "varies")) + ". Lines: the seed mean; bands: the lowest to the highest seed.</p>")
    for fid, title, caption in figures:
        parts.append(f"<h3>{html.escape(title)}</h3><img src=\"figures/{fid}.png\" alt=\"{html.escape(title)}\"><p>{html.escape(caption)}</p>")
    parts.append("<h2>What each factor does</h2><p>Per factor varied from the base (one at a time): each metric's seed mean "
                 "[lowest, highest seed] at the base and at the other levels, and the change of the mean.</p>")
    parts.append(factors_html(rows, configurations))
    parts.append("</body></html>")
    path.write_text("\n".join(parts))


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
    config = args.configuration if args.configuration in configurations else chosen or order[0]
    data = report / "data"
    figs = []
    damage_roles = [f"{g}_{s}_{b}_damage" for g in pc.GRAINS for s in pc.STATES for b in pc.BCS]
    if breakage_figure(groups, config, data / "fig4", damage_roles):
        figs.append(("fig4", "Breakage factor vs sliding work per unit area (cf. Figure 4)",
                     "Every damage case of the configuration: B (paper D50) against the Eq. 2 sliding work per unit area. Thick: CS, thin: CV; dashed: loose.",
                     FIGURES / "breakage_band.gp", data / "fig4"))
    for bc in pc.BCS:
        for damage in ("nodamage", "damage"):
            sub = data / f"montage_{bc}_{damage}"
            if montage_figure(groups, config, sub, bc, damage):
                n = {"cs": 5, "cv": 7}[bc] + (damage == "damage")
                figs.append((f"fig{n}", f"{'Constant stress' if bc == 'cs' else 'Constant volume'}, {'with' if damage == 'damage' else 'without'} damage (cf. Figure {n})",
                             "Shear force and " + ("dilation" if bc == "cs" else "normal force") + " vs shear displacement; mean displacement and rotation per layer at the end.",
                             FIGURES / "montage_band.gp", sub))
    if breakage_figure(groups, config, data / "fig9", [f"{g}_{s}_{b}_damage" for g in ("C3", "C4", "C5A") for s in pc.STATES for b in pc.BCS]):
        figs.append(("fig9", "Breakage by cluster type (cf. Figure 9)", "C3, C4 and C5A: the paper's claim is that the more angular C5A breaks more at equal work.",
                     FIGURES / "breakage_band.gp", data / "fig9"))
    if breakage_figure(groups, config, data / "fig10", [f"{g}_dense_{b}_damage" for g in pc.GRAINS for b in pc.BCS]):
        figs.append(("fig10", "Dense media: breakage at a decreasing rate? (cf. Figure 10)", "Dense samples, CS thick and CV thin.",
                     FIGURES / "breakage_band.gp", data / "fig10"))
    figures = render(figs, report)
    write_html(report / "index.html", rows, order, claims, configurations, figures, config, missing, runs_dir,
               choice_html(table, chosen, classes, configurations))
    counts = {v: sum(r["verdict"] == v for r in rows) for v in pc.VERDICTS}
    print(f"study_report: {len(rows)} scorecard rows ({', '.join(f'{n} {v}' for v, n in counts.items())}) over "
          f"{len(order)} configurations, {len(groups)} configuration-seeds; {len(missing)} shear cases without outputs; "
          f"chosen configuration {chosen}; {report}/index.html")
    return 0


if __name__ == "__main__":
    sys.exit(main())
