#!/usr/bin/env python3
"""Writes the scenes of the reproduction study, the campaign `study` (issue 27).

    python3 -m validation.study.make_study_scenes            rewrite validation/shear/scenes/study/
    python3 -m validation.study.make_study_scenes --check    exit 1 if a committed scene differs
    python3 -m validation.study.make_study_scenes --cost     the estimated CPU time per configuration
    python3 -m validation.study.make_study_scenes --design toy --out DIR   the toy campaign (tests)

    (from the repository root, or with it on PYTHONPATH: docs/architecture.md "Outside the solver")

The study varies the readings the paper leaves open one factor at a time around a base, every
configuration on the same sample seeds (common random numbers: two configurations differ by their
factor, not by their samples). A configuration is one line of DESIGNS: its name, the factors it
changes, the runs (roles) it needs, how many seeds, and the reading it stands for. The base is the
paper profile's reading: size scale 2, 500 grains per 15 mm, W0 = 1e7 J/m^3 on the disc volume
pi r^2 t, 33.3 N per 15 mm = 2220 N/m, the paper's preparation.

A scene is a case (validation/cases.py) whose factors go into its [case] table: kind, role, seed,
the levels of the factors, and every configuration the scene serves with that configuration's
levels and the factors it varies. A scene several configurations share (a preparation, a no-damage
run whose factors a configuration does not change) is one case, listed under all of them; the
report counts its measurement once. Every scene is 4 teeth of exactly 3D wide: 7.2 mm at size scale
2, 3.6 mm at size scale 1 (a scale-1 scene is its scale-2 twin shrunk by half: the same stress, the
same grains per tooth), with the grain count of the paper's bed per width (240 for 500 per 15 mm),
the paper's 6.3 mm of shear at the step the study has always run at (0.1 dt_crit), disc states every
0.45 mm of shear (the micromechanics and the shear zone against displacement) and 20 layers.
Standard library only.
"""

import argparse
import math
import re
import subprocess
import sys
import json
from pathlib import Path

from validation.cases import SCENES, Case, run_dir, write_campaign
from validation.shear import make_scenes as ms
from validation.shear import shear_cases as sc

HERE = Path(__file__).resolve().parent
REPO = HERE.parents[1]
GENERATOR = "validation/study/make_study_scenes.py"

STATES, BCS, DAMAGES = ("loose", "dense"), ("cs", "cv"), ("nodamage", "damage")
PAPER_LOAD = sc.PAPER["normal_force_N"] / sc.PAPER["width_m"]

# the factors of a configuration and the base's levels
BASE = {"size_scale": 2.0, "grains_per_15mm": 500, "W0_J_m3": 1e7, "volume": "disc", "load_N_per_m": PAPER_LOAD, "preparation": "paper"}
# the factors that only a damage run reads (a no-damage run is shared by configurations that differ in them)
DAMAGE_FACTORS = ("W0_J_m3", "volume")
# the slow platen covers the ~15 mm above the loose grains in 0.3 s, the paper preparation's whole
# allowance (measured: it had just met the sample at 0.3 s, 2.9 N of 16 N); it may take 1 s
PREPARATIONS = {"paper": {}, "friction_0.2": {"prep_friction": 0.2},
                "platen_0.05_m_s": {"servo_max_speed_m_s": 0.05, "prepare_max_duration_s": 1.0}}


def full(grain):
    return [(grain, s, b, d) for s in STATES for b in BCS for d in DAMAGES]


def dense_full(grain):
    return [(grain, "dense", b, d) for b in BCS for d in DAMAGES]


# The step the study has always run at (dt / dt_crit): pinned, not make_scenes' default, so a change
# of the shear campaigns' step leaves the study's scenes as they were run.
STUDY_DT_FRACTION = 0.1
EIGHT = [1001, 1002, 1003, 1004, 1005, 1006, 1007, 1008]
FIVE = EIGHT[:5]
# C4 and C5A: dense, both boundary conditions with damage and the constant-stress no-damage twin (the
# damage claims under constant stress compare with it; issue 27 item 5)
ANGULAR = [(g, "dense", b, "damage") for g in ("C4", "C5A") for b in BCS] + [(g, "dense", "cs", "nodamage") for g in ("C4", "C5A")]
ALL_GRAINS = full("C3") + ANGULAR

