"""Render the report view (built by make_report.build_view) as one self-contained HTML page.

The first screen: the verdict counts per section (comparisons and invariants apart), then the
checks that fail or differ from the paper, then the figures; each section's full table of checks
follows, collapsed (<details>). Tables wrap their text so that the page has no horizontal overflow
at 1280 px (tests/report/test_report_layout.py renders it in headless chromium).
Inline CSS only, no scripts, no external resources; the only links are to the PNGs
in figures/ next to index.html.  Every piece of text from results.json goes through
esc() -- nothing from the runner is trusted as markup.
"""

from html import escape

from reports import study_claims

CSS = """
body { font-family: system-ui, -apple-system, "Segoe UI", "DejaVu Sans", sans-serif;
       margin: 0 auto; max-width: 1200px; padding: 1em 2em 4em; color: #222;
       line-height: 1.45; }
h1 { margin-bottom: 0.2em; }
h2 { border-bottom: 2px solid #ccc; padding-bottom: 0.2em; margin-top: 2em; }
.meta { color: #555; margin: 0; }
.banner { font-size: 1.3em; font-weight: 700; padding: 0.4em 0.8em; margin: 0.5em 0; }
.banner.pass { background: #c8ecc9; color: #0b5d1e; }
.banner.fail { background: #f7c6c5; color: #8b0000; }
.summary { font-size: 1.15em; font-weight: 600; margin: 1em 0; }
nav { background: #f6f6f6; border: 1px solid #ddd; padding: 0.5em 1.5em; }
nav ul { margin: 0.3em 0; padding-left: 1.2em; }
.scroll { overflow-x: auto; margin: 0.8em 0; }
table { border-collapse: collapse; font-size: 0.9em; width: 100%; }
th, td { border: 1px solid #ccc; padding: 0.3em 0.55em; text-align: left;
         vertical-align: top; overflow-wrap: anywhere; }
table.counts td, table.counts th { text-align: right; overflow-wrap: normal; }
table.counts td:first-child, table.counts th:first-child { text-align: left; }
details { margin: 0.8em 0; }
details > summary { cursor: pointer; font-weight: 600; }
.invariant { color: #555; font-style: italic; }
th { background: #eee; overflow-wrap: normal; }
tr:nth-child(even) td { background: #fafafa; }
td.num { text-align: right; font-family: "DejaVu Sans Mono", monospace; overflow-wrap: normal; }
td.id { font-family: "DejaVu Sans Mono", monospace; font-size: 0.95em; }
td.verdict { font-weight: 700; text-align: center; overflow-wrap: normal; }
td.verdict.pass { background: #c8ecc9; color: #0b5d1e; }
td.verdict.fail { background: #f7c6c5; color: #8b0000; }
td.verdict.differ { background: #fde2b0; color: #7a4a00; }
td.verdict.info, td.verdict.other { background: #e4e4e4; color: #444; }
figure { margin: 1.5em 0; }
figure img { max-width: 100%; height: auto; border: 1px solid #ddd; }
figcaption { max-width: 900px; color: #333; }
.small { color: #666; font-size: 0.85em; }
"""

# (header, row key, cell class) of the summary table and of the per-section tables.
SUMMARY_COLUMNS = [
    ("id", "id", "id"), ("kind", "kind", ""), ("title", "title", ""),
    ("measured", "measured", "num"), ("reference", "reference", "num"),
    ("unit", "unit", ""), ("tolerance", "tolerance", "num"), ("error", "error", "num"),
    ("verdict", "verdict", "verdict"),
]
SECTION_COLUMNS = SUMMARY_COLUMNS + [
    ("reference source", "reference_source", ""),
    ("tolerance source", "tolerance_source", ""), ("notes", "notes", ""),
]


def esc(text):
    return escape(str(text), quote=True)


def plural(n, word):
    return f"{n} {word}" if n == 1 else f"{n} {word}s"


def render(view):
    """The whole page as a string."""
    parts = [
        "<!DOCTYPE html>",
        '<html lang="en">',
        "<head>",
        '<meta charset="utf-8">',
        '<meta name="viewport" content="width=device-width, initial-scale=1">',
        f"<title>{esc(view['title'])}</title>",
        f"<style>{CSS}</style>",
        "</head>",
        "<body>",
        claims_block(view),
        header(view),
        '<h2 id="summary">Verdicts per section</h2>',
        counts_table(view),
        '<h2 id="attention">Checks that fail or differ from the paper</h2>',
        checks_table(view["attention"], SUMMARY_COLUMNS, link_to_section=True) if view["attention"]
        else '<p>None: every check passes or is a recorded value (info).</p>',
        figures_block(view),
        toc(view),
    ]
    parts += [section(s) for s in view["sections"]]
    if view["provenance"]:
        parts.append(provenance(view["provenance"]))
    parts += ["</body>", "</html>", ""]
    return "\n".join(parts)


