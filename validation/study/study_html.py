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
COLOURS = {"reproduced": "#c8ecc9", "differs": "#fde2b0", "inconclusive": "#fff6b8", "not tested": "#e4e4e4",
           "holds": "#dfe9f7", "violated": "#f4b6b6"}


def short(v):
    """Three significant digits: the matrix's cells (the CSV keeps six)."""
    return fmt(float(f"{v:.3g}")) if isinstance(v, float) and math.isfinite(v) else fmt(v)


def numbers(r):
    if r["mean"] is None:
        return ""
    if r["ci_low"] is None:
        return short(r["mean"])
    return f"{short(r['mean'])} [{short(r['ci_low'])}, {short(r['ci_high'])}]"


def cell(r):
    if r is None:
        return "<td></td>"
    same = f"<br><small>the runs of {html.escape(r['same_runs_as'])}</small>" if r["same_runs_as"] else ""
    nums = numbers(r)
    nums = f"<br><small>{nums} ({r['seeds']})</small>" if nums else f"<br><small>({r['seeds']} seeds)</small>"
    return f'<td style="background:{COLOURS[r["verdict"]]}">{html.escape(r["verdict"])}{nums}{same}</td>'


def label(r):
    return {"sub-row": "&nbsp;&nbsp;&#8627; ", "widened": "&nbsp;&nbsp;&#8627; widened: "}.get(r["role"], "") + html.escape(r["claim"])


def matrix_html(rows, order, claims):
    """Claims (counted) with their sub-rows and widened bands beneath; invariants apart."""
    by = {(r["claim"], r["configuration"]): r for r in rows}
    out = []
    for title, roles in (("Claims (each counted once; sub-rows and widened bands beneath it are not counted)", ("claim", "sub-row", "widened")),
                         ("Invariants (true by construction: checked on every run, never counted as reproduced)", ("invariant",))):
        ids = list(dict.fromkeys(r["claim"] for r in rows if r["role"] in roles))
        if not ids:
            continue
        out.append(f'<h3>{html.escape(title)}</h3><div style="overflow-x:auto"><table><tr><th>claim</th><th>band</th>'
                   + "".join(f"<th>{html.escape(c)}</th>" for c in order) + "</tr>")
        for mid in ids:
            any_row = next(r for r in rows if r["claim"] == mid)
            claim = claims[any_row["base_claim"]]
            out.append(f'<tr><th title="{html.escape(claim["metric"])}">{label(any_row)}</th>'
                       f'<td title="{html.escape(any_row["band_source"])}">[{fmt(any_row["band_low"])}, {fmt(any_row["band_high"])}]</td>'
                       + "".join(cell(by.get((mid, c))) for c in order) + "</tr>")
        out.append("</table></div>")
    return "\n".join(out)


def answer_html(rows, claims, chosen):
    """The first screen: per claim, the paper's words, the verdict at the defended profile, the seed
    mean with its 95 % interval, the seeds, and the band with its source."""
    out = [f"<h2>The answer: the paper's claims at the defended profile, <code>{html.escape(str(chosen))}</code></h2>",
           "<table><tr><th>claim</th><th>the paper's words</th><th>verdict</th><th>seed mean [95 % interval]</th><th>seeds</th>"
           "<th>band and its source</th></tr>"]
    for r in rows:
        if r["configuration"] != chosen or r["role"] not in ("claim", "invariant"):
            continue
        c = claims[r["base_claim"]]
        words = c["quote"] if len(c["quote"]) < 240 else c["quote"][:237] + "..."
        out.append(f'<tr><th>{html.escape(r["claim"])}</th><td><i>"{html.escape(words)}"</i> ({html.escape(c["paper_section"])})</td>'
                   f'<td style="background:{COLOURS[r["verdict"]]}">{html.escape(r["verdict"])}</td><td>{numbers(r)}</td><td>{r["seeds"]}</td>'
                   f'<td>[{fmt(r["band_low"])}, {fmt(r["band_high"])}]: {html.escape(r["band_source"])}</td></tr>')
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
        for mid in [i for i in ids if by.get((i, base), {}).get("role") != "widened"]:
            b = by.get((mid, base))
            cells = []
            for n in names:
                r = by.get((mid, n))
                if r is None or r["mean"] is None:
                    cells.append("<td></td>")
                    continue
                change = f"; change {fmt(r['mean'] - b['mean'])}" if b and b["mean"] is not None and math.isfinite(r["mean"] - b["mean"]) else ""
                cells.append(f'<td style="background:{COLOURS[r["verdict"]]}">{numbers(r)}{change}</td>')
            if all(c == "<td></td>" for c in cells):
                continue
            bcell = f"<td>{numbers(b)}</td>" if b and b["mean"] is not None else "<td></td>"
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


