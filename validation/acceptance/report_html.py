"""index.html of an acceptance report (reports/acceptance/SOLVER/): from its results.json, self-contained."""
import html

STYLE = """body{font-family:DejaVu Sans,sans-serif;margin:1.5em;max-width:110em}table{border-collapse:collapse;font-size:85%}
td,th{border:1px solid #bbb;padding:2px 5px;vertical-align:top}th{background:#eee}.pass{background:#dfd}.fail{background:#fdd}
.refused{background:#eee;color:#555}.info{background:#eef}.changed{outline:2px solid #c60}code{font-size:90%}"""


def _fmt(x):
    if x is None:
        return ""
    if isinstance(x, float):
        return f"{x:.9g}"
    return html.escape(str(x))


def _verdict(v):
    v = v or "not run"
    return f'<td class="{html.escape(v.split()[0])}">{html.escape(v)}</td>'


def write_index(path, results):
    s = results["solver"]
    variants = list(s.get("variants", {}))
    name = s["name"]
    out = [f"<!doctype html><html><head><meta charset='utf-8'><title>{html.escape(results['title'])}</title><style>{STYLE}</style></head><body>",
           f"<h1>{html.escape(results['title'])}</h1>",
           f"<p>Generated {html.escape(results['generated_utc'])}. Solver: <b>{html.escape(s['version'])}</b>; dem2d: {html.escape(s['git'])}.</p>",
           f"<p>{html.escape(results['sections'][0]['text'])}</p>", "<h2>Mapping</h2><ul>"]
    out += [f"<li>{html.escape(m)}</li>" for m in s.get("mapping", [])]
    out.append("</ul>")
    if variants:
        out.append("<p>Mapping variants beside it (each undoes one choice; a verdict that differs from the adapter's mapping is outlined):</p><ul>")
        out += [f"<li><b>{html.escape(n)}</b>: {html.escape(t)}</li>" for n, t in s["variants"].items()]
        out.append("</ul>")
    # pass counts per case
    out.append("<h2>Pass counts per case</h2><table><tr><th>case</th><th>dem2d</th>" + f"<th>{html.escape(name)}</th>"
               + "".join(f"<th>{html.escape(n)}</th>" for n in variants) + "<th>refused checks</th></tr>")
    cases = []
    for r in results["checks"]:
        if r["case"] not in cases:
            cases.append(r["case"])
    for c in cases:
        rows = [r for r in results["checks"] if r["case"] == c]
        judged = [r for r in rows if r["verdict"] in ("pass", "fail")]
        d = sum(r.get("dem2d_verdict") == "pass" for r in rows)
        dn = sum(r.get("dem2d_verdict") in ("pass", "fail") for r in rows)
        out.append(f"<tr><td>{html.escape(c)}</td><td>{d}/{dn}</td><td>{sum(r['verdict'] == 'pass' for r in judged)}/{len(judged)}</td>"
                   + "".join(f"<td>{sum(r['variants'][n]['verdict'] == 'pass' for r in rows)}</td>" for n in variants)
                   + f"<td>{sum(r['verdict'] == 'refused' for r in rows)}</td></tr>")
    out.append("</table>")
    out.append("<h2>Checks</h2><table><tr><th>check</th><th>closed form (reference source)</th><th>reference</th><th>tolerance</th>"
               f"<th>dem2d</th><th>dem2d verdict</th><th>{html.escape(name)}</th><th>verdict</th>"
               + "".join(f"<th>{html.escape(n)}</th>" for n in variants) + "<th>notes</th></tr>")
    for r in results["checks"]:
        tol = f"{_fmt(r['tolerance'])} ({html.escape(r['tolerance_mode'])})<br><small>{html.escape(r['tolerance_source'] or '')}</small>"
        cells = [f"<td><code>{html.escape(r['id'])}</code><br>{html.escape(r['title'])} [{html.escape(r['unit'] or '')}]</td>",
                 f"<td><small>{html.escape(r['reference_source'] or '')}</small></td>", f"<td>{_fmt(r['reference'])}</td>", f"<td>{tol}</td>",
                 f"<td>{_fmt(r.get('dem2d_measured'))}</td>", _verdict(r.get("dem2d_verdict")), f"<td>{_fmt(r['measured'])}</td>", _verdict(r["verdict"])]
        for n in variants:
            v = r["variants"][n]
            changed = " changed" if v["verdict"] != r["verdict"] else ""
            cells.append(f'<td class="{html.escape((v["verdict"] or "").split()[0])}{changed}">{_fmt(v["measured"])}<br><small>{html.escape(v["verdict"] or "")}</small></td>')
        cells.append(f"<td><small>{html.escape(r.get('notes') or '')}</small></td>")
        out.append("<tr>" + "".join(cells) + "</tr>")
    out.append("</table><h2>Mismatches the mapping could not remove (per case)</h2><table><tr><th>case</th><th>spec</th><th>mismatches</th></tr>")
    for p in results.get("provenance", []):
        out.append(f"<tr><td>{html.escape(p['case'])}</td><td><code>{html.escape(p['spec'])}</code></td><td><small>{html.escape(p['mismatches'])}</small></td></tr>")
    out.append("</table><h2>Cases refused or not yet expressed as specs</h2><table><tr><th>dem2d-validate case</th><th>needs</th><th>"
               f"{html.escape(name)}</th></tr>")
    for c in results.get("refused_cases", []):
        out.append(f"<tr><td>{html.escape(c['case'])}: {html.escape(c['title'])}</td><td>{html.escape(', '.join(c['needs']))}</td>"
                   f"<td>{html.escape(c['reason'])}</td></tr>")
    out.append("</table>")
    if "dem2d_validate_comparison" in results:
        out.append("<h2>dem2d through the adapter against dem2d-validate</h2><table><tr><th>check</th><th>adapter</th><th>dem2d-validate</th><th>relative difference</th></tr>")
        for c in results["dem2d_validate_comparison"]:
            out.append(f"<tr><td>{html.escape(c['check'])}</td><td>{_fmt(c['adapter'])}</td><td>{_fmt(c['dem2d_validate'])}</td><td>{_fmt(c['relative_difference'])}</td></tr>")
        out.append("</table>")
    out.append("</body></html>")
    path.write_text("\n".join(out) + "\n")
