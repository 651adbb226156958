#!/usr/bin/env python3
"""Writes the scene files of the paper's interface shear test (Jensen et al. 2001, section IV).

    python3 -m validation.shear.make_scenes            rewrite validation/shear/scenes/<profile>/
    python3 -m validation.shear.make_scenes --check    exit 1 if a committed scene differs

    (from the repository root, or with it on PYTHONPATH: docs/architecture.md "Outside the solver")

One folder per campaign profile: `paper` (the paper's 500 grains in a 15 mm wide domain, 6.3 mm of
shear), `quick` (the same test scaled down for `make report`) and `w0-sweep` (the quick C5A dense
cases for W0 = 1e6 .. 1e8 J/m^3). Each folder holds, per grain type,
the two sample preparations and the shear cases of the matrix of Figures 4-10:

    <type>_loose            random grains consolidated by the servo platen until at rest
    <type>_dense            the loose sample again, with friction 0, until at rest
    <type>_<state>_<bc>_<damage>   state loose|dense, bc cs (constant stress) | cv (constant volume),
                                   damage nodamage | W0 = 1e7 J/m^3 (Single: nodamage only)

A shear case reads its prepared sample from the run folder of the preparation case,
runs/<profile>/<case>/ at the repository root: the campaign workflow (workflow/Snakefile) derives
the order from these [discs_file] paths. Every choice the paper leaves open is written into the
scene as a comment (see INCONSISTENCIES below and the report's shear-test section).
Standard library only.
"""

import argparse
import json
import csv
import math
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
SCENES = HERE / "scenes"
RUNS_FROM_SCENE = "../../../../runs"  # validation/shear/scenes/<profile>/ -> repository root

# The paper's parameters (section IV), as data with their provenance: reference_data/paper_parameters.csv
def _paper_parameters():
    path = HERE.parents[1] / "reference_data" / "paper_parameters.csv"
    with open(path) as f:
        rows = csv.DictReader(line for line in f if not line.startswith("#"))
        return {r["key"]: float(r["value"]) for r in rows}


PAPER = _paper_parameters()

# What the paper leaves open or states inconsistently, and what these scenes do (one sentence each
# is repeated in the report).
INCONSISTENCIES = [
    "33.3 N is called 35 kPa, but 33.3 N over 15 mm x 1 mm is 2.22 MPa; the scenes apply the force "
    "as a force per width, 33.3 N per 15 mm = 2220 N/m (2.22 MPa), which gives breakage within 6.3 mm of shear.",
    "500 grains with the Table 2 sizes read as diameters fill only a 3-4 mm bed, not 15 mm; the scenes "
    "use size_scale = 2 (sizes read as radii), which gives a bed of about 13 mm (see the report's measured height).",
    "The tooth period 3D (D: the single disc's diameter, 0.3 mm x size_scale) does not divide the periodic "
    "width in general; the scenes use the whole number of teeth nearest to width / 3D: at size scale 2 "
    "(3D = 1.8 mm) 8 teeth of 1.875 mm in 15 mm and 3 teeth of 2 mm in the quick profile's 6 mm.",
    "Shear velocity, damping and density are not given; the scenes use 0.1 m/s (inertial number about "
    "1e-4), damping ratio 0.1 and quartz, 2650 kg/m^3; the report's velocity-halving study checks the velocity.",
]

COMMON = {
    "density_kg_m3": 2650.0,     # quartz
    "thickness_m": 1.0e-3,       # paper: domain thickness 1 mm
    "damping_ratio": 0.1,        # "small amounts of viscous damping" (section I.A), not given
    "gravity_m_s2": -9.81,       # negligible beside 33.3 N (the whole sample weighs ~4e-3 N)
    "size_scale": 2.0,           # docs/design.md section 5 item 2: the reading of Table 2 that fills ~15 mm x 15 mm
    "dt_fraction": 0.2,          # of the critical step, sample preparation (docs/scene_reference.md "Time step")
    "shear_dt_fraction": 0.1,    # shear runs: keeps the energy audit below 1e-3 in the violent constant-volume cases
    "shear_velocity_m_s": 0.1,
    "servo_max_speed_m_s": 0.5,  # consolidation: platen approach speed
    "prepare_max_duration_s": 0.3,
    "dense_min_duration_s": 2.0e-3,
}

