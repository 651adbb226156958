"""The paper's claims measured on a set of shear runs (issue 17 item 1: honest metrics).

Each claim of reference_data/paper_claims.csv becomes one metric computed here from the runs of one
campaign (or one configuration and sample seed of the study), with the number of runs behind it, and a
verdict: `reproduced` (inside the claim's band), `differs` (outside), `not tested` (the runs cannot
test it: a damage claim whose damage runs broke nothing or equal their no-damage twins, a missing
case, data the text does not give). The CV/CS ratios are also given per initial state, as the paper's
figures show them: ids `<claim>[dense]`, `<claim>[loose]`.

`runs` maps role names `<grain>_<state>_<bc>_<damage>` (C3_dense_cs_damage, ...) to runs with the
public methods of shear_metrics.Run. Definitions:

  B(W)        breakage factor (paper D50, Eq. 4-5) against the Eq. 2 sliding work per unit area W
  usable damage run   a damage run that broke something (final B > 1) and whose shear and normal
              force series differ from its no-damage twin's (when the twin is there)
  at equal W  B of two runs compared at common W: linear interpolation on the W of the other run
  late rate ratio     of a damage run reaching W_end: (B(W_end) - B(3/4 W_end)) / (B(3/4 W_end) -
              B(1/2 W_end)), the local rate dB/dW over the last quarter of the work over that of the
              quarter before; < 1 = a decreasing rate (the threshold onset, always convex, is left out)
  W scatter   for the damage runs of one type (loose/dense x CS/CV): the work W each needs to reach
              B - 1 = f x the smallest final B - 1 among them, f = 1/4, 1/2, 3/4, 1; coefficient of
              variation of those W (W is far from zero, unlike B - 1), mean over the four levels
  shear zone  from the final layer profile: the profile runs from the floor (y = 0, displacement S)
              through the 10 layers' mean displacements to the glued top (displacement 0); of its 11
              intervals, the fewest that carry 80 % of the displacement change S, taken largest
              first; their summed height over the bed height is the shear-zone thickness (1 = no
              localisation, small = a thin band)
Standard library only.
"""

import csv
import math
import statistics
from dataclasses import dataclass
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]
CLAIMS = REPO / "reference_data" / "paper_claims.csv"
GRAINS = ["C3", "C4", "C5A", "CMIX"]
STATES = ("loose", "dense")
BCS = ("cs", "cv")
VERDICTS = ("reproduced", "differs", "not tested")


def load_claims(path=CLAIMS):
    with open(path) as f:
        rows = list(csv.DictReader(line for line in f if not line.startswith("#")))
    return {r["id"]: r for r in rows}


@dataclass
class Metric:
    id: str             # the claim id, or "<claim>[dense]" / "<claim>[loose]"
    claim: str          # the claim id of paper_claims.csv
    value: object       # float, or None when not tested
    runs: int           # the number of runs behind the value
    notes: str = ""
    untested: str = ""  # why the claim could not be tested ("" when it was)

    @property
    def tested(self):
        return not self.untested and self.value is not None and not math.isnan(self.value)


def verdict(metric, claim):
    """reproduced inside [low, high], differs outside, not tested without a value."""
    if not metric.tested:
        return "not tested"
    return "reproduced" if float(claim["low"]) <= metric.value <= float(claim["high"]) else "differs"


# --- helpers on runs
def curve(run):
    return run.column("sliding_work_per_area_J_m2"), run.column("breakage_factor_paper_d50")


def final_breakage(run):
    return run.column("breakage_factor_paper_d50")[-1] if run.has("breakage_factor_paper_d50") else 1.0


def role(grain, state, bc, damage):
    """The key of one case of the paper's matrix in a `runs` dict (grain, state, bc, damage: bool),
    built from its factors; a key is never parsed back into them."""
    return f"{grain}_{state}_{bc}_{'damage' if damage else 'nodamage'}"


