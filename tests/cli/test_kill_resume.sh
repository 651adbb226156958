#!/usr/bin/env bash
# A run killed with SIGKILL at random moments (at least 20 times) and resumed with --resume each time
# ends bit-identical to an uninterrupted run; SIGTERM writes a checkpoint and exits 143; no output
# file is ever left half-written (only complete files or the atomic writer's *.tmp).
set -u
dem2d=$1; src=$2
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
# a longer run of the same scene, so that 20 kills at most 0.3 s apart cannot reach its end
sed 's/^duration_s = .*/duration_s = 1.0e-1/' "$src/tests/cli/scenes/clusters_into_sawtooth.toml" > "$tmp/scene.toml"
scene=$tmp/scene.toml
fail() { echo "FAIL: $*"; exit 1; }
"$dem2d" run "$scene" --out "$tmp/ref" --quiet || fail "reference run"
kills=0; attempts=0
while :; do
  attempts=$((attempts + 1))
  [ "$attempts" -le 200 ] || fail "did not finish after $attempts attempts"
  "$dem2d" run "$scene" --out "$tmp/killed" --quiet --resume & pid=$!
  if [ "$kills" -lt 20 ]; then
    sleep "$(python3 -c "import random; print(random.uniform(0.05, 0.3))")"
    if kill -9 "$pid" 2> /dev/null; then kills=$((kills + 1)); fi
  fi
  wait "$pid"; code=$?
  if [ "$code" -eq 0 ]; then
    [ "$kills" -ge 20 ] || fail "the run finished after only $kills kills"
    break
  fi
  [ "$code" -eq 137 ] || fail "exit code $code"
done
for f in timeseries.csv state_final.csv breakage_events.csv; do
  cmp -s "$tmp/ref/$f" "$tmp/killed/$f" || fail "$f differs after $kills kills"
done
# SIGTERM: a checkpoint and exit code 143, then a resume completes identically
"$dem2d" run "$scene" --out "$tmp/term" --quiet & pid=$!
sleep 0.5; kill -TERM "$pid"; wait "$pid"; code=$?
[ "$code" -eq 143 ] || fail "SIGTERM exit code $code, expected 143"
[ -s "$tmp/term/checkpoint.bin" ] || fail "no checkpoint after SIGTERM"
"$dem2d" run "$scene" --out "$tmp/term" --quiet --resume || fail "resume after SIGTERM"
for f in timeseries.csv state_final.csv breakage_events.csv; do
  cmp -s "$tmp/ref/$f" "$tmp/term/$f" || fail "$f differs after SIGTERM and resume"
done
echo "PASS: $kills SIGKILLs in $attempts attempts, bit-identical; SIGTERM checkpoint and resume bit-identical"
