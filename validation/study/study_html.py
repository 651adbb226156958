"""The reproduction study's page (REPORT/index.html): the scorecard matrix, the choice of the paper
profile and the per-claim classification, the written argument (validation/study/argument.md), the
figures, what each factor does, and the table of runs. Standard library only."""

import html
import math
import re
import time
from pathlib import Path

from workflow.provenance_table import fmt  # a number as the study's CSV files write it

HERE = Path(__file__).resolve().parent
ARGUMENT = HERE / "argument.md"   # the written argument (mechanisms), shown after the choice
COLOURS = {"reproduced": "#c8ecc9", "differs": "#fde2b0", "not tested": "#e4e4e4"}


def short(v):
    """Three significant digits: the matrix's cells (the CSV keeps six)."""
    return fmt(float(f"{v:.3g}")) if isinstance(v, float) and math.isfinite(v) else fmt(v)


def cell(r):
    if r is None:
        return "<td></td>"
    nums = "" if r["mean"] is None else f"<br><small>{short(r['mean'])} [{short(r['low'])}, {short(r['high'])}] ({r['seeds']})</small>"
    return f'<td style="background:{COLOURS[r["verdict"]]}">{html.escape(r["verdict"])}{nums}</td>'


def matrix_html(rows, order, claims):
    by = {(r["claim"], r["configuration"]): r for r in rows}
    ids = list(dict.fromkeys(r["claim"] for r in rows))
    out = ['<div style="overflow-x:auto"><table><tr><th>claim</th><th>band</th>' + "".join(f"<th>{html.escape(c)}</th>" for c in order) + "</tr>"]
    for mid in ids:
        any_row = next(r for r in rows if r["claim"] == mid)
        claim = claims[mid.split("[")[0]]
        title = html.escape(claim["metric"])
        out.append(f'<tr><th title="{title}">{html.escape(mid)}</th><td>[{fmt(any_row["band_low"])}, {fmt(any_row["band_high"])}]</td>'
                   + "".join(cell(by.get((mid, c))) for c in order) + "</tr>")
    out.append("</table></div>")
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


def runs_html(table, measures):
    head = "".join(f"<th title=\"{html.escape(what)}\">{html.escape(c)}</th>" for c, what, _ in measures)
    out = ["<details><summary>Every configuration and role: seed mean [lowest, highest] (runs.csv)</summary>",
           f"<table><tr><th>configuration</th><th>role</th><th>seeds</th>{head}</tr>"]
    for config, role, n, vals in table:
        cells = "".join(f"<td>{fmt(vals[c][0])} [{fmt(vals[c][1])}, {fmt(vals[c][2])}]</td>" for c, _, _ in measures)
        out.append(f"<tr><td>{html.escape(config)}</td><td>{html.escape(role)}</td><td>{n}</td>{cells}</tr>")
    out.append("</table></details>")
    return "\n".join(out)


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


def write_html(path, rows, order, claims, configurations, figures, config, missing, runs_dir, choice="", campaign=""):
    levels = configurations.get(config, {})
    parts = [f"""<!DOCTYPE html><html><head><meta charset="utf-8"><title>dem2d reproduction study</title>
<style>body{{font-family:sans-serif;max-width:1400px;margin:1em auto}} table{{border-collapse:collapse;margin:1em 0}}
td,th{{border:1px solid #bbb;padding:2px 4px;font-size:82%;text-align:left;vertical-align:top}} img{{max-width:100%}}</style></head><body>
<h1>Reproduction study of Jensen et al. (2001): the scorecard</h1>
<p>Generated {time.strftime('%Y-%m-%d %H:%M UTC', time.gmtime())} from {html.escape(str(runs_dir))} by validation/study/study_report.py.
Each cell: the verdict over the configuration's sample seeds, the seed mean of the claim's metric [lowest, highest seed] and the
number of seeds that tested it. <b>reproduced</b>: every seed inside the band (reference_data/paper_claims.csv);
<b>differs</b>: a seed outside it; <b>not tested</b>: a seed's runs cannot test it (a damage run that broke nothing or equals its
no-damage twin, a case the configuration does not run). Metric definitions: validation/shear/paper_comparisons.py.
The same numbers: scorecard.csv; per seed: per_seed.csv.</p>""",
             f"<p>{html.escape(campaign)}</p>" if campaign else "", "<h2>Scorecard</h2>", matrix_html(rows, order, claims)]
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