# A profile: width_m, grains (the grain count: any, so that a bed height can be matched at any scale),
# shear_displacement_m, region_top_m (top of the region the grains are placed in at random), and
# optionally size_scale (default COMMON) and load_N_per_m (default the paper's 33.3 N per 15 mm).
# The tooth count follows from the width and the size scale (teeth()).
PROFILES = {
    # the paper's test
    "paper": {"width_m": 0.015, "grains": 500, "shear_displacement_m": 6.3e-3, "region_top_m": 0.028},
    # the same test in a 6 mm wide domain (area ratio (6/15)^2 = 0.16, 80 grains), 2 mm of shear
    "quick": {"width_m": 0.006, "grains": 80, "shear_displacement_m": 2.0e-3, "region_top_m": 0.011},
    # W0 calibration (issue 'validation harness and reports' item 2): the quick geometry, C5A dense,
    # constant volume and constant stress, for W0 = 1e6 .. 1e8 J/m^3
    "w0-sweep": {"width_m": 0.006, "grains": 80, "shear_displacement_m": 2.0e-3, "region_top_m": 0.011},
}
# Keys added to the [discs_file] table of every shear scene, as (key, value): the value is TOML text in
# which {base} is the preparation's run folder, e.g. ("contacts_path", '"{base}/contacts_final.csv"')
# or ("sliding_work", '"keep"'). One line per key.
SHEAR_DISCS_FILE_KEYS = [
    # the preparation's contact history (tangential springs, neighbour list, half-step velocities): the
    # shear starts from the prepared sample exactly as the preparation left it (issue 20 item 5)
    ("contacts_path", '"{base}/contacts_final.csv"'),
    # the sliding work of Eq. 2-3 counts from the start of the shear, for W_i (Eq. 1) and for the plotted
    # work per area alike: the paper's B compares before and after the shear event and its Figures 4, 9,
    # 10 plot B against the work of the shear (docs/scene_reference.md, [discs_file] sliding_work)
    ("sliding_work", '"reset"'),
]
W0_SWEEP = [1e6, 3e6, 1e7, 3e7, 1e8]

TYPES = ["Single", "C3", "C4", "C5A", "CMIX"]
SEEDS = {"Single": 11, "C3": 13, "C4": 17, "C5A": 19, "CMIX": 23}


def num(v):
    return repr(float(v))


# A shear-campaign scene's factors, as data (validation/shear/case_factors.py reads them; dem2d ignores
# comments): role "preparation" (grain, state) or "shear" (grain, state, bc, damage, variant, W0_J_m3,
# preparation: the case it starts from). The report never parses a case's factors out of its name.
FACTORS_TAG = "# shear case factors: "


def header(profile, name, what, factors):
    lines = [f"# dem2d scene, generated by validation/shear/make_scenes.py (profile {profile}); edit that script, not this file.",
             FACTORS_TAG + json.dumps(factors, sort_keys=True),
             f"# {what}",
             "# Paper: Jensen, Plesha, Edil, Bosscher, Ben Kahla (2001), section IV. Choices the paper leaves open:"]
    lines += [f"#  - {text}" for text in INCONSISTENCIES]
    return "\n".join(lines) + "\n"


def body(text):
    """A scene text without its first two lines (the generator's name and the factors line): what a
    derived campaign (study, trade study) keeps under its own title and factors."""
    first, second, rest = text.split("\n", 2)
    if not second.startswith(FACTORS_TAG):
        raise ValueError("a make_scenes text has its factors on the second line")
    return rest


def size_scale(p):
    return p.get("size_scale", COMMON["size_scale"])


def load_per_width(p):
    """Normal load per unit width (N/m): the paper's 33.3 N per 15 mm unless the profile says otherwise."""
    return p.get("load_N_per_m", PAPER["normal_force_N"] / PAPER["width_m"])


def platen_force(p):
    """The load per width times the width: the same normal stress in a narrower domain."""
    return load_per_width(p) * p["width_m"]


def sample_mass(p):
    """Every grain type has the disc area of one Single disc (docs/design.md section 3.2); radius 0.15 mm x size_scale."""
    r = 0.5 * PAPER["single_diameter_m"] * size_scale(p)
    return p["grains"] * COMMON["density_kg_m3"] * math.pi * r * r * COMMON["thickness_m"]


def teeth(p):
    """Paper section IV: period 3D, D the single disc's diameter (0.3 mm x size_scale); the nearest whole
    number of teeth in the periodic width."""
    period = PAPER["tooth_period_D"] * PAPER["single_diameter_m"] * size_scale(p)
    return max(1, round(p["width_m"] / period))


# the derived tooth count, for readers of PROFILES (validation/trade); the scenes use teeth(p)
for _p in PROFILES.values():
    _p["teeth"] = teeth(_p)


def tooth_period(p):
    return p["width_m"] / teeth(p)


