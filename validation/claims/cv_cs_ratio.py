"""Peak shear force under constant volume over constant stress (paper, Results C and D).

Per grain type and initial state with both runs: r = peak shear force CV / peak shear force CS; the
group's value is the geometric mean of the r, pooled over the states (the claim) and per state
(sub-rows `[dense]`, `[loose]`). With damage the CV run must have broken measurably (usability.py:
at least MIN_EVENTS discs broken off); the CS damage run is the denominator as it is (under constant
stress damage lowers the forces "a little", paper Results A; its breakage is in the notes).
"""

from validation.claims.claim_table import metric
from validation.claims.curves import GRAINS, STATES, final_breakage


def cv_cs_ratios(runs, damage, thresholds):
    """[pooled, [dense], [loose]] Metrics of the claim cv_cs_peak_ratio_<damage|nodamage>."""
    dmg = "damage" if damage else "nodamage"
    claim = f"cv_cs_peak_ratio_{dmg}"
    per, sources, parts, skipped = ({s: [] for s in STATES} for _ in range(4))
    for g in ["Single"] + GRAINS:
        for state in STATES:
            a, b = f"{g}_{state}_cv_{dmg}", f"{g}_{state}_cs_{dmg}"
            if a not in runs or b not in runs:
                continue
            if damage and not thresholds.usable(runs[a], "cv"):
                skipped[state].append(f"{a}: {thresholds.reason(runs[a], 'cv')}")
                continue
            r = runs[a].peak_shear_force() / runs[b].peak_shear_force()
            per[state].append(r)
            sources[state] += [a, b]
            parts[state].append(f"{g} {state} {r:.2f}" + (f" (CS B - 1 = {final_breakage(runs[b]) - 1:.3g})" if damage else ""))
    why = "no CV/CS pair" + (" with a usable CV damage run" if damage else "")
    out = [metric(claim, claim, "ratio", per["loose"] + per["dense"], sources["loose"] + sources["dense"],
                  parts["loose"] + parts["dense"], skipped["loose"] + skipped["dense"], why)]
    for state in ("dense", "loose"):
        out.append(metric(f"{claim}[{state}]", claim, "ratio", per[state], sources[state], parts[state], skipped[state], why))
    return out
