"""Measurements behind the study's argument: why a claim holds or fails under a reading.

threshold_fraction   how close the discs came to breaking: over the discs of clusters, the mean of
                     W_i / (W0 V_i) at the end of a damage run (W_i: the disc's Eq. 2 sliding work
                     from state_final.csv; W0 V_i: its Eq. 1 threshold under the run's reading of
                     V_i), and the fraction of discs broken off. A constant-stress run whose discs
                     reach a tenth of their threshold breaks by chance; one that reaches it breaks.
broken_fraction      at equal sliding work per area, the fraction of each grain type's discs broken
                     off (break events / discs) beside its B - 1: the paper's D50 breakage factor
                     weights a break by the mass and caliper it takes from its grain, so two types
                     can rank one way in breaks and the other way in B.
unloading            a loose constant-volume run's floor normal force at the end over its peak, with
                     and without damage: if the no-damage twin unloads too, the bed's contraction,
                     not breakage, takes the load off.
Standard library only.
"""

import math
import statistics
import tomllib

from validation.claims import curves
from validation.shear.shear_metrics import read_csv


def _scene(run):
    return tomllib.loads((run.folder / "scene.toml").read_text(encoding="utf-8"))


def threshold_fraction(run):
    """(mean W_i / (W0 V_i) over the discs still in clusters at the start, fraction of discs broken off)
    of a damage run, or None without a [damage] W0."""
    scene = _scene(run)
    damage = scene.get("damage", {})
    if "W0_J_m3" not in damage:
        return None
    w0, volume, t = damage["W0_J_m3"], damage.get("volume", "disc"), scene["material"]["thickness_m"]
    rows = read_csv(run.folder / "state_final.csv")
    fractions = []
    for d in rows:
        r = d["radius"]
        v = 4.0 / 3.0 * math.pi * r ** 3 if volume == "sphere" else math.pi * r * r * t
        fractions.append(d["sliding_work"] / (w0 * v))
    discs = len(rows)
    return statistics.fmean(fractions), curves.final_breaks(run) / discs if discs else 0.0


def broken_fraction_at(run, w):
    """(discs broken off / discs, B - 1) of a run at sliding work per area w."""
    ws, n = curves.break_counts(run)
    _, b = curves.curve(run)
    return curves.interp(ws, n, w) / run.summary["discs"], curves.interp(ws, b, w) - 1.0


def angular_comparison(runs, state="dense", bc="cv"):
    """{grain: (broken fraction, B - 1)} of the C3, C4 and C5A damage runs at their common final work."""
    names = {g: f"{g}_{state}_{bc}_damage" for g in ("C3", "C4", "C5A")}
    if not all(n in runs for n in names.values()):
        return None
    wc = min(curves.work(runs[n])[-1] for n in names.values())
    return {g: broken_fraction_at(runs[n], wc) for g, n in names.items()}


def unloading(runs, grain="C3"):
    """(end / peak floor normal force with damage, without) of the loose CV pair, or None."""
    a, b = runs.get(f"{grain}_loose_cv_damage"), runs.get(f"{grain}_loose_cv_nodamage")
    if not (a and b):
        return None

    def end_over_peak(r):
        fn = r.floor_normal_force()
        return fn[-1] / max(fn) if max(fn) > 0 else 0.0
    return end_over_peak(a), end_over_peak(b)


def table(groups, order):
    """[(configuration, measure, role or grain, seeds, mean, low, high)] over the seeds of each configuration."""
    out = []
    for config in order:
        seeds = {s: runs for (c, s), runs in groups.items() if c == config}
        per = {}
        for runs in seeds.values():
            for name, r in runs.items():
                if name.endswith("_damage"):
                    t = threshold_fraction(r)
                    if t:
                        per.setdefault(("threshold fraction W_i / (W0 V_i), mean over discs", name), []).append(t[0])
                        per.setdefault(("discs broken off / discs", name), []).append(t[1])
            for bc in ("cs", "cv"):
                a = angular_comparison(runs, "dense", bc)
                if a:
                    for g, (frac, excess) in a.items():
                        per.setdefault((f"dense {bc.upper()} at the common work: discs broken off / discs", g), []).append(frac)
                        per.setdefault((f"dense {bc.upper()} at the common work: B - 1", g), []).append(excess)
            u = unloading(runs)
            if u:
                per.setdefault(("loose CV: floor normal end / peak, with damage", "C3"), []).append(u[0])
                per.setdefault(("loose CV: floor normal end / peak, no damage", "C3"), []).append(u[1])
        for (measure, what), xs in per.items():
            out.append((config, measure, what, len(xs), statistics.fmean(xs), min(xs), max(xs)))
    return out
