#!/usr/bin/env python3
"""dem2d report assembler: results.json -> figures (gnuplot) -> index.html + report.md.

Usage (from the repository root, or anywhere with it on PYTHONPATH: docs/architecture.md "Outside the solver"):
    python3 -m reports.make_report REPORT_DIR

Reads REPORT_DIR/results.json (written by the C++ validation runner; schema below,
validated by results_schema.py), renders every figure with gnuplot into
REPORT_DIR/figures/, and writes REPORT_DIR/index.html (self-contained page, the one
stylesheet inlined, no external resources) and REPORT_DIR/report.md (same content, GitHub
Markdown), both from the jinja2 templates reports/templates/report.html.j2 and report.md.j2
(reports/render.py). Verdicts: the one vocabulary of reports/vocabulary.py.

Exit status: 0 when the report was written -- also when checks FAIL, the report shows
the failures; 1 when results.json is missing or malformed, or a figure cannot be drawn.
Python 3 with Debian's python3-jinja2 and python3-jsonschema.

Gnuplot convention (also in reports/figures/README.md)
-------------------------------------------------------
For each entry of "figures" the assembler runs, with cwd = REPORT_DIR:

    gnuplot -e "datadir='<abs REPORT_DIR/<data>>'; outfile='<abs REPORT_DIR/figures/<name>.png>'" \
            reports/figures/preamble.gp <script>

* <script> is the figure's "script", a path relative to the repo root (the parent of
  the reports/ folder holding this file); <data> is its "data", a folder relative to
  REPORT_DIR.  <name> is the figure id made file-safe ("a.b c" -> "a-b_c").
* preamble.gp sets the terminal (pngcairo, 900x600), `set output outfile`, grid, key
  and the line-style palette.  A figure script must NOT set terminal or output; it
  reads its files as  datadir.'/file.csv'  and just plots.
* A figure fails (exit 1, figure named, gnuplot's stderr shown) when gnuplot exits
  non-zero, times out, or leaves no non-empty PNG behind.

results.json schema (docs/schemas/results.schema.json), in short (every key required unless marked optional):
    title, generated_utc, profile, solver{version, git, build},
    first_screen (optional) ["claims" | "<section id>.<table id>", ...]   default ["claims"]
    sections[{id, title, text, tables (optional)}]   text: blank line = new paragraph, "- " lines = a list;
                                                tables[{id, title, columns, rows, notes (optional)}]
    checks[{id, section, case, kind, title, measured, reference, unit, tolerance,
            tolerance_mode, error, pass, verdict, reference_source, tolerance_source,
            notes (optional), invariant (optional)}]     verdict: reports/vocabulary.py
    figures[{id, section, case, title, caption, script, data}]
    provenance (optional) [flat objects, shown as one table]
"""

import argparse
import math
import re
import subprocess
import sys
from pathlib import Path

from reports import render, study_claims, vocabulary
from reports.results_schema import ResultsError, is_number, load_results

REPO_ROOT = Path(__file__).resolve().parent.parent
PREAMBLE = REPO_ROOT / "reports" / "figures" / "preamble.gp"
GNUPLOT_TIMEOUT_S = 120


class ReportError(Exception):
    """Anything that stops the report from being written (exit 1)."""


# ---------------------------------------------------------------- figures

def file_safe(name):
    """Figure/anchor id -> file- and URL-safe name: dots become '-', other odd chars '_'."""
    return re.sub(r"[^A-Za-z0-9_-]", "_", name.replace(".", "-"))


def gnuplot_quote(text):
    """Quote a string for gnuplot: single quotes, an inner ' is doubled."""
    return "'" + text.replace("'", "''") + "'"