COUNT_COLUMNS = [("pass", "pass"), ("fail", "fail"), ("differs from the paper", "differ"), ("info", "info")]


def counts_table(view):
    """One row per section: its comparisons by verdict, then its invariants by verdict."""
    head = ("<tr><th>section</th>" + "".join(f"<th>{esc(h)}</th>" for h, _ in COUNT_COLUMNS)
            + "<th>invariants pass</th><th>invariants fail</th><th>figures</th></tr>")

    def row(name, counts, figures):
        comp, inv = counts["comparisons"], counts["invariants"]
        cells = [f'<td class="verdict {c if comp[c] and c != "pass" else ""}">{comp[c]}</td>' for _, c in COUNT_COLUMNS]
        cells += [f"<td>{inv['pass']}</td>",
                  f'<td class="verdict {"fail" if inv["fail"] else ""}">{inv["fail"]}</td>', f"<td>{figures}</td>"]
        return f"<tr><td>{name}</td>" + "".join(cells) + "</tr>"

    body = [row(f'<a href="#{s["anchor"]}">{esc(s["title"])}</a>', s["counts"], len(s["figures"]))
            for s in view["sections"]]
    body.append(row("<b>all</b>", view["totals"], sum(len(s["figures"]) for s in view["sections"])))
    note = ('<p class="small">Comparisons are checks against a reference (closed form, the paper, an '
            "independent computation, a golden regression); invariants are properties that hold by "
            "construction (conservation, bit-identity, fixed boundaries) and are counted apart.</p>")
    return ('<div class="scroll"><table class="counts">\n<thead>' + head + "</thead>\n<tbody>\n"
            + "\n".join(body) + "\n</tbody></table></div>\n" + note)


def figures_block(view):
    parts = []
    for s in view["sections"]:
        if s["figures"]:
            parts.append(f'<h3>{esc(s["title"])}</h3>')
            parts += [figure(f) for f in s["figures"]]
    return '<h2 id="figures">Figures</h2>\n' + "\n".join(parts) if parts else ""


# a claim verdict -> the page's verdict colours
VERDICT_CLASSES = {"reproduced": "pass", "holds": "pass", "differs": "differ", "violated": "fail", "inconclusive": "info", "not tested": "info"}


def claims_block(view):
    """The first screen: the paper's claims as the reproduction study decides them (reports/study_claims.py)."""
    claims = view.get("claims")
    if not claims:
        return ('<h2 id="claims">The paper\'s claims</h2><p>The reproduction study (make study, reports/study/) has not '
                "been run in this tree: no claim is decided here (one seed per case is one realisation).</p>")
    rows = []
    for r in claims["rows"]:
        cls = VERDICT_CLASSES.get(r["verdict"], "other")
        rows.append(f'<tr><td>{esc(r["claim"])}</td><td><i>"{esc(r["words"])}"</i> ({esc(r["section"])})</td>'
                    f'<td class="verdict {cls}">{esc(r["verdict"])}</td><td>{esc(study_claims.interval_text(r))}</td>'
                    f'<td>{esc(r["seeds"])}</td><td>{esc(r["band"])}: {esc(r["band_source"])}</td></tr>')
    return "\n".join([
        f'<h2 id="claims">The paper\'s claims at the defended profile <code>{esc(claims["configuration"])}</code> '
        "(the reproduction study, reports/study/)</h2>",
        '<div class="scroll"><table class="claims"><thead><tr><th>claim</th><th>the paper\'s words</th><th>verdict</th>'
        "<th>seed mean [95 % interval]</th><th>seeds</th><th>band and its source</th></tr></thead><tbody>",
        *rows, "</tbody></table></div>",
        '<p class="small">Decided by the 95 % interval of the seed mean against the band: reproduced inside it, differs outside '
        "it, inconclusive straddling an edge, not tested with fewer than 3 seeds that test it; an invariant holds by construction "
        "and is not counted. The checks of this report follow.</p>"])


