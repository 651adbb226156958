"""The paper's claims in a shear campaign's report (make report: the quick campaign; make paper-report:
the paper matrix).

A campaign runs one sample seed per case: one realisation, which decides no claim about a chaotic
macroscopic measure. Its report therefore gives every claim's metric (validation/claims/) on its runs
as information, with the runs behind it, and the verdicts come from the reproduction study's seed
ensembles (reports/study/scorecard.csv: the interval of the seed mean against the band,
validation/study/verdicts.py), shown first on the page (reports/make_report.py). The usable-damage
thresholds (validation/claims/usability.py) are derived from the campaign's own damage/twin pairs.
The shear zones (continuous thickness, validation/claims/shear_zone.py), peak rotations and
dilations are information too. Standard library only.
"""

import math

from validation.claims.claim_table import load_claims
from validation.claims.curves import GRAINS, STATES, BCS, final_breakage, role
from validation.claims.evaluate import evaluate
from validation.claims.shear_zone import thickness
from validation.claims.usability import derive

ONE_SEED = "one realisation (one sample seed): the verdict is the reproduction study's (reports/study/scorecard.csv)"


def peak_rotation_layer(run):
    layers = run.layers
    return max(range(len(layers)), key=lambda k: abs(layers[k]["mean_rotation_rad"])) if layers else None


def compare(ck, runs):
    """Every claim's metric on the campaign's runs, as information rows; the shear zones and dilations."""
    claims = load_claims()
    thresholds = derive([runs])
    for m in evaluate(runs, thresholds, claims):
        c = claims[m.claim]
        cid = m.id.replace("[", "_").replace("]", "").replace("/", "_")
        title = c["metric"] + (f" ({m.part})" if m.part else "")
        value = m.value if m.tested else math.nan
        notes = (f"{m.runs} runs; {ONE_SEED}; band [{c['low']:g}, {c['high']:g}]: {c['band_source']}"
                 + (f"; {m.notes}" if m.notes else "") + ("" if m.tested else f"; not tested: {m.untested or 'no value'}"))
        ck.info(f"paper.{cid}", "value", title, value, "-", notes)
    ck.info("paper.usable_damage_thresholds", "value", "usable damage runs (validation/claims/usability.py), from this campaign's pairs",
            math.nan, "-", thresholds.describe())
    matrix = {role(g, st, b, d) for g in ["Single"] + GRAINS for st in STATES for b in BCS for d in (False, True)}
    zones = []
    for n, r in runs.items():
        if n in matrix or (getattr(r, "factors", None) or {}).get("role") == "shear":
            t = thickness(r)
            if t is not None:
                zones.append(n)
                ck.info(n, "shear_zone", f"{n}: shear-zone thickness / bed height (participation width of the layer velocity profile)", t, "-",
                        f"peak rotation in layer {peak_rotation_layer(r)}")
    for g in ("C5A", "CMIX"):
        a, b = runs.get(f"{g}_loose_cs_damage"), runs.get(f"{g}_loose_cs_nodamage")
        if a and b:
            ck.info(f"paper.dilation_{g}_loose", "value", f"{g} loose CS: final dilation with damage minus without (paper: less dilation with damage)",
                    a.dilation()[-1] - b.dilation()[-1], "m", "negative = less dilation with damage, as the paper reports; " + ONE_SEED
                    + ("" if final_breakage(a) > 1.0 else f"; not tested: {g}_loose_cs_damage broke nothing"))