def render_figure(fig, report_dir, png):
    """Run gnuplot for one figure; raise ReportError naming the figure on failure."""
    script = REPO_ROOT / fig["script"]  # an absolute "script" stays absolute
    datadir = (report_dir / fig["data"]).resolve()
    where = f'figure "{fig["id"]}"'
    if not script.is_file():
        raise ReportError(f"{where}: script not found: {script}")
    if not datadir.is_dir():
        raise ReportError(f"{where}: data folder not found: {datadir}")
    if png.exists():
        png.unlink()  # so a stale PNG from an earlier run cannot pass for a new one
    variables = f"datadir={gnuplot_quote(str(datadir))}; outfile={gnuplot_quote(str(png))}"
    cmd = ["gnuplot", "-e", variables, str(PREAMBLE), str(script)]
    try:
        run = subprocess.run(cmd, cwd=report_dir, stdin=subprocess.DEVNULL,
                             capture_output=True, text=True, timeout=GNUPLOT_TIMEOUT_S)
    except FileNotFoundError:
        raise ReportError("gnuplot not found on PATH (Debian: apt-get install gnuplot-nox)")
    except subprocess.TimeoutExpired:
        raise ReportError(f"{where}: gnuplot did not finish within {GNUPLOT_TIMEOUT_S} s "
                          f"(script {script})")
    stderr = run.stderr.strip()
    if run.returncode != 0 or not png.is_file() or png.stat().st_size == 0:
        reason = (f"gnuplot exited with status {run.returncode}" if run.returncode
                  else "gnuplot wrote no PNG")
        png.unlink(missing_ok=True)  # no half-drawn image left behind
        raise ReportError(f"{where}: {reason} (script {script})\n"
                          f"--- gnuplot stderr ---\n{stderr or '(empty)'}")
    if stderr:  # warnings (e.g. skipped lines) do not fail the report, but are shown
        print(f"{where}: gnuplot said:\n{stderr}", file=sys.stderr)


def render_figures(results, report_dir):
    """Render every figure; return {figure id: PNG path relative to REPORT_DIR}."""
    out_dir = report_dir / "figures"
    out_dir.mkdir(exist_ok=True)
    names, failures = {}, []
    for fig in results["figures"]:
        name = file_safe(fig["id"]) + ".png"
        if name in names.values():
            raise ReportError(f'figure "{fig["id"]}": its file name {name} clashes with '
                              "another figure id")
        names[fig["id"]] = "figures/" + name
        try:
            render_figure(fig, report_dir, (out_dir / name).resolve())
        except ReportError as e:  # keep going: report every broken figure at once
            failures.append(str(e))
    if failures:
        raise ReportError("\n\n".join(failures))
    return names


# ---------------------------------------------------------------- formatting

def format_number(x):
    """4 significant digits; scientific when |x| < 1e-3 or >= 1e5; trailing zeros dropped."""
    if not math.isfinite(x):
        return str(x)  # nan, inf, -inf
    if x == 0:
        return "0"
    mantissa, exponent = f"{x:.3e}".split("e")
    exponent = int(exponent)
    if abs(x) < 1e-3 or abs(float(f"{x:.3e}")) >= 1e5:
        return f"{_strip_zeros(mantissa)}e{exponent}"
    return _strip_zeros(f"{float(f'{x:.3e}'):.{max(0, 3 - exponent)}f}")


def _strip_zeros(text):
    return text.rstrip("0").rstrip(".") if "." in text else text


def format_value(value):
    """Any JSON value as display text; null -> an em dash."""
    if value is None:
        return "\u2014"
    if isinstance(value, bool):
        return "true" if value else "false"
    if is_number(value):
        return format_number(value)
    if isinstance(value, list):
        return "[" + ", ".join(format_value(v) for v in value) + "]"
    return str(value)


def format_tolerance(check):
    """Tolerance with its mode, e.g. '<= 0.005 (relative)', '[1, 2] (band)'."""
    mode, tol = check["tolerance_mode"], check["tolerance"]
    if tol is None or mode == "info":
        return f"\u2014 ({mode})"
    prefix = {"relative": "\u2264 ", "absolute": "\u2264 ", "at_most": "\u2264 ",
              "at_least": "\u2265 "}.get(mode, "")
    if mode == "band" and is_number(tol):
        prefix = "\u00b1 "
    return f"{prefix}{format_value(tol)} ({mode.replace('_', ' ')})"


# ---------------------------------------------------------------- view model

