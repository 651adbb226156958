#!/usr/bin/env python3
"""Writes the per-grain-type golden regression scenes (reference_data/golden/scenes/grains_*.toml).

    python3 tests/golden/make_grain_scenes.py            rewrite them
    python3 tests/golden/make_grain_scenes.py --check    exit 1 if a committed scene differs

For each grain type of the paper's matrix (Single, C3, C4, C5A, CMIX): a small preparation (random
grains pressed by a servo platen for a fixed time) and a short shear run that starts from it (the
sawtooth floor moving under a glued, load-controlled top, continued from the preparation's contacts
file as the shear campaigns are, damage on with a low W0 so that discs
break within the run). REGRESSION scenes, not validations: they exist so that `make test` catches a
change of any grain type's trajectory in seconds (tests/golden/golden.py, CTest label golden).

The domain is 6 mm wide like the quick shear profile, so that each type's neighbour grid has the same
number of cell columns as its quick campaign: C5A is the only type with more than 16 columns, where
the grid numbers its cells in strips (solver/contact/neighbour_list.hpp). A change there is exactly the
kind that once changed the C5A quick campaign alone, unnoticed by `make test` (issue 13).
Standard library only.
"""

import argparse
import sys
from pathlib import Path

SCENES = Path(__file__).resolve().parents[2] / "reference_data" / "golden" / "scenes"
TYPES = ["Single", "C3", "C4", "C5A", "CMIX"]
WIDTH = 0.006        # m, the quick profile's periodic width
TEETH = 7            # the quick profile's sawtooth: 7 teeth in 6 mm
COUNT = 24           # grains
TOP = 0.0036         # m, the platen's start height (the sample region ends 0.1 mm below it)
LOAD = 13.32         # N, the quick profile's platen load (33.3 N per 15 mm over 6 mm)

COMMON = f"""[domain]
periodic_width_m = {WIDTH}
gravity_m_s2 = [0.0, -9.81]

[material]
density_kg_m3 = 2650.0
thickness_m = 0.001
kn_N_m = 1.2e6
kt_N_m = 1.2e6
friction = 0.4
damping_ratio = 0.1
"""


def floor(velocity):
    return f"""[[wall]]
name = "floor"
shape = "sawtooth"
base_y_m = 0.0
tooth_period_m = {WIDTH / TEETH!r}
face_angle_deg = 45.0
velocity_m_s = [{velocity}, 0.0]
"""


def header(what):
    return ("# Golden REGRESSION scene (reference_data/golden/README.md), written by tests/golden/make_grain_scenes.py:\n"
            f"# {what}\n# Not a physical case; its outputs are this code's own earlier outputs.\n")


def prepare(grain):
    return header(f"{grain}: {COUNT} grains pressed by a servo platen for 4 ms (not to rest).") + f"""[scene]
name = "golden_{grain}_prepare"

[time]
dt_fraction = 0.2
duration_s = 4.0e-3

{COMMON}
[[sample]]
grains = "{grain}"
count = {COUNT}
region_m = [0.0, 0.0004, {WIDTH}, {TOP - 1e-4!r}]
seed = 11
size_scale = 2.0

{floor(0.0)}
[[wall]]
name = "top"
point_m = [0.0, {TOP}]
normal = [0.0, -1.0]
motion = "servo"
load_N = [0.0, -{LOAD}]
servo_max_speed_m_s = 0.5

[output]
interval_steps = 2000
"""


def shear(grain):
    clusters = "" if grain == "Single" else f'clusters_path = "../out/grains_{grain}_prepare/clusters_final.toml"\n'
    damage = "" if grain == "Single" else "\n[damage]\nW0_J_m3 = 5.0e5\ndeclustering = \"table\"\n"
    return header(f"{grain}: the prepared sample sheared for 2 ms at 0.1 m/s under a glued load platen"
                  + ("" if grain == "Single" else ", damage with W0 = 5e5 J/m^3") + ".") + f"""[scene]
name = "golden_{grain}_shear"

[time]
dt_fraction = 0.1
duration_s = 2.0e-3

{COMMON}
[discs_file]
path = "../out/grains_{grain}_prepare/state_final.csv"
{clusters}contacts_path = "../out/grains_{grain}_prepare/contacts_final.csv"
sliding_work = "reset"

{floor(0.1)}
[[wall]]
name = "top"
point_from_discs_file = true
normal = [0.0, -1.0]
glue = "touching"
motion = "load"
load_N = [0.0, -{LOAD}]
mass_kg = 2.0e-5
{damage}
[output]
interval_steps = 1000
layers = 5
"""


def scenes():
    out = {}
    for g in TYPES:
        out[f"grains_{g}_prepare.toml"] = prepare(g)
        out[f"grains_{g}_shear.toml"] = shear(g)
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--check", action="store_true")
    a = ap.parse_args()
    stale = []
    for name, text in scenes().items():
        path = SCENES / name
        if a.check:
            if not path.exists() or path.read_text() != text:
                stale.append(name)
        else:
            path.write_text(text)
    if stale:
        print("make_grain_scenes: stale (rerun tests/golden/make_grain_scenes.py): " + ", ".join(stale))
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
