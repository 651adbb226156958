"""The reproduction study's choice of a paper profile: which configurations are consistent with the
numbers the paper states, which of them reproduces the most claims, and, per claim, whether it holds
under every reading, hinges on some, or holds under none.

The paper's stated numbers (reference_data/paper_parameters.csv, sections III and IV):
  W0 = 1e7 J/m^3; 500 grains in the 15 mm width; a normal force of 33.3 N over 15 mm (2220 N/m),
  which the paper also calls 35 kPa (35 N/m over the 1 mm thickness: either reading is one stated
  number, docs/design.md section 5 item 1); "the approximate height after consolidation is also
  15 mm": accepted within the one height tolerance of the project (paper_parameters.csv
  height_tolerance, the shear report's height check too).
The size scale, Eq. 1's volume and the preparation's friction and rate are not stated: every level is
consistent with the text.

The choice: among the configurations whose seed ensembles are complete (every planned case ran),
those inconsistent with the fewest stated numbers, the one that
reproduces the most claims (scorecard.tally: one count per claim); a tie goes to the one with fewer
claims that differ, then to the earlier one (the base first), so the profile changes only for a
strict gain. Standard library only.
"""

import statistics

from validation.study import scorecard


def stated_numbers(paper):
    """The paper's stated levels of the study's factors, from shear_cases.PAPER (paper_parameters.csv)."""
    return {"W0_J_m3": paper["W0_J_m3"], "grains_per_15mm": paper["grains"],
            "load_N_per_m": (paper["normal_force_N"] / paper["width_m"], 35e3 * paper["thickness_m"]),
            "height_m": paper["height_m"], "height_tolerance": paper["height_tolerance"]}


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
        tol = stated["height_tolerance"]
        ok = abs(h - stated["height_m"]) <= tol * stated["height_m"]
        out.append(("height", ok, f"prepared bed {h * 1e3:.1f} mm (median of {len(heights)}, {min(heights) * 1e3:.1f}-{max(heights) * 1e3:.1f}; "
                                  f"stated about {stated['height_m'] * 1e3:g} mm, accepted within {tol:.0%})"))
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
    "unique_relation": "one B(W) relation for loose and dense, CS and CV",
    "damage_shear_drop": "damage lowers the steady shear force a little",
    "damage_localises": "damage makes a thinner shear zone",
    "loose_cv_damage_unloads": "loose CV with damage unloads to zero force",
    "W0_match": "W0 = 1e7 J/m^3 matches the laboratory B(W)",
}


def label(claim):
    base, _, rest = claim.partition("[")
    text = LABELS.get(base.split(":")[0], base)
    if rest:
        text += f" ({rest.rstrip(']')})"
    if base.endswith(":widened"):
        text += " (widened band)"
    return text


def fmt_interval(r):
    if r["mean"] is None:
        return ""
    if r["ci_low"] is None:
        return f" {r['mean']:.3g}"
    return f" {r['mean']:.3g} [{r['ci_low']:.3g}, {r['ci_high']:.3g}]"


def claims_table(rows, order, chosen, claims):
    """The README's table (markdown): per claim (counted once), the paper's words, its verdict at the
    chosen configuration with the seed mean and 95 % interval, the seeds, and the configurations
    where it is reproduced (a configuration whose measurement is another's runs is marked)."""
    head = chosen or order[0]
    by = {(r["claim"], r["configuration"]): r for r in rows}
    lines = [f"| the paper's claim | the paper's words | `{head}`: verdict, mean [95 % interval] | seeds | reproduced under |",
             "| --- | --- | --- | --- | --- |"]
    for claim in dict.fromkeys(r["claim"] for r in rows if r["role"] in ("claim", "invariant")):
        r = by.get((claim, head))
        cell = "-" if r is None else r["verdict"] + fmt_interval(r)
        where = [c + (f" (the runs of {by[(claim, c)]['same_runs_as']})" if by[(claim, c)]["same_runs_as"] else "")
                 for c in order if by.get((claim, c), {}).get("verdict") == "reproduced"]
        if r is not None and r["role"] == "invariant":
            where = ["an invariant (true by construction), not counted"]
        words = claims[claim]["quote"].split(" ... ")[0][:110] + ("..." if len(claims[claim]["quote"]) > 110 else "")
        lines.append(f"| {label(claim)} (`{claim}`) | \"{words}\" | {cell} | {r['seeds'] if r else 0} | {', '.join(where) or 'none'} |")
    return "\n".join(lines) + "\n"


def choose(rows, order, checks, incomplete=()):
    """(chosen configuration, [(configuration, tally, number of inconsistencies, checks)]); a
    configuration whose seed ensemble is incomplete (a planned case without outputs) is not a
    candidate: its tally is not comparable. None when every configuration is incomplete."""
    table = []
    for c in order:
        bad = sum(not k[1] for k in checks.get(c, [("height", False, "")]))
        table.append((c, scorecard.tally(rows, c), bad, checks.get(c, [])))
    candidates = [t for t in table if t[0] not in incomplete]
    if not candidates:
        return None, table
    fewest = min(t[2] for t in candidates)
    best = None
    for c, t, bad, _ in candidates:
        key = (t["reproduced"], -t["differs"])
        if bad == fewest and (best is None or key > best[1]):
            best = (c, key)
    return best[0], table


def classify(rows, order):
    """{claim: (category, reproduced in [...], differs in [...], inconclusive in [...])} over the
    counted rows: 'every reading' (reproduced wherever decided, somewhere), 'hinges' (reproduced in
    some, differs in others), 'none' (differs wherever decided), 'undecided' (nowhere decided)."""
    out = {}
    for claim in dict.fromkeys(r["claim"] for r in rows if r["role"] == "claim"):
        by = {r["configuration"]: r["verdict"] for r in rows if r["claim"] == claim}
        rep = [c for c in order if by.get(c) == "reproduced"]
        dif = [c for c in order if by.get(c) == "differs"]
        inc = [c for c in order if by.get(c) == "inconclusive"]
        category = "every reading" if rep and not dif else "hinges" if rep else "none" if dif else "undecided"
        out[claim] = (category, rep, dif, inc)
    return out
