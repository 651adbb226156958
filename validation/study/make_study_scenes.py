#!/usr/bin/env python3
"""Writes the scenes of the reproduction study (issue 17 item 4), the campaign `study`.

    python3 -m validation.study.make_study_scenes            rewrite validation/shear/scenes/study/
    python3 -m validation.study.make_study_scenes --check    exit 1 if a committed scene differs
    python3 -m validation.study.make_study_scenes --cost     the estimated CPU time per configuration
    python3 -m validation.study.make_study_scenes --design toy --out DIR   the toy campaign (tests)

    (from the repository root, or with it on PYTHONPATH: docs/architecture.md "Outside the solver")

The study varies the paper's open choices one factor at a time around a base (the paper profile's
reading: size scale 2, the paper's 500 grains per 15 mm, W0 = 1e7 J/m^3, 33.3 N per 15 mm = 2220 N/m,
the paper's preparation), each configuration at the same three sample seeds (common random numbers:
two configurations differ by their factor, not by their samples):

    base         C3: loose/dense x CS/CV x damage/no damage; C4 and C5A: dense CS and CV with damage
    W0_5e6, W0_2p5e6        C3 damage runs at W0 = 5e6, 2.5e6 J/m^3 (the no-damage twins: base's)
    scale1       the base's runs at size scale 1 (500 grains per 15 mm: a bed of about 3 mm); with
                 C4 and C5A, the angularity claim at both scales
    scale1_tall  size scale 1 with 2250 grains per 15 mm (a 13-15 mm bed: 500 grains make 3.1 mm,
                 issue 17): C3 dense CS with and without damage, dense CV with damage
    load_35kPa, load_280Npm C3 dense CS/CV with and without damage at 35 N/m (35 kPa over 1 mm) and at
                 280 N/m (the geometric mean of 35 and 2220 N/m); the samples consolidated at that load
    loose_mu0p2, loose_slow loose samples that may keep contact under constant volume: consolidated
                 with friction 0.2 instead of 0.4 (the friction while consolidating sets how loose the
                 packing stays, and the dense sample is the friction-0 limit), or with the platen 10x
                 slower (0.05 m/s: the rate); C3 loose CS without damage, CV with and without damage.
                 The load is not a variant: at 2.22 MPa the overlaps are 0.1-0.2 % of a diameter, so a
                 higher consolidation load changes the packing elastically only

Every scene is 4 teeth of exactly 3D wide: 7.2 mm (3D = 1.8 mm) at size scale 2, 3.6 mm (0.9 mm) at
size scale 1, so a scale-1 scene is its scale-2 twin shrunk by half (same stress, same grains per tooth),
with the grain count of the paper's bed per width (240 for 500 per 15 mm), the paper's 6.3 mm of
shear. A scene shared by configurations (a preparation, a no-damage run) is written once and lists
them all. The case factors are in each scene's comment block `# study.<key> = <TOML value>` (read by
validation/study/study_cases.py), never in its file name. Standard library only.
"""

import argparse
import json
import math
import re
import subprocess
import sys
from pathlib import Path

from validation.shear import make_scenes as ms
from validation.study import study_cases

HERE = Path(__file__).resolve().parent
REPO = HERE.parents[1]

STATES, BCS = ("loose", "dense"), ("cs", "cv")
PAPER_LOAD = ms.PAPER["normal_force_N"] / ms.PAPER["width_m"]

# factor names (the keys of a configuration) and the base's levels
BASE = {"size_scale": 2.0, "grains_per_15mm": 500, "W0_J_m3": 1e7, "load_N_per_m": PAPER_LOAD, "preparation": "paper"}
# the slow platen covers the ~15 mm above the loose grains in 0.3 s, the paper preparation's whole
# allowance (measured: it had just met the sample at 0.3 s, 2.9 N of 16 N); it may take 1 s
PREPARATIONS = {"paper": {}, "friction_0.2": {"prep_friction": 0.2},
                "platen_0.05_m_s": {"servo_max_speed_m_s": 0.05, "prepare_max_duration_s": 1.0}}


def full(grain):
    return [(grain, s, b, d) for s in STATES for b in BCS for d in ("nodamage", "damage")]


def damage_only(roles):
    return [r for r in roles if r[3] == "damage"]


