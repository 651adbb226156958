"""Damage against its no-damage twin (paper, Results A and D; Remarks 4-5).

damage_shear_drop        "a small decrease in peak shear stress ... the steady state shear stress is
                         also lower": steady shear force with damage / without, constant stress
damage_localises         "a pronounced shear zone ... when damage is included": shear-zone thickness
                         with damage / without (shear_zone.py), constant stress
loose_cv_damage_unloads  "enough of the clusters are broken in the loose constant volume test that the
                         particles reconsolidate ... the forces eventually go to zero": final / peak
                         normal force on the floor of a loose CV damage run whose twin keeps its load

Every damage run must be usable (usability.py): under constant stress its breakage above the threshold
at which damage's effect exceeds twin noise; under constant volume at least MIN_EVENTS discs broken off. The group's value is the geometric mean of the pairs' ratios (a ratio) or
the mean of the fractions.
"""

from validation.claims.claim_table import metric
from validation.claims.curves import GRAINS, STATES
from validation.claims.shear_zone import thickness


def usable_pairs(runs, thresholds, bc, states=STATES):
    """(label, damage run name, twin name) of the usable damage runs with a twin; the skipped, why."""
    pairs, skipped = [], []
    for g in GRAINS:
        for state in states:
            a, b = f"{g}_{state}_{bc}_damage", f"{g}_{state}_{bc}_nodamage"
            if a in runs and b in runs:
                if thresholds.usable(runs[a], bc):
                    pairs.append((f"{g} {state}", a, b))
                else:
                    skipped.append(f"{a}: {thresholds.reason(runs[a], bc)}")
    return pairs, skipped


def damage_shear_drop(runs, thresholds):
    pairs, skipped = usable_pairs(runs, thresholds, "cs")
    vals = [(k, runs[a].steady_mean(runs[a].shear_force()) / runs[b].steady_mean(runs[b].shear_force()), a, b) for k, a, b in pairs]
    return [metric("damage_shear_drop", "damage_shear_drop", "ratio", [v for _, v, _, _ in vals], [s for *_, a, b in vals for s in (a, b)],
                   [f"{k} {v:.3f}" for k, v, _, _ in vals], skipped, "no usable CS damage run with its twin")]


def damage_localises(runs, thresholds):
    pairs, skipped = usable_pairs(runs, thresholds, "cs")
    vals = []
    for k, a, b in pairs:
        ta, tb = thickness(runs[a]), thickness(runs[b])
        if ta and tb:
            vals.append((k, ta / tb, a, b))
        else:
            skipped.append(f"{k}: no layer profiles")
    return [metric("damage_localises", "damage_localises", "ratio", [v for _, v, _, _ in vals], [s for *_, a, b in vals for s in (a, b)],
                   [f"{k} {v:.2f}" for k, v, _, _ in vals], skipped, "no usable CS damage run with its twin")]


def end_over_peak(run):
    fn = run.floor_normal_force()
    return fn[-1] / max(fn) if max(fn) > 0 else 0.0


def loose_cv_damage_unloads(runs, thresholds, claim):
    high = claim["high"]
    values, sources, parts, skipped = [], [], [], []
    pairs, skipped = usable_pairs(runs, thresholds, "cv", states=("loose",))
    for k, a, b in pairs:
        t = end_over_peak(runs[b])
        if t <= high:
            skipped.append(f"{k}: the no-damage twin unloads as well ({t:.2f}), so the unloading is not damage's doing")
            continue
        values.append(end_over_peak(runs[a]))
        sources += [a, b]
        parts.append(f"{k} {values[-1]:.2f} (twin {t:.2f})")
    return [metric("loose_cv_damage_unloads", "loose_cv_damage_unloads", "difference", values, sources, parts, skipped,
                   "no usable loose CV damage run whose no-damage twin keeps its load")]
