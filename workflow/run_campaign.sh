#!/usr/bin/env bash
# Runs one campaign through the Snakemake workflow (what `make campaign CAMPAIGN=NAME` calls).
#   workflow/run_campaign.sh CAMPAIGN [snakemake options: --cores N, or --profile workflow/profiles/slurm]
# Environment: ROOT (default: the repository; the runs go to ROOT/runs, where the scenes' [discs_file]
# paths point), SCENES (default validation/shear/scenes, relative to ROOT), DEM2D (default: the
# repository's build/bin/dem2d), SNAKEMAKE (default snakemake), CAMPAIGN_REPORT (default yes; "no"
# skips the campaign's own shear report, for a caller that writes it: make report).
# Exit 0 when every case completed; 1 when one did not (blow-up, failed, not run) -- the summary
# RUNS/CAMPAIGN/campaign_summary.{json,md} is written either way; else Snakemake's own failure.
set -uo pipefail
[ $# -ge 1 ] || { echo "usage: $0 CAMPAIGN [snakemake options]" >&2; exit 2; }
campaign=$1; shift
wf=$(cd "$(dirname "$0")" && pwd)
root=$(cd "${ROOT:-$wf/..}" && pwd)
scenes=${SCENES:-validation/shear/scenes}
runs_abs=$root/runs
mkdir -p "$runs_abs"
# Snakemake runs in runs/ (-d), so a relative profile path would no longer be found
args=()
while [ $# -gt 0 ]; do
  args+=("$1")
  if [ "$1" = --profile ] && [ $# -ge 2 ]; then args+=("$(realpath "$2")"); shift; fi
  shift
done

# One driver per campaign at a time: that is what makes the --unlock below safe (Snakemake keeps its
# records in runs/<campaign>/.snakemake, so different campaigns may run at once).
mkdir -p "$runs_abs/$campaign"
exec 9> "$runs_abs/$campaign/.campaign.lock"
flock -n 9 || { echo "run_campaign: campaign $campaign is already running in $runs_abs" >&2; exit 1; }

sm=("${SNAKEMAKE:-snakemake}" -s "$wf/Snakefile" -d "$runs_abs/$campaign"
    --config "campaign=$campaign" "root=$root" "scenes=$scenes"
    "campaign_report=${CAMPAIGN_REPORT:-yes}" ${DEM2D:+"dem2d=$DEM2D"})
# A campaign killed earlier leaves Snakemake's lock behind.
"${sm[@]}" --unlock > /dev/null 2>&1

# A case that failed on both attempts has a provenance.json saying so, which Snakemake counts as
# done: drop those markers, so that this run tries the failed cases again (and what starts from
# them). Snakemake does not remake a missing input of an up-to-date output, so when a case has no
# marker (failed, or its job died), the campaign summary is forced to rerun: that remakes the case.
missing=$(python3 - "$root/$scenes/$campaign" "$runs_abs/$campaign" <<'EOF'
import json, pathlib, sys
scenes, runs = map(pathlib.Path, sys.argv[1:])
missing = False
for case in sorted(p.stem for p in scenes.glob("*.toml")):
    marker = runs / case / "provenance.json"
    try:
        failed = json.loads(marker.read_text()).get("status") == "failed"
    except FileNotFoundError:
        missing = True
        continue
    except ValueError:
        failed = True   # half a marker is no marker
    if failed:
        marker.unlink()
        missing = True
print("missing" if missing else "")
EOF
)
[ "$missing" = missing ] && args+=(--forcerun campaign_summary)

"${sm[@]}" --keep-going --rerun-incomplete "${args[@]}"
status=$?
summary=$runs_abs/$campaign/campaign_summary.json
[ -f "$summary" ] || { echo "run_campaign: no summary (snakemake exit $status)" >&2; exit $((status ? status : 1)); }
[ -f "${summary%.json}.md" ] && cat "${summary%.json}.md"
python3 - "$summary" <<'EOF' || { [ "$status" -eq 0 ] && status=1; }
import json, sys
cases = json.load(open(sys.argv[1]))["cases"]
bad = [f"{c['case']} ({c['status']})" for c in cases if c["status"] != "completed"]
if bad:
    sys.exit("run_campaign: not completed: " + ", ".join(bad))
EOF
echo "run_campaign: summary in $summary"
exit $status
