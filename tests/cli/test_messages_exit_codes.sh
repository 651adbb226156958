#!/usr/bin/env bash
# Issue 16 items 7 and 11: a directory given as a scene or discs file is "a folder, not a file" (not
# "9223372036854775807 bytes"), exit 2; `dem2d bench --n abc` and `--steps 1e20` are usage errors
# (exit 2), not "stoi"/"stol" failures (exit 1); an output folder that cannot be created is exit 2
# (as docs/scene_reference.md says); a requested state time after the end of the run is reported on
# stderr and in summary.json (state_times_not_reached_s); a newline in the scene's path does not make
# state_final.csv unreadable by dem2d itself.
set -u
dem2d=$1; src=$2
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
expect() {  # $1 what, $2 exit code, $3 message pattern, then the command
  local what=$1 want=$2 pattern=$3; shift 3
  "$@" > "$tmp/out" 2> "$tmp/err"; local code=$?
  [ "$code" -eq "$want" ] || fail "$what: exit code $code, expected $want: $(head -c 300 "$tmp/err")"
  grep -q -- "$pattern" "$tmp/err" || fail "$what: the message does not say '$pattern': $(head -c 300 "$tmp/err")"
}
mkdir "$tmp/scene.toml"
expect "a folder as the scene" 2 "is a folder, not a file" "$dem2d" run "$tmp/scene.toml" --out "$tmp/o1"
scene=$src/validation/analytic/scenes/disc_on_incline.toml
mkdir "$tmp/in" "$tmp/in/discs.csv"
sed 's/^\[\[disc\]\]/[discs_file]\npath = "discs.csv"\n\n[[disc]]/' "$scene" > "$tmp/in/with_file.toml"
expect "a folder as the discs file" 2 "discs.csv: is a folder, not a file" "$dem2d" check "$tmp/in/with_file.toml"
expect "bench --n abc" 2 "needs whole numbers" "$dem2d" bench --n abc
expect "bench --steps 1e20" 2 "needs whole numbers" "$dem2d" bench --steps 1e20
expect "bench --n -5" 2 "needs whole numbers" "$dem2d" bench --n 100,-5
expect "an output folder that cannot be created" 2 "cannot create the output folder" "$dem2d" run "$scene" --out /proc/dem2d_no_such_dir/out
sed 's/^duration_s = .*/duration_s = 0.002\n/' "$scene" > "$tmp/late.toml"
printf '\n[output]\nstate_times_s = [0.001, 5.0]\n' >> "$tmp/late.toml"
expect "a state time after the end" 0 "state time 5 s is after the end of the run" "$dem2d" run "$tmp/late.toml" --out "$tmp/late"
python3 - "$tmp/late/summary.json" <<'PY' || fail "summary.json does not list the state time not reached"
import json, sys
s = json.load(open(sys.argv[1]))
sys.exit(0 if s["state_times_not_reached_s"] == [5.0] else 1)
PY
[ -e "$tmp/late/state_t1.000000e-03.csv" ] || fail "the state time within the run was not written"
# a newline in the scene's path does not break the CSV files (it is written as '?' in their comments)
mkdir "$tmp/new
line"
cp "$scene" "$tmp/new
line/scene.toml"
"$dem2d" run "$tmp/new
line/scene.toml" --out "$tmp/nl" --quiet || fail "a scene in a folder with a newline in its name"
grep -v '^#' "$tmp/nl/state_final.csv" | awk -F, 'NF != 11 { bad = 1 } END { exit bad }' || fail "state_final.csv has a broken line"
grep -v '^#' "$tmp/nl/timeseries.csv" | awk -F, 'NR == 1 { n = NF } NF != n { bad = 1 } END { exit bad }' || fail "timeseries.csv has a broken line"
printf '[discs_file]\npath = "nl/state_final.csv"\n' > "$tmp/reuse.toml"
sed -n '/^\[time\]/,/^damping_ratio/p' "$scene" >> "$tmp/reuse.toml"
"$dem2d" check "$tmp/reuse.toml" > /dev/null || fail "dem2d cannot read back the state_final.csv of that run"
echo "PASS"
