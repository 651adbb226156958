#!/usr/bin/env bash
# Issue 16 items 4 and 6: a run owns its output folder. run.json (scene, input hashes, start, status)
# is written first; a folder holding another run's outputs is refused (exit 2) unless --overwrite,
# which removes the old outputs first (and leaves other files alone); --out may not hold the scene's
# inputs; a second run on a folder in use is refused naming the holder's PID, and a lock left by a
# dead process is taken over; a rerun that blows up leaves no earlier state_final.csv behind.
set -u
dem2d=$1; src=$2
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
a=$src/tests/cli/scenes/clusters_collide_and_break.toml
b=$src/validation/analytic/scenes/disc_on_incline.toml
"$dem2d" run "$a" --out "$tmp/out" --quiet || fail "run A"
grep -q '"status": "completed"' "$tmp/out/run.json" || fail "run.json does not say completed"
grep -q '"inputs_key"' "$tmp/out/run.json" || fail "run.json has no input hashes"
ls "$tmp/out" | grep -q '^clusters_final.toml$' || fail "run A wrote no clusters_final.toml"
echo "notes" > "$tmp/out/my_notes.txt"
# scene B into A's folder: refused, nothing touched
"$dem2d" run "$b" --out "$tmp/out" --quiet 2> "$tmp/err"; code=$?
[ "$code" -eq 2 ] || fail "B into A's folder: exit code $code, expected 2"
grep -q "holds the outputs of another run" "$tmp/err" || fail "B into A's folder: unclear message: $(cat "$tmp/err")"
grep -q "clusters_collide_and_break" "$tmp/out/run.json" || fail "the refused run touched run.json"
# a rerun of A itself is refused too (it would mix two runs), but --resume of it is accepted
"$dem2d" run "$a" --out "$tmp/out" --quiet 2> "$tmp/err"; code=$?
[ "$code" -eq 2 ] || fail "A again without --overwrite: exit code $code"
grep -q "same inputs" "$tmp/err" || fail "A again: the message does not say it is the same inputs: $(cat "$tmp/err")"
# --overwrite: A's outputs removed first, other files kept
"$dem2d" run "$b" --out "$tmp/out" --quiet --overwrite || fail "B with --overwrite"
for f in clusters_final.toml breakage_events.csv; do [ ! -e "$tmp/out/$f" ] || fail "$f of run A left beside run B's outputs"; done
[ -e "$tmp/out/my_notes.txt" ] || fail "--overwrite removed a file that is not a dem2d output"
grep -q "disc_on_incline" "$tmp/out/run.json" || fail "run.json does not name scene B"
# a rerun that blows up leaves no earlier state_final.csv
dtcrit=$("$dem2d" check "$src/validation/analytic/scenes/bonded_pair.toml" | sed -n 's/.*dt_crit (\([0-9.e+-]*\) s).*/\1/p')
sed -e '/^dt_fraction/d' -e "s/^duration_s = .*/duration_s = 1e-3\ndt_s = $(python3 -c "print(1.05*$dtcrit)")\nallow_unstable_dt = true/" \
  "$src/validation/analytic/scenes/bonded_pair.toml" > "$tmp/unstable.toml"
"$dem2d" run "$tmp/unstable.toml" --out "$tmp/out" --quiet --overwrite 2> /dev/null; code=$?
[ "$code" -eq 3 ] || fail "unstable rerun: exit code $code"
[ ! -e "$tmp/out/state_final.csv" ] || fail "an earlier run's state_final.csv beside a blow-up's state_last_good.csv"
# --out holding the scene's inputs
mkdir "$tmp/in"; cp "$b" "$tmp/in/scene.toml"
"$dem2d" run "$tmp/in/scene.toml" --out "$tmp/in" --quiet 2> "$tmp/err"; code=$?
[ "$code" -eq 2 ] || fail "--out holding the scene: exit code $code"
grep -q "holds an input of the run" "$tmp/err" || fail "--out holding the scene: unclear message: $(cat "$tmp/err")"
# a live holder of the lock, then a dead one
mkdir "$tmp/locked"; sleep 30 & holder=$!
echo "$holder" > "$tmp/locked/run.lock"
"$dem2d" run "$b" --out "$tmp/locked" --quiet 2> "$tmp/err"; code=$?
kill "$holder"; wait "$holder" 2> /dev/null
[ "$code" -eq 2 ] || fail "folder in use: exit code $code"
grep -q "in use by another dem2d run (PID $holder" "$tmp/err" || fail "folder in use: the message does not name PID $holder: $(cat "$tmp/err")"
"$dem2d" run "$b" --out "$tmp/locked" --quiet || fail "a stale lock of a dead process was not taken over"
[ ! -e "$tmp/locked/run.lock" ] || fail "the lock was not released at the end"
# two runs started at once on one folder: one runs, the other is refused with exit 2
"$dem2d" run "$a" --out "$tmp/twice" --quiet 2> "$tmp/e1" & p1=$!
"$dem2d" run "$a" --out "$tmp/twice" --quiet 2> "$tmp/e2" & p2=$!
wait "$p1"; c1=$?; wait "$p2"; c2=$?
[ "$((c1 + c2))" -eq 2 ] && [ "$((c1 * c2))" -eq 0 ] || fail "two runs at once: exit codes $c1 and $c2, expected 0 and 2"
echo "PASS: run.json first, other runs' folders refused, --overwrite cleans, inputs protected, lock with PID"
