"""Which damage runs can test a damage claim: the thresholds, derived from twin noise.

A damage run and its no-damage twin start from the same sample; after the first break their
trajectories part like any two realisations, so a measure compared between them carries the noise of
a realisation (twin noise) besides the effect of damage. For the constant-stress claims that compare
a damage run with its twin (the steady shear force, the shear zone), with y = ln(M_damage / M_twin)
of the steady shear force and x = B - 1 of the damage run, over every such pair of the study:

    twin noise s   the root mean square of y over the pairs whose damage run broke at most
                   B_NOISE in B - 1 (a handful of discs: their trajectories differ from the twin's
                   by the divergence of two realisations, not by what breakage does to the bed)
    effect k       y = k x fitted through the origin over the other pairs (ln ratio per unit B - 1)
    usable         B - 1 >= B_min = max(B_NOISE, 2 s / |k|): the expected effect of its breakage
                   is at least twice the twin noise

With fewer than 4 pairs on either side, or no effect (k = 0), no run is usable. The constant-volume
claims (the CV/CS ratio with damage, the loose beds' unloading) and the breakage-curve claims (rate,
angularity, unique relation) need measurable breakage instead: at least MIN_EVENTS discs broken off
(the Poisson noise of a count n is sqrt(n), 32 % of 10); a constant-volume run's peak force often
comes before its first break, so its twin comparison measures no noise at small breakage.
"""

import math
from dataclasses import dataclass, field

from validation.claims.curves import TWINS, final_breakage, final_breaks

MIN_EVENTS = 10
B_NOISE = 0.01   # B - 1 of a bed whose breakage is a handful of discs (about 1 % of them)


@dataclass
class Threshold:
    bc: str
    b_min: float             # B - 1 above which a damage run of this boundary condition is usable
    slope: float = math.nan  # k: ln(M_damage / M_twin) per unit B - 1
    noise: float = math.nan  # s: the twin noise (root mean square of ln ratio over the low-breakage pairs)
    pairs: int = 0           # pairs with an effect (B - 1 > B_NOISE)
    noise_pairs: int = 0     # pairs that measure the noise
    measure: str = ""

    def describe(self):
        if not math.isfinite(self.b_min):
            return (f"{self.bc}: no damage run usable ({self.noise_pairs} pairs to measure the twin noise, {self.pairs} with an effect; "
                    f"at least 4 of each and a measurable effect of damage on the {self.measure} are needed)")
        return (f"{self.bc}: B - 1 >= {self.b_min:.3g} (= max({B_NOISE:g}, 2 x twin noise {self.noise:.3g} / effect {abs(self.slope):.3g} per unit B - 1 "
                f"of ln({self.measure} damage / twin)); noise from {self.noise_pairs} pairs with B - 1 <= {B_NOISE:g}, effect from {self.pairs} pairs)")


@dataclass
class Thresholds:
    by_bc: dict = field(default_factory=dict)

    def usable(self, run, bc):
        """A constant-stress damage run: breakage above the twin-noise threshold; a constant-volume
        one: at least MIN_EVENTS discs broken off."""
        if bc == "cv":
            return final_breaks(run) >= MIN_EVENTS
        t = self.by_bc.get(bc)
        return t is not None and final_breakage(run) - 1.0 >= t.b_min

    def reason(self, run, bc):
        """Why a damage run is not usable ("" when it is)."""
        if self.usable(run, bc):
            return ""
        if bc == "cv":
            return f"{final_breaks(run):.0f} discs broken off (< {MIN_EVENTS})"
        t = self.by_bc.get(bc)
        return f"B - 1 = {final_breakage(run) - 1:.3g} below the usable {t.b_min:.3g}" if t else "no threshold"

    def describe(self):
        return "; ".join([t.describe() for t in self.by_bc.values()] + [f"cv: at least {MIN_EVENTS} discs broken off"])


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
    quiet = [y for x, y in points if x <= B_NOISE]
    active = [(x, y) for x, y in points if x > B_NOISE]
    s = math.sqrt(sum(y * y for y in quiet) / len(quiet)) if quiet else math.nan
    k, _ = fit_through_origin(active)
    ok = len(quiet) >= 4 and len(active) >= 4 and math.isfinite(k) and k != 0
    return Threshold(bc, max(B_NOISE, 2 * s / abs(k)) if ok else math.inf, k, s, len(active), len(quiet), measure)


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


def derive(groups):
    """Thresholds from every group of runs of a study (or one campaign): constant stress by the steady
    shear force, the measure of the damage claims under constant stress."""
    return Thresholds({"cs": threshold("cs", pair_points(list(groups), "cs", steady_shear), "steady shear force")})
