#!/usr/bin/env bash
# make test-cluster: runs a campaign locally, then through a real single-node SLURM cluster started on
# this machine (tests/cluster/local_slurm.sh), and checks that every case ran as a SLURM job and that
# every output file is bit-identical to the local run (summary.json up to its timings). The cluster is
# shut down and the scratch folder removed on every exit (trap), pass or fail.
#   tests/cluster/test_slurm_campaign.sh        the toy campaign (tests/workflow/toy)
#   CAMPAIGN=quick SCENES=validation/shear/scenes tests/cluster/test_slurm_campaign.sh
# Needs root (slurmd), slurm-wlm, munge and snakemake (scripts/install_deps.sh --cluster) and a built
# build/bin/dem2d. Exit 77 (skip) when not root.
set -uo pipefail
repo=$(cd "$(dirname "$0")/../.." && pwd)
campaign=${CAMPAIGN:-toy}
scenes=${SCENES:-tests/workflow}
[ "$(id -u)" -eq 0 ] || { echo "SKIP: needs root to start slurmd"; exit 77; }
for c in munged slurmctld slurmd sbatch snakemake flock; do
  command -v "$c" > /dev/null || { echo "FAIL: $c not found (scripts/install_deps.sh --cluster)"; exit 1; }
done
source "$repo/tests/cluster/local_slurm.sh"

T=$(mktemp -d /tmp/dem2d-test-cluster.XXXXXX)
cleanup() { slurm_stop "$T/cluster"; rm -rf "$T"; }
trap cleanup EXIT
trap 'exit 130' INT TERM
fail() {
  echo "FAIL: $*"
  for f in "$T"/*.log "$T"/cluster/log/*.log; do [ -f "$f" ] && { echo "--- $f"; tail -n 25 "$f"; }; done
  exit 1
}

# Both runs use the same paths (the outputs name their scene, and the scenes point into ROOT/runs):
# a copy of the scene folders in $T/tree, run locally, moved aside, then run through SLURM.
mkdir -p "$T/tree/$(dirname "$scenes")"
cp -r "$repo/$scenes" "$T/tree/$scenes"
run() { ROOT=$T/tree SCENES=$scenes bash "$repo/workflow/run_campaign.sh" "$campaign" "$@"; }

t0=$SECONDS
run --cores "$(nproc)" > "$T/local.log" 2>&1 || fail "local campaign"
mv "$T/tree/runs" "$T/local_runs"
t1=$SECONDS
slurm_start "$T/cluster" || fail "could not start the SLURM cluster"
t2=$SECONDS
# CI=true: Snakemake 7 then polls its cluster jobs every second instead of every 10 s
CI=true run --profile "$repo/workflow/profiles/slurm" > "$T/slurm.log" 2>&1 || fail "SLURM campaign"
t3=$SECONDS

python3 - "$T/local_runs/$campaign" "$T/tree/runs/$campaign" <<'EOF' || fail "outputs differ"
import filecmp, json, pathlib, sys
local, slurm = map(pathlib.Path, sys.argv[1:])
# files that record where, when and how long, not what was computed
RECORDS = {"provenance.json", "segments.jsonl", "dem2d.log", "run.json"}  # run.json: start time and PID
TIMINGS = {"cpu_s", "wall_s", "particle_steps_per_s"}
cases = sorted(p.name for p in local.iterdir() if p.is_dir() and not p.name.startswith("."))  # not .snakemake
bad, compared = [], 0
for case in cases:
    prov = json.loads((slurm / case / "provenance.json").read_text())
    if not prov.get("slurm_job_id"):
        bad.append(f"{case}: not run as a SLURM job")
    if prov["status"] != "completed":
        bad.append(f"{case}: {prov['status']} under SLURM")
    names = sorted(str(p.relative_to(local / case)) for p in (local / case).rglob("*") if p.is_file())
    other = sorted(str(p.relative_to(slurm / case)) for p in (slurm / case).rglob("*") if p.is_file())
    if names != other:
        bad.append(f"{case}: different files: {sorted(set(names) ^ set(other))}")
    for required in ("state_final.csv", "timeseries.csv"):
        if required not in names:
            bad.append(f"{case}: no {required}")
    for name in set(names) & set(other):
        a, b = local / case / name, slurm / case / name
        if name in RECORDS:
            continue
        if name == "summary.json":
            ja, jb = (json.loads(p.read_text()) for p in (a, b))
            same = {k: v for k, v in ja.items() if k not in TIMINGS} == {k: v for k, v in jb.items() if k not in TIMINGS}
        else:
            same = filecmp.cmp(a, b, shallow=False)
        compared += 1
        if not same:
            bad.append(f"{case}/{name} differs")
if not cases:
    bad.append("no cases")
print(f"compared {compared} files of {len(cases)} cases")
if bad:
    sys.exit("\n".join(bad))
EOF
echo "PASS: campaign $campaign through SLURM is bit-identical to the local run" \
  "(local $((t1 - t0)) s, cluster start $((t2 - t1)) s, SLURM campaign $((t3 - t2)) s)"
