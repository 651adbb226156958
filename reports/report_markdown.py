"""Render the report view (built by make_report.build_view) as GitHub-flavoured Markdown.

Same structure as index.html: header, contents, summary table, one part per section
(text, checks table, figures as image links), provenance.  Text from results.json is
escaped so that ids like a_b_c or a note "x < y | z" show literally.
"""

import re

from reports.report_html import plural

from reports import study_claims

# Verdict class -> a badge shown in the verdict column (Markdown tables have no colour).
BADGE = {"pass": "\u2705 ", "fail": "\u274c ", "differ": "\u26a0\ufe0f ", "info": "\u2139\ufe0f ",
         "other": ""}

SUMMARY_COLUMNS = [("id", "id"), ("kind", "kind"), ("title", "title"),
                   ("measured", "measured"), ("reference", "reference"), ("unit", "unit"),
                   ("tolerance", "tolerance"), ("error", "error"), ("verdict", "verdict")]
SECTION_COLUMNS = SUMMARY_COLUMNS + [("reference source", "reference_source"),
                                     ("tolerance source", "tolerance_source"),
                                     ("notes", "notes")]
NUMERIC = {"measured", "reference", "tolerance", "error"}  # right-aligned columns


def esc(text):
    """Escape Markdown/HTML specials; keep everything on one line (safe in table cells)."""
    text = re.sub(r"\s*\n\s*", " ", str(text))
    text = text.replace("&", "&amp;").replace("<", "&lt;").replace(">", "&gt;")
    return re.sub(r"([\\`*_\[\]|#])", r"\\\1", text)


def code(text):
    """Inline code span (ids): shown literally; a backtick would end the span."""
    return "`" + str(text).replace("`", "'") + "`"


def render(view):
    parts = [claims(view),
        f"# {esc(view['title'])}",
        f"Generated {esc(view['generated_utc'])} · solver {esc(view['solver'])} · "
        f"profile **{esc(view['profile'])}**",
        f"**{esc(view['summary'])}**",
        toc(view),
        anchored("summary", "## Summary of all checks"),
        table(view["checks"], SUMMARY_COLUMNS, link_to_section=True),
    ]
    parts += [section(s) for s in view["sections"]]
    if view["provenance"]:
        parts.append(provenance(view["provenance"]))
    return "\n\n".join(parts) + "\n"


def claims(view):
    """The first screen: the paper's claims as the reproduction study decides them."""
    c = view.get("claims")
    if not c:
        return "## The paper's claims\n\nThe reproduction study (make study, reports/study/) has not been run in this tree: no claim is decided here."
    lines = [f"## The paper's claims at the defended profile `{c['configuration']}` (the reproduction study, reports/study/)", "",
             "| claim | the paper's words | verdict | seed mean [95 % interval] | seeds | band |", "| --- | --- | --- | --- | --- | --- |"]
    for r in c["rows"]:
        lines.append(f"| {esc(r['claim'])} | \"{esc(r['words'][:160])}\" | **{esc(r['verdict'])}** | {esc(study_claims.interval_text(r))} | "
                     f"{esc(r['seeds'])} | {esc(r['band'])} |")
    return "\n".join(lines)


def anchored(anchor, heading):
    """An explicit anchor before a heading, so links match the HTML page's anchors."""
    return f'<a id="{anchor}"></a>\n\n{heading}'


def toc(view):
    lines = ["**Contents**", "", "- [Summary of all checks](#summary)"]
    for s in view["sections"]:
        lines.append(f"- [{esc(s['title'])}](#{s['anchor']}) "
                     f"({plural(len(s['checks']), 'check')}, "
                     f"{plural(len(s['figures']), 'figure')})")
    if view["provenance"]:
        lines.append("- [Provenance](#provenance)")
    return "\n".join(lines)


def table(rows, columns, link_to_section=False):
    if not rows:
        return "_No checks._"
    lines = ["| " + " | ".join(h for h, _ in columns) + " |",
             "|" + "|".join("---:" if k in NUMERIC else "---" for _, k in columns) + "|"]
    for r in rows:
        cells = []
        for _, key in columns:
            text = esc(r[key])
            if key == "id":
                text = code(r[key]).replace("|", "\\|")  # a pipe would split the cell
                if link_to_section:
                    text = f"[{text}](#{r['section_anchor']})"
            elif key == "verdict":
                text = f"{BADGE[r['verdict_class']]}**{text}**"
            cells.append(text)
        lines.append("| " + " | ".join(cells) + " |")
    return "\n".join(lines)


def section(s):
    parts = [anchored(s["anchor"], f"## {esc(s['title'])}")]
    parts += [esc(p) for p in s["paragraphs"]]
    if s["checks"]:
        parts += ["### Checks", table(s["checks"], SECTION_COLUMNS)]
    if s["figures"]:
        parts.append("### Figures")
    for f in s["figures"]:
        parts.append(f"![{esc(f['title'])}]({f['src']})\n\n"
                     f"**{esc(f['title'])}.** {esc(f['caption'])}  \n"
                     f"<sub>figure {code(f['id'])} · case {code(f['case'])}</sub>")
    return "\n\n".join(parts)


def provenance(t):
    lines = ["| " + " | ".join(esc(c) for c in t["columns"]) + " |",
             "|" + "|".join("---" for _ in t["columns"]) + "|"]
    lines += ["| " + " | ".join(esc(v) for v in row) + " |" for row in t["rows"]]
    return anchored("provenance", "## Provenance") + "\n\n" + "\n".join(lines)
