#!/usr/bin/env bash
# Valgrind memcheck on a short run in which clusters collide and break: no errors, no leaks.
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
echo PASS
