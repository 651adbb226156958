"""The paper's interface shear test (Jensen et al. 2001, section IV) as scenes built from factors.

A case of a shear campaign is a dict of factors (validation/cases.py); the three builders here turn
one into a dem2d scene (python/dem2d/scene.py):

    preparation_scene(f)    f["state"] == "loose": random grains consolidated by the servo platen
                            until at rest;  "dense": the loose sample again with friction 0
    shear_scene(f)          the sawtooth floor moves under a glued top (constant stress: a dead load
                            on a platen of the sample's mass; constant volume: the top held fixed)

Every factor has a default below (DEFAULTS: the paper profile's reading); a campaign gives only what
its cases vary. The paper's own parameters come from reference_data/paper_parameters.csv; the
choices the paper leaves open (density, damping, shear velocity, ...) are DEFAULTS, and every scene
repeats them in its comment (INCONSISTENCIES). Standard library only.
"""

import csv
import math
from pathlib import Path

from dem2d.scene import Scene

REPO = Path(__file__).resolve().parents[2]


def _paper_parameters():
    path = REPO / "reference_data" / "paper_parameters.csv"
    with open(path) as f:
        rows = csv.DictReader(line for line in f if not line.startswith("#"))
        return {r["key"]: float(r["value"]) for r in rows}


PAPER = _paper_parameters()

# What the paper leaves open or states inconsistently, and what the scenes do (docs/design.md section 5)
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

# The factors of a shear-campaign case and their defaults. Geometry: width_m, grains (the grain count),
# region_top_m (top of the region the random grains are placed in), shear_displacement_m, size_scale,
# teeth (None: the whole number nearest to width / 3D), load_N_per_m (None: the paper's 33.3 N per 15 mm).
DEFAULTS = {
    "width_m": 0.015, "grains": 500, "region_top_m": 0.028, "shear_displacement_m": 6.3e-3,
    "size_scale": 2.0,               # docs/design.md section 5 item 2: the reading of Table 2 that fills ~15 mm x 15 mm
    "teeth": None, "load_N_per_m": None,
    "density_kg_m3": 2650.0,         # quartz
    "thickness_m": 1.0e-3,           # paper: domain thickness 1 mm
    "damping_ratio": 0.1,            # "small amounts of viscous damping" (section I.A), not given
    "gravity_m_s2": -9.81,           # negligible beside 33.3 N (the whole sample weighs ~4e-3 N)
    # preparation
    "seed": None,                    # the sample seed (None: the grain type's default, SEEDS)
    "prep_dt_fraction": 0.2,         # of the critical step (docs/scene_reference.md "Time step")
    "prep_friction": None,           # friction while consolidating loose (None: the paper's 0.4)
    "servo_max_speed_m_s": 0.5,      # consolidation: the platen's approach speed
    "prepare_max_duration_s": 0.3,   # the loose preparation's allowance (it stops at rest)
    "dense_max_duration_s": 0.3,     # the dense preparation's
    "dense_min_duration_s": 2.0e-3,
    # shear
    "dt_fraction": 0.1,              # shear runs: keeps the energy audit below 1e-3 in the violent constant-volume cases
    "dt_s": None, "duration_s": None,  # a given step and duration instead (the trade study's short runs)
    "shear_velocity_m_s": 0.1,
    "mass_scale": 1.0,               # density x m, gravity / m (the weight unchanged), the platen's mass x m
    "W0_J_m3": None,                 # damage runs: None = the paper's 1e7 J/m^3
    "volume": "disc",                # Eq. 1's V_i (docs/design.md section 2.4)
    "declustering": "table",
    "layers": 10,                    # paper section IV: ten horizontal layers of equal depth
    "state_fractions": [1 / 3, 2 / 3],  # disc states written at these fractions of the shear
}
SEEDS = {"Single": 11, "C3": 13, "C4": 17, "C5A": 19, "CMIX": 23}
# Keys added to the [discs_file] table of every shear scene: the preparation's contact history (the
# shear starts from the prepared sample exactly as the preparation left it), and the sliding work of
# Eq. 2-3 counted from the start of the shear (the paper's B compares before and after the shear
# event and its Figures 4, 9, 10 plot B against the work of the shear)
SHEAR_DISCS_FILE = {"contacts_path": "contacts_final.csv", "sliding_work": "reset"}