DESIGNS = {
    "study": {
        "campaign": "study", "width_m": 0.0072, "shear_displacement_m": sc.PAPER["shear_displacement_m"],
        "state_fractions": [k / 14 for k in range(1, 14)], "layers": 20,
        # (name, changes, roles, seeds, the reading it stands for). The four that can change the choice of
        # profile (base and the three that reproduce the most or read the paper's text otherwise) at 8
        # seeds, the others at 5 (issue 27 item 6).
        "configurations": [
            ("base", {}, ALL_GRAINS, EIGHT,
             "the paper profile's reading: Table 2's sizes as radii (size scale 2), W0 = 1e7 J/m^3 on the disc's volume pi r^2 t"),
            ("sphere_volume", {"volume": "sphere"}, ALL_GRAINS, EIGHT,
             "Eq. 1's V_i as the sphere of the disc's radius, (4/3) pi r^3: W0 = 1e7 J/m^3 acts like 1.8-2.3e6 on a disc"),
            ("W0_2p5e6", {"W0_J_m3": 2.5e6}, ALL_GRAINS, EIGHT, "W0 / 4 on the disc volume (not the paper's stated W0)"),
            ("scale1", {"size_scale": 1.0}, ALL_GRAINS, EIGHT,
             "Table 2 read literally: its sizes as diameters (size scale 1), 500 grains per 15 mm (a bed of about 3 mm)"),
            ("W0_5e6", {"W0_J_m3": 5e6}, full("C3"), FIVE, "W0 / 2 on the disc volume"),
            ("scale1_tall", {"size_scale": 1.0, "grains_per_15mm": 2250},
             [("C3", "dense", "cs", "nodamage"), ("C3", "dense", "cs", "damage"), ("C3", "dense", "cv", "damage")], FIVE,
             "Table 2 as diameters with a bed about 15 mm high (2250 grains per 15 mm, not the stated 500)"),
            ("load_35kPa", {"load_N_per_m": 35.0}, dense_full("C3"), FIVE, "the load as the stated 35 kPa (35 N/m over 1 mm), not 33.3 N"),
            ("load_280Npm", {"load_N_per_m": 280.0}, dense_full("C3"), FIVE, "a load between the two readings (280 N/m)"),
            ("loose_mu0p2", {"preparation": "friction_0.2"},
             [("C3", "loose", "cs", "nodamage"), ("C3", "loose", "cv", "nodamage"), ("C3", "loose", "cv", "damage")], FIVE,
             "loose samples consolidated with friction 0.2 instead of 0.4"),
            ("loose_slow", {"preparation": "platen_0.05_m_s"},
             [("C3", "loose", "cs", "nodamage"), ("C3", "loose", "cv", "nodamage"), ("C3", "loose", "cv", "damage")], FIVE,
             "loose samples consolidated by a 10x slower platen"),
        ],
    },
    # a few tiny scenes (seconds of CPU) with the study's structure, for the end-to-end test
    "toy": {
        "campaign": "study-toy", "width_m": 0.0036, "shear_displacement_m": 0.4e-3, "state_fractions": [0.5], "layers": 10,
        "prep": {"prepare_max_duration_s": 0.05, "dense_max_duration_s": 0.05, "dense_min_duration_s": 2.0e-3},
        "base": {"grains_per_15mm": 100, "W0_J_m3": 2e5},
        "configurations": [
            ("base", {}, full("C3") + [("C4", "dense", "cs", d) for d in DAMAGES] + [("C5A", "dense", "cs", d) for d in DAMAGES],
             [1, 2, 3], "the toy's base"),
            ("W0_1e5", {"W0_J_m3": 1e5}, [("C3", s, "cs", d) for s in STATES for d in DAMAGES], [1, 2, 3], "W0 halved"),
        ],
    },
}


def config_factors(design, changes):
    return {**BASE, **design.get("base", {}), **changes}


def profile(design, f):
    """The geometry of one configuration: 4 teeth of 3D at every size scale (a size-scale-1 scene is the
    size-scale-2 scene shrunk by half: same grains per tooth, same load per width = same stress)."""
    width = design["width_m"] * f["size_scale"] / BASE["size_scale"]
    grains = round(f["grains_per_15mm"] * width / sc.PAPER["width_m"])
    # the random grains' region: the paper profile's 28 mm for 500 grains per 15 mm at size scale 2,
    # scaled by the solid area per width, above the teeth
    paper = {**sc.DEFAULTS, **ms.PROFILES["paper"]}
    free = paper["region_top_m"] - sc.tooth_height(paper)
    p = {"width_m": width, "grains": grains, "shear_displacement_m": design["shear_displacement_m"], "size_scale": f["size_scale"],
         "load_N_per_m": f["load_N_per_m"], **PREPARATIONS[f["preparation"]], **design.get("prep", {})}
    p["region_top_m"] = sc.tooth_height({**sc.DEFAULTS, **p}) + free * (f["grains_per_15mm"] / 500) * (f["size_scale"] / 2) ** 2
    return p


