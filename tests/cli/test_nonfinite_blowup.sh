#!/usr/bin/env bash
# Issue 16 item 3: a non-finite energy, force or state is a blow-up wherever it appears: a disc spin
# of 1e200 rad/s (infinite kinetic energy from the start), a velocity, a wall velocity or a wall load
# of 1e308. Each stops with exit code 3, status "blow-up" in summary.json, and no inf, nan or null
# written as data (time series, summary, states).
set -u
dem2d=$1; src=$2
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
scene() {  # $1 name, $2 disc keys, $3 wall keys
  cat > "$tmp/$1.toml" <<TOML
[time]
dt_fraction = 0.1
duration_s = 5e-3
[domain]
gravity_m_s2 = [0.0, -9.81]
[material]
density_kg_m3 = 2650.0
thickness_m = 1e-3
kn_N_m = 1.0e4
kt_N_m = 1.0e4
friction = 0.4
damping_ratio = 0.3
[[disc]]
x_m = 0.0
y_m = 5.0e-4
radius_m = 5.0e-4
$2
[[wall]]
name = "floor"
point_m = [0.0, 0.0]
normal = [0.0, 1.0]
[[wall]]
name = "lid"
point_m = [0.0, 2.0e-3]
normal = [0.0, -1.0]
$3
[output]
interval_steps = 50
TOML
}
scene spin 'omega_rad_s = 1e200' ''
scene fast 'vx_m_s = 1e308' ''
scene wall_speed '' 'velocity_m_s = [1e308, 0.0]'
scene wall_load '' $'motion = "load"\nmass_kg = 1e-3\nload_N = [0.0, -1e308]'
for c in spin fast wall_speed wall_load; do
  "$dem2d" run "$tmp/$c.toml" --out "$tmp/out_$c" --quiet 2> "$tmp/err_$c"; code=$?
  [ "$code" -eq 3 ] || fail "$c: exit code $code, expected 3 ($(cat "$tmp/err_$c"))"
  grep -q '"status": "blow-up"' "$tmp/out_$c/summary.json" || fail "$c: summary.json status is not blow-up"
  grep -q "blow-up at step" "$tmp/err_$c" || fail "$c: no blow-up message on stderr"
  for f in "$tmp/out_$c"/*.csv "$tmp/out_$c/summary.json"; do
    grep -v '^#' "$f" | grep -v blow_up_reason | grep -qiE '(^|[,: ])-?(inf|nan)' && fail "$c: $(basename "$f") holds inf or nan as data"
  done
  grep -v '"last_good_step": null' "$tmp/out_$c/summary.json" | grep -q 'null' && fail "$c: summary.json holds null values"
done
echo "PASS: spin 1e200, velocity, wall velocity and wall load 1e308: exit 3, no non-finite data written"
