#!/usr/bin/env bash
# dem2d cg: the coarse-grained fields of a run's written states (docs/micromechanics.md, section 4):
# the files, their columns, the mass they hold, the .vti read by VTK; bad arguments exit 2.
set -u
dem2d=$1; src=$2
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
cp "$src/examples/shear_cell/scene.toml" "$tmp/scene.toml"
(cd "$tmp" && "$dem2d" run scene.toml --out run --quiet) || fail "run failed"
(cd "$tmp" && "$dem2d" cg run --width 1.5e-4 --cells 12,24 2> cg.err) || fail "cg failed: $(cat "$tmp/cg.err")"
for f in cg_final.csv cg_final.vti cg_t5.000000e-03.csv cg_t5.000000e-03.vti cg.pvd; do [ -s "$tmp/run/cg/$f" ] || fail "missing cg/$f"; done
head -20 "$tmp/run/cg/cg_final.csv" | grep -v '^#' | head -1 > "$tmp/header"
for c in i j x_m y_m density_kg_m3 velocity_x_m_s velocity_y_m_s solid_fraction stress_xx_Pa stress_yy_Pa stress_contact_xy_Pa stress_kinetic_yy_Pa wall_force_y_N_m3; do
  tr ',' '\n' < "$tmp/header" | grep -qx "$c" || fail "cg_final.csv lacks column $c"
done
# the density integrates to the discs' mass (rho = 2650 kg/m^3, t = 1 mm), and VTK reads the image
/usr/bin/python3 - "$tmp/run" <<'PY' || fail "mass or VTK check"
import csv, math, sys
run = sys.argv[1]
rows = list(csv.DictReader(l for l in open(f"{run}/cg/cg_final.csv") if not l.startswith("#")))
xs = sorted({float(r["x_m"]) for r in rows}); ys = sorted({float(r["y_m"]) for r in rows})
dx, dy = xs[1] - xs[0], ys[1] - ys[0]
cg = sum(float(r["density_kg_m3"]) for r in rows) * dx * dy * 1e-3
discs = list(csv.DictReader(l for l in open(f"{run}/state_final.csv") if not l.startswith("#")))
m = sum(2650 * math.pi * float(d["radius"]) ** 2 * 1e-3 for d in discs)
assert abs(cg / m - 1) < 1e-9, (cg, m)
import vtk
r = vtk.vtkXMLImageDataReader(); r.SetFileName(f"{run}/cg/cg_final.vti"); r.Update()
im = r.GetOutput()
assert im.GetNumberOfCells() == 12 * 24, im.GetNumberOfCells()
names = [im.GetCellData().GetArrayName(k) for k in range(im.GetCellData().GetNumberOfArrays())]
assert {"density_kg_m3", "velocity_m_s", "stress_Pa", "wall_force_N_m3"} <= set(names), names
assert im.GetCellData().GetArray("stress_Pa").GetNumberOfComponents() == 9
print("mass", cg, m)
PY
# --stride 2 takes every other state; --out elsewhere
(cd "$tmp" && "$dem2d" cg run --width 1.5e-4 --cells 4,8 --kernel lucy --stride 2 --out lucy 2> /dev/null) || fail "cg --kernel lucy --stride 2"
[ "$(ls "$tmp/lucy"/cg_*.csv | wc -l)" -eq 1 ] || fail "--stride 2 of two states should give one"
# without a findable scene, the material must be given
mkdir -p "$tmp/deep/moved" && cp "$tmp/run"/state_final.csv "$tmp/run"/contacts_final.csv "$tmp/run"/run.json "$tmp/deep/moved/"
"$dem2d" cg "$tmp/deep/moved" --width 1.5e-4 --cells 4,8 2> "$tmp/err"; code=$?
[ "$code" -eq 2 ] || fail "no scene: exit code $code"
grep -q -- "--density" "$tmp/err" || fail "no scene: the message does not name --density"
"$dem2d" cg "$tmp/deep/moved" --width 1.5e-4 --cells 4,8 --density 2650 --thickness 1e-3 2> /dev/null || fail "cg with --density --thickness"
for bad in "--cells 4,8" "--width 1e-4" "--width -1 --cells 4,8" "--width 1e-4 --cells 0,8" "--width 1e-4 --cells 4" "--width 1e-4 --cells 4,8 --kernel box"; do
  "$dem2d" cg "$tmp/run" $bad > /dev/null 2>&1; code=$?
  [ "$code" -eq 2 ] || fail "cg $bad: exit code $code (expected 2)"
done
"$dem2d" cg "$tmp/nothing" --width 1e-4 --cells 4,8 2> "$tmp/err"; code=$?
[ "$code" -eq 2 ] && grep -q "nothing" "$tmp/err" || fail "missing run folder: exit $code"
echo "PASS"
