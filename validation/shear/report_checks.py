"""Checks in the report's results.json schema (reports/make_report.py), written from Python.

The same fields and verdict rules as the C++ harness (validation/harness/validation_case.hpp):
relative |m - r| / |r| <= tol, absolute |m - r| <= tol, at_most m <= bound, at_least m >= bound,
info (a recorded value without a verdict); band (a claim of the paper: low <= m <= high, verdict
"reproduced" inside it, "differs" outside it -- a finding about the model, not a defect of the code).
The verdicts are the one vocabulary of reports/vocabulary.py: `paper(c)` makes a check against the
paper's number a claim (reproduced | differs), `invariant(c)` a property true by construction
(holds | violated).
"""

import json
import math
import os
import subprocess
import time
from pathlib import Path

from reports import results_schema  # docs/schemas/results.schema.json: the one schema, shared with the C++ harness
from reports import vocabulary

REPO = Path(__file__).resolve().parents[2]


def new_results(results_path, title, profile, first_screen=("claims",)):
    """Starts a report's results.json when no harness run wrote one (a campaign's report alone, e.g.
    make paper-report): no section, check or figure yet; first_screen: what the page opens with
    ("claims": the paper's claims as the study decides them; "<section>.<table>": a section's table).
    The Python side writes results.json only here and in Checks.merge_into."""
    git = subprocess.run(["git", "-C", str(REPO), "rev-parse", "--short", "HEAD"], capture_output=True, text=True).stdout.strip()
    _write({"title": title, "generated_utc": time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime()), "profile": profile,
            "solver": {"version": "0.1", "git": git or "unknown", "build": "Release"}, "first_screen": list(first_screen),
            "sections": [], "checks": [], "figures": []},
           Path(results_path))


def _write(results, results_path):
    """Validates against the schema, then replaces the file atomically: an invalid report is never written."""
    problems = results_schema.validate(results)
    if problems:
        raise results_schema.ResultsError(f"{results_path}: not written, {len(problems)} problem(s) with the schema:\n"
                                          + "\n".join("  - " + q for q in problems))
    tmp = results_path.with_suffix(".json.tmp")
    tmp.write_text(json.dumps(results, indent=1))
    os.replace(tmp, results_path)


class Checks:
    def __init__(self, section, kind):
        self.section, self.kind = section, kind
        self.checks, self.figures = [], []

    def _add(self, case, cid, title, measured, reference, unit, tolerance, mode, error, passed, rs, ts, notes=""):
        ok = passed and measured is not None and math.isfinite(measured)
        c = {"id": f"{case}.{cid}", "section": self.section, "case": case, "kind": self.kind, "title": title,
             "measured": measured, "reference": reference, "unit": unit, "tolerance": tolerance,
             "tolerance_mode": mode, "error": error, "pass": ok, "verdict": vocabulary.check(ok),
             "reference_source": rs, "tolerance_source": ts}
        if notes:
            c["notes"] = notes
        self.checks.append(c)
        return c

    def relative(self, case, cid, title, measured, reference, tol, unit, rs, ts, notes=""):
        err = abs(measured - reference) / abs(reference)
        return self._add(case, cid, title, measured, reference, unit, tol, "relative", err, err <= tol, rs, ts, notes)

    def absolute(self, case, cid, title, measured, reference, tol, unit, rs, ts, notes=""):
        err = abs(measured - reference)
        return self._add(case, cid, title, measured, reference, unit, tol, "absolute", err, err <= tol, rs, ts, notes)

    def at_most(self, case, cid, title, measured, bound, unit, rs, ts, notes=""):
        return self._add(case, cid, title, measured, bound, unit, bound, "at_most", measured - bound, measured <= bound, rs, ts, notes)

    def at_least(self, case, cid, title, measured, bound, unit, rs, ts, notes=""):
        return self._add(case, cid, title, measured, bound, unit, bound, "at_least", measured - bound, measured >= bound, rs, ts, notes)

    def band(self, case, cid, title, measured, low, high, unit, rs, ts, notes=""):
        inside = measured is not None and math.isfinite(measured) and low <= measured <= high
        return self.paper(self._add(case, cid, title, measured, None, unit, [low, high], "band", None, inside, rs, ts, notes))

    @staticmethod
    def paper(c):
        """A check whose reference is the paper's number: a claim of the paper, reproduced or differs."""
        c["verdict"] = vocabulary.claim(c["pass"])
        return c

    @staticmethod
    def invariant(c):
        """A check of a property true by construction: holds or violated, counted apart."""
        c["invariant"], c["verdict"] = True, vocabulary.invariant(c["pass"])
        return c

    def info(self, case, cid, title, measured, unit, notes=""):
        c = self._add(case, cid, title, measured, None, unit, None, "info", None, True, "-", "-", notes)
        c["pass"], c["verdict"] = True, "info"  # a recorded value (NaN too: not tested) fails nothing
        return c

    def figure(self, case, fid, title, caption, script, data):
        self.figures.append({"id": f"{case}.{fid}", "section": self.section, "case": case, "title": title,
                             "caption": caption, "script": script, "data": data})

    def merge_into(self, results_path, title, text, tables=()):
        """Replaces this section (its text, tables, checks and figures) in a report's results.json,
        atomically; returns the ids of the failed checks (fail or violated). tables: [{id, title, columns,
        rows, notes}] (docs/schemas/results.schema.json, section.tables)."""
        results = json.loads(results_path.read_text())
        results["sections"] = [s for s in results["sections"] if s["id"] != self.section]
        results["sections"].append({"id": self.section, "title": title, "text": text, **({"tables": list(tables)} if tables else {})})
        results["checks"] = [c for c in results["checks"] if c["section"] != self.section] + self.checks
        results["figures"] = [f for f in results["figures"] if f["section"] != self.section] + self.figures
        _write(results, Path(results_path))
        return [c["id"] for c in self.checks if c["verdict"] in vocabulary.FAILURES]
