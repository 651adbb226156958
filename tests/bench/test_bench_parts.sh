#!/bin/bash
# make bench-parts runs (scripts/bench_parts.py): every optional part off and on, repeated into one
# work folder, and writes its table. A short version (200 steps, one repeat); the timings themselves
# are not tested (timing is the machine's).
set -euo pipefail
dem2d=$1
root=$(cd "$(dirname "$0")/../.." && pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
python3 "$root/scripts/bench_parts.py" --dem2d "$dem2d" --out "$tmp" --repeats 2 --steps 200 > "$tmp/log" 2>&1 \
  || { cat "$tmp/log"; echo "FAIL: bench_parts.py failed"; exit 1; }
for part in clusters damage walls observers vtk audit; do
  grep -q "^$part," "$tmp/bench_parts.csv" || { echo "FAIL: no row for $part in bench_parts.csv"; exit 1; }
done
echo "bench_parts: every part measured"
