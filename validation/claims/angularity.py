"""The angular C5A breaks more than C3 and C4 at equal work (paper, Observations, Figure 9).

For each initial state and boundary condition with C3, C4 and C5A damage runs that all broke
measurably (at least MIN_EVENTS breaks each below the common work W_c, the smallest final W of the
three): d = the mean over a grid of W in [0, W_c] of B(C5A) - max(B(C3), B(C4)). The group's value is
the mean of the d. Runs that broke by a handful of discs (noise, e.g. constant stress at the paper's
W0) do not decide it.
"""

from validation.claims.claim_table import metric
from validation.claims.curves import BCS, STATES, breaks_between, curve, interp, work
from validation.claims.usability import MIN_EVENTS


def angular_breaks_more(runs, points=40):
    values, sources, parts, skipped = [], [], [], []
    for state in STATES:
        for bc in BCS:
            names = [f"{g}_{state}_{bc}_damage" for g in ("C3", "C4", "C5A")]
            if not all(n in runs for n in names):
                continue
            wc = min(work(runs[n])[-1] for n in names)
            few = [f"{n.split('_')[0]} {breaks_between(runs[n], 0.0, wc):.0f}" for n in names if breaks_between(runs[n], 0.0, wc) < MIN_EVENTS]
            if few:
                skipped.append(f"{state} {bc}: breaks below the common work, " + ", ".join(few) + f" (< {MIN_EVENTS})")
                continue
            cs = [curve(runs[n]) for n in names]
            grid = [wc * (k + 0.5) / points for k in range(points)]
            d = sum(interp(*cs[2], w) - max(interp(*cs[0], w), interp(*cs[1], w)) for w in grid) / points
            values.append(d)
            sources += names
            parts.append(f"{state} {bc} {d:+.4f}")
    return [metric("angular_breaks_more", "angular_breaks_more", "difference", values, sources, parts, skipped,
                   f"no state and boundary condition where C3, C4 and C5A each broke {MIN_EVENTS} discs")]
