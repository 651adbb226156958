#!/usr/bin/env bash
# The interface shear test end to end on the quick profile's C3 cases, in a scratch copy of the
# layout the campaign uses (scenes under validation/shear/scenes/quick/, runs under runs/quick/):
# loose preparation until at rest, a constant-stress damage case and a constant-volume case, then the
# report's shear checks (validation/shear/shear_report.py): at rest, height, constant stress within
# 2 %, top fixed, energy audit below 1e-3, glued discs exact, layers partition the discs, and a
# (the SIGTERM + --resume bit-identity mid-shear: cli.test_resume_mid_shear). Every check must pass.
# Determinism: the same scene run twice gives the same sha256 of its final state and time series.
set -u
dem2d=$(realpath "$1"); src=$2
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
mkdir -p "$tmp/validation/shear/scenes/quick" "$tmp/runs/quick" "$tmp/report"
for c in C3_loose C3_loose_cs_damage C3_loose_cv_nodamage; do
  cp "$src/validation/shear/scenes/quick/$c.toml" "$tmp/validation/shear/scenes/quick/"
done
cd "$tmp"
for c in C3_loose C3_loose_cs_damage C3_loose_cv_nodamage; do
  "$dem2d" run "validation/shear/scenes/quick/$c.toml" --out "runs/quick/$c" --quiet || fail "run $c (exit $?)"
done
"$dem2d" run validation/shear/scenes/quick/C3_loose_cs_damage.toml --out runs/again --quiet || fail "second run"
for f in state_final.csv timeseries.csv clusters_final.toml layers_final.csv; do
  a=$(sha256sum < "runs/quick/C3_loose_cs_damage/$f"); b=$(sha256sum < "runs/again/$f")
  [ "$a" = "$b" ] || fail "$f differs between two runs of the same scene"
done
echo "determinism: $(sha256sum < runs/again/state_final.csv | cut -c1-16) twice"
printf '{"title": "t", "generated_utc": "t", "profile": "quick", "solver": {"version": "t", "git": "t", "build": "t"}, "sections": [], "checks": [], "figures": []}\n' > report/results.json
python3 -m validation.shear.shear_report --runs runs/quick --profile quick --report report --dem2d "$dem2d"; code=$?
[ "$code" -eq 0 ] || fail "shear_report exit $code (a check failed)"
python3 - report/results.json <<'PY' || fail "checks missing"
import json, sys
checks = {c["id"]: c for c in json.load(open(sys.argv[1]))["checks"]}
need = ["C3_loose.at_rest", "C3_loose.height", "C3_loose_cs_damage.top_force", "C3_loose_cv_nodamage.top_fixed",
        "C3_loose_cs_damage.energy_audit", "C3_loose_cv_nodamage.energy_audit", "shear.glued.glued_exact",
        "C3_loose_cs_damage.layers_partition"]
missing = [n for n in need if n not in checks]
if missing:
    sys.exit(f"missing checks: {missing}")
print("checks:", ", ".join(f"{n} {checks[n]['measured']:.3g}" for n in need))
PY
echo PASS