# (header, row key, cell class) of the first screen's table of checks and of the per-section tables
SUMMARY_COLUMNS = [("id", "id", "id"), ("kind", "kind", ""), ("title", "title", ""), ("measured", "measured", "num"),
                   ("reference", "reference", "num"), ("unit", "unit", ""), ("tolerance", "tolerance", "num"),
                   ("error", "error", "num"), ("verdict", "verdict", "verdict")]
SECTION_COLUMNS = SUMMARY_COLUMNS + [("reference source", "reference_source", ""), ("tolerance source", "tolerance_source", ""),
                                     ("notes", "notes", "")]


def check_row(check):
    """One check as display strings (the templates escape them)."""
    return {
        "id": check["id"], "anchor": "check-" + file_safe(check["id"]),
        "section_anchor": "sec-" + file_safe(check["section"]),
        "kind": check["kind"], "title": check["title"],
        "measured": format_value(check["measured"]),
        "reference": format_value(check["reference"]),
        "unit": check["unit"] or "", "tolerance": format_tolerance(check),
        "error": format_value(check["error"]),
        "verdict": str(check["verdict"]),
        "reference_source": check["reference_source"] or "",
        "tolerance_source": check["tolerance_source"] or "",
        "notes": check.get("notes") or "",
        "invariant": bool(check.get("invariant")),
    }


def section_ids(results):
    """Listed sections in order, then sections only named by checks/figures."""
    ids = [s["id"] for s in results["sections"]]
    for item in results["checks"] + results["figures"]:
        if item["section"] not in ids:
            ids.append(item["section"])
    return ids


def paragraphs(text):
    """A section's text as blocks: blank lines part them; in a block, the lines that start with "- " are
    a list under the block's first lines."""
    blocks = []
    for block in re.split(r"\n\s*\n", text or ""):
        lead, items = [], []
        for line in block.splitlines():
            if line.startswith("- "):
                items.append(line[2:].strip())
            elif items and line.strip():
                items[-1] += " " + line.strip()  # an item's continuation
            elif line.strip():
                lead.append(line.strip())
        if lead or items:
            blocks.append({"text": " ".join(lead), "items": items})
    return blocks


def table_view(sid, table):
    """A section's table with its cells as display strings."""
    return {"id": table["id"], "anchor": "table-" + file_safe(f"{sid}.{table['id']}"), "title": table["title"],
            "columns": table["columns"], "rows": [[format_value(v) for v in row] for row in table["rows"]],
            "notes": table.get("notes", "")}


def first_screen(results, sections):
    """What the page opens with: results.json's first_screen (default: the paper's claims)."""
    tables = {f"{s['id']}.{t['id']}": (s, t) for s in sections for t in s["tables"]}
    items = []
    for name in results.get("first_screen", ["claims"]):
        if name == "claims":
            items.append({"kind": "claims", "claims": claims_view(study_claims.load())})
        elif name in tables:
            s, t = tables[name]
            items.append({"kind": "table", "anchor": "first-" + t["anchor"], "table": t, "section_anchor": s["anchor"],
                          "section_title": s["title"]})
        else:
            raise ReportError(f'first_screen names "{name}", which is neither "claims" nor a table of a section')
    return items


def claims_view(claims):
    """The study's claims (reports/study_claims.py) as the claims table's display rows, or None."""
    if not claims:
        return None
    rows = [dict(r, interval=study_claims.interval_text(r)) for r in claims["rows"]]
    return {"configuration": claims["configuration"], "rows": rows}


def families(verdicts):
    """[(family, [its words that occur])]: the columns of the counts table (only what the report has)."""
    found = vocabulary.counts(verdicts)
    out = [(name, [w for w in words if w in found]) for name, words in vocabulary.FAMILIES]
    return [(name, words) for name, words in out if words] or [("checks", ["pass", "fail"])]


def attention_title(verdicts):
    """'Checks that fail', naming the invariants and the claims of the paper only where the report has them."""
    found = {vocabulary.family(v) for v in verdicts}
    return ("Checks that fail" + (", invariants violated" if "invariants" in found else "")
            + (", claims that differ from the paper" if "claims of the paper" in found else ""))


