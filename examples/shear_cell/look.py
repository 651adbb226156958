"""What examples/shear_cell shows, read with python/dem2d: usage  look.py OUT_DIR.
Prints the lid force, the shear force and the friction ratio over the last half of the run; exits 1
unless the servo holds the lid near 6.66 N and the floor has sheared the sample."""

import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "python"))  # python/dem2d: a user script, run without PYTHONPATH
from dem2d import load_run  # noqa: E402

run = load_run(sys.argv[1])
ts = run.timeseries
late = ts["time_s"] >= 0.5 * ts["time_s"][-1]
normal = ts["lid_fy_N"][late].mean()
shear = -ts["floor_fx_N"][late].mean()  # the discs resist the floor's +x motion
print(f"shear displacement {ts['floor_dx_m'][-1] * 1e3:.2f} mm; last half: lid force {normal:.3f} N "
      f"(servo target 6.66 N), mean shear force {shear:.3f} N, tau/sigma_n = {shear / normal:.2f}; "
      f"discs broken off: {int(ts['breaks'][-1])}; lid height {(2.6e-3 + ts['lid_dy_m'][-1]) * 1e3:.2f} mm")
sys.exit(0 if abs(normal / 6.66 - 1) < 0.05 and ts["floor_dx_m"][-1] > 0.9e-3 else 1)
