#!/usr/bin/env bash
# dem2d bench at a tiny size: the JSON carries both scenes ("discs" and "clusters-C5A", a "scene"
# field on every entry) and the cluster-to-disc ratio at the nearest N. A shape test: timings are
# not asserted (they are noise on a shared machine).
set -u
dem2d=$1
src=$2
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
"$dem2d" bench --n 150,300 --steps 300 --repeats 2 --cluster-grains 50 --json "$tmp/bench.json" --write-state "$tmp/states" \
  > "$tmp/out" 2> "$tmp/err" || { cat "$tmp/err"; fail "dem2d bench exit code $?"; }
grep -q "^clusters-C5A / discs at N = 300: particle-steps/s ratio .* round by round median" "$tmp/out" || fail "the ratio is not printed"
[ -f "$tmp/states/clusters-C5A/prep/state_final.csv" ] && [ -f "$tmp/states/clusters-C5A/prep/clusters_final.toml" ] \
  || fail "--write-state does not keep the cluster scene's prepared sample"
python3 - "$tmp/bench.json" <<'PY' || fail "bench.json"
import json, math, sys
j = json.load(open(sys.argv[1]))
r = j["results"]
assert all("scene" in e for e in r), "an entry without a scene field"
assert [e["scene"] for e in r] == ["discs", "discs", "clusters-C5A"], [e["scene"] for e in r]
d = [e for e in r if e["scene"] == "discs"]
c = r[-1]
assert [e["discs"] for e in d] == [150, 300] and all(e["bonds"] == 0 and e["clusters"] == 0 for e in d)
assert c["discs"] == 250 and c["clusters"] == 50 and c["bonds"] == 50 * 7, c  # 50 C5A grains: 5 discs, 7 bonds each
assert abs(c["width_m"] - 0.015) < 1e-12
for e in r:
    for k in ("particle_steps_per_s", "particle_steps_per_s_with_energy_audit"):
        assert e[k] > 0 and math.isfinite(e[k]), (e["scene"], k, e[k])
    assert e["steps"] == 300 and e["repeats"] == 2
q = j["cluster_to_disc_ratio"]
assert q["scene"] == "clusters-C5A" and q["reference_discs"] == 300 and q["discs"] == 250, q
assert abs(q["particle_steps_per_s_ratio"] - c["particle_steps_per_s"] / d[1]["particle_steps_per_s"]) < 1e-9 * q["particle_steps_per_s_ratio"]
assert abs(q["particle_steps_per_s_ratio_with_energy_audit"]
           - c["particle_steps_per_s_with_energy_audit"] / d[1]["particle_steps_per_s_with_energy_audit"]) < 1e-9 * q["particle_steps_per_s_ratio_with_energy_audit"]
# round by round: one paired ratio per repeat; the best of each scene can be from different rounds,
# so the ratio of the bests need not be one of them, but the median lies within the rounds' range
rounds = q["per_round"]
assert len(rounds) == 2 and all(x > 0 and math.isfinite(x) for x in rounds), rounds
assert min(rounds) <= q["median_of_rounds"] <= max(rounds) and abs(q["median_of_rounds"] - sum(rounds) / 2) < 1e-12 * q["median_of_rounds"], q
PY
# the bench's shear scene is the paper's C5A dense constant-stress damage case (validation/shear/make_scenes.py)
# but for the sample's mass, which scales with the 50 grains of this run; its preparation has the paper's
# material with friction 0 (the dense state), floor and servo load
python3 - "$tmp/states/clusters-C5A" "$src/validation/shear/scenes/paper" <<'PY' || fail "the cluster scene differs from the paper's case"
import sys, tomllib
from pathlib import Path
bench, paper = (Path(p) for p in sys.argv[1:])
load = lambda p: tomllib.loads(p.read_text())
b, p = load(bench / "shear.toml"), load(paper / "C5A_dense_cs_damage.toml")
for key in ("domain", "material", "damage"):
    assert b[key] == p[key], (key, b[key], p[key])
assert b["time"]["dt_fraction"] == p["time"]["dt_fraction"]
bt, pt = b["wall"][1], p["wall"][1]
assert abs(bt.pop("mass_kg") - pt.pop("mass_kg") * 50 / 500) < 1e-15
assert b["wall"] == p["wall"], (b["wall"], p["wall"])
b, p = load(bench / "prep.toml"), load(paper / "C5A_dense.toml")
assert b["material"] == p["material"] and b["material"]["friction"] == 0.0, (b["material"], p["material"])
assert b["domain"] == p["domain"] and b["wall"][0] == p["wall"][0] and b["time"]["dt_fraction"] == p["time"]["dt_fraction"]
for key in ("normal", "motion", "load_N"):
    assert b["wall"][1][key] == p["wall"][1][key], key
s = b["sample"][0]
assert (s["grains"], s["count"], s["seed"], s["size_scale"]) == ("C5A", 50, 19, 2.0), s
PY
# one scene alone: no ratio; an unknown scene is a usage error
"$dem2d" bench --n 150 --steps 50 --scenes discs --json "$tmp/discs.json" > /dev/null 2>&1 || fail "--scenes discs exit code $?"
python3 -c "import json,sys; j=json.load(open(sys.argv[1])); assert [e['scene'] for e in j['results']]==['discs'] and 'cluster_to_disc_ratio' not in j" \
  "$tmp/discs.json" || fail "--scenes discs"
"$dem2d" bench --scenes spheres > /dev/null 2> "$tmp/err"; code=$?
[ "$code" -eq 2 ] || fail "--scenes spheres: exit code $code, expected 2"
grep -q "unknown scene 'spheres'" "$tmp/err" || fail "--scenes spheres: the scene is not named"
echo "ok"
