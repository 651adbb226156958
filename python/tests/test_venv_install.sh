#!/usr/bin/env bash
# The reader installs as docs/python.md says, offline: a venv that sees Debian's python3-numpy and
# python3-setuptools (--system-site-packages), `pip install --no-build-isolation ./python` with no
# package index (PIP_NO_INDEX: nothing may come from the network), then, from outside the
# repository and without PYTHONPATH, the installed package loads a finished run and a killed one and
# gives arrays, and its version is the solver's (`dem2d --version`).
#   test_venv_install.sh DEM2D SOURCE_DIR
set -u
dem2d=$1; src=$2
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
unset PYTHONPATH
export PIP_NO_INDEX=1 PIP_DISABLE_PIP_VERSION_CHECK=1 PIP_NO_INPUT=1
cd "$tmp" || exit 1
/usr/bin/python3 -m venv --system-site-packages venv || fail "python3 -m venv (scripts/install_deps.sh installs python3-venv)"
cp -r "$src/python" python  # the build writes python/build and python/*.egg-info: a copy keeps the source tree clean
venv/bin/pip install --no-build-isolation ./python > pip.log 2>&1 || { cat pip.log; fail "pip install --no-build-isolation ./python"; }
rm -rf python

"$dem2d" run "$src/python/tests/reader_scene.toml" --out finished --quiet || fail "the reader scene did not run"
"$dem2d" run "$src/examples/shear_cell/scene.toml" --out killed --quiet & pid=$!
for _ in $(seq 600); do rows=$(grep -vc '^#' killed/timeseries.csv 2>/dev/null); [ "${rows:-0}" -gt 5 ] && break; sleep 0.05; done
kill -KILL $pid; wait $pid 2>/dev/null

version=$("$dem2d" --version | sed -n 's/^dem2d \([^ ]*\).*/\1/p')
venv/bin/python - "$version" <<'EOF' || fail "the installed reader"
import sys, warnings
import numpy
import dem2d
assert "/venv/" in dem2d.__file__, f"dem2d imported from {dem2d.__file__}, not the venv"
assert dem2d.__version__ == sys.argv[1], f"python package version {dem2d.__version__}, dem2d --version {sys.argv[1]}"
run = dem2d.load_run("finished")
assert run.status == "completed", run.status
ts = run.timeseries
assert isinstance(ts["kinetic_J"], numpy.ndarray) and ts["kinetic_J"].dtype == float and len(ts["kinetic_J"]) > 10
state = run.state_at(run.summary["time_s"])
assert state["id"].dtype.kind == "i" and len(state["id"]) == run.summary["discs"]
contacts = run.contacts_at(8e-4)
assert set(contacts["kind"]) <= {"contact", "wall", "bond"}
assert len(run.frames) > 0 and len(run.frames[-1].discs["radius"]) == run.summary["discs"]
with warnings.catch_warnings():
    warnings.simplefilter("ignore", dem2d.PartialRowWarning)
    killed = dem2d.load_run("killed")
    n = len(killed.timeseries["time_s"])
assert killed.status == "incomplete", killed.status
assert n > 5, n
print(f"installed dem2d {dem2d.__version__} from {dem2d.__file__}: finished run {len(ts['time_s'])} rows, killed run {n} rows")
EOF
echo PASS