# each damage case of the matrix -> its no-damage twin
TWINS = {role(g, s, b, True): role(g, s, b, False) for g in GRAINS for s in STATES for b in BCS}


def twin_of(name):
    return TWINS.get(name)


def damage_problem(runs, name):
    """Why the damage run `name` cannot test a damage claim ("" if it can)."""
    run = runs[name]
    if not final_breakage(run) > 1.0:
        return f"{name} broke nothing"
    twin = runs.get(twin_of(name))
    if twin and twin.shear_force() == run.shear_force() and twin.floor_normal_force() == run.floor_normal_force():
        return f"{name} equals its no-damage twin"
    return ""


def interp(xs, ys, x):
    if x <= xs[0]:
        return ys[0]
    for k in range(1, len(xs)):
        if xs[k] >= x:
            x0, x1 = xs[k - 1], xs[k]
            return ys[k] if x1 == x0 else ys[k - 1] + (ys[k] - ys[k - 1]) * (x - x0) / (x1 - x0)
    return ys[-1]


def work_to_reach(w, b, level):
    """The first W at which B - 1 reaches `level` (linear between rows), None if never."""
    for k, bk in enumerate(b):
        if bk - 1 >= level:
            if k == 0:
                return w[0]
            b0, b1 = b[k - 1] - 1, bk - 1
            return w[k - 1] + (w[k] - w[k - 1]) * (level - b0) / (b1 - b0) if b1 > b0 else w[k]
    return None


def late_rate_ratio(w, b):
    """dB/dW over the last quarter of the work over that of the quarter before; None unless B grew in
    both quarters: a run whose breakage stopped (ratio 0) or only began (ratio inf) in the last half
    measures its onset or a lull between a few breaks, not how the rate changes."""
    end = w[-1]
    if not end > 0:
        return None
    b2, b3, b4 = (interp(w, b, end * f) for f in (0.5, 0.75, 1.0))
    early, late = b3 - b2, b4 - b3
    if not (early > 0 and late > 0):
        return None
    return late / early


def shear_zone(run):
    """(thickness fraction, index of the intervals in the zone, layer of peak |rotation|)."""
    layers = run.layers
    if not layers:
        return None
    S = run.shear_displacement()[-1]
    y = [0.0] + [0.5 * (r["y_low_m"] + r["y_high_m"]) for r in layers] + [layers[-1]["y_high_m"]]
    dx = [S] + [r["mean_dx_m"] for r in layers] + [0.0]
    steps = [(abs(dx[k] - dx[k + 1]), y[k + 1] - y[k], k) for k in range(len(dx) - 1)]
    total = sum(s[0] for s in steps)
    if total <= 0:
        return None
    zone, carried, thick = [], 0.0, 0.0
    for change, height, k in sorted(steps, reverse=True):
        if carried >= 0.8 * total:
            break
        zone.append(k)
        carried += change
        thick += height
    peak_rot = max(range(len(layers)), key=lambda k: abs(layers[k]["mean_rotation_rad"]))
    return thick / y[-1], sorted(zone), peak_rot


def _median(values):
    return statistics.median(values) if values else None


def _notes(parts, skipped):
    text = ", ".join(parts)
    if skipped:
        text += ("; " if text else "") + "left out: " + "; ".join(skipped)
    return text


def _metric(mid, claim, values, runs, parts, skipped, empty_reason):
    value = _median(values)
    return Metric(mid, claim, value, runs if value is not None else 0, _notes(parts, skipped),
                  "" if value is not None else (empty_reason + (" (" + "; ".join(skipped) + ")" if skipped else "")))


# --- the claims
def breakage_monotone(runs, damage):
    used = [n for n in damage if final_breakage(runs[n]) > 1.0]
    drops = [max([0.0] + [b0 - b1 for b0, b1 in zip(curve(runs[n])[1], curve(runs[n])[1][1:])]) for n in used]
    return Metric("breakage_monotone", "breakage_monotone", max(drops) if drops else None, len(used),
                  f"{len(used)} damage runs that broke", "" if used else "no damage run broke anything")