def choice_html(table, chosen, classes, configurations, partial=()):
    out = ["<table><tr><th>configuration</th><th>factors varied</th><th>reproduced</th><th>differs</th><th>inconclusive</th><th>not tested</th>"
           "<th>inconsistent with the paper's stated numbers</th></tr>"]
    for c, t, bad, checks in table:
        varied = ", ".join(f"{k} = {configurations[c][k]}" for k in configurations[c].get("varies", [])) or "(the base)"
        why = "none" if not bad else f"{bad}: " + "; ".join(text for _, good, text in checks if not good)
        mark = " <b>(chosen)</b>" if c == chosen else " (partial ensemble: not a candidate)" if c in partial else ""
        out.append(f"<tr><th>{html.escape(c)}{mark}</th><td>{html.escape(varied)}</td><td>{t['reproduced']}</td><td>{t['differs']}</td>"
                   f"<td>{t['inconclusive']}</td><td>{t['not tested']}</td><td>{html.escape(why)}</td></tr>")
    out.append("</table>")
    out.append("<p>Counts: one per claim of reference_data/paper_claims.csv (no sub-row, widened band or invariant). Rule "
               "(validation/study/study_choice.py): among the configurations whose seed ensembles are complete, those inconsistent with the fewest of the paper's stated "
               "numbers, the one with the most claims reproduced, then the fewest that differ; a tie keeps the earlier (the base). "
               f"Chosen: <b>{html.escape(str(chosen))}</b>.</p>")
    names = {"every reading": "Reproduced under every reading that decides it", "hinges": "Hinges on the reading (reproduced in some configurations, differs in others)",
             "none": "Differs under every reading that decides it", "undecided": "Decided under no reading (inconclusive or not tested everywhere)"}
    for cat, title in names.items():
        mine = [(k, v) for k, v in classes.items() if v[0] == cat]
        if not mine:
            continue
        out.append(f"<h3>{html.escape(title)} ({len(mine)})</h3><ul>")
        for k, (_, rep, dif, inc) in mine:
            bits = [f"{w}: " + ", ".join(cs) for w, cs in (("reproduced", rep), ("differs", dif), ("inconclusive", inc)) if cs]
            out.append(f"<li><b>{html.escape(k)}</b>: {html.escape('; '.join(bits) or 'not tested anywhere')}</li>")
        out.append("</ul>")
    return "\n".join(out)


def mechanisms_html(rows):
    if not rows:
        return ""
    out = ["<h3>The measurements behind the argument (mechanisms.csv)</h3><details><summary>per configuration: seed mean "
           "[lowest, highest seed] (validation/study/mechanisms.py)</summary>",
           "<table><tr><th>configuration</th><th>measure</th><th>of</th><th>seeds</th><th>mean [lowest, highest]</th></tr>"]
    for config, measure, what, n, mean, lo, hi in rows:
        out.append(f"<tr><td>{html.escape(config)}</td><td>{html.escape(measure)}</td><td>{html.escape(what)}</td><td>{n}</td>"
                   f"<td>{short(mean)} [{short(lo)}, {short(hi)}]</td></tr>")
    out.append("</table></details>")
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


def write_html(path, rows, order, claims, configurations, figures, config, missing, runs_dir, choice="", campaign="", chosen=None,
               thresholds=None):
    levels = configurations.get(config, {})
    counts = {v: sum(r["verdict"] == v for r in rows if r["role"] == "claim") for v in ("reproduced", "differs", "inconclusive", "not tested")}
    parts = [f"""<!DOCTYPE html><html><head><meta charset="utf-8"><title>dem2d reproduction study</title>
<style>body{{font-family:sans-serif;max-width:1400px;margin:1em auto}} table{{border-collapse:collapse;margin:1em 0}}
td,th{{border:1px solid #bbb;padding:2px 4px;font-size:82%;text-align:left;vertical-align:top}} img{{max-width:100%}}</style></head><body>
<h1>Reproduction study of Jensen et al. (2001)</h1>""", answer_html(rows, claims, chosen or order[0]),
             f"<p>Over all {len(order)} configurations, the counted claims: " + ", ".join(f"{n} {v}" for v, n in counts.items())
             + ". A verdict is decided by the 95 % interval of the seed mean (Student t; geometric for ratios) against the band: "
               "<b>reproduced</b> inside it, <b>differs</b> outside it, <b>inconclusive</b> straddling an edge, <b>not tested</b> with "
               "fewer than 3 seeds whose runs test the claim (validation/study/verdicts.py). Metric definitions: validation/claims/. "
               f"Generated {time.strftime('%Y-%m-%d %H:%M UTC', time.gmtime())} from {html.escape(str(runs_dir))} by validation/study/study_report.py; "
               "the numbers: scorecard.csv, per seed: per_seed.csv.</p>",
             f"<p>Damage runs usable for the damage claims (validation/claims/usability.py, thresholds.csv): {html.escape(thresholds.describe())}.</p>" if thresholds else "",
             f"<p>{html.escape(campaign)}</p>" if campaign else "", "<h2>Scorecard: every configuration</h2>", matrix_html(rows, order, claims)]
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
                 "[95 % interval] at the base and at the other levels, and the change of the mean.</p>")
    parts.append(factors_html(rows, configurations))
    parts.append("</body></html>")
    path.write_text("\n".join(parts))
