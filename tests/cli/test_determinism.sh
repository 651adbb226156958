#!/usr/bin/env bash
# The same scene and build give bit-identical outputs (final state and time series), with clusters
# colliding and breaking.
set -u
dem2d=$1; src=$2
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
scene=$src/tests/cli/scenes/clusters_collide_and_break.toml
"$dem2d" run "$scene" --out "$tmp/a" --quiet || { echo "FAIL: run a"; exit 1; }
"$dem2d" run "$scene" --out "$tmp/b" --quiet || { echo "FAIL: run b"; exit 1; }
for f in state_final.csv timeseries.csv breakage_events.csv; do
  a=$(grep -v '^# scene' "$tmp/a/$f" | sha256sum); b=$(grep -v '^# scene' "$tmp/b/$f" | sha256sum)
  [ "$a" = "$b" ] || { echo "FAIL: $f differs between identical runs"; exit 1; }
done
echo PASS