def tooth_height(p):
    return 0.5 * tooth_period(p) * math.tan(math.radians(PAPER["tooth_angle_deg"]))


def blocks_common(p, name, description, duration, friction, dt_fraction=None):
    return f"""
[scene]
name = "{name}"
description = "{description}"

[time]
dt_fraction = {dt_fraction or COMMON['dt_fraction']}
duration_s = {num(duration)}

[domain]
periodic_width_m = {num(p['width_m'])}
gravity_m_s2 = [0.0, {COMMON['gravity_m_s2']}]

[material]
density_kg_m3 = {COMMON['density_kg_m3']}
thickness_m = {num(COMMON['thickness_m'])}
kn_N_m = {num(PAPER['k_N_m'])}
kt_N_m = {num(PAPER['k_N_m'])}
friction = {friction}
damping_ratio = {COMMON['damping_ratio']}
"""


def floor_block(p, velocity):
    period = tooth_period(p)
    three_d = PAPER["tooth_period_D"] * PAPER["single_diameter_m"] * size_scale(p)
    return f"""
# the rough structure surface: +-45 degree sawtooth, {teeth(p)} teeth of {period * 1e3:.4f} mm (paper: 3D = {three_d * 1e3:.4g} mm at size scale {size_scale(p):g})
[[wall]]
name = "floor"
shape = "sawtooth"
base_y_m = 0.0
tooth_period_m = {num(period)}
face_angle_deg = {PAPER['tooth_angle_deg']}
velocity_m_s = [{num(velocity)}, 0.0]
"""


def servo_platen(p, point):
    where = "point_from_discs_file = true" if point is None else f"point_m = [0.0, {num(point)}]"
    return f"""
# consolidation: the top boundary pressed down by a servo holding {platen_force(p):.4g} N ({load_per_width(p):.4g} N/m of width)
[[wall]]
name = "top"
{where}
normal = [0.0, -1.0]
motion = "servo"
load_N = [0.0, {num(-platen_force(p))}]
servo_max_speed_m_s = {p.get('servo_max_speed_m_s', COMMON['servo_max_speed_m_s'])}
"""


def discs_file(profile, case, clusters, extra=()):
    base = f"{RUNS_FROM_SCENE}/{profile}/{case}"
    text = f"\n[discs_file]\npath = \"{base}/state_final.csv\"\n"
    if clusters:
        text += f"clusters_path = \"{base}/clusters_final.toml\"\n"
    for key, value in extra:
        text += f"{key} = {value.format(base=base)}\n"
    return text


def loose_scene(profile, p, grain, name=None, seed=None):
    """Preparation, loose; p may set prep_friction (the friction while consolidating, default the paper's),
    servo_max_speed_m_s (the platen's approach speed) and prepare_max_duration_s (a slower platen needs
    longer to reach the sample)."""
    h = tooth_height(p)
    name = name or f"{grain}_loose"
    text = header(profile, name, f"Sample preparation, loose: {p['grains']} {grain} grains at random, consolidated until at rest.",
                  {"role": "preparation", "grain": grain, "state": "loose"})
    text += blocks_common(p, name, "loose sample: random grains consolidated by the top boundary", p.get("prepare_max_duration_s", COMMON["prepare_max_duration_s"]),
                          p.get("prep_friction", PAPER["friction"]))
    text += f"""
[[sample]]
grains = "{grain}"
count = {p['grains']}
region_m = [0.0, {num(h + 1e-5)}, {num(p['width_m'])}, {num(p['region_top_m'])}]
seed = {seed or SEEDS[grain]}
size_scale = {size_scale(p)}
"""
    text += floor_block(p, 0.0) + servo_platen(p, p["region_top_m"] + 1e-5)
    text += "\n[stop]\nat_rest = true\n"
    return name, text


def dense_scene(profile, p, grain, name=None, loose_case=None):
    name = name or f"{grain}_dense"
    text = header(profile, name, "Sample preparation, dense: the loose sample consolidated again with friction 0 (paper section IV).",
                  {"role": "preparation", "grain": grain, "state": "dense"})
    text += blocks_common(p, name, "dense sample: the loose one with friction 0 until at rest", COMMON["prepare_max_duration_s"], 0.0)
    text += discs_file(profile, loose_case or f"{grain}_loose", grain != "Single")
    text += floor_block(p, 0.0) + servo_platen(p, None)
    text += f"\n[stop]\nat_rest = true\nmin_time_s = {num(COMMON['dense_min_duration_s'])}\n"
    return name, text


