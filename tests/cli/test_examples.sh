#!/usr/bin/env bash
# Every examples/*/scene.toml is accepted by `dem2d check`, runs to completion, and shows what its
# README says (its look.py reads the run with python/dem2d and exits 1 otherwise).
set -u
dem2d=$1; src=$2
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
n=0
for scene in "$src"/examples/*/scene.toml; do
  name=$(basename "$(dirname "$scene")")
  [ -f "$src/examples/$name/README.md" ] || fail "$name: no README.md"
  "$dem2d" check "$scene" > /dev/null || fail "$name: dem2d check refused the scene"
  "$dem2d" run "$scene" --out "$tmp/$name" --quiet || fail "$name: dem2d run exit code $?"
  [ -f "$tmp/$name/run.pvd" ] || fail "$name: no run.pvd"
  /usr/bin/python3 "$src/examples/$name/look.py" "$tmp/$name" || fail "$name: look.py: the run does not show what the README says"
  n=$((n + 1))
done
[ "$n" -ge 3 ] || fail "only $n examples"
echo "PASS ($n examples)"
