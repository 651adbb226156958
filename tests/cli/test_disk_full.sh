#!/usr/bin/env bash
# A full output folder: the run stops at the first failed write with a clear message (exit 1),
# leaves no half-written file (the atomic writer removes its *.tmp), keeps the last checkpoint, and
# resumes from it bit-identically once there is room. Needs root to mount a tiny tmpfs; exit 77
# (CTest: skipped, not passed) where mounting is not allowed.
set -u
dem2d=$1; src=$2
tmp=$(mktemp -d)
mnt=$tmp/full
cleanup() { umount "$mnt" 2> /dev/null; rm -rf "$tmp"; }
trap cleanup EXIT
fail() { echo "FAIL: $*"; exit 1; }
mkdir -p "$mnt"
mount -t tmpfs -o size=160k tmpfs "$mnt" 2> /dev/null || { echo "SKIP: cannot mount a tmpfs here"; exit 77; }
# VTK snapshots fill the 160 kB folder part-way through the run
sed -e 's/^interval_steps = .*/interval_steps = 2000\nvtk_interval_steps = 20000/' \
  "$src/tests/cli/scenes/clusters_into_sawtooth.toml" > "$tmp/scene.toml"
"$dem2d" run "$tmp/scene.toml" --out "$mnt/out" --quiet 2> "$tmp/err"; code=$?
[ "$code" -eq 1 ] || fail "exit code $code on a full disk, expected 1"
grep -q "No space left on device" "$tmp/err" || fail "the message does not say the disk is full: $(cat "$tmp/err")"
ls "$mnt/out" "$mnt/out/vtk" | grep -q '\.tmp$' && fail "a half-written temporary file was left behind"
[ -s "$mnt/out/checkpoint.bin" ] || fail "the last checkpoint was not kept"
# make room (a larger tmpfs), resume with the same scene: identical to an uninterrupted run
mount -o remount,size=20m "$mnt" || fail "cannot grow the tmpfs"
"$dem2d" run "$tmp/scene.toml" --out "$mnt/out" --quiet --resume || fail "resume after the disk was freed"
"$dem2d" run "$tmp/scene.toml" --out "$tmp/ref" --quiet || fail "reference run"
for f in timeseries.csv state_final.csv breakage_events.csv; do
  cmp -s "$tmp/ref/$f" "$mnt/out/$f" || fail "$f differs after the disk-full stop and resume"
done
echo "PASS: stopped at the full disk with the last checkpoint kept, resumed bit-identically"
