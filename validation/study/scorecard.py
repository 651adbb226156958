"""The study's scorecard: per claim and configuration, the seed ensemble's interval and verdict.

Rows (reports/study/scorecard.csv; header HEADER):
  claim        a claim of reference_data/paper_claims.csv counted once ("claim" rows); its sub-rows
               `<claim>[part]` (per state, per boundary condition, per comparison: shown, not counted);
               `<claim>:widened` the verdict in a widened band, labelled, never counted; an invariant
               (true by construction) is checked on every run and shown apart
  seeds        the seeds whose runs tested it (a verdict needs >= 3: verdicts.py)
  mean, ci_low, ci_high   the seed mean and its 95 % interval (geometric for a ratio)
  band_low, band_high, band_source   the band and the words of the paper it reads
  verdict      reproduced | differs | inconclusive | not tested (verdicts.py)
A row whose measurement is the same runs as an earlier configuration's (the same run folders for
every seed it tested, or a subset of them: a configuration that changes only damage factors shares
the base's no-damage runs) says so in `same_runs_as` (internal,
in per_seed.csv and the page) and adds no independent evidence. Standard library only.
"""

from validation.study import verdicts

HEADER = ["claim", "configuration", "seeds", "mean", "ci_low", "ci_high", "band_low", "band_high", "band_source", "verdict"]
CONJUNCTIONS = {"unique_relation"}   # claims that hold only where every sub-row holds


def rows_of(per, order, claims):
    """per: {(configuration, metric id): {seed: Metric}}. Returns the scorecard rows, in claim order."""
    rows = []
    ids = list(dict.fromkeys(mid for (_, mid) in per))
    signature = {}
    for mid in ids:
        for config in order:
            values = per.get((config, mid))
            if values is None:
                continue
            first = next(iter(values.values()))
            claim = claims[first.claim]
            tested = {s: m for s, m in values.items() if m.tested}
            sig = tuple(sorted((s, m.sources) for s, m in tested.items()))
            same = next((c for c in order if c != config and (mid, c) in signature and set(sig) <= set(signature[(mid, c)])), "") if sig else ""
            signature[(mid, config)] = sig
            kind = claim["kind"]
            role = "invariant" if kind == "invariant" else "sub-row" if first.part else "claim"
            base = {"claim": mid, "base_claim": first.claim, "configuration": config, "role": role, "same_runs_as": same,
                    "values": {s: m.value for s, m in tested.items()}, "seeds": len(tested)}
            if role == "invariant":
                held = all(m.value == claim["low"] for m in tested.values())
                rows.append({**base, "mean": max(base["values"].values()) if tested else None, "ci_low": None, "ci_high": None,
                             "band_low": claim["low"], "band_high": claim["high"], "band_source": claim["band_source"],
                             "verdict": ("holds" if held else "violated") if tested else "not tested"})
                continue
            ci = verdicts.interval(list(base["values"].values()), kind)
            rows.append({**base, **_numbers(ci), "band_low": claim["low"], "band_high": claim["high"],
                         "band_source": claim["band_source"], "verdict": verdicts.decide(ci, claim["low"], claim["high"])})
            if claim.get("widened_low") is not None and role == "claim":
                rows.append({**base, "claim": f"{mid}:widened", "role": "widened", **_numbers(ci),
                             "band_low": claim["widened_low"], "band_high": claim["widened_high"],
                             "band_source": "widened band, not the paper's number: " + claim["widened_why"],
                             "verdict": verdicts.decide(ci, claim["widened_low"], claim["widened_high"])})
    _conjunctions(rows)
    return rows


def _numbers(ci):
    return dict(zip(("mean", "ci_low", "ci_high"), ci)) if ci else {"mean": None, "ci_low": None, "ci_high": None}


def _conjunctions(rows):
    """A conjunction claim's verdict is that of its sub-rows together (verdicts.combine)."""
    for r in rows:
        if r["role"] == "claim" and r["claim"] in CONJUNCTIONS:
            parts = [p["verdict"] for p in rows if p["base_claim"] == r["claim"] and p["role"] == "sub-row"
                     and p["configuration"] == r["configuration"]]
            if parts:
                r["verdict"] = verdicts.combine(parts)
                r["band_source"] += " (holds where every comparison holds: " + ", ".join(parts) + ")"


def counted(rows, configuration):
    """The rows that count for a configuration's tally: one per claim, no sub-row, widened row or invariant."""
    return [r for r in rows if r["configuration"] == configuration and r["role"] == "claim"]


def tally(rows, configuration):
    vs = [r["verdict"] for r in counted(rows, configuration)]
    return {v: vs.count(v) for v in verdicts.VERDICTS}
