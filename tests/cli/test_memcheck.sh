#!/usr/bin/env bash
# Valgrind memcheck: no errors, no leaks, on (1) a short run in which clusters collide and break and
# (2) a short interface shear run: the golden C3 sample prepared by a servo platen, then sheared from
# its state, clusters and contacts files with the glued dead-load platen, damage (a low W0, so that
# discs break) and layer profiles.
set -u
dem2d=$1; src=$2
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
command -v valgrind > /dev/null || { echo "FAIL: valgrind is not installed (scripts/install_deps.sh installs it)"; exit 1; }
valgrind --error-exitcode=9 --leak-check=full --errors-for-leak-kinds=definite,indirect \
  "$dem2d" run "$src/tests/cli/scenes/clusters_collide_and_break.toml" --out "$tmp/out" --quiet 2> "$tmp/vg"
code=$?
tail -5 "$tmp/vg"
[ "$code" -eq 0 ] || { echo "FAIL: valgrind exit code $code"; exit 1; }
grep -q "ERROR SUMMARY: 0 errors" "$tmp/vg" || { echo "FAIL: memcheck errors"; exit 1; }
grep -q "breakage_events" <(ls "$tmp/out") || { echo "FAIL: no breakage events file"; exit 1; }
[ "$(wc -l < "$tmp/out/breakage_events.csv")" -gt 3 ] || { echo "FAIL: the clusters did not break"; exit 1; }

# the golden C3 preparation and its shear run (reference_data/golden/scenes: a servo platen, then the
# glued load platen, the contacts-file hand-off, damage that breaks discs, layer profiles)
mkdir -p "$tmp/scenes" "$tmp/out"
cp "$src/reference_data/golden/scenes/grains_C3_prepare.toml" "$src/reference_data/golden/scenes/grains_C3_shear.toml" "$tmp/scenes/"
cd "$tmp"
# memcheck SCENE OUT EXPECTED_EXIT WHAT: run dem2d under valgrind, expect that exit code and 0 errors
memcheck() {
  valgrind --error-exitcode=9 --leak-check=full --errors-for-leak-kinds=definite,indirect \
    "$dem2d" run "$1" --out "$2" --quiet 2> "$tmp/vg_$4"
  local code=$?
  tail -3 "$tmp/vg_$4"
  [ "$code" -eq "$3" ] || { echo "FAIL: $4 under valgrind: exit code $code, expected $3"; exit 1; }
  grep -q "ERROR SUMMARY: 0 errors" "$tmp/vg_$4" || { echo "FAIL: memcheck errors ($4)"; exit 1; }
}
memcheck scenes/grains_C3_prepare.toml out/grains_C3_prepare 0 preparation
memcheck scenes/grains_C3_shear.toml out/grains_C3_shear 0 shear
[ -s out/grains_C3_shear/layers_final.csv ] || { echo "FAIL: no layer profile"; exit 1; }
[ -s out/grains_C3_shear/contacts_final.csv ] || { echo "FAIL: no contacts file"; exit 1; }
[ "$(wc -l < out/grains_C3_shear/breakage_events.csv)" -gt 3 ] || { echo "FAIL: no disc broke in the shear run"; exit 1; }
echo PASS