def factors(**given):
    """DEFAULTS with the given factors; refuses a name DEFAULTS does not have (a misspelt factor)."""
    unknown = set(given) - set(DEFAULTS) - {"grain", "state", "bc", "damage", "role"}
    if unknown:
        raise KeyError(f"unknown shear-case factors: {sorted(unknown)}")
    return {**DEFAULTS, **given}


def load_per_width(f):
    """Normal load per unit width (N/m): the paper's 33.3 N per 15 mm unless the case says otherwise."""
    f = {**DEFAULTS, **f}  # a profile may give only some factors
    return f["load_N_per_m"] if f["load_N_per_m"] is not None else PAPER["normal_force_N"] / PAPER["width_m"]


def platen_force(f):
    """The load per width times the width: the same normal stress in a narrower domain."""
    return load_per_width(f) * f["width_m"]


def sample_mass(f):
    """Every grain type has the disc area of one Single disc (docs/design.md section 3.2); radius 0.15 mm x size_scale."""
    f = {**DEFAULTS, **f}  # a profile may give only some factors
    r = 0.5 * PAPER["single_diameter_m"] * f["size_scale"]
    return f["grains"] * f["density_kg_m3"] * math.pi * r * r * f["thickness_m"]


def teeth(f):
    """Paper section IV: period 3D, D the single disc's diameter (0.3 mm x size_scale); the nearest whole
    number of teeth in the periodic width, unless the case gives it."""
    f = {**DEFAULTS, **f}  # a profile may give only some factors
    if f["teeth"] is not None:
        return f["teeth"]
    period = PAPER["tooth_period_D"] * PAPER["single_diameter_m"] * f["size_scale"]
    return max(1, round(f["width_m"] / period))


def tooth_period(f):
    return f["width_m"] / teeth(f)


def tooth_height(f):
    return 0.5 * tooth_period(f) * math.tan(math.radians(PAPER["tooth_angle_deg"]))


def _header(what):
    return [what, "Paper: Jensen, Plesha, Edil, Bosscher, Ben Kahla (2001), section IV. Choices the paper leaves open:"] + \
        [f" - {t}" for t in INCONSISTENCIES]


def _common(s, f, name, description, duration, friction, dt_fraction):
    s.table("scene", name=name, description=description)
    s.table("time", dt_fraction=dt_fraction, duration_s=float(duration))
    s.table("domain", periodic_width_m=float(f["width_m"]), gravity_m_s2=[0.0, f["gravity_m_s2"]])
    s.table("material", density_kg_m3=f["density_kg_m3"], thickness_m=f["thickness_m"], kn_N_m=PAPER["k_N_m"],
            kt_N_m=PAPER["k_N_m"], friction=friction, damping_ratio=f["damping_ratio"])


def _floor(s, f, velocity):
    three_d = PAPER["tooth_period_D"] * PAPER["single_diameter_m"] * f["size_scale"]
    s.add("wall", [f"the rough structure surface: +-45 degree sawtooth, {teeth(f)} teeth of {tooth_period(f) * 1e3:.4f} mm "
                   f"(paper: 3D = {three_d * 1e3:.4g} mm at size scale {f['size_scale']:g})"],
          name="floor", shape="sawtooth", base_y_m=0.0, tooth_period_m=tooth_period(f), face_angle_deg=PAPER["tooth_angle_deg"],
          velocity_m_s=[float(velocity), 0.0])


def _servo(s, f, point):
    w = s.add("wall", [f"consolidation: the top boundary pressed down by a servo holding {platen_force(f):.4g} N "
                       f"({load_per_width(f):.4g} N/m of width)"], name="top")
    if point is None:
        w.set(point_from_discs_file=True)
    else:
        w.set(point_m=[0.0, float(point)])
    w.set(normal=[0.0, -1.0], motion="servo", load_N=[0.0, -platen_force(f)], servo_max_speed_m_s=f["servo_max_speed_m_s"])


def _discs_file(s, run_dir, clusters, extra=None):
    t = s.table("discs_file", path=f"{run_dir}/state_final.csv")
    if clusters:
        t.set(clusters_path=f"{run_dir}/clusters_final.toml")
    for key, value in (extra or {}).items():
        t.set(**{key: f"{run_dir}/{value}" if key.endswith("_path") else value})


