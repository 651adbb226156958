#!/usr/bin/env bash
# [output] energy_audit = false skips only the audit's bookkeeping: the trajectory, the sliding work
# (Eq. 2) and the breakage are bit-identical to the audited run; the dissipation and residual
# columns are left out of timeseries.csv and summary.json says the audit was off.
set -u
dem2d=$1; src=$2
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
scene=$src/tests/cli/scenes/clusters_into_sawtooth.toml
sed 's/^\[output\]$/[output]\nenergy_audit = false/' "$scene" > "$tmp/off.toml"
grep -q '^energy_audit = false' "$tmp/off.toml" || { echo "FAIL: could not write the scene without audit"; exit 1; }
"$dem2d" run "$scene" --out "$tmp/on" --quiet || { echo "FAIL: audited run"; exit 1; }
"$dem2d" run "$tmp/off.toml" --out "$tmp/off" --quiet || { echo "FAIL: run without audit"; exit 1; }
for f in state_final.csv breakage_events.csv; do
  a=$(grep -v '^#' "$tmp/on/$f" | sha256sum); b=$(grep -v '^#' "$tmp/off/$f" | sha256sum)
  [ "$a" = "$b" ] || { echo "FAIL: $f differs with the audit off"; exit 1; }
done
[ "$(grep -vc '^#' "$tmp/on/breakage_events.csv")" -gt 1 ] || { echo "FAIL: the scene should break discs"; exit 1; }
header_on=$(grep -v '^#' "$tmp/on/timeseries.csv" | head -1); header_off=$(grep -v '^#' "$tmp/off/timeseries.csv" | head -1)
case "$header_on" in *energy_residual_rel*friction*|*friction_dissipated_J*energy_residual_rel*) ;; *) echo "FAIL: audited header: $header_on"; exit 1;; esac
case "$header_off" in *energy_residual_rel*|*dissipated*) echo "FAIL: header without audit has audit columns: $header_off"; exit 1;; esac
# the columns both runs write agree exactly (the sliding work among them)
python3 - "$tmp/on/timeseries.csv" "$tmp/off/timeseries.csv" <<'PY' || exit 1
import csv, sys
def read(p):
    rows = list(csv.DictReader(l for l in open(p) if not l.startswith('#')))
    return rows
on, off = read(sys.argv[1]), read(sys.argv[2])
assert len(on) == len(off) > 2, (len(on), len(off))
for a, b in zip(on, off):
    for k in b:
        if a[k] != b[k]:
            sys.exit(f"FAIL: column {k} differs at step {a['step']}: {a[k]} vs {b[k]}")
PY
grep -q '"audit": false' "$tmp/off/summary.json" || { echo "FAIL: summary.json does not say the audit was off"; exit 1; }
grep -q '"residual_relative"' "$tmp/off/summary.json" && { echo "FAIL: summary.json has a residual without the audit"; exit 1; }
grep -q '"residual_relative"' "$tmp/on/summary.json" || { echo "FAIL: audited summary.json lacks the residual"; exit 1; }
echo PASS
