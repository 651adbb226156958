"""What examples/bonded_column shows, read with python/dem2d: usage  look.py OUT_DIR.
Prints the floor's force against the column's weight; exits 1 unless they agree to 1e-6 and the
column is at rest (kinetic energy below 1e-9 of the weight times a disc diameter)."""

import math
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "python"))  # python/dem2d: a user script, run without PYTHONPATH
from dem2d import load_run  # noqa: E402

run = load_run(sys.argv[1])
state = run.final_state
mass = float(sum(2650.0 * math.pi * r * r * 1.0e-3 for r in state["radius"]))  # rho pi r^2 t
weight = mass * 9.81
floor = -run.timeseries["floor_fy_N"][-1]  # the discs press the floor down: fy < 0
kinetic = run.timeseries["kinetic_J"][-1]
print(f"floor force {floor:.9g} N, weight {weight:.9g} N, relative difference {floor / weight - 1:.2e}; "
      f"kinetic energy {kinetic:.3g} J; {int(run.timeseries['contacts'][-1])} contacts (the two bottom discs on the floor)")
sys.exit(0 if abs(floor / weight - 1) < 1e-6 and kinetic < 1e-9 * weight * 3e-4 else 1)
