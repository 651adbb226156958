"""The reproduction study's page (REPORT/index.html): the claims at the defended profile first (the
same table as every report's first screen), then the scorecard matrix, the choice of the paper profile
and the per-claim classification, the written argument (validation/study/argument.md), the figures and
what each factor does. This module turns the scorecard rows (validation/study/scorecard.py) into display
strings; the page is the template reports/templates/study.html.j2 with the one stylesheet and the one
verdict vocabulary (reports/render.py, reports/vocabulary.py). Debian's python3-jinja2 and python3-markdown."""

import math
import time
from pathlib import Path

import markdown
from markupsafe import Markup

from reports import render
from workflow.provenance_table import fmt  # a number as the study's CSV files write it

HERE = Path(__file__).resolve().parent
ARGUMENT = HERE / "argument.md"   # the written argument (mechanisms), shown after the choice
COUNTED = ("reproduced", "differs", "inconclusive", "not tested")
ROLE_MARK = {"sub-row": "\u21b3 ", "widened": "\u21b3 widened: "}


def short(v):
    """Three significant digits: the matrix's cells (the CSV keeps six)."""
    return fmt(float(f"{v:.3g}")) if isinstance(v, float) and math.isfinite(v) else fmt(v)


def numbers(r):
    if r["mean"] is None:
        return ""
    if r["ci_low"] is None:
        return short(r["mean"])
    return f"{short(r['mean'])} [{short(r['ci_low'])}, {short(r['ci_high'])}]"


def band(r):
    return f"[{fmt(r['band_low'])}, {fmt(r['band_high'])}]"


def cell(r):
    """A matrix cell: the verdict, the numbers with the seeds, whose runs a shared measurement is."""
    if r is None:
        return None
    nums = numbers(r)
    return {"verdict": r["verdict"], "detail": f"{nums} ({r['seeds']})" if nums else f"({r['seeds']} seeds)",
            "same": f"the runs of {r['same_runs_as']}" if r["same_runs_as"] else ""}


def matrix(rows, order, claims):
    """Claims (counted) with their sub-rows and widened bands beneath; invariants apart."""
    by = {(r["claim"], r["configuration"]): r for r in rows}
    groups = []
    for title, roles in (("Claims (each counted once; sub-rows and widened bands beneath it are not counted)", ("claim", "sub-row", "widened")),
                         ("Invariants (true by construction: checked on every run, never counted as reproduced)", ("invariant",))):
        ids = list(dict.fromkeys(r["claim"] for r in rows if r["role"] in roles))
        lines = []
        for mid in ids:
            first = next(r for r in rows if r["claim"] == mid)
            lines.append({"label": ROLE_MARK.get(first["role"], "") + mid, "metric": claims[first["base_claim"]]["metric"],
                          "band": band(first), "band_source": first["band_source"],
                          "cells": [cell(by.get((mid, c))) for c in order]})
        if lines:
            groups.append({"title": title, "rows": lines})
    return groups


def answer(rows, claims, chosen):
    """The first screen: per claim (and invariant) at the defended profile, the claims table's rows."""
    out = []
    for r in rows:
        if r["configuration"] != chosen or r["role"] not in ("claim", "invariant"):
            continue
        c = claims[r["base_claim"]]
        out.append({"claim": r["claim"], "words": c["quote"], "section": c["paper_section"], "verdict": r["verdict"],
                    "interval": numbers(r), "seeds": r["seeds"], "band": band(r), "band_source": r["band_source"]})
    return out


def factors(rows, configurations, base="base"):
    """Per varied factor: each metric's base value beside its value at the factor's other levels."""
    by = {(r["claim"], r["configuration"]): r for r in rows}
    ids = list(dict.fromkeys(r["claim"] for r in rows))
    groups = {}
    for name, levels in configurations.items():
        if levels.get("varies"):
            groups.setdefault(", ".join(levels["varies"]), []).append(name)
    out = []
    for factor, names in groups.items():
        def levels(n):
            return ", ".join(f"{k} = {configurations[n][k]}" for k in configurations[n]["varies"])
        base_level = ", ".join(f"{k} = {configurations[base][k]}" for k in configurations[names[0]]["varies"]) if base in configurations else "-"
        lines = []
        for mid in [i for i in ids if by.get((i, base), {}).get("role") != "widened"]:
            b = by.get((mid, base))
            cells = []
            for n in names:
                r = by.get((mid, n))
                if r is None or r["mean"] is None:
                    cells.append(None)
                    continue
                change = f"; change {fmt(r['mean'] - b['mean'])}" if b and b["mean"] is not None and math.isfinite(r["mean"] - b["mean"]) else ""
                cells.append({"verdict": r["verdict"], "detail": numbers(r) + change})
            if any(cells):
                lines.append({"metric": mid, "base": numbers(b) if b and b["mean"] is not None else "", "cells": cells})
        out.append({"factor": factor, "base": f"{base} ({base_level})", "headers": [f"{n} ({levels(n)})" for n in names], "rows": lines})
    return out