def shear_scene(profile, p, grain, state, bc, damage, velocity=None, suffix="", W0=None, name=None, prep_case=None, dt_fraction=None):
    """A shear run; dt_fraction (default COMMON["shear_dt_fraction"]) lets a derived campaign keep the
    step it ran at."""
    v = velocity or COMMON["shear_velocity_m_s"]
    name = name or f"{grain}_{state}_{bc}_{damage}{suffix}"
    disp = p["shear_displacement_m"]
    what = (f"Interface shear, {state} sample, {'constant normal stress' if bc == 'cs' else 'constant volume'}, "
            f"{('damage W0 = ' + ('1e7' if W0 is None else f'{W0:.0e}') + ' J/m^3') if damage == 'damage' else 'no damage'}: the floor moves {disp * 1e3:g} mm at {v:g} m/s.")
    prep = prep_case or f"{grain}_{state}"
    factors = {"role": "shear", "grain": grain, "state": state, "bc": bc, "damage": damage == "damage",
               "variant": suffix.lstrip("_"), "W0_J_m3": (W0 or PAPER["W0_J_m3"]) if damage == "damage" else None,
               "preparation": prep}
    text = header(profile, name, what, factors)
    text += blocks_common(p, name, what, disp / v, PAPER["friction"], dt_fraction or COMMON["shear_dt_fraction"])
    text += discs_file(profile, prep, grain != "Single", SHEAR_DISCS_FILE_KEYS)
    text += floor_block(p, v)
    text += """
# the top boundary; the discs touching it when shearing starts are glued to it (paper section IV)
[[wall]]
name = "top"
point_from_discs_file = true
normal = [0.0, -1.0]
glue = "touching"
"""
    if bc == "cs":
        text += f"""# constant normal stress: a dead load of {platen_force(p):.4g} N ({load_per_width(p):.4g} N/m of width) on a platen of the sample's mass
# (Newton: M a = F_load - F_discs, so the mean force in steady shear is the load)
motion = "load"
load_N = [0.0, {num(-platen_force(p))}]
mass_kg = {num(sample_mass(p))}
"""
    else:
        text += "# constant volume: the top boundary is held fixed\nmotion = \"velocity\"\n"
    if damage == "damage":
        text += f"\n[damage]\nW0_J_m3 = {num(W0 or PAPER['W0_J_m3'])}\ndeclustering = \"table\"\n"
    times = ", ".join(num(disp / v * f) for f in (1 / 3, 2 / 3))
    text += f"""
[output]
layers = 10
state_times_s = [{times}]
"""
    return name, text


def w0_scenes(profile):
    p = PROFILES[profile]
    scenes = [loose_scene(profile, p, "C5A"), dense_scene(profile, p, "C5A")]
    for bc in ("cs", "cv"):
        for w0 in W0_SWEEP:
            name, text = shear_scene(profile, p, "C5A", "dense", bc, "damage", W0=w0, suffix=f"_W0_{w0:.0e}".replace("+0", ""))
            scenes.append((name, text))
    return scenes


def profile_scenes(profile):
    if profile == "w0-sweep":
        return w0_scenes(profile)
    p = PROFILES[profile]
    scenes = []
    for grain in TYPES:
        scenes.append(loose_scene(profile, p, grain))
        scenes.append(dense_scene(profile, p, grain))
        for state in ("loose", "dense"):
            for bc in ("cs", "cv"):
                for damage in (("nodamage",) if grain == "Single" else ("nodamage", "damage")):
                    scenes.append(shear_scene(profile, p, grain, state, bc, damage))
    # velocity-halving study (issue: the peak shear force changes by < 5 % at half the velocity)
    scenes.append(shear_scene(profile, p, "C5A", "dense", "cs", "nodamage", COMMON["shear_velocity_m_s"] / 2, "_halfspeed"))
    return scenes


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--check", action="store_true", help="only compare with the committed scenes")
    args = ap.parse_args()
    stale = []
    for profile in PROFILES:
        folder = SCENES / profile
        wanted = dict(profile_scenes(profile))
        existing = {f.stem for f in folder.glob("*.toml")} if folder.exists() else set()
        for name, text in wanted.items():
            path = folder / f"{name}.toml"
            if not path.exists() or path.read_text() != text:
                stale.append(str(path))
                if not args.check:
                    folder.mkdir(parents=True, exist_ok=True)
                    path.write_text(text)
        for name in existing - set(wanted):
            stale.append(str(folder / f"{name}.toml") + " (not generated)")
            if not args.check:
                (folder / f"{name}.toml").unlink()
    if args.check and stale:
        print("scenes out of date with make_scenes.py:\n  " + "\n  ".join(stale), file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
