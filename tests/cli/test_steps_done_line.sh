#!/usr/bin/env bash
# The last line of `dem2d run` on stderr gives the steps done, not the steps requested: a run that
# stops at rest ([stop] at_rest, added with --set to examples/bonded_column) says how many steps it
# did (summary.json's steps_done) and how many were requested; a run to its end says its full count.
#   test_steps_done_line.sh DEM2D SOURCE_DIR
set -u
dem2d=$1; src=$2
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
field() { sed -n "s/^ *\"$1\": \([0-9]*\),*$/\1/p" "$2"; }
scene="$src/examples/bonded_column/scene.toml"
"$dem2d" run "$scene" --set stop.at_rest=true --out "$tmp/rest" 2> "$tmp/rest.err" || fail "the at-rest run: exit $?"
done_=$(field steps_done "$tmp/rest/summary.json"); requested=$(field steps_requested "$tmp/rest/summary.json")
[ -n "$done_" ] && [ "$done_" -lt "$requested" ] || fail "the run did not stop early ($done_ of $requested): the test would check nothing"
last=$(tail -1 "$tmp/rest.err")
[ "$last" = "dem2d: $done_ steps done (stopped at rest; $requested requested); outputs in $tmp/rest" ] || fail "last line: '$last' (steps done $done_)"
"$dem2d" run "$src/python/tests/reader_scene.toml" --out "$tmp/full" 2> "$tmp/full.err" || fail "the full run: exit $?"
done_=$(field steps_done "$tmp/full/summary.json")
[ "$(tail -1 "$tmp/full.err")" = "dem2d: $done_ steps done ($done_ requested); outputs in $tmp/full" ] || fail "last line of a full run: '$(tail -1 "$tmp/full.err")'"
"$dem2d" run "$src/python/tests/reader_scene.toml" --out "$tmp/quiet" --quiet 2> "$tmp/quiet.err" || fail "--quiet run"
[ ! -s "$tmp/quiet.err" ] || fail "--quiet wrote to stderr: $(cat "$tmp/quiet.err")"
echo PASS