def banner(rows):
    """The first line a reader sees after the first screen: did any check fail (fail or violated)?"""
    failing = sum(r["verdict"] in vocabulary.FAILURES for r in rows)
    if failing:
        return {"tone": "bad", "text": f"FAIL: {render.plural(failing, 'check')} of {len(rows)} failed"}
    return {"tone": "good", "text": f"PASS: no check failed ({render.plural(len(rows), 'check')})"}


def provenance_table(provenance):
    """Flat dicts -> (columns, rows); "case" first, then keys in first-seen order."""
    if not provenance:
        return None
    columns = []
    for entry in provenance:
        columns += [k for k in entry if k not in columns]
    if "case" in columns:
        columns.insert(0, columns.pop(columns.index("case")))
    rows = [[format_value(entry.get(c)) for c in columns] for entry in provenance]
    return {"columns": columns, "rows": rows}


def build_view(results, figure_files):
    """Everything the templates need, in display order, as plain (unescaped) strings."""
    rows = [check_row(c) for c in results["checks"]]
    listed = {s["id"]: s for s in results["sections"]}
    sections = []
    for sid in section_ids(results):
        mine = [r for r, c in zip(rows, results["checks"]) if c["section"] == sid]
        sections.append({
            "id": sid, "anchor": "sec-" + file_safe(sid),
            "title": listed.get(sid, {}).get("title") or sid,
            "paragraphs": paragraphs(listed.get(sid, {}).get("text")),
            "tables": [table_view(sid, t) for t in listed.get(sid, {}).get("tables", [])],
            "checks": mine, "counts": vocabulary.counts(r["verdict"] for r in mine),
            "invariants": sum(r["invariant"] for r in mine),
            "figures": [{"id": f["id"], "anchor": "fig-" + file_safe(f["id"]),
                         "title": f["title"], "caption": f["caption"], "case": f["case"],
                         "src": figure_files[f["id"]]}
                        for f in results["figures"] if f["section"] == sid],
        })
    verdicts = [r["verdict"] for r in rows]
    solver = results["solver"]
    return {
        "title": results["title"], "generated_utc": results["generated_utc"],
        "solver": f'{solver["version"]} (git {solver["git"]}, {solver["build"]} build)',
        "profile": results["profile"], "banner": banner(rows), "summary": vocabulary.counts_text(verdicts),
        "checks": rows, "sections": sections, "totals": vocabulary.counts(verdicts), "families": families(verdicts),
        "legend": render.legend(verdicts), "figure_count": sum(len(s["figures"]) for s in sections),
        "attention": [r for r in rows if r["verdict"] in vocabulary.ATTENTION or r["verdict"] not in vocabulary.VERDICTS],
        "attention_title": attention_title(verdicts),
        "provenance": provenance_table(results.get("provenance")),
        "first_screen": first_screen(results, sections),
        "summary_columns": SUMMARY_COLUMNS, "section_columns": SECTION_COLUMNS,
    }


# ---------------------------------------------------------------- main

def write_text(path, text):
    tmp = path.with_name(path.name + ".tmp")
    tmp.write_text(text, encoding="utf-8")
    tmp.replace(path)  # atomic: a reader never sees half a page


def make_report(report_dir):
    """Assemble the report in report_dir; return the path of index.html."""
    if not report_dir.is_dir():
        raise ReportError(f"{report_dir}: no such directory")
    for old in ("index.html", "report.md"):  # never leave a stale report behind a failure
        (report_dir / old).unlink(missing_ok=True)
    results = load_results(report_dir / "results.json")
    view = build_view(results, render_figures(results, report_dir))
    write_text(report_dir / "report.md", render.markdown("report.md.j2", **view))
    index = report_dir / "index.html"
    write_text(index, render.html("report.html.j2", **view))
    return index


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("report_dir", metavar="REPORT_DIR",
                        help="folder holding results.json and the data/ it names")
    args = parser.parse_args(argv)
    try:
        index = make_report(Path(args.report_dir).resolve())
    except (ResultsError, ReportError) as e:
        print(f"make_report: error: {e}", file=sys.stderr)
        return 1
    print(index)
    return 0


if __name__ == "__main__":
    sys.exit(main())
