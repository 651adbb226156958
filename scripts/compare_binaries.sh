#!/bin/bash
# Are two dem2d binaries bit-identical on this tree's scenes? Runs the examples (examples/*/scene.toml)
# and the golden grain scenes (reference_data/golden/scenes) with each binary in a scratch folder and
# compares every output file byte for byte: time series, states, contacts, clusters, layers, breakage
# events, VTK frames; summary.json without its timing fields; checkpoint.bin up to the source-tree
# path each binary records for the reference tables (scripts/checkpoint_equal.py).
#
#   bash scripts/compare_binaries.sh OLD_DEM2D OLD_SOURCE_DIR NEW_DEM2D NEW_SOURCE_DIR [SCRATCH]
#
# OLD_SOURCE_DIR / NEW_SOURCE_DIR: the source trees the binaries were built from (their DEM2D_SOURCE_DIR).
# Exit 0 when no file differs, 1 when one does (each is listed), 2 on a usage error.
# COLUMNS_ADDED=1 (for a build that adds output columns): a differing CSV passes when every old column
# is in the new file with the same text in every row (scripts/same_old_columns.py), and checkpoint.bin
# may differ in its record of timeseries.csv's length and CRC; such files are counted apart.
set -u
[ $# -ge 4 ] || { sed -n 2,12p "$0"; exit 2; }
OLD=$(realpath "$1"); OLD_SRC=$(realpath "$2"); NEW=$(realpath "$3"); NEW_SRC=$(realpath "$4")
REPO=$(cd "$(dirname "$0")/.." && pwd)
R=$(realpath -m "${5:-$(mktemp -d)}")
rm -rf "$R/old" "$R/new"
for b in old new; do
  bin=$OLD; [ $b = new ] && bin=$NEW
  mkdir -p "$R/$b/scenes"
  cp "$REPO"/reference_data/golden/scenes/*.toml "$R/$b/scenes/"
  for ex in "$REPO"/examples/*/scene.toml; do cp "$ex" "$R/$b/scenes/ex_$(basename "$(dirname "$ex")").toml"; done
  ( cd "$R/$b" || exit 1
    for s in scenes/ex_*.toml; do "$bin" run "$s" --out "out/$(basename "$s" .toml)" --quiet || echo "$b: $s failed"; done
    for p in scenes/grains_*_prepare.toml; do
      "$bin" run "$p" --out "out/$(basename "$p" .toml)" --quiet || echo "$b: $p failed"
      sh=${p/_prepare/_shear}; "$bin" run "$sh" --out "out/$(basename "$sh" .toml)" --quiet || echo "$b: $sh failed"
    done )
done
cd "$R" || exit 2
timing='"(cpu|wall|elapsed|started|finished|time_per|particle_steps_per)[a-z_]*"'
n=0; bad=0; added=0
for f in $( (cd old && find out -type f; cd ../new && find out -type f) | sort -u | grep -v -E '/(run\.json|dem2d\.log|provenance\.json)$'); do
  n=$((n + 1))
  if [ ! -f "old/$f" ] || [ ! -f "new/$f" ]; then echo "only one has: $f"; bad=$((bad + 1)); continue; fi
  case $f in
    */checkpoint.bin) python3 "$REPO/scripts/checkpoint_equal.py" "old/$f" "new/$f" "$OLD_SRC/" "$NEW_SRC/" ;;
    */summary.json) diff <(grep -v -E "$timing" "old/$f") <(grep -v -E "$timing" "new/$f") > /dev/null ;;
    */scene.toml) diff <(sed "s#$R/old/#$R/new/#g" "old/$f") "new/$f" > /dev/null ;;  # it records its inputs' paths
    *) cmp -s "old/$f" "new/$f" ;;
  esac && continue
  if [ "${COLUMNS_ADDED:-0}" = 1 ]; then
    case $f in
      */checkpoint.bin) python3 "$REPO/scripts/checkpoint_equal.py" "old/$f" "new/$f" "$OLD_SRC/" "$NEW_SRC/" --series-may-differ ;;
      *.csv) python3 "$REPO/scripts/same_old_columns.py" old new "$f" > /dev/null ;;
      *) false ;;
    esac && { echo "columns added: $f"; added=$((added + 1)); continue; }
  fi
  echo "differs: $f"; bad=$((bad + 1))
done
echo "compare_binaries: $n output files compared, $bad differ${COLUMNS_ADDED:+, $added differ only by added columns} (scratch: $R)"
[ $bad -eq 0 ]
