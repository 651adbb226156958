#!/usr/bin/env bash
# `cmake --install` gives a dem2d that finds its reference data relative to itself (or by DEM2D_DATA),
# wherever the prefix is moved, and reads nothing of the source tree: installed into a scratch prefix,
# the prefix moved, `dem2d check` reports the moved folder, a scene that declusters by Table 1 runs and
# gives the build tree's breakage events byte for byte; DEM2D_DATA points it at another copy; with the
# data gone, `dem2d check` and the run fail (exit 1) naming where they looked, before anything is written.
#   test_install.sh BUILD_DIR DEM2D SOURCE_DIR
set -u
build=$1; dem2d=$2; src=$3
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
unset DEM2D_DATA
scene="$src/reference_data/golden/scenes/cluster_collision.toml"   # [damage] declustering = "table"
cmake --install "$build" --prefix "$tmp/first" > "$tmp/install.log" || { cat "$tmp/install.log"; fail "cmake --install"; }
[ -x "$tmp/first/bin/dem2d" ] || fail "no bin/dem2d in the prefix"
for f in "$src"/reference_data/*.csv; do
  cmp -s "$f" "$tmp/first/share/dem2d/reference_data/$(basename "$f")" || fail "share/dem2d/reference_data/$(basename "$f") not installed"
done
mv "$tmp/first" "$tmp/moved"
bin="$tmp/moved/bin/dem2d"
"$bin" --version | head -1 | grep -q "^dem2d [0-9]" || fail "the installed dem2d --version"
"$bin" check > "$tmp/check.out" || fail "dem2d check of the moved install: exit $?"
grep -q "^reference data: $tmp/moved/share/dem2d/reference_data (beside the binary" "$tmp/check.out" || { cat "$tmp/check.out"; fail "check does not report the moved prefix's data"; }
"$bin" check "$scene" > "$tmp/check_scene.out" || fail "dem2d check SCENE of the moved install"
"$bin" run "$scene" --out "$tmp/installed_run" --quiet || fail "the installed dem2d could not run a Table 1 scene"
"$dem2d" run "$scene" --out "$tmp/build_run" --quiet || fail "the build tree's dem2d"
for f in breakage_events.csv timeseries.csv state_final.csv; do
  cmp -s "$tmp/installed_run/$f" "$tmp/build_run/$f" || fail "the installed and the built dem2d differ in $f"
done
grep -q "$tmp/moved/share/dem2d/reference_data/table1_declustering.csv" "$tmp/installed_run/run.json" || fail "run.json does not name the installed Table 1"
# the library compiles no source path in: the source tree's reference_data is nowhere in the binary
! grep -q -a "$src/reference_data" "$bin" || fail "the installed binary holds the source tree's reference_data path"

cp -r "$tmp/moved/share/dem2d/reference_data" "$tmp/elsewhere"
rm -rf "$tmp/moved/share"
"$bin" check > "$tmp/gone.out" 2> "$tmp/gone.err"; code=$?
[ "$code" -eq 1 ] || fail "check without reference data: exit $code, expected 1"
grep -q "reference data folder was not found: beside the binary: $tmp/moved/bin/../share/dem2d/reference_data" "$tmp/gone.err" || { cat "$tmp/gone.err"; fail "the message does not say where it looked"; }
grep -q "DEM2D_DATA" "$tmp/gone.err" || fail "the message does not name DEM2D_DATA"
"$bin" run "$scene" --out "$tmp/no_data_run" --quiet 2> "$tmp/run.err"; code=$?
[ "$code" -eq 1 ] || fail "a Table 1 run without reference data: exit $code, expected 1"
[ ! -e "$tmp/no_data_run" ] || fail "a run without reference data wrote $tmp/no_data_run"
DEM2D_DATA="$tmp/elsewhere" "$bin" check > "$tmp/env.out" || fail "check with DEM2D_DATA: exit $?"
grep -q "^reference data: $tmp/elsewhere (\$DEM2D_DATA = $tmp/elsewhere)" "$tmp/env.out" || { cat "$tmp/env.out"; fail "check does not report DEM2D_DATA"; }
DEM2D_DATA="$tmp/elsewhere" "$bin" run "$scene" --out "$tmp/env_run" --quiet || fail "a run with DEM2D_DATA"
cmp -s "$tmp/env_run/breakage_events.csv" "$tmp/build_run/breakage_events.csv" || fail "the DEM2D_DATA run differs"
DEM2D_DATA="$tmp/nowhere" "$bin" check > /dev/null 2> "$tmp/env.err"; code=$?
[ "$code" -eq 1 ] && grep -q "\$DEM2D_DATA = $tmp/nowhere" "$tmp/env.err" || fail "a DEM2D_DATA that is not a folder: exit $code, $(cat "$tmp/env.err")"
echo PASS
