#!/usr/bin/env bash
# Issue 16 items 1-2: a checkpoint carries a CRC-32 of its contents and the hashes of every input the
# run read. A checkpoint with a byte flipped anywhere is refused (exit 2, "corrupted" or "not a
# checkpoint"), never resumed and never a crash; a resume after a change of the scene or of its discs
# file is refused (exit 2) naming the file that changed.
set -u
dem2d=$1; src=$2
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
# a scene reading its discs through [discs_file]
mkdir "$tmp/in"
cat > "$tmp/in/scene.toml" <<TOML
[time]
dt_fraction = 0.1
duration_s = 2e-3
[domain]
gravity_m_s2 = [0.0, -9.81]
[material]
density_kg_m3 = 2650.0
thickness_m = 1e-3
kn_N_m = 1.0e5
kt_N_m = 1.0e5
friction = 0.4
damping_ratio = 0.3
[discs_file]
path = "discs.csv"
[[wall]]
name = "floor"
point_m = [0.0, -0.01]
normal = [0.0, 1.0]
[output]
interval_steps = 20
checkpoint_interval_steps = 200
TOML
python3 - "$tmp/in/discs.csv" <<'PY'
import sys
rows = ["id,x,y,theta,vx,vy,omega,radius,cluster,sliding_work,x_image"]
for k in range(12):
    rows.append(f"{k},{(k % 4) * 2.1e-3},{(k // 4) * 2.1e-3},0,0,0,0,1e-3,-1,0,0")
open(sys.argv[1], "w").write("\n".join(rows) + "\n")
PY
"$dem2d" run "$tmp/in/scene.toml" --out "$tmp/ref" --quiet || fail "reference run"
ck=$tmp/ref/checkpoint.bin
[ -s "$ck" ] || fail "no checkpoint left by the run"
cp "$ck" "$tmp/good.bin"
size=$(stat -c %s "$ck")
# a byte flipped at 80 offsets spread over the file, and at each of the first 24 (magic, length, CRC)
rm -rf "$tmp/flip"; cp -r "$tmp/ref" "$tmp/flip"
tried=$(python3 - "$dem2d" "$tmp/in/scene.toml" "$tmp/flip" "$tmp/good.bin" <<'PY'
import subprocess, sys
dem2d, scene, out, good = sys.argv[1:]
data = open(good, "rb").read()
n = len(data)
offsets = sorted(set(list(range(24)) + [k * (n - 1) // 79 for k in range(80)]))
for o in offsets:
    b = bytearray(data)
    b[o] ^= 0x5A
    open(out + "/checkpoint.bin", "wb").write(b)
    r = subprocess.run([dem2d, "run", scene, "--out", out, "--quiet", "--resume"], capture_output=True, text=True)
    if r.returncode != 2 or not any(w in r.stderr for w in ("corrupted", "not a checkpoint", "truncated")):
        sys.exit(f"byte {o} of {n} flipped: exit code {r.returncode}, expected 2 with a clear message: {r.stderr[:300]}")
print(len(offsets))
PY
) || fail "$tried"
# truncated
rm -rf "$tmp/flip"; cp -r "$tmp/ref" "$tmp/flip"; head -c $((size / 2)) "$tmp/good.bin" > "$tmp/flip/checkpoint.bin"
"$dem2d" run "$tmp/in/scene.toml" --out "$tmp/flip" --quiet --resume 2> "$tmp/err"; code=$?
[ "$code" -eq 2 ] || fail "truncated checkpoint: exit code $code"
# the intact checkpoint resumes and ends identically
rm -rf "$tmp/flip"; cp -r "$tmp/ref" "$tmp/flip"
"$dem2d" run "$tmp/in/scene.toml" --out "$tmp/flip" --quiet --resume || fail "intact checkpoint: resume failed"
cmp -s "$tmp/ref/state_final.csv" "$tmp/flip/state_final.csv" || fail "intact checkpoint: another final state"
cmp -s "$tmp/ref/timeseries.csv" "$tmp/flip/timeseries.csv" || fail "intact checkpoint: another time series"
# changed inputs: the discs file loses a disc, or the scene changes
cp "$tmp/in/discs.csv" "$tmp/discs.orig"
sed -i '$d' "$tmp/in/discs.csv"
rm -rf "$tmp/flip"; cp -r "$tmp/ref" "$tmp/flip"
"$dem2d" run "$tmp/in/scene.toml" --out "$tmp/flip" --quiet --resume 2> "$tmp/err"; code=$?
[ "$code" -eq 2 ] || fail "discs file changed: exit code $code, expected 2"
grep -q "discs.csv changed" "$tmp/err" || fail "discs file changed: the message does not name it: $(cat "$tmp/err")"
cp "$tmp/discs.orig" "$tmp/in/discs.csv"
sed -i 's/^friction = 0.4/friction = 0.5/' "$tmp/in/scene.toml"
rm -rf "$tmp/flip"; cp -r "$tmp/ref" "$tmp/flip"
"$dem2d" run "$tmp/in/scene.toml" --out "$tmp/flip" --quiet --resume 2> "$tmp/err"; code=$?
[ "$code" -eq 2 ] || fail "scene changed: exit code $code, expected 2"
grep -q "scene.toml changed" "$tmp/err" || fail "scene changed: the message does not name it: $(cat "$tmp/err")"
echo "PASS: $tried flipped checkpoints refused, a truncated one refused, the intact one resumed identically; changed discs file and scene refused"
