#!/usr/bin/env bash
# The two kinetic energies of timeseries.csv (docs/scene_reference.md, "The two kinetic energies"), on
# a free disc falling from rest under gravity, whose scheme values are closed forms: with
# v_{-1/2} = -g dt/2 the leapfrog gives v_{n+1/2} = g (n + 1/2) dt and the whole-step v_n = g n dt, so
#   kinetic_whole_step_J = m (g t)^2 / 2          (the velocity state_final.csv writes)
#   kinetic_J            = m g^2 (t^2 - dt^2/4) / 2  (v_{n-1/2} . v_{n+1/2}, the energy audit's)
# at t = n dt. Tolerance 1e-9 relative: the 12 significant digits of timeseries.csv.
set -u
dem2d=$1
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
cat > "$tmp/fall.toml" <<'TOML'
[time]
dt_s = 1.0e-6
duration_s = 1.0e-3
[domain]
gravity_m_s2 = [0.0, -9.81]
[material]
density_kg_m3 = 2500.0
thickness_m = 0.001
kn_N_m = 1.0e5
kt_N_m = 0.8e5
friction = 0.5
damping_ratio = 0.1
[[disc]]
x_m = 0.0
y_m = 0.0
radius_m = 0.001
[output]
interval_steps = 100
TOML
"$dem2d" run "$tmp/fall.toml" --out "$tmp/out" --quiet || { echo "FAIL: run"; exit 1; }
python3 - "$tmp/out" <<'PY'
import csv, math, sys
out = sys.argv[1]
rows = list(csv.DictReader(l for l in open(f"{out}/timeseries.csv") if not l.startswith("#")))
state = next(csv.DictReader(l for l in open(f"{out}/state_final.csv") if not l.startswith("#")))
g, dt, m = 9.81, 1.0e-6, 2500.0 * math.pi * 1e-6 * 1e-3
worst = 0.0
for r in rows[1:]:
    t = float(r["time_s"])
    whole, leap = 0.5 * m * (g * t) ** 2, 0.5 * m * g * g * (t * t - dt * dt / 4)
    worst = max(worst, abs(float(r["kinetic_whole_step_J"]) - whole) / whole, abs(float(r["kinetic_J"]) - leap) / leap)
t = float(rows[-1]["time_s"])
v_state = float(state["vy"])
if worst > 1e-9 or abs(v_state + g * t) > 1e-9 * g * t:
    sys.exit(f"FAIL: largest relative error {worst:.3g}; state_final vy {v_state!r}, whole-step -g t = {-g * t!r}")
print(f"PASS: kinetic_J and kinetic_whole_step_J match the scheme's closed forms (largest relative error {worst:.2g}); state_final.csv holds v_n")
PY
