#!/usr/bin/env python3
"""Writes the scenes of the speed/accuracy trade study (campaign `trade-study`).

    python3 -m validation.trade.make_trade_scenes            rewrite validation/shear/scenes/trade-study/
    python3 -m validation.trade.make_trade_scenes --check    exit 1 if a committed scene differs
    python3 -m validation.trade.make_trade_scenes --cost     the campaign's estimated CPU time

    (from the repository root, or with it on PYTHONPATH: docs/architecture.md "Outside the solver")

Paired seed ensembles of one-knob-at-a-time variants of the quick profile's C5A dense shear cases
(validation/shear/make_scenes.py, profile `quick`). Every knob setting runs on the same 10 seeds
(STUDY.seeds; 10, not 5: with 5 the 95 % interval of a paired shift is 1.24 sd of the differences
wide on each side, with 10 it is 0.72, so a chaotic measure can pass the verdict's 0.5 seed spread);
seed k of every setting starts from the same prepared sample prep_n80_s<k>_dense (paired), except the
number of grains, which makes another sample (unpaired: its seeds are independent draws).

Families (the case a knob is varied on):
    cs     constant stress, no damage: knobs dt, velocity, mass, grains
    cv     constant volume, damage W0 = 1e7 J/m^3 (the quick profile's case; the constant-stress
           damage case breaks nothing, B = 1; this one breaks from about 0.6 mm of the 2 mm of shear
           on, measured: 82 discs, final B 1.105, seed 19 at dt 0.1): knobs dt, declustering
    short120, short1200   the cs centre for 120 (1200) x dt_crit only, at steps dt_s that divide that
           time exactly: the distance between the final states of two steps is the step's own error.
           Measured on seed 19 (main at 2e4a154): after 120 dt_crit it grows with the step, 4.2e-8,
           1.2e-7, 2.8e-7, 4.6e-7, 6.6e-7 grain diameters at 0.05 .. 0.4 against 0.02 (order ~1.2);
           after 1200 dt_crit the chaos has taken over (3.6e-6, 5.0e-6, 6.9e-5, 3.9e-5, 3.8e-5) (knob dt)
Knobs (the reference setting first, the centre of the others marked *):
    dt            step / dt_crit: 0.02, 0.05, 0.1*, 0.2, 0.3, 0.4 (0.4 is about the stability limit
                  of a dense bonded packing, docs/scene_reference.md "Time step")
    velocity      shear velocity / 0.1 m/s: 0.25, 0.5, 1*, 2, 4 (inertial number ~1e-4 at 1)
    mass          density x 1*, 3, 10, 30, 100, gravity / the factor (the weight unchanged: inertia only;
                  the platen's mass scaled too)
    grains        160, 80*, 40 grains, width x sqrt(N / 80) (the bed keeps its shape, the load its stress)
    declustering  "table"*, "rigidity"
Revised from the one-run-per-setting study: dt 0.6 and 0.8 are gone (above the dense packing's
stability limit they blow up, so they have no ensemble); the velocity is a factor of the centre's, so
the centre run is shared, and the slowest is 1/4 (I = 1e-5, 1/10, would cost 10x the centre per seed);
the seed is no knob any more (every setting has its seeds). The step of a preset of
solver/scene/step_presets.hpp is not written as `preset = ...`: the study measures the fractions,
trade_presets.py derives the presets from the results.

Each scene's factors are in its [case] table (validation/cases.py; dem2d copies it into the run
folder's scene.toml): family, seed, sample (the prepared sample it starts from: equal samples =
paired), the knob values and the knobs it is a setting of (`member_of`; the centre is a setting of
every knob of its family). trade_cases.py reads them from the run folder, never from a file name.
Standard library only.
"""

import argparse
import json
import math
import sys
from dataclasses import dataclass, field
from pathlib import Path

from validation.cases import SCENES, write_campaign
from validation.shear import make_scenes as ms
from workflow import costs as wcosts

HERE = Path(__file__).resolve().parent
GENERATOR = "validation/trade/make_trade_scenes.py"
GRAIN = "C5A"
CENTRE = {"dt": 0.1, "velocity": 1.0, "mass": 1.0, "grains": 80, "declustering": "table"}
# dt_crit of the quick C5A shear scenes, `dem2d check validation/shear/scenes/quick/C5A_dense_cv_damage.toml`
# (2.42558e-07 s, the lightest disc's contact; main at 2e4a154). Only the short runs use it, to give
# steps dt_s that divide their duration; their dt / dt_crit is read back from summary.json.
DT_CRIT_S = 2.42558e-07


@dataclass
class Design:
    """What a trade-study campaign runs: its seeds, knobs (settings, the reference first), families."""
    campaign: str
    seeds: list
    knobs: dict
    family_knobs: dict
    base: dict                       # the profile of the centre (make_scenes.PROFILES entry)
    short_dt_crit: dict = field(default_factory=dict)   # short family: its duration in dt_crit
    centre: dict = field(default_factory=lambda: dict(CENTRE))

    @property
    def folder(self):
        return SCENES / self.campaign