def breakage_concave(runs, usable):
    parts, skipped, values = [], [], []
    for n in usable:
        r = late_rate_ratio(*curve(runs[n]))
        if r is None:
            skipped.append(f"{n}: B did not grow in both of the last two quarters of its work")
        else:
            values.append(r)
            parts.append(f"{n} {r:.2f}")
    return _metric("breakage_concave", "breakage_concave", values, len(values), parts, skipped, "no damage run that broke")


def angular_breaks_more(runs, damage):
    parts, skipped, values, count = [], [], [], 0
    for state in STATES:
        for bc in BCS:
            names = [f"{g}_{state}_{bc}_damage" for g in ("C3", "C4", "C5A")]
            if not all(n in damage for n in names):
                continue
            if not any(final_breakage(runs[n]) > 1.0 for n in names):
                skipped.append(f"{state} {bc}: none of C3, C4, C5A broke")
                continue
            cs = [curve(runs[n]) for n in names]
            lo = min(next((w for w, b in zip(*c) if b > 1), math.inf) for c in cs)
            hi = min(c[0][-1] for c in cs)
            if not hi > lo:
                skipped.append(f"{state} {bc}: no common work range after the first break")
                continue
            pts = [lo + (hi - lo) * (k + 0.5) / 20 for k in range(20)]
            d = statistics.fmean(interp(*cs[2], w) - max(interp(*cs[0], w), interp(*cs[1], w)) for w in pts)
            values.append(d)
            count += 3
            parts.append(f"{state} {bc} {d:+.4f}")
    return _metric("angular_breaks_more", "angular_breaks_more", values, count, parts, skipped,
                   "no state and boundary condition with C3, C4 and C5A damage runs")


def unique_relation_scatter(runs, usable):
    parts, skipped, values, count = [], [], [], 0
    for g in GRAINS:
        names = [f"{g}_{s}_{b}_damage" for s in STATES for b in BCS]
        used = [n for n in names if n in usable]
        if len(used) < 2:
            if used:
                skipped.append(f"{g}: only {len(used)} usable damage run")
            continue
        cs = [curve(runs[n]) for n in used]
        top = min(c[1][-1] - 1 for c in cs)
        cvs = []
        for f in (0.25, 0.5, 0.75, 1.0):
            ws = [work_to_reach(w, b, f * top) for w, b in cs]
            m = statistics.fmean(ws)
            if m > 0:
                cvs.append(statistics.pstdev(ws) / m)
        if cvs:
            values.append(statistics.fmean(cvs))
            count += len(used)
            parts.append(f"{g} {values[-1]:.2f} ({len(used)} runs)")
    return _metric("unique_relation_scatter", "unique_relation_scatter", values, count, parts, skipped,
                   "no grain type with two usable damage runs")


def cv_cs_ratios(runs, dmg, usable):
    """Peak shear force CV / CS per (grain, state): pooled, dense, loose metrics."""
    claim = f"cv_cs_peak_ratio_{dmg}"
    per = {s: [] for s in STATES}
    parts, skipped = {s: [] for s in STATES}, {s: [] for s in STATES}
    for g in ["Single"] + GRAINS:
        for state in STATES:
            a, b = f"{g}_{state}_cv_{dmg}", f"{g}_{state}_cs_{dmg}"
            if a not in runs or b not in runs:
                continue
            if dmg == "damage" and (a not in usable or b not in usable):
                skipped[state].append(f"{g} {state}: " + " and ".join(damage_problem(runs, n) for n in (a, b) if n not in usable))
                continue
            ra, rb = runs[a], runs[b]
            s, n = ra.peak_shear_force() / rb.peak_shear_force(), ra.peak_normal_force() / rb.peak_normal_force()
            per[state].append(s)
            parts[state].append(f"{g} {state} {s:.1f} (normal {n:.1f})")
    why = "no CV/CS pair" + (" of usable damage runs" if dmg == "damage" else "")
    pooled = per["loose"] + per["dense"]
    out = [_metric(claim, claim, pooled, 2 * len(pooled), parts["loose"] + parts["dense"], skipped["loose"] + skipped["dense"], why)]
    for state in ("dense", "loose"):
        out.append(_metric(f"{claim}[{state}]", claim, per[state], 2 * len(per[state]), parts[state], skipped[state], why))
    return out


