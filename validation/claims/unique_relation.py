"""One B(W) relation for loose and dense, constant stress and constant volume (paper section III,
Figure 4: "appears to be uniquely related to sliding work").

For two damage runs of one grain type that differ in one condition (CV against CS at the same initial
state; dense against loose under the same boundary condition), compared up to their common work W_c
(the smaller final W): q = mean(B - 1 of one over [0, W_c]) / mean(B - 1 of the other over [0, W_c]),
the ratio of B - 1 at equal sliding work. A unique relation is q = 1. Both runs must have broken at
least MIN_EVENTS discs below W_c. Sub-rows `[cv/cs]` and `[dense/loose]` (geometric means of their
q); the claim's value is the geometric mean of every q, and the claim holds only where both sub-rows
hold (validation/study/verdicts.py combines them).
"""

from validation.claims.claim_table import metric
from validation.claims.curves import BCS, GRAINS, STATES, breaks_between, mean_excess_breakage, work
from validation.claims.usability import MIN_EVENTS

COMPARISONS = {"cv/cs": [((s, "cv"), (s, "cs")) for s in STATES], "dense/loose": [(("dense", b), ("loose", b)) for b in BCS]}


def excess_ratio(a, b):
    """(q, W_c, breaks of a, breaks of b) of two runs at equal work."""
    wc = min(work(a)[-1], work(b)[-1])
    ea, eb = mean_excess_breakage(a, wc), mean_excess_breakage(b, wc)
    return (ea / eb if eb > 0 else None), wc, breaks_between(a, 0.0, wc), breaks_between(b, 0.0, wc)


def unique_relation(runs):
    per, sources, parts, skipped = ({k: [] for k in COMPARISONS} for _ in range(4))
    for kind, pairs in COMPARISONS.items():
        for g in GRAINS:
            for (s1, b1), (s2, b2) in pairs:
                a, b = f"{g}_{s1}_{b1}_damage", f"{g}_{s2}_{b2}_damage"
                if a not in runs or b not in runs:
                    continue
                q, wc, na, nb = excess_ratio(runs[a], runs[b])
                if min(na, nb) < MIN_EVENTS or q is None:
                    skipped[kind].append(f"{a} / {b}: {na:.0f} and {nb:.0f} breaks below W = {wc:.4g} J/m^2 (< {MIN_EVENTS})")
                    continue
                per[kind].append(q)
                sources[kind] += [a, b]
                parts[kind].append(f"{a} / {b} {q:.2f} up to {wc:.4g} J/m^2")
    why = f"no pair of damage runs that each broke {MIN_EVENTS} discs"
    all_q = [q for k in COMPARISONS for q in per[k]]
    out = [metric("unique_relation", "unique_relation", "ratio", all_q, [s for k in COMPARISONS for s in sources[k]],
                  [p for k in COMPARISONS for p in parts[k]], [s for k in COMPARISONS for s in skipped[k]], why)]
    for kind in COMPARISONS:
        out.append(metric(f"unique_relation[{kind}]", "unique_relation", "ratio", per[kind], sources[kind], parts[kind], skipped[kind], why))
    return out