def dense_damage(grain):
    return [(grain, "dense", b, "damage") for b in BCS]


# The study's shear step, dt / dt_crit: the one it ran at (reports/study/provenance.csv). Pinned, so a
# later change of the shear scenes' default step (make_scenes.COMMON) leaves the study's scenes and
# their recorded hashes as they were run.
STUDY_DT_FRACTION = 0.1

DESIGNS = {
    "study": {
        "campaign": "study", "width_m": 0.0072, "shear_displacement_m": ms.PAPER["shear_displacement_m"], "seeds": [1001, 1002, 1003],
        "configurations": [
            ("base", {}, full("C3") + dense_damage("C4") + dense_damage("C5A")),
            ("W0_5e6", {"W0_J_m3": 5e6}, full("C3")),
            ("W0_2p5e6", {"W0_J_m3": 2.5e6}, full("C3")),
            ("scale1", {"size_scale": 1.0}, full("C3") + dense_damage("C4") + dense_damage("C5A")),
            ("scale1_tall", {"size_scale": 1.0, "grains_per_15mm": 2250},
             [("C3", "dense", "cs", "nodamage"), ("C3", "dense", "cs", "damage"), ("C3", "dense", "cv", "damage")]),
            ("load_35kPa", {"load_N_per_m": 35.0}, [("C3", "dense", b, d) for b in BCS for d in ("nodamage", "damage")]),
            ("load_280Npm", {"load_N_per_m": 280.0}, [("C3", "dense", b, d) for b in BCS for d in ("nodamage", "damage")]),
            ("loose_mu0p2", {"preparation": "friction_0.2"},
             [("C3", "loose", "cs", "nodamage"), ("C3", "loose", "cv", "nodamage"), ("C3", "loose", "cv", "damage")]),
            ("loose_slow", {"preparation": "platen_0.05_m_s"},
             [("C3", "loose", "cs", "nodamage"), ("C3", "loose", "cv", "nodamage"), ("C3", "loose", "cv", "damage")]),
        ],
    },
    # a few tiny scenes (seconds of CPU) with the study's structure, for the end-to-end test
    "toy": {
        "campaign": "study-toy", "width_m": 0.0036, "shear_displacement_m": 0.4e-3, "seeds": [1, 2, 3],
        "prepare_max_duration_s": 0.05,
        "base": {"grains_per_15mm": 100, "W0_J_m3": 2e5},
        "configurations": [
            ("base", {}, full("C3") + [("C4", "dense", "cs", "damage"), ("C5A", "dense", "cs", "damage")]),
            ("W0_1e5", {"W0_J_m3": 1e5}, [("C3", s, "cs", d) for s in STATES for d in ("nodamage", "damage")]),
        ],
    },
}


def config_factors(design, changes):
    return {**BASE, **design.get("base", {}), **changes}


def profile(design, f):
    """The make_scenes profile of one configuration."""
    # the width scales with the size: 4 teeth of 3D at every size scale, so a size-scale-1 scene is
    # the size-scale-2 scene shrunk by half (same grains per tooth, same load per width = same stress)
    width = design["width_m"] * f["size_scale"] / BASE["size_scale"]
    grains = round(f["grains_per_15mm"] * width / ms.PAPER["width_m"])
    p = {"width_m": width, "grains": grains, "shear_displacement_m": design["shear_displacement_m"],
         "size_scale": f["size_scale"], "load_N_per_m": f["load_N_per_m"], **PREPARATIONS[f["preparation"]]}
    # the random grains' region: the paper profile's 28 mm for 500 grains per 15 mm at size scale 2,
    # scaled by the solid area per width, above the teeth
    paper = ms.PROFILES["paper"]
    free = paper["region_top_m"] - ms.tooth_height(paper)
    p["region_top_m"] = ms.tooth_height(p) + free * (f["grains_per_15mm"] / 500) * (f["size_scale"] / 2) ** 2
    return p


def scene_key(role, seed, f):
    """The factors a scene depends on: W0 only for a damage run."""
    return (role, seed, f["size_scale"], f["grains_per_15mm"], f["load_N_per_m"], f["preparation"],
            f["W0_J_m3"] if role[-1] == "damage" else None)


def toml_value(v):
    return json.dumps(v) if isinstance(v, str) else repr(float(v)) if isinstance(v, float) else str(v)