STUDY = Design(
    campaign="trade-study",
    seeds=[19, 29, 31, 37, 41, 43, 47, 53, 59, 61],
    knobs={"dt": [0.02, 0.05, 0.1, 0.2, 0.3, 0.4], "velocity": [0.25, 0.5, 1.0, 2.0, 4.0],
           "mass": [1.0, 3.0, 10.0, 30.0, 100.0], "grains": [160, 80, 40], "declustering": ["table", "rigidity"]},
    family_knobs={"cs": ["dt", "velocity", "mass", "grains"], "cv": ["dt", "declustering"],
                  "short120": ["dt"], "short1200": ["dt"]},
    base=ms.PROFILES["quick"],
    short_dt_crit={"short120": 120, "short1200": 1200},  # divisible by 1 / every dt fraction
)
# the end-to-end test's campaign (tests/trade/test_trade_toy.py): seconds of CPU in all
TOY = Design(
    campaign="trade-toy", seeds=[3, 5, 7], knobs={"dt": [0.05, 0.1, 0.2], "grains": [16, 8], "velocity": [1.0, 2.0]},
    family_knobs={"cs": ["dt", "grains", "velocity"], "short120": ["dt"]},
    base={"width_m": 0.003, "grains": 8, "shear_displacement_m": 5e-5, "region_top_m": 0.006},
    short_dt_crit={"short120": 120}, centre=dict(CENTRE, grains=8),
)


def profile_for(grains, base=STUDY.base):
    """The base profile with `grains` grains; width, teeth and sample region scaled by sqrt(N / N_base)."""
    s = math.sqrt(grains / base["grains"])
    return {"width_m": base["width_m"] * s, "grains": grains,
            "shear_displacement_m": base["shear_displacement_m"], "region_top_m": base["region_top_m"] * s}


def grain_diameter():
    """Mean grain size d: the diameter of a disc of the grain's area (every type has the area of one
    Single disc of radius 0.15 mm x size_scale, docs/design.md section 3.2)."""
    return 2 * 0.15e-3 * ms.COMMON["size_scale"]


def nominal_height(p):
    """Bed height before measuring: the paper's 15 mm for 500 grains in 15 mm, scaled by grains / width."""
    return 0.015 * (p["grains"] / 500) * (0.015 / p["width_m"])


def normal_stress(p):
    return ms.platen_force(p) / (p["width_m"] * ms.COMMON["thickness_m"])


def inertial_number(velocity, height, d, stress, density):
    """I = gamma_dot d sqrt(rho / p), gamma_dot = v / h (GDR MiDi 2004)."""
    return velocity / height * d * math.sqrt(density / stress)


def velocity_m_s(factor):
    return ms.COMMON["shear_velocity_m_s"] * factor


def prep_name(grains, seed, state):
    return f"prep_n{grains}_s{seed}_{state}"


def _retitle(case, design, what):
    case.scene.comment[0:0] = [f"Trade study: {what} (campaign {design.campaign}, from make_scenes.py's quick profile)"]
    return case


def preparations(design, grains, seed):
    """The loose and dense samples of `grains` grains and this seed (every setting of a knob but the
    grain count starts from the same dense sample: paired)."""
    p = profile_for(grains, design.base)
    loose, dense = prep_name(grains, seed, "loose"), prep_name(grains, seed, "dense")
    what = f"preparation of {grains} {GRAIN} grains, seed {seed}"
    return [_retitle(ms.preparation_case(design.campaign, p, GRAIN, "loose", name=loose, seed=seed), design, what + ", loose"),
            _retitle(ms.preparation_case(design.campaign, p, GRAIN, "dense", name=dense, loose=loose), design, what + ", dense")]


def fmt(v):
    return f"{v:g}".replace(".", "p")


def case_name(design, family, knobs, seed):
    changed = [f"{k}{fmt(v) if isinstance(v, float) else v}" for k, v in knobs.items() if v != design.centre[k]]
    return f"{family}_{'_'.join(changed) or 'centre'}_s{seed}"


def shear_case(design, family, knobs, seed, name, member_of):
    p = profile_for(knobs["grains"], design.base)
    bc, damage = ("cv", "damage") if family == "cv" else ("cs", "nodamage")
    more = {"shear_velocity_m_s": velocity_m_s(knobs["velocity"]), "dt_fraction": knobs["dt"], "mass_scale": knobs["mass"],
            "declustering": knobs["declustering"]}
    short = design.short_dt_crit.get(family)
    if short:
        # steps dt_s that divide the duration exactly: n - 0.5 steps of duration, so ceil gives n steps
        n = round(short / knobs["dt"])
        more["dt_s"] = short * DT_CRIT_S / n
        more["duration_s"] = (n - 0.5) * more["dt_s"]
    case = ms.shear_case(design.campaign, p, GRAIN, "dense", bc, damage, name=name, prep=prep_name(knobs["grains"], seed, "dense"), **more)
    case.factors = {"family": family, "bc": bc, "damage": damage == "damage", "duration_dt_crit": short,
                    "seed": seed, "sample": prep_name(knobs["grains"], seed, "dense"), "knobs": knobs,
                    "width_m": p["width_m"], "load_N": ms.platen_force({**p, "load_N_per_m": None}),
                    "member_of": member_of, "reference": {k: design.knobs[k][0] for k in member_of}}
    if short:
        what = f"C5A dense constant stress, no damage, the first {short} dt_crit only"
    else:
        what = {"cs": "C5A dense constant stress, no damage", "cv": "C5A dense constant volume, damage W0 = 1e7 J/m^3"}[family]
    changed = ", ".join(f"{k} {v:g}" if isinstance(v, float) else f"{k} {v}" for k, v in knobs.items() if v != design.centre[k])
    return _retitle(case, design, f"{what}; seed {seed}; knobs changed: {changed or 'none (the centre)'}")


