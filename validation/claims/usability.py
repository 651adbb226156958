"""Which damage runs can test a damage claim: the thresholds, derived from twin noise.

A damage run and its no-damage twin start from the same sample; after the first break their
trajectories part like any two realisations, so a measure compared between them carries the noise of
a realisation (twin noise) besides the effect of damage. Over the pairs of one boundary condition,
the log ratio y = ln(M_damage / M_twin) of a measure M against the breakage x = B - 1 of the damage
run is fitted through the origin, y = k x + e: k is the effect of damage per unit breakage, the
residual standard deviation s the twin noise. A damage run is usable for the claims that compare it
with its twin when its breakage exceeds the level at which the expected effect is twice the noise:

    B - 1 >= B_min = 2 s / |k|          (one pair's effect distinguishable from one pair's noise)

With fewer than 4 pairs, or no effect (k = 0), no run is usable. The breakage-curve claims (rate,
angularity, unique relation) count break events instead: a run tests them only with at least
MIN_EVENTS discs broken off in the range of work compared (the Poisson noise of a count n is
sqrt(n), 32 % of 10).
"""

import math
from dataclasses import dataclass, field

from validation.claims.curves import TWINS, final_breakage

MIN_EVENTS = 10


@dataclass
class Threshold:
    bc: str
    b_min: float            # B - 1 above which a damage run of this boundary condition is usable
    slope: float = math.nan  # k: ln(M_damage / M_twin) per unit B - 1
    noise: float = math.nan  # s: the residual standard deviation (twin noise)
    pairs: int = 0
    measure: str = ""

    def describe(self):
        if self.pairs < 4 or not math.isfinite(self.b_min):
            return f"{self.bc}: no damage run usable ({self.pairs} pairs; no measurable effect of damage on the {self.measure})"
        return (f"{self.bc}: B - 1 >= {self.b_min:.3g} (= 2 x twin noise {self.noise:.3g} / effect {self.slope:.3g} per unit B - 1 "
                f"of ln({self.measure} damage / twin), over {self.pairs} pairs)")


@dataclass
class Thresholds:
    by_bc: dict = field(default_factory=dict)

    def usable(self, run, bc):
        t = self.by_bc.get(bc)
        return t is not None and final_breakage(run) - 1.0 >= t.b_min

    def describe(self):
        return "; ".join(t.describe() for t in self.by_bc.values())


def fit_through_origin(points):
    """(k, s) of y = k x + e over (x, y) points: least squares, residual sd with n - 1 degrees of freedom."""
    sxx = sum(x * x for x, _ in points)
    if not sxx > 0 or len(points) < 2:
        return math.nan, math.nan
    k = sum(x * y for x, y in points) / sxx
    s = math.sqrt(sum((y - k * x) ** 2 for x, y in points) / (len(points) - 1))
    return k, s


def threshold(bc, points, measure):
    """The Threshold of one boundary condition from (B - 1, ln ratio) points of its pairs."""
    k, s = fit_through_origin(points)
    b_min = 2 * s / abs(k) if len(points) >= 4 and math.isfinite(k) and k != 0 else math.inf
    return Threshold(bc, b_min, k, s, len(points), measure)


def pair_points(groups, bc, measure):
    """(B - 1, ln(measure damage / measure twin)) of every damage run of this boundary condition that
    broke and has its twin, over groups of runs ({role: run} each)."""
    points = []
    for runs in groups:
        for name, twin_name in TWINS.items():
            if f"_{bc}_" not in name or name not in runs or twin_name not in runs:
                continue
            a, b = runs[name], runs[twin_name]
            x = final_breakage(a) - 1.0
            ma, mb = measure(a), measure(b)
            if x > 0 and ma > 0 and mb > 0:
                points.append((x, math.log(ma / mb)))
    return points


def steady_shear(run):
    return run.steady_mean(run.shear_force())


def peak_shear(run):
    return run.peak_shear_force()


def derive(groups):
    """Thresholds from every group of runs of a study (or one campaign): constant stress by the steady
    shear force (the measure of the damage claims under constant stress), constant volume by the peak
    shear force (the measure of the CV/CS ratio with damage)."""
    groups = list(groups)
    return Thresholds({"cs": threshold("cs", pair_points(groups, "cs", steady_shear), "steady shear force"),
                       "cv": threshold("cv", pair_points(groups, "cv", peak_shear), "peak shear force")})
