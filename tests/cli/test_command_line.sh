#!/usr/bin/env bash
# The command line a user relies on: `dem2d --help` and `dem2d COMMAND --help` print the usage on
# stdout and exit 0; no arguments or a wrong one exit 2 with the usage on stderr; `--out=DIR` is
# `--out DIR` (the same outputs, byte for byte).
set -u
dem2d=$1; src=$2
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
"$dem2d" --help > "$tmp/help" 2> "$tmp/err" || fail "dem2d --help exit code $?"
for cmd in run check bench clusters; do
  grep -q "dem2d $cmd" "$tmp/help" || fail "dem2d --help does not list $cmd"
  "$dem2d" $cmd --help > "$tmp/$cmd.help" 2> "$tmp/err" || fail "dem2d $cmd --help exit code $?"
  head -1 "$tmp/$cmd.help" | grep -q "^usage: dem2d $cmd" || fail "dem2d $cmd --help: no usage line"
  [ ! -s "$tmp/err" ] || fail "dem2d $cmd --help wrote to stderr"
done
"$dem2d" run -h | grep -q -- "--out=DIR" || fail "run -h does not mention --out=DIR"
"$dem2d" > /dev/null 2> "$tmp/err"; code=$?
[ "$code" -eq 2 ] || fail "no arguments: exit code $code, expected 2"
grep -q "^usage" "$tmp/err" || fail "no arguments: no usage on stderr"
"$dem2d" run "$src/python/tests/reader_scene.toml" --bogus > /dev/null 2> "$tmp/err"; code=$?
[ "$code" -eq 2 ] || fail "an unknown option: exit code $code, expected 2"
grep -q "unexpected argument '--bogus'" "$tmp/err" || fail "an unknown option is not named"
grep -q "^usage: dem2d run" "$tmp/err" || fail "an unknown option: not the run usage"
"$dem2d" run "$src/python/tests/reader_scene.toml" --out="$tmp/a" --quiet || fail "--out=DIR refused"
"$dem2d" run "$src/python/tests/reader_scene.toml" --out "$tmp/b" --quiet || fail "--out DIR refused"
for f in timeseries.csv state_final.csv breakage_events.csv; do
  cmp -s "$tmp/a/$f" "$tmp/b/$f" || fail "--out=DIR and --out DIR differ in $f"
done
echo "PASS"
