#!/usr/bin/env bash
# A run folder describes itself: dem2d run writes scene.toml, the scene as read (every default and
# derived value explicit, the [case] factors, the --set overrides applied). Running that file again
# gives the same run, byte for byte (time series, final state, contacts, breakage events); --set is
# checked like the file, recorded in run.json and refused on --resume when it differs.
set -u
dem2d=$1; src=$2
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
same_run() {  # folder a, folder b
  for f in timeseries.csv state_final.csv contacts_final.csv breakage_events.csv clusters_final.toml; do
    [ -f "$1/$f" ] || [ -f "$2/$f" ] || continue
    cmp -s <(grep -v -E '^# (scene|dem2d time series)' "$1/$f") <(grep -v -E '^# (scene|dem2d time series)' "$2/$f") || fail "$f differs between $1 and its scene.toml's run $2"
  done
}
values() { grep -v '^#' "$1" | sed 's/  # .*$//'; }

# every example and golden scene, shortened through --set; the shear scene continues the preparation
cp "$src"/reference_data/golden/scenes/grains_C3_*.toml "$tmp/"
mkdir -p "$tmp/scenes" && mv "$tmp"/grains_C3_*.toml "$tmp/scenes/"
n=0
for scene in "$src"/examples/*/scene.toml "$tmp/scenes/grains_C3_prepare.toml" "$tmp/scenes/grains_C3_shear.toml"; do
  name=$(basename "$(dirname "$scene")"); [ "$name" = scenes ] && name=$(basename "$scene" .toml)
  duration=2e-4; [ "$name" = grains_C3_prepare ] && duration=4e-3  # the preparation reaches the top
  ( cd "$tmp/scenes" && "$dem2d" run "$scene" --out "$tmp/out/$name" --set time.duration_s=$duration --set 'case.probe="scene_as_read"' --quiet )
  code=$?; [ $code -eq 0 ] || [ $code -eq 4 ] || fail "$name: exit $code"
  [ -f "$tmp/out/$name/scene.toml" ] || fail "$name: no scene.toml in the run folder"
  grep -q "^duration_s = ${duration/4e-3/0.004}  # --set$" "$tmp/out/$name/scene.toml" || fail "$name: scene.toml does not show the --set duration"
  grep -q '^probe = "scene_as_read"  # --set$' "$tmp/out/$name/scene.toml" || fail "$name: scene.toml lacks the [case] factor"
  grep -q "command line: --set time.duration_s=$duration --set case.probe=" "$tmp/out/$name/run.json" || fail "$name: run.json does not record --set"
  "$dem2d" run "$tmp/out/$name/scene.toml" --out "$tmp/again/$name" --quiet
  code=$?; [ $code -eq 0 ] || [ $code -eq 4 ] || fail "$name: scene.toml run exit $code"
  same_run "$tmp/out/$name" "$tmp/again/$name"
  cmp -s <(values "$tmp/out/$name/scene.toml") <(values "$tmp/again/$name/scene.toml") || fail "$name: scene.toml read back is not the same scene"
  n=$((n + 1))
done

# --set is checked like the file, and names itself in the message; nothing is written
ex=$src/examples/shear_cell/scene.toml
expect_refusal() {  # pattern, args...
  local pat=$1; shift
  out=$("$dem2d" run "$ex" --out "$tmp/refused" "$@" 2>&1); code=$?
  [ $code -eq 2 ] || fail "$* gave exit $code, not 2 ($out)"
  echo "$out" | grep -q -- "$pat" || fail "$*: message '$out' lacks '$pat'"
  [ ! -e "$tmp/refused" ] || fail "$*: wrote $tmp/refused"
}
expect_refusal "command line (--set time.dt_fraction=2): key 'time.dt_fraction'" --set time.dt_fraction=2
expect_refusal "command line (--set time.dt_fractoin=0.1): key 'time.dt_fractoin': unknown key" --set time.dt_fractoin=0.1
expect_refusal "is not a TOML value" --set damage.volume=sphere
expect_refusal "name the table and the key" --set duration_s=1
expect_refusal "has 2 \[\[wall\]\] tables" --set 'wall[2].friction=0.3'
expect_refusal "give --set TABLE.KEY=VALUE" --set time.duration_s
expect_refusal "a date/time" --set case.when=1979-05-27
"$dem2d" check "$ex" --set damage.volume='"sphere"' --set 'wall[1].friction=0.3' --print-scene > "$tmp/p.toml" || fail "check --print-scene"
grep -q '^volume = "sphere"  # --set$' "$tmp/p.toml" || fail "--print-scene lacks the override"

# --resume with other overrides is refused, naming them
"$dem2d" run "$ex" --out "$tmp/r" --set time.duration_s=0.01 --set output.interval_steps=100 --set output.checkpoint_interval_steps=100 --quiet > /dev/null 2>&1 &
pid=$!
for _ in $(seq 100); do [ -f "$tmp/r/checkpoint.bin" ] && break; sleep 0.1; done
kill -TERM $pid 2> /dev/null; wait $pid
[ -f "$tmp/r/checkpoint.bin" ] || fail "no checkpoint to resume from"
out=$("$dem2d" run "$ex" --out "$tmp/r" --resume --set time.duration_s=0.02 --set output.interval_steps=100 --set output.checkpoint_interval_steps=100 --quiet 2>&1); code=$?
[ $code -eq 2 ] || fail "--resume with another --set gave exit $code ($out)"
echo "$out" | grep -q -- "command line: --set time.duration_s=0.02 .* changed" || fail "--resume refusal does not name the overrides: $out"
echo "PASS: $n scenes read back from their scene.toml bit-identically; --set refusals"