def scene_key(role, seed, f):
    """What a scene depends on: the damage factors only for a damage run."""
    return (role, seed) + tuple(f[k] for k in BASE if k not in DAMAGE_FACTORS or role[-1] == "damage")


def levels_of(f, role):
    return {k: f[k] for k in BASE if k not in DAMAGE_FACTORS or role[-1] == "damage"}


def study_cases(design_name):
    """The design's cases (validation/cases.py), in the order first wanted."""
    design = DESIGNS[design_name]
    campaign = design["campaign"]
    wanted = {}   # scene_key -> {"name", "role", "seed", "f", "configurations": {name: levels+varies}}

    def want(role, seed, f, config, changes):
        key = scene_key(role, seed, f)
        entry = wanted.setdefault(key, {"name": f"{config}_s{seed}_{'_'.join(role)}", "role": role, "seed": seed, "f": f,
                                        "configurations": {}})
        entry["configurations"].setdefault(config, {**config_factors(design, changes), "varies": list(changes)})
        return entry["name"]

    for config, changes, roles, seeds, _ in design["configurations"]:
        f = config_factors(design, changes)
        for seed in seeds:
            for grain, state, *rest in roles:
                want((grain, "loose"), seed, f, config, changes)
                if state == "dense":
                    want((grain, "dense"), seed, f, config, changes)
                want((grain, state, *rest), seed, f, config, changes)
    cases = []
    for key, e in wanted.items():
        role, seed, f = e["role"], e["seed"], e["f"]
        p = profile(design, f)
        grain = role[0]
        prep = lambda state: wanted[scene_key((grain, state), seed, f)]["name"]  # noqa: E731
        factors = {"kind": "preparation" if len(role) == 2 else "shear", "role": "_".join(role), "seed": seed,
                   **levels_of(f, role), "configurations": e["configurations"]}
        if len(role) == 2:
            case = ms.preparation_case(campaign, p, grain, role[1], name=e["name"], loose=prep("loose") if role[1] == "dense" else None,
                                       seed=seed)
        else:
            state, bc, damage = role[1:]
            more = {"W0_J_m3": f["W0_J_m3"], "volume": f["volume"]} if damage == "damage" else {}
            case = ms.shear_case(campaign, p, grain, state, bc, damage, name=e["name"], prep=prep(state), dt_fraction=STUDY_DT_FRACTION,
                                 state_fractions=design["state_fractions"], layers=design["layers"], **more)
        case.factors = factors
        case.scene.comment[1:1] = [f"Study: {e['name']}; configurations {', '.join(e['configurations'])}",
                                   f"This scene's reading (it overrides the open-choice lines below where they differ): size_scale = "
                                   f"{f['size_scale']:g}, {f['grains_per_15mm']} grains per 15 mm ({p['grains']} in {p['width_m'] * 1e3:g} mm), "
                                   f"load {f['load_N_per_m']:g} N/m, preparation {f['preparation']}"
                                   + (f", W0 = {f['W0_J_m3']:g} J/m^3 on the {f['volume']} volume" if role[-1] == "damage" else "")]
        cases.append(case)
    return cases


def readings(design_name="study"):
    """{configuration: the reading it stands for} (the report's descriptions)."""
    return {c[0]: c[4] for c in DESIGNS[design_name]["configurations"]}


# --- the cost estimate
def check_scene(dem2d, scene, cwd):
    """(discs, dt_crit) from `dem2d check` of a scene (a loose preparation: it reads no file)."""
    r = scene.check(dem2d, Path(cwd) / "_cost_check.toml")
    (Path(cwd) / "_cost_check.toml").unlink()
    return r["discs"], r["dt_crit_s"]


