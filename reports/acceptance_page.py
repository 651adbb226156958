"""The page of an acceptance report (reports/acceptance/<solver>/index.html, written by
validation/acceptance/): its results.json as display strings for reports/templates/acceptance.html.j2,
with the one stylesheet and the one verdict vocabulary (reports/render.py, reports/vocabulary.py).

    from reports import acceptance_page
    path.write_text(acceptance_page.html(results))

First screen: per case, the checks that pass for dem2d and for the solver (and each mapping variant)
out of those with a verdict of pass or fail, and those not tested (a case or check the solver cannot run).
"""

from reports import render, vocabulary
from reports.make_report import format_value

JUDGED = ("pass", "fail")


def _count(verdicts):
    verdicts = list(verdicts)
    judged = [v for v in verdicts if v in JUDGED]
    return f"{judged.count('pass')} / {len(judged)}" if judged else "-"


def summary(verdicts):
    """'65 checks: 36 pass, 8 fail, 18 info, 3 not tested': every row of an acceptance report is a check of a
    closed form, also one the solver cannot run (not tested), never a claim of the paper."""
    found = vocabulary.counts(verdicts)
    return render.plural(sum(found.values()), "check") + ": " + ", ".join(f"{n} {v}" for v, n in found.items())


def view(results):
    s = results["solver"]
    variants = list(s.get("variants", {}))
    checks = results["checks"]
    cases = list(dict.fromkeys(c["case"] for c in checks))
    per_case = []
    for case in cases:
        mine = [c for c in checks if c["case"] == case]
        per_case.append({"case": case, "dem2d": _count(c.get("dem2d_verdict") for c in mine), "solver": _count(c["verdict"] for c in mine),
                         "variants": [_count(c.get("variants", {}).get(n, {}).get("verdict") for c in mine) for n in variants],
                         "not_tested": sum(c["verdict"] not in vocabulary.CHECK for c in mine)})
    rows = []
    for c in checks:
        rows.append({"id": c["id"], "title": c["title"], "unit": c.get("unit") or "", "reference_source": c.get("reference_source") or "",
                     "reference": format_value(c.get("reference")), "tolerance": f"{format_value(c.get('tolerance'))} ({c['tolerance_mode']})",
                     "tolerance_source": c.get("tolerance_source") or "", "dem2d": format_value(c.get("dem2d_measured")),
                     "dem2d_verdict": c.get("dem2d_verdict") or "not tested", "measured": format_value(c.get("measured")), "verdict": c["verdict"],
                     "variants": [{"measured": format_value(c.get("variants", {}).get(n, {}).get("measured")),
                                   "verdict": c.get("variants", {}).get(n, {}).get("verdict") or "not tested",
                                   "changed": c.get("variants", {}).get(n, {}).get("verdict") != c["verdict"]} for n in variants],
                     "notes": c.get("notes") or ""})
    verdicts = [c["verdict"] for c in checks] + [c.get("dem2d_verdict") for c in checks if c.get("dem2d_verdict")]
    return {"title": results["title"], "generated_utc": results["generated_utc"], "solver": s, "variants": variants,
            "intro": results["sections"][0]["text"] if results["sections"] else "", "per_case": per_case, "checks": rows,
            "summary": summary(c["verdict"] for c in checks), "legend": render.legend(verdicts),
            "provenance": results.get("provenance", []), "refused_cases": results.get("refused_cases", []),
            "comparison": [dict(c, adapter=format_value(c.get("adapter")), dem2d_validate=format_value(c.get("dem2d_validate")),
                                relative_difference=format_value(c.get("relative_difference")))
                           for c in results.get("dem2d_validate_comparison", [])]}


def html(results):
    return render.html("acceptance.html.j2", **view(results))
