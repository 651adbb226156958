#!/usr/bin/env bash
# dem2d says what it is and speaks one list of exit codes: `dem2d --version` gives the version of
# CMakeLists.txt (and of the Python reader), the git commit of the source tree it was built from, the
# build type and the compiler; `dem2d --help`, every `dem2d COMMAND --help` and docs/scene_reference.md's
# "Exit codes" table give the same codes.
#   test_identity.sh DEM2D SOURCE_DIR
set -u
dem2d=$1; src=$2
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
"$dem2d" --version > "$tmp/v" 2> "$tmp/err" || fail "dem2d --version: exit $?"
[ ! -s "$tmp/err" ] || fail "dem2d --version wrote to stderr"
version=$(sed -n 's/^project(dem2d VERSION \([0-9.]*\).*/\1/p' "$src/CMakeLists.txt")
[ -n "$version" ] || fail "no project VERSION in CMakeLists.txt"
grep -qx "dem2d $version" "$tmp/v" || fail "first line is not 'dem2d $version': $(head -1 "$tmp/v")"
grep -q "__version__ = \"$version\"" "$src/python/dem2d/__init__.py" || fail "python/dem2d/__init__.py's __version__ is not $version"
if commit=$(git -C "$src" rev-parse HEAD 2>/dev/null); then
  grep -q "^git commit $commit" "$tmp/v" ||
    fail "dem2d --version says '$(grep '^git commit' "$tmp/v")', the source tree's HEAD is $commit (a binary built before the last commit: make build)"
fi
grep -q "^build type [A-Za-z]" "$tmp/v" || fail "no build type"
grep -q "^compiler [A-Za-z]* [0-9]" "$tmp/v" || fail "no compiler and version"

codes_of() { grep -E '^  (0|1|2|3|4|128 \+ N) ' "$1" | awk '{print ($1 == "128") ? "128+N" : $1}' | tr '\n' ' '; }
"$dem2d" --help > "$tmp/help" || fail "dem2d --help"
expected=$(codes_of "$tmp/help")
[ "$expected" = "0 1 2 3 4 128+N " ] || fail "dem2d --help lists the exit codes '$expected'"
for cmd in run check bench clusters; do
  "$dem2d" $cmd --help > "$tmp/$cmd" || fail "dem2d $cmd --help"
  [ "$(codes_of "$tmp/$cmd")" = "$expected" ] || fail "dem2d $cmd --help lists '$(codes_of "$tmp/$cmd")', dem2d --help '$expected'"
done
docs=$(awk '/^## Exit codes/{f=1; next} f && /^## /{exit} f && /^\| *[0-9]/' "$src/docs/scene_reference.md" |
       sed -E 's/^\| *([0-9]+( \+ N)?) *\|.*/\1/; s/128 \+ N/128+N/' | tr '\n' ' ')
[ "$docs" = "$expected" ] || fail "docs/scene_reference.md lists '$docs', dem2d --help '$expected'"
echo "PASS (dem2d $version, exit codes $expected)"
