#!/usr/bin/env bash
# Issue 16 item 5: SIGTERM acts within a bounded number of steps (the run loop looks every 256 steps),
# not at the next time-series row: with one row at the end of the run only, a SIGTERM still writes a
# checkpoint and stops with exit code 143 at once, and --resume then ends bit-identical to an
# uninterrupted run. The same holds for SIGINT (exit code 130).
set -u
dem2d=$1; src=$2
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
sed -e 's/^duration_s = .*/duration_s = 1.5e-2/' -e 's/^interval_steps = .*/interval_steps = 100000000/' \
  "$src/tests/cli/scenes/clusters_into_sawtooth.toml" > "$tmp/scene.toml"
"$dem2d" run "$tmp/scene.toml" --out "$tmp/ref" --quiet || fail "reference run"
for sig in TERM INT; do
  want=$([ $sig = TERM ] && echo 143 || echo 130)
  "$dem2d" run "$tmp/scene.toml" --out "$tmp/$sig" --quiet & pid=$!
  sleep 0.7
  kill -$sig "$pid" || fail "the run ended before the signal"
  t0=$(date +%s.%N)
  wait "$pid"; code=$?
  took=$(python3 -c "print(round($(date +%s.%N) - $t0, 2))")
  [ "$code" -eq "$want" ] || fail "SIG$sig: exit code $code, expected $want"
  python3 -c "import sys; sys.exit(0 if $took < 3.0 else 1)" || fail "SIG$sig: the run took $took s to stop"
  [ -s "$tmp/$sig/checkpoint.bin" ] || fail "SIG$sig: no checkpoint"
  grep -q "stopped by signal" "$tmp/$sig/run.json" || fail "SIG$sig: run.json does not say the run was stopped"
  "$dem2d" run "$tmp/scene.toml" --out "$tmp/$sig" --quiet --resume || fail "SIG$sig: resume"
  for f in timeseries.csv state_final.csv breakage_events.csv clusters_final.toml; do
    cmp -s "$tmp/ref/$f" "$tmp/$sig/$f" || fail "SIG$sig: $f differs after the stop and --resume"
  done
  echo "SIG$sig: stopped in $took s (exit $code), resumed bit-identically"
done
echo "PASS"
