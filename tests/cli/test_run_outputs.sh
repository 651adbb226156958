#!/usr/bin/env bash
# dem2d run writes the documented outputs; a bad scene exits 2 and writes nothing.
set -u
dem2d=$1; src=$2
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
"$dem2d" run "$src/validation/analytic/scenes/disc_on_incline.toml" --out "$tmp/out" --quiet || fail "run failed"
for f in timeseries.csv summary.json state_final.csv; do [ -s "$tmp/out/$f" ] || fail "missing $f"; done
head -3 "$tmp/out/timeseries.csv" | grep -q "units" || fail "time series header lacks units"
grep -q '"status": "completed"' "$tmp/out/summary.json" || fail "summary status"
ls "$tmp/out" | grep -q '\.tmp$' && fail "temporary files left behind"
# the written state is a valid input: a scene that reads it runs
cat > "$tmp/reuse.toml" <<TOML
[time]
dt_fraction = 0.1
duration_s = 1e-4
[domain]
gravity_m_s2 = [0.0, -9.81]
[material]
density_kg_m3 = 2650.0
thickness_m = 1e-3
kn_N_m = 1.0e4
kt_N_m = 1.0e4
friction = 0.4
damping_ratio = 0.3
[discs_file]
path = "out/state_final.csv"
TOML
"$dem2d" check "$tmp/reuse.toml" > /dev/null || fail "the written state does not load"
printf '[time]\ndt_fraction = 0.1\n' > "$tmp/bad.toml"
"$dem2d" run "$tmp/bad.toml" --out "$tmp/never" 2> "$tmp/err"; code=$?
[ "$code" -eq 2 ] || fail "bad scene exit code $code"
[ ! -e "$tmp/never" ] || fail "output folder created for a bad scene"
grep -q "bad.toml" "$tmp/err" || fail "error does not name the file"
# an output folder that cannot be created gives a clear error before the run starts (exit 2); as root
# permissions do not stop us, so use a path under /proc
"$dem2d" run "$src/validation/analytic/scenes/disc_on_incline.toml" --out /proc/dem2d_no_such_dir/out 2> "$tmp/err2"; code=$?
[ "$code" -eq 2 ] || fail "unwritable output folder: exit code $code"
grep -q "cannot create the output folder\|not writable" "$tmp/err2" || fail "unwritable output folder: unclear message"
echo "PASS"
