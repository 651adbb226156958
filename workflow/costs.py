"""Cluster resources of a case from its measured cost (workflow/costs.json).

costs.json maps "<campaign>/<case>" keys, or fnmatch patterns of them ("paper/*_prepare"), to the
cost of one run: cpu_s (CPU seconds) and max_rss_mb (peak resident memory of dem2d), as measured by
run_case.py into each case's provenance.json; `python3 -m workflow.measure_costs RUNS/<campaign>`
writes the measured entries. Lookup: the exact key, else the first matching pattern in file order,
else "default".
"""
import fnmatch
import json
import math
from pathlib import Path

COSTS = Path(__file__).resolve().parent / "costs.json"

# A SLURM job also runs Snakemake itself (about 100-150 MB) around dem2d, and starts it (seconds).
SNAKEMAKE_MB = 300
START_MIN = 5
SAFETY = 3          # run-to-run and node-to-node spread of the CPU time


def load(path=COSTS):
    return json.loads(Path(path).read_text(encoding="utf-8"))


def cost(table, campaign, case):
    key = f"{campaign}/{case}"
    entries = table.get("cases", {})
    if key in entries:
        return entries[key]
    for pattern, entry in entries.items():
        if fnmatch.fnmatchcase(key, pattern):
            return entry
    return table["default"]


def runtime_min(entry, attempt=1):
    # a retry gets twice the time: it resumes from the checkpoint the timed-out attempt wrote
    return (START_MIN + math.ceil(SAFETY * entry["cpu_s"] / 60)) * attempt


def mem_mb(entry, attempt=1):
    return (SNAKEMAKE_MB + math.ceil(2 * entry["max_rss_mb"])) * attempt