def metadata(role, seed, f, configs, design):
    grain, state = role[0], role[1]
    kind = "preparation" if len(role) == 2 else "shear"
    lines = ["# Study factors (validation/study/study_cases.py reads these `# study.` lines; dem2d ignores comments):",
             f"# study.kind = {toml_value(kind)}",
             f"# study.role = {toml_value('_'.join(role))}",
             f"# study.seed = {seed}"]
    for key in ("size_scale", "grains_per_15mm", "load_N_per_m", "preparation"):
        lines.append(f"# study.{key} = {toml_value(f[key])}")
    if role[-1] == "damage":
        lines.append(f"# study.W0_J_m3 = {toml_value(f['W0_J_m3'])}")
    for name, changes in configs:
        levels = ", ".join(f"{k} = {toml_value(v)}" for k, v in config_factors(design, changes).items())
        varied = ", ".join(json.dumps(k) for k in changes)
        lines.append(f"# study.configuration.{name} = {{{levels}, varies = [{varied}]}}")
    return "\n".join(lines) + "\n"


def reading(f, width):
    """One comment line: this scene's levels of the open choices (they override the generic lines of
    make_scenes.py's header below where the two differ)."""
    return (f"# This scene's reading (it overrides the open-choice lines below where they differ): size_scale = {f['size_scale']:g}, "
            f"{f['grains_per_15mm']} grains per 15 mm ({round(f['grains_per_15mm'] * width / ms.PAPER['width_m'])} in "
            f"{width * 1e3:g} mm), load {f['load_N_per_m']:g} N/m, preparation {f['preparation']}\n")


def retitle(text, campaign, what, meta, line):
    rest = ms.body(text)  # make_scenes' own first lines name make_scenes and its factors
    return (f"# dem2d scene, generated by validation/study/make_study_scenes.py (campaign {campaign}) from make_scenes.py's "
            f"functions; edit those scripts, not this file.\n# Study: {what}\n" + meta + line + rest)


def generate(design_name):
    """{case: scene text} of a design."""
    design = DESIGNS[design_name]
    campaign = design["campaign"]
    scenes = {}          # key -> [name, role, seed, factors, [(config, changes)]]
    order = []

    def want(role, seed, f, config, changes):
        key = scene_key(role, seed, f)
        if key not in scenes:
            scenes[key] = [f"{config}_s{seed}_{'_'.join(role)}", role, seed, f, []]
            order.append(key)
        if config not in [c for c, _ in scenes[key][4]]:
            scenes[key][4].append((config, changes))
        return scenes[key][0]

    for config, changes, roles in design["configurations"]:
        f = config_factors(design, changes)
        for seed in design["seeds"]:
            for role in roles:
                grain, state = role[0], role[1]
                want((grain, "loose"), seed, f, config, changes)
                if state == "dense":
                    want((grain, "dense"), seed, f, config, changes)
                want(role, seed, f, config, changes)
    saved = dict(ms.COMMON)
    if "prepare_max_duration_s" in design:
        ms.COMMON["prepare_max_duration_s"] = design["prepare_max_duration_s"]
        ms.COMMON["dense_min_duration_s"] = min(ms.COMMON["dense_min_duration_s"], design["prepare_max_duration_s"] / 10)
    try:
        out = {}
        for key in order:
            name, role, seed, f, configs = scenes[key]
            p = profile(design, f)
            grain = role[0]
            meta = metadata(role, seed, f, configs, design)
            prep = lambda state: scenes[scene_key((grain, state), seed, f)][0]  # noqa: E731
            if role[1:] == ("loose",):
                _, text = ms.loose_scene(campaign, p, grain, name=name, seed=seed)
                what = f"{grain} loose preparation, seed {seed}"
            elif role[1:] == ("dense",):
                _, text = ms.dense_scene(campaign, p, grain, name=name, loose_case=prep("loose"))
                what = f"{grain} dense preparation, seed {seed}"
            else:
                _, text = ms.shear_scene(campaign, p, grain, role[1], role[2], role[3], name=name, prep_case=prep(role[1]),
                                         W0=f["W0_J_m3"] if role[-1] == "damage" else None, dt_fraction=STUDY_DT_FRACTION)
                what = f"{'_'.join(role)}, seed {seed}"
            out[name] = retitle(text, campaign, what + "; configurations " + ", ".join(c for c, _ in configs), meta,
                                reading(f, p["width_m"]))
        return out
    finally:
        ms.COMMON.clear()
        ms.COMMON.update(saved)