def damage_pairs(runs, usable, bc, states=STATES):
    """(label, damage run, its no-damage twin) for the usable damage runs with a twin."""
    pairs, skipped = [], []
    for g in GRAINS:
        for state in states:
            a, b = f"{g}_{state}_{bc}_damage", f"{g}_{state}_{bc}_nodamage"
            if a in runs and b in runs:
                if a in usable:
                    pairs.append((f"{g} {state}", runs[a], runs[b]))
                else:
                    skipped.append(damage_problem(runs, a))
    return pairs, skipped


def damage_shear_drop(runs, usable):
    pairs, skipped = damage_pairs(runs, usable, "cs")
    vals = [(k, a.steady_mean(a.shear_force()) / b.steady_mean(b.shear_force())) for k, a, b in pairs]
    return _metric("damage_shear_drop", "damage_shear_drop", [v for _, v in vals], 2 * len(vals),
                   [f"{k} {v:.3f}" for k, v in vals], skipped, "no usable CS damage run with its twin")


def damage_localises(runs, usable):
    pairs, skipped = damage_pairs(runs, usable, "cs")
    vals = []
    for k, a, b in pairs:
        za, zb = shear_zone(a), shear_zone(b)
        if za and zb:
            vals.append((k, za[0] / zb[0]))
        else:
            skipped.append(f"{k}: no layer profile")
    return _metric("damage_localises", "damage_localises", [v for _, v in vals], 2 * len(vals),
                   [f"{k} {v:.2f}" for k, v in vals], skipped, "no usable CS damage run with its twin")


def loose_cv_damage_unloads(runs, usable, claim):
    """final / peak normal force of the loose CV damage runs whose no-damage twin keeps its load."""
    high = float(claim["high"])
    parts, skipped, values, count = [], [], [], 0
    for g in GRAINS:
        name = f"{g}_loose_cv_damage"
        if name not in runs:
            continue
        if name not in usable:
            skipped.append(damage_problem(runs, name))
            continue
        fn = runs[name].floor_normal_force()
        ratio = fn[-1] / max(fn) if max(fn) > 0 else 0.0
        twin = runs.get(twin_of(name))
        if twin:
            tn = twin.floor_normal_force()
            t = tn[-1] / max(tn) if max(tn) > 0 else 0.0
            if t <= high:
                skipped.append(f"{g}: the no-damage twin unloads as well ({t:.2f}), so the unloading is not damage's doing")
                continue
        values.append(ratio)
        count += 2 if twin else 1
        parts.append(f"{g} {ratio:.2f}")
    return _metric("loose_cv_damage_unloads", "loose_cv_damage_unloads", values, count, parts, skipped,
                   "no usable loose CV damage run whose no-damage twin keeps its load")


