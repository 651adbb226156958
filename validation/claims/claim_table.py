"""The paper's claims as data (reference_data/paper_claims.csv) and the value a metric gives.

Each claim has a band from the paper's own words (`band_source` quotes the number, or says that the
text gives none and which reading the band is), a kind (how a seed ensemble is summarised:
`ratio` on the log scale, `difference` on the linear scale, `invariant` checked per run and never
counted as a reproduction), and optionally a widened band with its reason, shown only as a second,
labelled verdict.
"""

import csv
import math
from dataclasses import dataclass, field
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]
CLAIMS = REPO / "reference_data" / "paper_claims.csv"
KINDS = ("ratio", "difference", "invariant")


def load_claims(path=CLAIMS):
    """{id: row} with low, high (and widened_low, widened_high when given) as floats."""
    with open(path) as f:
        rows = list(csv.DictReader(line for line in f if not line.startswith("#")))
    out = {}
    for r in rows:
        for key in ("low", "high", "widened_low", "widened_high"):
            r[key] = float(r[key]) if r.get(key) not in (None, "") else None
        if r["kind"] not in KINDS:
            raise ValueError(f"{path}: claim {r['id']}: kind '{r['kind']}' is not one of {KINDS}")
        out[r["id"]] = r
    return out


@dataclass
class Metric:
    id: str             # the claim id, or "<claim>[<part>]" for a sub-row (per state, per condition)
    claim: str          # the claim id of paper_claims.csv
    value: object       # float, or None when not tested
    runs: int           # the number of runs behind the value
    notes: str = ""
    untested: str = ""  # why the runs cannot test the claim ("" when they do)
    sources: tuple = field(default_factory=tuple)   # the run folders the value was computed from

    @property
    def tested(self):
        return not self.untested and self.value is not None and not math.isnan(self.value)

    @property
    def part(self):
        return self.id[len(self.claim) + 1:-1] if "[" in self.id else ""


def summarise(values, kind):
    """One group's value from its per-pair values: the geometric mean of ratios, the mean of differences."""
    values = list(values)
    if not values:
        return None
    if kind == "ratio":
        if any(not v > 0 for v in values):
            return math.nan if any(math.isnan(v) for v in values) else (0.0 if any(v == 0 for v in values) else math.inf)
        return math.exp(sum(math.log(v) for v in values) / len(values))
    return sum(values) / len(values)


def metric(mid, claim, kind, values, sources, parts, skipped, empty_reason):
    """A Metric from per-pair values (summarised by kind), with notes of what was used and left out."""
    value = summarise(values, kind)
    notes = ", ".join(parts)
    if skipped:
        notes += ("; " if notes else "") + "left out: " + "; ".join(skipped)
    untested = "" if value is not None else (empty_reason + (" (" + "; ".join(skipped) + ")" if skipped else ""))
    return Metric(mid, claim, value, len(sources) if value is not None else 0, notes, untested, tuple(sorted(sources)))