def runs_html(table, measures):
    """Every configuration and role: seed mean [lowest, highest] (runs.csv), collapsed."""
    rows = [{"configuration": config, "role": role, "seeds": n,
             "values": [f"{fmt(vals[c][0])} [{fmt(vals[c][1])}, {fmt(vals[c][2])}]" for c, _, _ in measures]}
            for config, role, n, vals in table]
    return render.fragment("study_parts.html.j2", "runs", rows=rows, measures=[(c, what) for c, what, _ in measures])


def mechanisms_html(rows):
    """The measurements behind the argument (validation/study/mechanisms.py, mechanisms.csv), collapsed."""
    if not rows:
        return ""
    shown = [{"configuration": config, "measure": measure, "of": what, "seeds": n, "value": f"{short(mean)} [{short(lo)}, {short(hi)}]"}
             for config, measure, what, n, mean, lo, hi in rows]
    return render.fragment("study_parts.html.j2", "mechanisms", rows=shown)


def choice_html(table, chosen, classes, configurations, partial=()):
    """The choice of the paper profile (study_choice.choose) and the per-claim classification."""
    rows = []
    for c, t, bad, checks in table:
        rows.append({"configuration": c, "chosen": c == chosen, "partial": c in partial,
                     "varied": ", ".join(f"{k} = {configurations[c][k]}" for k in configurations[c].get("varies", [])) or "(the base)",
                     "counts": [t[v] for v in COUNTED],
                     "why": "none" if not bad else f"{bad}: " + "; ".join(text for _, good, text in checks if not good)})
    names = {"every reading": "Reproduced under every reading that decides it",
             "hinges": "Hinges on the reading (reproduced in some configurations, differs in others)",
             "none": "Differs under every reading that decides it", "undecided": "Decided under no reading (inconclusive or not tested everywhere)"}
    kinds = []
    for cat, title in names.items():
        mine = [(k, v) for k, v in classes.items() if v[0] == cat]
        if mine:
            items = []
            for k, (_, rep, dif, inc) in mine:
                bits = [f"{w}: " + ", ".join(cs) for w, cs in (("reproduced", rep), ("differs", dif), ("inconclusive", inc)) if cs]
                items.append((k, "; ".join(bits) or "not tested anywhere"))
            kinds.append({"title": f"{title} ({len(mine)})", "items": items})
    return render.fragment("study_parts.html.j2", "choice", rows=rows, chosen=str(chosen), counted=COUNTED, kinds=kinds)


def write_html(path, rows, order, claims, configurations, figures, config, missing, runs_dir, choice="", campaign="", chosen=None,
               thresholds=None):
    chosen = chosen or order[0]
    levels = configurations.get(config, {})
    counts = {v: sum(r["verdict"] == v for r in rows if r["role"] == "claim") for v in COUNTED}
    argument = markdown.markdown(ARGUMENT.read_text(encoding="utf-8")) if ARGUMENT.exists() else ""
    page = render.html(
        "study.html.j2", title="dem2d reproduction study", chosen=str(chosen), answer=answer(rows, claims, chosen),
        configurations=len(order), counts=counts, generated=time.strftime("%Y-%m-%d %H:%M UTC", time.gmtime()), runs_dir=str(runs_dir),
        thresholds=thresholds.describe() if thresholds else "", campaign=campaign, order=order,
        matrix=matrix(rows, order, claims), choice=Markup(choice), argument=Markup(argument), missing=missing, config=config,
        factors_of_config=", ".join(f"{k} = {v}" for k, v in levels.items() if k != "varies"),
        figures=[{"id": "", "anchor": f"fig-{fid}", "title": title, "caption": caption, "src": f"figures/{fid}.png"} for fid, title, caption in figures],
        factors=factors(rows, configurations), legend=render.legend(r["verdict"] for r in rows))
    path.write_text(page, encoding="utf-8")