def shear_cases(design=STUDY):
    """{name: (family, knobs, seed, member_of)} of every shear case; the centre is one case per
    (family, seed), a setting of each knob of its family."""
    cases = {}
    for family, knobs in design.family_knobs.items():
        for seed in design.seeds:
            for knob in knobs:
                for value in design.knobs[knob]:
                    k = dict(design.centre, **{knob: value})
                    name = case_name(design, family, k, seed)
                    cases.setdefault(name, (family, k, seed, []))[3].append(knob)
    return cases


def campaign_cases(design=STUDY):
    """The campaign as a list of cases (validation/cases.py)."""
    out = []
    grains = sorted({design.centre["grains"], *design.knobs.get("grains", [])})
    for seed in design.seeds:
        for n in grains:
            out += preparations(design, n, seed)
    for name, (family, knobs, seed, member_of) in shear_cases(design).items():
        out.append(shear_case(design, family, knobs, seed, name, member_of))
    return out


def estimated_cpu_s(design=STUDY, table=None):
    """{name: CPU s} from workflow/costs.json's quick cases, scaled by discs x steps: a shear case by
    (grains / 80) x (duration / (dt x sqrt(mass))) against the quick case of its family at dt 0.1
    (dt_crit ~ sqrt(m / k): mass scaling x m lengthens the step by sqrt(m)); a preparation by grains / 80
    (it stops at rest, the steps are not known before)."""
    table = table or wcosts.load()
    quick = lambda case: wcosts.cost(table, "quick", case)["cpu_s"]  # noqa: E731
    q = ms.PROFILES["quick"]
    steps_quick = q["shear_displacement_m"] / ms.COMMON["shear_velocity_m_s"] / (ms.COMMON["shear_dt_fraction"] * DT_CRIT_S)  # the quick campaign's cost basis
    out = {}
    for seed in design.seeds:
        for n in sorted({design.centre["grains"], *design.knobs.get("grains", [])}):
            for state in ("loose", "dense"):
                out[prep_name(n, seed, state)] = quick(f"{GRAIN}_{state}") * n / q["grains"]
    for name, (family, k, seed, _) in shear_cases(design).items():
        ref = quick(f"{GRAIN}_dense_cv_damage" if family == "cv" else f"{GRAIN}_dense_cs_nodamage")
        if family in design.short_dt_crit:
            steps = round(design.short_dt_crit[family] / k["dt"])
        else:
            steps = design.base["shear_displacement_m"] / velocity_m_s(k["velocity"]) / (k["dt"] * DT_CRIT_S * math.sqrt(k["mass"]))
        out[name] = ref * k["grains"] / q["grains"] * steps / steps_quick
    return out


def print_cost(design=STUDY):
    est = estimated_cpu_s(design)
    cases = shear_cases(design)
    groups = {}
    for name, cpu in est.items():
        g = "preparations" if name.startswith("prep_") else f"{cases[name][0]}: {', '.join(cases[name][3])}"
        groups[g] = groups.get(g, 0.0) + cpu
    print(f"{design.campaign}: {len(est)} cases, {len(design.seeds)} seeds; estimated CPU time from workflow/costs.json "
          "(quick C5A cases scaled by discs x steps):")
    for g, cpu in sorted(groups.items(), key=lambda kv: -kv[1]):
        print(f"  {g:40s} {cpu:8.0f} s")
    total = sum(est.values())
    print(f"  {'total':40s} {total:8.0f} s = {total / 3600:.2f} CPU-hours")


def write(design, folder, check):
    """Writes (or, with check, compares) the design's scenes in folder; returns the stale paths."""
    return write_campaign(campaign_cases(design), folder, GENERATOR, design.campaign, check=check)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--check", action="store_true", help="only compare with the committed scenes")
    ap.add_argument("--cost", action="store_true", help="print the estimated CPU time of the campaign")
    ap.add_argument("--toy", metavar="FOLDER", help="write the end-to-end test's tiny campaign into FOLDER instead")
    args = ap.parse_args()
    if args.cost:
        print_cost()
        return 0
    if args.toy:
        write(TOY, args.toy, False)
        return 0
    stale = write(STUDY, STUDY.folder, args.check)
    if args.check and stale:
        print(f"scenes out of date with make_trade_scenes.py ({len(stale)}):\n  " + "\n  ".join(stale[:20]), file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
