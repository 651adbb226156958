#!/usr/bin/env bash
# A bonded pair at 1.05 x the derived critical step must stop with exit code 3, say which disc and
# step, write the last good state and never write the blown-up state as data; at 0.95 x it completes.
set -u
dem2d=$1; src=$2
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
scene=$src/validation/analytic/scenes/bonded_pair.toml
sed -e 's/^dt_fraction = 0.95/dt_fraction = 1.05/' "$scene" > "$tmp/unstable.toml"
# dt_fraction > 1 is refused by the loader: use the explicit step with the override instead
dtcrit=$("$dem2d" check "$scene" | sed -n 's/.*dt_crit (\([0-9.e+-]*\) s).*/\1/p')
sed -e '/^dt_fraction/d' -e "s/^duration_s = .*/duration_s = 1e-3\ndt_s = $(python3 -c "print(1.05*$dtcrit)")\nallow_unstable_dt = true/" "$scene" > "$tmp/unstable.toml"
"$dem2d" run "$tmp/unstable.toml" --out "$tmp/out" --quiet 2> "$tmp/err"; code=$?
fail() { echo "FAIL: $*"; cat "$tmp/err"; exit 1; }
[ "$code" -eq 3 ] || fail "exit code $code, expected 3"
grep -q "blow-up at step" "$tmp/err" || fail "no blow-up message"
grep -q "disc id\|energy grew" "$tmp/err" || fail "message does not say what blew up"
[ -f "$tmp/out/state_last_good.csv" ] || fail "no last good state"
[ ! -f "$tmp/out/state_final.csv" ] || fail "a final state was written after a blow-up"
grep -q '"status": "blow-up"' "$tmp/out/summary.json" || fail "summary does not say blow-up"
if grep -qiE 'nan|inf' "$tmp/out/timeseries.csv" "$tmp/out/state_last_good.csv"; then fail "non-finite numbers written as data"; fi
"$dem2d" run "$scene" --out "$tmp/ok" --quiet || fail "0.95 x dt_crit did not complete"
echo "PASS"
