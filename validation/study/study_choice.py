"""The reproduction study's choice of a paper profile (issue 17 item 6): which configurations are
consistent with the numbers the paper states, which of them reproduces the most claims, and, per
claim, whether it holds under every reading, hinges on some, or holds under none.

The paper's stated numbers (reference_data/paper_parameters.csv, section IV and III):
  W0 = 1e7 J/m^3; 500 grains in the 15 mm width; a normal force of 33.3 N over 15 mm (2220 N/m),
  which the paper also calls 35 kPa (35 N/m over the 1 mm thickness: either reading is one stated
  number, docs/design.md section 5 item 1); "the approximate height after consolidation is also
  15 mm": accepted within HEIGHT_TOLERANCE, since the paper says "approximate".
The size scale, the preparation's friction and rate are not stated: every level is consistent.

Standard library only.
"""

import statistics

HEIGHT_TOLERANCE = 0.25   # "approximate": a quarter of the stated 15 mm either way


def stated_numbers(paper):
    """The paper's stated levels of the study's factors, from make_scenes.PAPER."""
    return {"W0_J_m3": paper["W0_J_m3"], "grains_per_15mm": paper["grains"],
            "load_N_per_m": (paper["normal_force_N"] / paper["width_m"], 35e3 * paper["thickness_m"]),
            "height_m": paper["height_m"]}


def consistency(levels, heights, stated):
    """[(what, ok, text)] of one configuration: its factor levels and the measured height of its
    prepared samples (heights: top boundary y in m, one per sample, loose and dense; may be empty)."""
    out = [("W0", levels["W0_J_m3"] == stated["W0_J_m3"], f"W0 = {levels['W0_J_m3']:g} J/m^3 (stated {stated['W0_J_m3']:g})"),
           ("grains", levels["grains_per_15mm"] == stated["grains_per_15mm"],
            f"{levels['grains_per_15mm']} grains per 15 mm (stated {stated['grains_per_15mm']:g})"),
           ("load", any(abs(levels["load_N_per_m"] - v) <= 1e-6 * v for v in stated["load_N_per_m"]),
            f"load {levels['load_N_per_m']:g} N/m (stated 33.3 N per 15 mm = {stated['load_N_per_m'][0]:g} N/m, or '35 kPa' = {stated['load_N_per_m'][1]:g} N/m)")]
    if heights:
        h = statistics.median(heights)
        ok = abs(h - stated["height_m"]) <= HEIGHT_TOLERANCE * stated["height_m"]
        out.append(("height", ok, f"prepared bed {h * 1e3:.1f} mm (median of {len(heights)}, {min(heights) * 1e3:.1f}-{max(heights) * 1e3:.1f}; "
                                  f"stated about {stated['height_m'] * 1e3:g} mm, accepted within {HEIGHT_TOLERANCE:.0%})"))
    else:
        out.append(("height", False, "no prepared sample measured: the height is unknown"))
    return out


# the paper's claims in a few words (reference_data/paper_claims.csv has the quotes and bands)
LABELS = {
    "cv_cs_peak_ratio_nodamage": "CV/CS peak force ratio without damage: nearly an order of magnitude",
    "cv_cs_peak_ratio_damage": "CV/CS peak force ratio with damage: 3 to 4",
    "lab_cv_cs_ratio": "with damage, CV/CS within the laboratory range 2-5",
    "breakage_monotone": "breakage never decreases",
    "breakage_concave": "breakage grows at a decreasing rate",
    "angular_breaks_more": "the angular C5A breaks more than C3 and C4 at equal work",
    "unique_relation_scatter": "one B(W) relation for loose and dense, CS and CV",
    "damage_shear_drop": "damage lowers the steady shear force a little",
    "damage_localises": "damage makes a thinner shear zone",
    "loose_cv_damage_unloads": "loose CV with damage unloads to zero force",
    "W0_match": "W0 = 1e7 J/m^3 matches the laboratory B(W)",
}


def label(claim):
    base, _, state = claim.partition("[")
    return LABELS.get(base, base) + (f" ({state.rstrip(']')} samples)" if state else "")


def claims_table(rows, order, chosen):
    """The README's table (markdown): per claim, its verdict in the chosen configuration and where it
    is reproduced."""
    by = {(r["claim"], r["configuration"]): r for r in rows}
    head = chosen or order[0]
    lines = [f"| the paper's claim | `{head}` (seed mean [range]) | reproduced under |", "| --- | --- | --- |"]
    for claim in dict.fromkeys(r["claim"] for r in rows):
        r = by.get((claim, head))
        if r is None:
            cell = "-"
        else:
            nums = "" if r["mean"] is None else f" {r['mean']:.3g} [{r['low']:.3g}, {r['high']:.3g}]"
            cell = r["verdict"] + nums
        where = [c for c in order if by.get((claim, c), {}).get("verdict") == "reproduced"]
        lines.append(f"| {label(claim)} (`{claim}`) | {cell} | {', '.join(where) or 'none'} |")
    return "\n".join(lines) + "\n"


def tally(rows, configuration):
    verdicts = [r["verdict"] for r in rows if r["configuration"] == configuration]
    return {v: verdicts.count(v) for v in ("reproduced", "differs", "not tested")}


def choose(rows, order, checks):
    """(chosen configuration or None, [(configuration, tally, consistent, checks)]) : the consistent
    configuration with the most reproduced claims; a tie goes to the earlier one in `order` (the base
    first), so the profile changes only for a strict gain."""
    table = []
    for c in order:
        ok = all(k[1] for k in checks.get(c, [("height", False, "")]))
        table.append((c, tally(rows, c), ok, checks.get(c, [])))
    best = None
    for c, t, ok, _ in table:
        if ok and (best is None or t["reproduced"] > best[1]["reproduced"]):
            best = (c, t)
    return (best[0] if best else None), table


def classify(rows, order):
    """{claim: (category, reproduced in [...], differs in [...], not tested in [...])}: category
    'every reading' (reproduced wherever tested, at least one configuration), 'hinges' (reproduced in
    some, differs in others), 'none' (tested somewhere, reproduced nowhere), 'untested' (nowhere)."""
    out = {}
    for claim in dict.fromkeys(r["claim"] for r in rows):
        by = {r["configuration"]: r["verdict"] for r in rows if r["claim"] == claim}
        rep = [c for c in order if by.get(c) == "reproduced"]
        dif = [c for c in order if by.get(c) == "differs"]
        unt = [c for c in order if by.get(c) == "not tested"]
        category = ("every reading" if rep and not dif else "hinges" if rep else "none" if dif else "untested")
        out[claim] = (category, rep, dif, unt)
    return out
