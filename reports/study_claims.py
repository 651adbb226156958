"""The paper's claims as the reproduction study decides them, for the first screen of every report.

Reads the committed study (reports/study/scorecard.csv and choice.csv, written by `make study`) and
the claims (reference_data/paper_claims.csv): per claim counted once, the paper's words, the verdict
at the defended profile (the study's chosen configuration), the seed mean with its 95 % interval
and the seeds. A report of one campaign (one seed per case) shows its own values as information
further down; this table is what decides. Standard library only.
"""

import csv
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
STUDY = REPO / "reports" / "study"
CLAIMS = REPO / "reference_data" / "paper_claims.csv"


def _rows(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(line for line in f if not line.startswith("#")))


def load(study=STUDY, claims_path=CLAIMS):
    """{"configuration", "rows": [{claim, words, section, verdict, mean, ci_low, ci_high, seeds, band, band_source}]},
    or None when the study has not been run (no scorecard with the interval columns)."""
    card, choice = Path(study) / "scorecard.csv", Path(study) / "choice.csv"
    if not card.exists() or not choice.exists():
        return None
    rows = _rows(card)
    if not rows or "ci_low" not in rows[0]:
        return None
    chosen = next((r["configuration"] for r in _rows(choice) if r.get("chosen") == "yes"), None)
    claims = {c["id"]: c for c in _rows(claims_path)}
    out = []
    for r in rows:
        c = claims.get(r["claim"])
        if r["configuration"] != chosen or c is None:   # sub-rows and widened rows are not claims
            continue
        out.append({"claim": r["claim"], "words": c["quote"], "section": c["paper_section"], "verdict": r["verdict"],
                    "mean": r["mean"], "ci_low": r["ci_low"], "ci_high": r["ci_high"], "seeds": r["seeds"],
                    "band": f"[{r['band_low']}, {r['band_high']}]", "band_source": r["band_source"], "kind": c["kind"]})
    return {"configuration": chosen, "rows": out}


def interval_text(r):
    if not r["mean"]:
        return ""
    return r["mean"] + (f" [{r['ci_low']}, {r['ci_high']}]" if r["ci_low"] else "")