def paper_rates(dem2d, costs, tmp):
    """Per grain type, from the paper campaign's measured CPU seconds (workflow/costs.json): the shear
    runs' CPU seconds per particle-step, and the preparations' CPU seconds with their discs and dt_crit."""
    rates = {}
    p = ms.PROFILES["paper"]
    duration = p["shear_displacement_m"] / sc.DEFAULTS["shear_velocity_m_s"]
    for grain in ("C3", "C4", "C5A"):
        discs, dt_crit = check_scene(dem2d, ms.preparation_case("paper", p, grain, "loose").scene, tmp)
        steps = math.ceil(duration / (sc.DEFAULTS["dt_fraction"] * dt_crit))
        shear = [v["cpu_s"] for k, v in costs.items() if re.fullmatch(rf"paper/{grain}_(loose|dense)_c[sv]_(no)?damage", k)]
        preps = [costs[f"paper/{grain}_{s}"]["cpu_s"] for s in STATES]
        rates[grain] = {"per_particle_step": sum(shear) / len(shear) / (discs * steps), "prep_cpu_s": sum(preps) / len(preps),
                        "discs": discs, "dt_crit": dt_crit, "runs": len(shear)}
    return rates


def estimate(design_name, dem2d, costs_path):
    design = DESIGNS[design_name]
    costs = json.loads(Path(costs_path).read_text())["cases"]
    tmp = REPO / "build"
    tmp.mkdir(exist_ok=True)
    rates = paper_rates(dem2d, costs, tmp)
    cases = study_cases(design_name)
    loose = {(c.factors["role"], c.factors["seed"], c.factors["size_scale"], c.factors["grains_per_15mm"]): c for c in cases
             if c.factors["role"].endswith("_loose")}
    checked, rows = {}, []
    for c in cases:
        grain = c.factors["role"].split("_")[0]
        key = (grain, c.factors["size_scale"], c.factors["grains_per_15mm"], c.factors["seed"])
        if key not in checked:
            checked[key] = check_scene(dem2d, loose[(f"{grain}_loose", key[3], key[1], key[2])].scene, tmp)
        discs, dt_crit = checked[key]
        r = rates[grain]
        if c.factors["kind"] == "preparation":
            cpu = r["prep_cpu_s"] * discs / r["discs"] * r["dt_crit"] / dt_crit
        else:
            steps = math.ceil(design["shear_displacement_m"] / sc.DEFAULTS["shear_velocity_m_s"] / (STUDY_DT_FRACTION * dt_crit))
            cpu = r["per_particle_step"] * discs * steps
        rows.append((c.name, list(c.factors["configurations"])[0], c.factors["kind"], discs, cpu))
    return rates, rows


def print_cost(design_name, dem2d, costs_path):
    rates, rows = estimate(design_name, dem2d, costs_path)
    print("CPU seconds per particle-step of the paper's shear runs (workflow/costs.json / dem2d check):")
    for g, r in rates.items():
        print(f"  {g}: {r['per_particle_step'] * 1e9:.1f} ns over {r['runs']} runs; preparation {r['prep_cpu_s']:.1f} s at {r['discs']} discs")
    print(f"{'configuration':<14} {'scenes':>6} {'shear':>6} {'CPU s':>9}   (scenes first written for it; shared ones count once)")
    total = 0.0
    for config in dict.fromkeys(c for _, c, _, _, _ in rows):
        mine = [r for r in rows if r[1] == config]
        cpu = sum(r[4] for r in mine)
        total += cpu
        print(f"{config:<14} {len(mine):>6} {sum(r[2] == 'shear' for r in mine):>6} {cpu:>9.0f}")
    print(f"{'total':<14} {len(rows):>6} {sum(r[2] == 'shear' for r in rows):>6} {total:>9.0f}   = {total / 3600:.2f} CPU-hours")
    return 0


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--design", default="study", choices=sorted(DESIGNS))
    ap.add_argument("--out", help="scene folder (default validation/shear/scenes/<campaign>)")
    ap.add_argument("--check", action="store_true", help="only compare with the committed scenes")
    ap.add_argument("--cost", action="store_true", help="print the estimated CPU time per configuration and in total")
    ap.add_argument("--dem2d", default=str(REPO / "build" / "bin" / "dem2d"))
    ap.add_argument("--costs", default=str(REPO / "workflow" / "costs.json"))
    args = ap.parse_args()
    if args.cost:
        return print_cost(args.design, args.dem2d, args.costs)
    campaign = DESIGNS[args.design]["campaign"]
    stale = write_campaign(study_cases(args.design), args.out or SCENES / campaign, GENERATOR, campaign, check=args.check)
    if args.check and stale:
        print("scenes out of date with make_study_scenes.py:\n  " + "\n  ".join(stale[:20]), file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