def header(view):
    # the first line a reader sees is the verdict of the whole report
    failing = view["counts"]["fail"]
    verdict = (f"FAIL: {plural(failing, 'check')} of {len(view['checks'])} failed" if failing
               else f"PASS: no check failed ({len(view['checks'])} checks)")
    return "\n".join([
        f'<p class="banner {"fail" if failing else "pass"}">{esc(verdict)}</p>',
        f"<h1>{esc(view['title'])}</h1>",
        f'<p class="meta">Generated {esc(view["generated_utc"])} &middot; '
        f'solver {esc(view["solver"])} &middot; profile <b>{esc(view["profile"])}</b></p>',
        f'<p class="summary">{esc(view["summary"])}</p>',
    ])


def toc(view):
    """Table of contents: the first screen's parts, each section (with its counts), provenance."""
    items = ['<li><a href="#summary">Verdicts per section</a></li>',
             '<li><a href="#attention">Checks that fail or differ from the paper</a></li>',
             '<li><a href="#figures">Figures</a></li>']
    for s in view["sections"]:
        counts = (f'{plural(len(s["checks"]), "check")}, '
                  f'{plural(len(s["figures"]), "figure")}')
        items.append(f'<li><a href="#{s["anchor"]}">{esc(s["title"])}</a> '
                     f'<span class="small">({counts})</span></li>')
    if view["provenance"]:
        items.append('<li><a href="#provenance">Provenance</a></li>')
    return "<nav><b>Contents</b>\n<ul>\n" + "\n".join(items) + "\n</ul></nav>"


def checks_table(rows, columns, link_to_section=False):
    """A table of checks; the id cell links to the check's row in its section (summary)
    or is that row's anchor (section tables)."""
    if not rows:
        return '<p class="small">No checks.</p>'
    head = "".join(f"<th>{esc(h)}</th>" for h, _, _ in columns)
    body = []
    for r in rows:
        cells = []
        for _, key, cls in columns:
            text = esc(r[key])
            if key == "id" and link_to_section:
                text = f'<a href="#{r["anchor"]}">{text}</a>'
            if key == "verdict":
                cls = f'verdict {r["verdict_class"]}'
            if key == "kind" and r.get("invariant"):
                text = f'<span class="invariant">invariant</span> &middot; {text}'
            cells.append(f'<td class="{cls}">{text}</td>' if cls else f"<td>{text}</td>")
        row_id = "" if link_to_section else f' id="{r["anchor"]}"'
        body.append(f"<tr{row_id}>" + "".join(cells) + "</tr>")
    return ('<div class="scroll"><table>\n<thead><tr>' + head + "</tr></thead>\n<tbody>\n"
            + "\n".join(body) + "\n</tbody></table></div>")


def section(s):
    parts = [f'<h2 id="{s["anchor"]}">{esc(s["title"])}</h2>']
    parts += [f"<p>{esc(p)}</p>" for p in s["paragraphs"]]
    if s["checks"]:
        invariants = sum(r["invariant"] for r in s["checks"])
        label = plural(len(s["checks"]), "check") + (f", {invariants} of them invariants" if invariants else "")
        parts.append(f"<details><summary>All {esc(label)} of this section</summary>")
        parts.append(checks_table(s["checks"], SECTION_COLUMNS))
        parts.append("</details>")
    if s["figures"]:
        parts.append(f'<p class="small">Figures of this section: '
                     + ", ".join(f'<a href="#{f["anchor"]}">{esc(f["title"])}</a>' for f in s["figures"]) + "</p>")
    return "\n".join(parts)


def figure(f):
    return "\n".join([
        f'<figure id="{f["anchor"]}">',
        f'<img src="{esc(f["src"])}" alt="{esc(f["title"])}" width="900" height="600">',
        f'<figcaption><b>{esc(f["title"])}.</b> {esc(f["caption"])}',
        f'<br><span class="small">figure {esc(f["id"])} &middot; case {esc(f["case"])}</span>'
        "</figcaption>",
        "</figure>",
    ])


def provenance(table):
    head = "".join(f"<th>{esc(c)}</th>" for c in table["columns"])
    body = "\n".join("<tr>" + "".join(f"<td>{esc(v)}</td>" for v in row) + "</tr>"
                     for row in table["rows"])
    return ('<h2 id="provenance">Provenance</h2>\n<details><summary>The provenance of every case</summary>\n'
            '<div class="scroll"><table>\n'
            f"<thead><tr>{head}</tr></thead>\n<tbody>\n{body}\n</tbody></table></div>\n</details>")
