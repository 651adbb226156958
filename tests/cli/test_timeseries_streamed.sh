#!/usr/bin/env bash
# Issue 16 item 12: timeseries.csv is streamed to disk as the rows are made, and checkpoints hold the
# state, not the history: an 11-disc run of 34k steps with a row every step (and a checkpoint every
# 20 rows) takes seconds, not the 38.5 s of a checkpoint holding the whole series; its checkpoint is
# no larger than that of a run a quarter as long; a run killed midway has left its rows on disk
# (the resume of a killed run, bit-identical: test_kill_resume.sh).
set -u
dem2d=$1; src=$2
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
scene() {  # $1 file, $2 duration (s); dt = 0.1 dt_crit = 1.0117e-6 s
  { cat <<TOML
[time]
dt_fraction = 0.1
duration_s = $2
[domain]
gravity_m_s2 = [0.0, -9.81]
[material]
density_kg_m3 = 2650.0
thickness_m = 1e-3
kn_N_m = 1.0e4
kt_N_m = 1.0e4
friction = 0.4
damping_ratio = 0.3
[[wall]]
name = "floor"
point_m = [0.0, 0.0]
normal = [0.0, 1.0]
[output]
interval_steps = 1
TOML
  for k in $(seq 0 10); do printf '[[disc]]\nx_m = %s\ny_m = 4.99e-4\nradius_m = 5.0e-4\n' "$(python3 -c "print($k * 1.1e-3)")"; done; } > "$1"
}
scene "$tmp/long.toml" 3.44e-2
scene "$tmp/short.toml" 8.6e-3
scene "$tmp/longer.toml" 3.44e-1
t0=$(date +%s.%N)
"$dem2d" run "$tmp/long.toml" --out "$tmp/long" --quiet || fail "long run"
took=$(python3 -c "print(round($(date +%s.%N) - $t0, 1))")
rows=$(grep -vc '^#' "$tmp/long/timeseries.csv")
[ "$rows" -gt 34000 ] || fail "only $rows time-series lines"
python3 -c "import sys; sys.exit(0 if $took < 10 else 1)" || fail "34k steps with a row every step took $took s"
"$dem2d" run "$tmp/short.toml" --out "$tmp/short" --quiet || fail "short run"
a=$(stat -c %s "$tmp/short/checkpoint.bin"); b=$(stat -c %s "$tmp/long/checkpoint.bin")
python3 -c "import sys; sys.exit(0 if $b <= 1.05 * $a else 1)" || fail "checkpoint of $b bytes after 34k steps, $a after 8.5k: it grows with the run"
# killed midway: the rows made so far are on disk (up to the last checkpoint at least)
"$dem2d" run "$tmp/longer.toml" --out "$tmp/killed" --quiet & pid=$!
sleep 1; kill -9 "$pid" 2> /dev/null || fail "the run ended before the kill"; wait "$pid"
lines=$(grep -vc '^#' "$tmp/killed/timeseries.csv" 2> /dev/null || echo 0)
[ "$lines" -gt 20 ] || fail "after a SIGKILL midway timeseries.csv holds $lines lines"
echo "PASS: 34k steps, a row each, in $took s; checkpoint $b bytes (long) vs $a (short); $lines rows on disk at the kill"
