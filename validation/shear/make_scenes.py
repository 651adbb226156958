#!/usr/bin/env python3
"""Writes the scene files of the paper's interface shear test (Jensen et al. 2001, section IV).

    python3 -m validation.shear.make_scenes            rewrite validation/shear/scenes/<profile>/
    python3 -m validation.shear.make_scenes --check    exit 1 if a committed scene differs

    (from the repository root, or with it on PYTHONPATH: docs/architecture.md "Outside the solver")

One folder per campaign profile: `paper` (the paper's 500 grains in a 15 mm wide domain, 6.3 mm of
shear), `quick` (the same test scaled down for `make report`) and `w0-sweep` (the quick C5A dense
cases for W0 = 1e6 .. 1e8 J/m^3). Each is a list of cases (validation/cases.py), per grain type the
two sample preparations and the shear cases of the matrix of Figures 4-10:

    <type>_loose            random grains consolidated by the servo platen until at rest
    <type>_dense            the loose sample again, with friction 0, until at rest
    <type>_<state>_<bc>_<damage>   state loose|dense, bc cs (constant stress) | cv (constant volume),
                                   damage nodamage | W0 = 1e7 J/m^3 (Single: nodamage only)

The scenes are built by validation/shear/shear_cases.py from each case's factors, which are written
into the scene's [case] table (role, grain, state, bc, damage, W0_J_m3, variant, preparation). A shear
case reads its prepared sample from the preparation's run folder, runs/<profile>/<case>/ at the
repository root. Every choice the paper leaves open is a comment in each scene (INCONSISTENCIES).
Standard library only.
"""

import argparse
import sys

from validation.cases import SCENES, Case, run_dir, write_campaign
from validation.shear import shear_cases as sc
from validation.shear.shear_cases import (INCONSISTENCIES, PAPER, SEEDS, load_per_width, platen_force,  # noqa: F401 (readers' names)
                                          sample_mass, teeth, tooth_height, tooth_period)

GENERATOR = "validation/shear/make_scenes.py"
# the defaults of shear_cases.DEFAULTS under the names the readers (reports, trade study) use
D = sc.DEFAULTS
COMMON = {"density_kg_m3": D["density_kg_m3"], "thickness_m": D["thickness_m"], "damping_ratio": D["damping_ratio"],
          "gravity_m_s2": D["gravity_m_s2"], "size_scale": D["size_scale"], "dt_fraction": D["prep_dt_fraction"],
          "shear_dt_fraction": D["dt_fraction"], "shear_velocity_m_s": D["shear_velocity_m_s"],
          "servo_max_speed_m_s": D["servo_max_speed_m_s"], "prepare_max_duration_s": D["prepare_max_duration_s"],
          "dense_min_duration_s": D["dense_min_duration_s"]}

# A profile: the geometry factors of its campaign (shear_cases.DEFAULTS has the rest): width_m, grains
# (the grain count: any, so that a bed height can be matched at any scale), shear_displacement_m and
# region_top_m (top of the region the grains are placed in at random).
PROFILES = {
    # the paper's test
    "paper": {"width_m": 0.015, "grains": 500, "shear_displacement_m": 6.3e-3, "region_top_m": 0.028},
    # the same test in a 6 mm wide domain (area ratio (6/15)^2 = 0.16, 80 grains), 2 mm of shear
    "quick": {"width_m": 0.006, "grains": 80, "shear_displacement_m": 2.0e-3, "region_top_m": 0.011},
    # W0 calibration: the quick geometry, C5A dense, constant volume and constant stress, W0 = 1e6 .. 1e8 J/m^3
    "w0-sweep": {"width_m": 0.006, "grains": 80, "shear_displacement_m": 2.0e-3, "region_top_m": 0.011},
}
W0_SWEEP = [1e6, 3e6, 1e7, 3e7, 1e8]
TYPES = ["Single", "C3", "C4", "C5A", "CMIX"]


def preparation_case(campaign, profile, grain, state, name=None, loose=None, **more):
    """The loose or dense preparation of a grain type; `loose` names the loose case a dense one starts
    from; `more` are further factors (shear_cases.DEFAULTS: seed, prep_friction, ...)."""
    name = name or f"{grain}_{state}"
    f = sc.factors(**profile, **more, grain=grain, state=state)
    loose = loose or f"{grain}_loose"
    scene = sc.preparation_scene(f, name, None if state == "loose" else run_dir(campaign, loose))
    return Case(name, {"role": "preparation", "grain": grain, "state": state}, scene, [] if state == "loose" else [loose])


def shear_case(campaign, profile, grain, state, bc, damage, name=None, prep=None, variant="", **more):
    """A shear case from the preparation `prep` (default <grain>_<state>); damage is "damage" or
    "nodamage"; `more` are further factors (W0_J_m3, volume, shear_velocity_m_s, dt_fraction, ...)."""
    name = name or f"{grain}_{state}_{bc}_{damage}{'_' + variant if variant else ''}"
    prep = prep or f"{grain}_{state}"
    f = sc.factors(**profile, **more, grain=grain, state=state, bc=bc, damage=damage == "damage")
    factors = {"role": "shear", "grain": grain, "state": state, "bc": bc, "damage": damage == "damage", "variant": variant,
               "W0_J_m3": (f["W0_J_m3"] or PAPER["W0_J_m3"]) if damage == "damage" else None, "preparation": prep}
    return Case(name, factors, sc.shear_scene(f, name, run_dir(campaign, prep)), [prep])


def w0_cases(profile):
    p = PROFILES[profile]
    cases = [preparation_case(profile, p, "C5A", s) for s in ("loose", "dense")]
    for bc in ("cs", "cv"):
        for w0 in W0_SWEEP:
            cases.append(shear_case(profile, p, "C5A", "dense", bc, "damage", variant=f"W0_{w0:.0e}".replace("+0", ""), W0_J_m3=w0))
    return cases


def profile_cases(profile):
    """The campaign of a profile as a list of cases."""
    if profile == "w0-sweep":
        return w0_cases(profile)
    p = PROFILES[profile]
    cases = []
    for grain in TYPES:
        cases += [preparation_case(profile, p, grain, s) for s in ("loose", "dense")]
        for state in ("loose", "dense"):
            for bc in ("cs", "cv"):
                for damage in (("nodamage",) if grain == "Single" else ("nodamage", "damage")):
                    cases.append(shear_case(profile, p, grain, state, bc, damage))
    # velocity-halving study (the peak shear force changes by < 5 % at half the velocity)
    cases.append(shear_case(profile, p, "C5A", "dense", "cs", "nodamage", variant="halfspeed",
                            shear_velocity_m_s=COMMON["shear_velocity_m_s"] / 2))
    return cases


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--check", action="store_true", help="only compare with the committed scenes")
    args = ap.parse_args()
    stale = []
    for profile in PROFILES:
        stale += write_campaign(profile_cases(profile), SCENES / profile, GENERATOR, profile, check=args.check)
    if args.check and stale:
        print("scenes out of date with make_scenes.py:\n  " + "\n  ".join(stale), file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
