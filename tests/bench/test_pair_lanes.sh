#!/bin/bash
# The pair passes' two-lane (SSE2) and four-lane (AVX2) forms give the same bits (solver/contact/lanes.hpp):
# every output of the examples and of the golden grain scenes (contacts, bonds, sawtooth walls, a glued
# platen, the periodic seam, damage), run once with DEM2D_SIMD=sse2 and once with the form the CPU
# selects, compared byte for byte by scripts/compare_binaries.sh.
#   bash tests/bench/test_pair_lanes.sh DEM2D SOURCE_DIR
set -u
DEM2D=$(realpath "$1"); SRC=$(realpath "$2")
T=$(mktemp -d); trap 'rm -rf "$T"' EXIT
printf '#!/bin/sh\nDEM2D_SIMD=sse2 exec "%s" "$@"\n' "$DEM2D" > "$T/dem2d_sse2"
chmod +x "$T/dem2d_sse2"
grep -qw avx2 /proc/cpuinfo || echo "test_pair_lanes: this CPU has no AVX2, so both runs use the two-lane form"
bash "$SRC/scripts/compare_binaries.sh" "$T/dem2d_sse2" "$SRC" "$DEM2D" "$SRC" "$T/cmp"