# --- the cost estimate
def check_scene(dem2d, text, cwd):
    """(discs, dt_crit) from `dem2d check` of a scene text (a preparation: it reads no file)."""
    path = Path(cwd) / "_cost_check.toml"
    path.write_text(text)
    try:
        out = subprocess.run([dem2d, "check", str(path)], capture_output=True, text=True)
    finally:
        path.unlink()
    m = re.search(r"ok: (\d+) discs.*dt_crit \(([0-9.e+-]+) s\)", out.stdout)
    if not m:
        raise RuntimeError(f"dem2d check: {out.stdout}{out.stderr}")
    return int(m.group(1)), float(m.group(2))


def paper_rates(dem2d, costs, tmp):
    """Per grain type, from the paper campaign's measured CPU seconds (workflow/costs.json):
    the shear runs' CPU seconds per particle-step (particle-steps: discs x duration / (shear
    dt_fraction x dt_crit), discs and dt_crit by `dem2d check` of the paper's loose preparation),
    and the preparations' CPU seconds (mean of loose and dense) with their discs and dt_crit."""
    rates = {}
    p = ms.PROFILES["paper"]
    duration = p["shear_displacement_m"] / ms.COMMON["shear_velocity_m_s"]
    for grain in ("C3", "C4", "C5A"):
        discs, dt_crit = check_scene(dem2d, ms.loose_scene("paper", p, grain)[1], tmp)
        steps = math.ceil(duration / (ms.COMMON["shear_dt_fraction"] * dt_crit))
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
    texts = generate(design_name)
    checked = {}
    rows = []
    for name, text in texts.items():
        meta = read_meta_text(text)
        grain, kind = meta["role"].split("_")[0], meta["kind"]
        loose = next(t for n, t in texts.items() if read_meta_text(t)["role"] == f"{grain}_loose"
                     and all(read_meta_text(t)[k] == meta[k] for k in ("seed", "size_scale", "grains_per_15mm", "load_N_per_m", "preparation")))
        key = (grain, meta["size_scale"], meta["grains_per_15mm"], meta["seed"])
        if key not in checked:
            checked[key] = check_scene(dem2d, loose, tmp)
        discs, dt_crit = checked[key]
        r = rates[grain]
        if kind == "preparation":
            cpu = r["prep_cpu_s"] * discs / r["discs"] * r["dt_crit"] / dt_crit
        else:
            steps = math.ceil(design["shear_displacement_m"] / ms.COMMON["shear_velocity_m_s"] / (STUDY_DT_FRACTION * dt_crit))
            cpu = r["per_particle_step"] * discs * steps
        rows.append((name, list(meta["configuration"])[0], kind, discs, cpu))
    return rates, rows


def read_meta_text(text):
    """The `# study.` lines of a scene text as a dict (study_cases.read_meta reads a file)."""
    return study_cases.parse_meta(text)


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


def write(texts, folder, check):
    folder = Path(folder)
    existing = {f.stem for f in folder.glob("*.toml")} if folder.exists() else set()
    stale = [str(folder / f"{n}.toml") for n, t in texts.items()
             if not (folder / f"{n}.toml").exists() or (folder / f"{n}.toml").read_text() != t]
    stale += [str(folder / f"{n}.toml") + " (not generated)" for n in existing - set(texts)]
    if check:
        if stale:
            print("scenes out of date with make_study_scenes.py:\n  " + "\n  ".join(stale), file=sys.stderr)
        return 1 if stale else 0
    folder.mkdir(parents=True, exist_ok=True)
    for n, t in texts.items():   # only the changed ones: a campaign reruns a case whose scene is newer
        path = folder / f"{n}.toml"
        if not path.exists() or path.read_text() != t:
            path.write_text(t)
    for n in existing - set(texts):
        (folder / f"{n}.toml").unlink()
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
    folder = args.out or ms.SCENES / DESIGNS[args.design]["campaign"]
    return write(generate(args.design), folder, args.check)


if __name__ == "__main__":
    sys.exit(main())