def preparation_scene(f, name, loose_dir=None):
    """f["state"] "loose" (random grains) or "dense" (the loose sample of loose_dir, friction 0);
    loose_dir: the loose preparation's run folder relative to the scene."""
    grain = f["grain"]
    if f["state"] == "loose":
        s = Scene(_header(f"Sample preparation, loose: {f['grains']} {grain} grains at random, consolidated until at rest."))
        _common(s, f, name, "loose sample: random grains consolidated by the top boundary", f["prepare_max_duration_s"],
                f["prep_friction"] if f["prep_friction"] is not None else PAPER["friction"], f["prep_dt_fraction"])
        s.add("sample", grains=grain, count=f["grains"], region_m=[0.0, tooth_height(f) + 1e-5, float(f["width_m"]), float(f["region_top_m"])],
              seed=f["seed"] or SEEDS[grain], size_scale=f["size_scale"])
        _floor(s, f, 0.0)
        _servo(s, f, f["region_top_m"] + 1e-5)
        s.table("stop", at_rest=True)
    else:
        s = Scene(_header("Sample preparation, dense: the loose sample consolidated again with friction 0 (paper section IV)."))
        _common(s, f, name, "dense sample: the loose one with friction 0 until at rest", f["dense_max_duration_s"], 0.0,
                f["prep_dt_fraction"])
        _discs_file(s, loose_dir, grain != "Single")
        _floor(s, f, 0.0)
        _servo(s, f, None)
        s.table("stop", at_rest=True, min_time_s=f["dense_min_duration_s"])
    return s


def shear_scene(f, name, prep_dir):
    """A shear run from the prepared sample in prep_dir (relative to the scene)."""
    grain, bc = f["grain"], f["bc"]
    v = f["shear_velocity_m_s"]
    disp = f["shear_displacement_m"]
    W0 = (f["W0_J_m3"] or PAPER["W0_J_m3"]) if f["damage"] else None
    damage_text = ("damage W0 = " + ("1e7" if f["W0_J_m3"] is None else f"{f['W0_J_m3']:.0e}") + " J/m^3"
                   + ("" if f["volume"] == "disc" else f", V_i of Eq. 1 the {f['volume']}")) if f["damage"] else "no damage"
    what = (f"Interface shear, {f['state']} sample, {'constant normal stress' if bc == 'cs' else 'constant volume'}, "
            f"{damage_text}: the floor moves {disp * 1e3:g} mm at {v:g} m/s.")
    s = Scene(_header(what))
    m = f["mass_scale"]
    short = f["dt_s"] is not None
    _common(s, {**f, "density_kg_m3": f["density_kg_m3"] * m, "gravity_m_s2": f["gravity_m_s2"] / m if m != 1.0 else f["gravity_m_s2"]},
            name, what, f["duration_s"] if short else disp / v, PAPER["friction"], f["dt_fraction"])
    if short:  # a given step: dt_s instead of dt_fraction
        t = s["time"]
        t._lines = [ln for ln in t._lines if ln != ("key", "dt_fraction")]
        del t._values["dt_fraction"]
        s.table("time", dt_s=f["dt_s"])
    _discs_file(s, prep_dir, grain != "Single", SHEAR_DISCS_FILE)
    _floor(s, f, v)
    top = s.add("wall", ["the top boundary; the discs touching it when shearing starts are glued to it (paper section IV)"],
                name="top", point_from_discs_file=True, normal=[0.0, -1.0], glue="touching")
    if bc == "cs":
        top.note(f"constant normal stress: a dead load of {platen_force(f):.4g} N ({load_per_width(f):.4g} N/m of width) on a platen "
                 "of the sample's mass")
        top.note("(Newton: M a = F_load - F_discs, so the mean force in steady shear is the load)")
        top.set(motion="load", load_N=[0.0, -platen_force(f)], mass_kg=sample_mass(f) * m)
    else:
        top.note("constant volume: the top boundary is held fixed")
        top.set(motion="velocity")
    if f["damage"]:
        d = s.table("damage", W0_J_m3=float(W0), declustering=f["declustering"])
        if f["volume"] != "disc":
            d.set(volume=f["volume"])
    times = [] if short else [disp / v * x for x in f["state_fractions"]]
    s.table("output", layers=f["layers"], state_times_s=times)
    return s
