"""How breakage grows with the sliding work (paper section III, Figure 10).

breakage_monotone (an invariant: discs only break off, so B never decreases; checked per run, never
counted as a reproduced claim): the largest decrease of B between two rows of any damage run that broke.

breakage_concave ("particle damage continues to evolve indefinitely, although at a decreasing rate";
"as more work is done on the system, fewer DEM particles tend to break"): for a damage run reaching
W_end, the late rate ratio

    r = (breaks over [3/4, 1] W_end) / (breaks over [1/2, 3/4] W_end)

the discs broken off per unit work over the last quarter of the work over the quarter before (< 1: a
decreasing rate; the convex onset of a threshold criterion, before 1/2 W_end, is left out). A run
tests it only with at least 2 x MIN_EVENTS breaks over the last half of its work: with 5 breaks at a
constant rate, r > 1 has a probability near one half (a coin). Per boundary condition (sub-rows
`[cs]`, `[cv]`; the paper: "the constant volume simulations show this better"), pooled for the claim.
"""

from validation.claims.claim_table import Metric, metric
from validation.claims.curves import BCS, TWINS, curve, final_breakage, breaks_between, work
from validation.claims.usability import MIN_EVENTS


def breakage_monotone(runs):
    used = [n for n in TWINS if n in runs and final_breakage(runs[n]) > 1.0]
    drops = [max([0.0] + [b0 - b1 for b0, b1 in zip(curve(runs[n])[1], curve(runs[n])[1][1:])]) for n in used]
    return Metric("breakage_monotone", "breakage_monotone", max(drops) if drops else None, len(used),
                  f"{len(used)} damage runs that broke", "" if used else "no damage run broke anything", tuple(sorted(used)))


def late_rate_ratio(run):
    """(ratio, breaks over the last half of the work) of a run; ratio None below the event threshold."""
    end = work(run)[-1]
    if not end > 0:
        return None, 0
    early, late = breaks_between(run, 0.5 * end, 0.75 * end), breaks_between(run, 0.75 * end, end)
    if early + late < 2 * MIN_EVENTS or early <= 0:
        return None, early + late
    return late / early, early + late


def breakage_concave(runs):
    per, sources, parts, skipped = ({b: [] for b in BCS} for _ in range(4))
    for n in sorted(TWINS):
        if n not in runs:
            continue
        bc = "cs" if "_cs_" in n else "cv"
        r, events = late_rate_ratio(runs[n])
        if r is None:
            if final_breakage(runs[n]) > 1.0:
                skipped[bc].append(f"{n}: {events:.0f} breaks over the last half of its work (< {2 * MIN_EVENTS})")
            continue
        per[bc].append(r)
        sources[bc].append(n)
        parts[bc].append(f"{n} {r:.2f}")
    why = f"no damage run with {2 * MIN_EVENTS} breaks over the last half of its work"
    out = [metric("breakage_concave", "breakage_concave", "ratio", per["cs"] + per["cv"], sources["cs"] + sources["cv"],
                  parts["cs"] + parts["cv"], skipped["cs"] + skipped["cv"], why)]
    for bc in BCS:
        out.append(metric(f"breakage_concave[{bc}]", "breakage_concave", "ratio", per[bc], sources[bc], parts[bc], skipped[bc], why))
    return out