def evaluate(runs, claims=None):
    """Every claim's metric (and the per-state CV/CS ratios) on `runs` (role name -> run)."""
    claims = claims or load_claims()
    damage = sorted(n for n in TWINS if n in runs)
    usable = [n for n in damage if not damage_problem(runs, n)]
    ratios_nd = cv_cs_ratios(runs, "nodamage", usable)
    ratios_d = cv_cs_ratios(runs, "damage", usable)
    lab = Metric("lab_cv_cs_ratio", "lab_cv_cs_ratio", ratios_d[0].value, ratios_d[0].runs,
                 "the DEM ratio with damage (pooled) against the laboratory's 2-5: " + ratios_d[0].notes, ratios_d[0].untested)
    metrics = ratios_nd + ratios_d + [lab, breakage_monotone(runs, damage), breakage_concave(runs, usable),
                                      angular_breaks_more(runs, damage), unique_relation_scatter(runs, usable),
                                      damage_shear_drop(runs, usable), damage_localises(runs, usable),
                                      loose_cv_damage_unloads(runs, usable, claims["loose_cv_damage_unloads"]),
                                      Metric("W0_match", "W0_match", None, 0, "",
                                             "the laboratory breakage data (Zeghal, Hoteit) are not in the paper's text")]
    missing = set(claims) - {m.claim for m in metrics}
    if missing:
        raise KeyError(f"{CLAIMS}: claims without a metric in paper_comparisons.py: {sorted(missing)}")
    return metrics


def compare(ck, runs):
    """The claims as checks of the report (verdict reproduced / differs / not tested), plus the shear
    zones, peak rotations and dilations as information."""
    claims = load_claims()
    for m in evaluate(runs, claims):
        c = claims[m.claim]
        low, high = float(c["low"]), float(c["high"])
        cid = m.id.replace("[", "_").replace("]", "")
        title = c["metric"] + (f" ({m.id.split('[')[1][:-1]} samples only)" if "[" in m.id else "")
        rs = f"paper {c['paper_section']}: \"{c['quote']}\" (reference_data/paper_claims.csv)"
        notes = f"{m.runs} runs" + (f"; {m.notes}" if m.notes else "")
        v = verdict(m, c)
        if v == "not tested":
            row = ck.info(f"paper.{cid}", "value", title, float("nan"), "-", notes + f"; not tested: {m.untested or 'no value'}")
        elif math.isinf(high):
            row = ck.at_least(f"paper.{cid}", "value", title, m.value, low, "-", rs, c["why"], notes)
        else:
            row = ck.band(f"paper.{cid}", "value", title, m.value, low, high, "-", rs, c["why"], notes)
        row["verdict"], row["pass"] = v, v == "reproduced"
    rows = []
    # every shear run: the paper's matrix (by role) and a campaign's variants (by their scene's factors)
    matrix = {role(g, st, b, d) for g in ["Single"] + GRAINS for st in STATES for b in BCS for d in (False, True)}
    for n, r in runs.items():
        if n in matrix or (getattr(r, "factors", None) or {}).get("role") == "shear":
            z = shear_zone(r)
            if z:
                rows.append((n, z))
                ck.info(n, "shear_zone", f"{n}: shear-zone thickness / bed height (80 % of the displacement change)", z[0], "-",
                        f"intervals {z[1]} (0 = floor to layer 0); peak rotation in layer {z[2]}"
                        + (" (inside the zone)" if z[2] in z[1] or z[2] + 1 in z[1] else " (outside the zone)"))
    inside = [n for n, z in rows if z[2] in z[1] or z[2] + 1 in z[1]]
    if rows:
        ck.info("paper.peak_rotation_in_zone", "value", "runs whose layer of peak rotation borders the shear zone (paper: 'the layer of peak rotation sits at the shear zone')",
                len(inside) / len(rows), "fraction", f"{len(inside)} of {len(rows)} runs")
    for g in ("C5A", "CMIX"):
        a, b = runs.get(f"{g}_loose_cs_damage"), runs.get(f"{g}_loose_cs_nodamage")
        if a and b:
            ck.info(f"paper.dilation_{g}_loose", "value", f"{g} loose CS: final dilation with damage minus without (paper: less dilation with damage)",
                    a.dilation()[-1] - b.dilation()[-1], "m", "negative = less dilation with damage, as the paper reports"
                    + ("" if final_breakage(a) > 1.0 else f"; not tested: {g}_loose_cs_damage broke nothing"))
